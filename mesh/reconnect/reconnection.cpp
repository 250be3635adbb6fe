#include "mesh/reconnect/reconnection.h"

#include <cmath>
#include <limits>
#include <span>

#include "mesh/core/cavity.h"
#include "mesh/core/enum_names.h"
#include "mesh/core/near_coplanar.h"
#include "mesh/core/predicates.h"

namespace tetopt {

const char* ToString(ReconnectResult result) {
  switch (result) {
    case ReconnectResult::kApplied: return "applied";
    case ReconnectResult::kNoImprovement: return "no_improvement";
    case ReconnectResult::kWouldInvert: return "would_invert";
    case ReconnectResult::kConstrained: return "constrained";
    case ReconnectResult::kNotApplicable: return "not_applicable";
    case ReconnectResult::kLockedSliver: return "locked_sliver";
    case ReconnectResult::kVolumeBudget: return "volume_budget";
  }
  return "unknown";
}

bool FromString(std::string_view name, ReconnectResult* result) {
  return FromStringAmong(name,
                         {ReconnectResult::kApplied, ReconnectResult::kNoImprovement,
                          ReconnectResult::kWouldInvert, ReconnectResult::kConstrained,
                          ReconnectResult::kNotApplicable, ReconnectResult::kLockedSliver,
                          ReconnectResult::kVolumeBudget},
                         result);
}

const char* ToString(ReconnectKind kind) {
  return kind == ReconnectKind::kEdgeRemoval ? "edge_removal" : "multi_face_removal";
}

bool FromString(std::string_view name, ReconnectKind* kind) {
  return FromStringAmong(name, {ReconnectKind::kEdgeRemoval, ReconnectKind::kMultiFaceRemoval}, kind);
}

double TetQualityOf(const TetMesh& mesh, const quality::TetQuality& quality, Index t) {
  const Tet& v = mesh.TetVertices(t);
  return quality(mesh.Point(v[0]), mesh.Point(v[1]), mesh.Point(v[2]), mesh.Point(v[3]));
}

double NewTetScore(const TetMesh& mesh, const SwapContext& context, const ReconnectRules& rules, const Tet& v,
                   double locked_limit, bool* locked_rejected) {
  constexpr double kForbidden = -std::numeric_limits<double>::infinity();
  const Eigen::Vector3d& p0 = mesh.Point(v[0]);
  const Eigen::Vector3d& p1 = mesh.Point(v[1]);
  const Eigen::Vector3d& p2 = mesh.Point(v[2]);
  const Eigen::Vector3d& p3 = mesh.Point(v[3]);
  if (!CertainlyPositive(p0, p1, p2, p3) || Orient3d(p0, p1, p2, p3) <= 0) return kForbidden;
  const double q = rules.quality(p0, p1, p2, p3);
  if (!std::isfinite(q)) return kForbidden;
  if (q < locked_limit && context.IsLocked(v)) {
    *locked_rejected = true;
    return kForbidden;
  }
  return q;
}

ReconnectResult ApplyReconnection(TetMesh& mesh, SwapContext& context, const Reconnection& plan,
                                  Index* new_ids) {
  std::array<int, kMaxNewTets> regions;
  regions.fill(plan.region);
  const ReplaceResult r =
      ReplaceTets(mesh, std::span<const Index>(plan.old_tets.data(), plan.num_old),
                  std::span<const Tet>(plan.new_tets.data(), plan.num_new),
                  std::span<const int>(regions.data(), plan.num_new), new_ids, plan.boundary_tag);
  if (r != ReplaceResult::kApplied) return ReconnectResult::kNotApplicable;
  if (plan.volume_change != 0.0) context.Spend(plan.volume_change);
  return ReconnectResult::kApplied;
}

}  // namespace tetopt
