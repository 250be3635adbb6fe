// The corpus of the end-to-end invariant tests: the meshes of tests/data
// that hold tets (two regions with an interface, a real mesh with many
// boundary-locked tets) and small generated ones.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/core/tet_mesh.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/io/mesh_io.h"

namespace tetopt::test {

struct CorpusMesh {
  std::string name;
  TetMesh mesh;
};

inline TetMesh Generated(RandomMeshKind kind, std::int64_t points, std::uint64_t seed) {
  RandomMeshOptions o;
  o.kind = kind;
  o.num_points = points;
  o.seed = seed;
  return GenerateRandomMesh(o);
}

/// cube.mesh, cube41.msh, house2, rand1 (300 points, seed 7), rand2 (400, seed 8).
inline std::vector<CorpusMesh> BaseCorpus() {
  const std::string data = TETOPT_TEST_DATA;
  std::vector<CorpusMesh> corpus;
  corpus.push_back({"cube.mesh", ReadMesh(data + "/cube.mesh")});
  corpus.push_back({"cube41.msh", ReadMesh(data + "/cube41.msh")});
  corpus.push_back({"house2", ReadMesh(data + "/house2/house2.node")});
  corpus.push_back({"rand1 300", Generated(RandomMeshKind::kRand1, 300, 7)});
  corpus.push_back({"rand2 400", Generated(RandomMeshKind::kRand2, 400, 8)});
  return corpus;
}

}  // namespace tetopt::test
