// The paper's random test meshes (section 4): rand1 and rand2.
//
// The unit cube is split into 6 tets. Random points are inserted one at a
// time; each is joined to the vertices of the tet that contains it. A point
// close to a face of that tet (closer than snap_fraction times the tet's
// mean edge length) is projected onto the face, or onto the edge when two
// faces qualify, and the tets sharing that face or edge are split. A point
// close to three or more faces, or projected close to a vertex, is skipped.
// No swapping or smoothing is done, so the mesh is poor on purpose.
//
// Skipping crowded points is what gives the paper's figures, but the share
// of skipped candidates grows with the mesh (rand1 at 1086 points draws
// about 45 candidates per point; at 100,000 points about 500). The kUniform
// kind therefore sends a crowded point to the edge of its two closest faces
// instead, which skips almost nothing: use it for large meshes.
#pragma once

#include <cstdint>
#include <string_view>

#include "mesh/core/tet_mesh.h"

namespace tetopt {

enum class RandomMeshKind {
  kRand1,  ///< points uniform in the cube (paper: 1086 points)
  kRand2,  ///< points from a Gaussian at the centre, sigma 0.15 (paper: 5086 points)
  kUniform,  ///< uniform points like rand1, crowded points snapped to an edge (fast at any size)
};

const char* ToString(RandomMeshKind kind);
bool FromString(std::string_view name, RandomMeshKind* kind);

struct RandomMeshOptions {
  RandomMeshKind kind = RandomMeshKind::kRand1;
  /// Vertices of the final mesh, the 8 cube corners included; 0 means the
  /// paper's count (1086 for rand1, 5086 for rand2).
  std::int64_t num_points = 0;
  /// Seed of the 64-bit Mersenne Twister; the same seed gives the same mesh.
  std::uint64_t seed = 1;
  /// Snap distance as a fraction of the containing tet's mean edge length;
  /// 0 means the paper's value (0.2 for rand1, 0.15 for rand2).
  double snap_fraction = 0.0;
  /// Standard deviation of the rand2 Gaussian (unit-cube lengths).
  double sigma = 0.15;
  /// Stop after this many candidate points even if num_points is not reached.
  std::int64_t max_candidates_factor = 2000;
};

enum class RandomMeshTermination {
  kReachedPointCount,  ///< the mesh has num_points vertices
  kCandidateLimit,     ///< max_candidates_factor * num_points candidates were tried
};
const char* ToString(RandomMeshTermination t);

struct RandomMeshSummary {
  RandomMeshTermination termination = RandomMeshTermination::kReachedPointCount;
  std::int64_t candidates = 0;         ///< random points drawn
  std::int64_t inserted_interior = 0;  ///< 1-to-4 splits
  std::int64_t inserted_on_face = 0;   ///< points projected onto a face
  std::int64_t inserted_on_edge = 0;   ///< points projected onto an edge
  std::int64_t skipped_near_vertex = 0;  ///< points close to three faces or to a vertex
  std::int64_t skipped_invalid = 0;    ///< projections that would make a bad tet
  std::int64_t walk_steps = 0;         ///< tets visited by point location
  double seconds = 0.0;
};

/// Generates a paper-style random mesh. Boundary faces carry tags 1..6:
/// x = 0, x = 1, y = 0, y = 1, z = 0, z = 1. Region 1 everywhere.
TetMesh GenerateRandomMesh(const RandomMeshOptions& options, RandomMeshSummary* summary = nullptr);

/// The unit cube split into 6 tets around the diagonal (0,0,0)-(1,1,1).
MeshData UnitCubeData();

}  // namespace tetopt
