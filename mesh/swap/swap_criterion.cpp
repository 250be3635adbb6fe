#include "mesh/swap/swap_criterion.h"

#include <algorithm>

#include "mesh/core/enum_names.h"
#include "mesh/measure/max_dihedral.h"
#include "mesh/core/predicates.h"

namespace tetopt {

const char* ToString(SwapCriterion criterion) {
  switch (criterion) {
    case SwapCriterion::kInSphere: return "insphere";
    case SwapCriterion::kMinMax: return "minmax";
  }
  return "unknown";
}

bool FromString(std::string_view name, SwapCriterion* criterion) {
  return FromStringAmong(name, {SwapCriterion::kInSphere, SwapCriterion::kMinMax}, criterion);
}

double TetMaxDihedralKey(const TetMesh& mesh, Index t) {
  const Tet& v = mesh.TetVertices(t);
  return MaxDihedralKey(mesh.Point(v[0]), mesh.Point(v[1]), mesh.Point(v[2]), mesh.Point(v[3]));
}

double OldMaxDihedral(const TetMesh& mesh, const FaceConfig& config) {
  double m = 0.0;
  for (int i = 0; i < config.num_old; ++i) {
    const Tet& v = mesh.TetVertices(config.old_tets[i]);
    m = std::max(m, MaxDihedralAngle(mesh.Point(v[0]), mesh.Point(v[1]), mesh.Point(v[2]), mesh.Point(v[3])));
  }
  return m;
}

double NewMaxDihedral(const TetMesh& mesh, const FaceConfig& config) {
  double m = 0.0;
  for (int i = 0; i < config.num_new; ++i) {
    const Tet& v = config.new_tets[i];
    m = std::max(m, MaxDihedralAngle(mesh.Point(v[0]), mesh.Point(v[1]), mesh.Point(v[2]), mesh.Point(v[3])));
  }
  return m;
}

int FaceInSphere(const TetMesh& mesh, Index t, int f) {
  const Tet& v = mesh.TetVertices(t);
  const FaceRef across = mesh.Neighbor(t, f);
  const Index b = mesh.TetVertices(FaceTet(across))[FaceCorner(across)];
  return InSphere(mesh.Point(v[0]), mesh.Point(v[1]), mesh.Point(v[2]), mesh.Point(v[3]), mesh.Point(b));
}

bool InSpherePrefersNew(int face_in_sphere, const FaceConfig& config) {
  return config.num_new < config.num_old ? face_in_sphere >= 0 : face_in_sphere > 0;
}

bool MinMaxPrefersNew(const TetMesh& mesh, const FaceConfig& config, double relative_margin,
                      std::span<const double> old_keys) {
  const bool to_fewer = config.num_new < config.num_old;
  double old_key = 0.0;
  for (int i = 0; i < config.num_old; ++i) {
    const Index t = config.old_tets[i];
    old_key = std::max(old_key, old_keys.empty() ? TetMaxDihedralKey(mesh, t) : old_keys[t]);
  }
  const double bound = to_fewer ? old_key : old_key * (1.0 - relative_margin);
  // Stop at the first new tet that reaches the bound: most candidates fail.
  for (int i = 0; i < config.num_new; ++i) {
    const Tet& v = config.new_tets[i];
    const double key = MaxDihedralKey(mesh.Point(v[0]), mesh.Point(v[1]), mesh.Point(v[2]), mesh.Point(v[3]));
    if (!(to_fewer ? key <= bound : key < bound)) return false;  // NaN-safe
  }
  return true;
}

bool PrefersNewConfiguration(SwapCriterion criterion, const TetMesh& mesh, const FaceConfig& config,
                             double relative_margin, std::span<const double> old_keys) {
  if (criterion == SwapCriterion::kInSphere) {
    const Index t = config.old_tets[0];
    const Tet& v = mesh.TetVertices(t);
    const int f = static_cast<int>(std::find(v.begin(), v.end(), config.a) - v.begin());
    return InSpherePrefersNew(FaceInSphere(mesh, t, f), config);
  }
  return MinMaxPrefersNew(mesh, config, relative_margin, old_keys);
}

}  // namespace tetopt
