// The two face-swapping criteria of Freitag & Ollivier-Gooch and how each
// chooses between the two configurations of a reconfigurable face.
//
// Ties follow the paper: two tets are preferred to three, and a 2-2 or 4-4
// swap is not made on a tie.
#pragma once

#include <span>
#include <string_view>

#include "mesh/swap/face_config.h"
#include "mesh/core/tet_mesh.h"

namespace tetopt {

enum class SwapCriterion {
  kInSphere,  ///< no tet's circumsphere may contain the fifth point (locally Delaunay)
  kMinMax,    ///< the configuration with the smaller largest dihedral angle
};

/// "insphere" or "minmax".
const char* ToString(SwapCriterion criterion);
/// Parses a name written by ToString; false (and *criterion unchanged) if unknown.
bool FromString(std::string_view name, SwapCriterion* criterion);

/// The exact sign of InSphere(t, b) for the interior face (t, f), where b is
/// the apex across the face: +1 if b lies strictly inside the circumsphere
/// of t (the face is not locally Delaunay), 0 on it, -1 outside. The sign is
/// a property of the five points: every tet of either configuration gives it.
int FaceInSphere(const TetMesh& mesh, Index t, int f);

/// In-sphere decision from that sign: a swap to as many or more tets (2-3,
/// 2-2, 4-4) needs +1, a 3-2 needs +1 or 0. A face with sign -1 keeps its
/// configuration whatever its kind.
bool InSpherePrefersNew(int face_in_sphere, const FaceConfig& config);

/// Minmax decision: compares the largest dihedral angles in floating point
/// by MaxDihedralKey (which increases with the angle). A swap to as many or
/// more tets needs new < old * (1 - relative_margin); a 3-2 needs new <= old.
/// The margin is far above rounding, so the reverse swap is never preferred
/// right after and swapping cannot cycle. old_keys, if not empty, holds
/// MaxDihedralKey per tet slot and spares recomputing the old tets.
bool MinMaxPrefersNew(const TetMesh& mesh, const FaceConfig& config, double relative_margin,
                      std::span<const double> old_keys = {});

/// True if `criterion` prefers config.new_tets to the configuration in the
/// mesh (config.old_tets); config must be reconfigurable.
bool PrefersNewConfiguration(SwapCriterion criterion, const TetMesh& mesh, const FaceConfig& config,
                             double relative_margin, std::span<const double> old_keys = {});

/// MaxDihedralKey of live tet t.
double TetMaxDihedralKey(const TetMesh& mesh, Index t);

/// The largest dihedral angle (radians) of the old configuration and of the
/// new one, for reports and tests.
double OldMaxDihedral(const TetMesh& mesh, const FaceConfig& config);
double NewMaxDihedral(const TetMesh& mesh, const FaceConfig& config);

}  // namespace tetopt
