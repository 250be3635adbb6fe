#include "mesh/smooth/global_smooth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include <ceres/ceres.h>

#include "mesh/core/enum_names.h"
#include "mesh/core/predicates.h"
#include "mesh/smooth/smooth_element.h"
#include "mesh/smooth/smooth_orient.h"
#include "quality/hex_corner.h"
#include "quality/mean_ratio.h"
#include "quality/tet_dihedral.h"

namespace tetopt {

const char* ToString(GlobalTermination termination) {
  switch (termination) {
    case GlobalTermination::kConverged: return "converged";
    case GlobalTermination::kIterationLimit: return "iteration_limit";
    case GlobalTermination::kNoImprovement: return "no_improvement";
    case GlobalTermination::kInfeasibleStart: return "infeasible_start";
    case GlobalTermination::kNothingToMove: return "nothing_to_move";
    case GlobalTermination::kStopped: return "stopped";
  }
  return "unknown";
}

bool FromString(std::string_view name, GlobalTermination* termination) {
  return FromStringAmong(name,
                         {GlobalTermination::kConverged, GlobalTermination::kIterationLimit,
                          GlobalTermination::kNoImprovement, GlobalTermination::kInfeasibleStart,
                          GlobalTermination::kNothingToMove, GlobalTermination::kStopped},
                         termination);
}

namespace {

/// A corner: the corner vertex and its three edge ends, positively oriented
/// in a valid mesh (a tet's corner 0, or a hex corner of quality/hex_corner.h).
using Corner = std::array<Index, 4>;

/// The corners of the barrier (those with a free vertex) and the matrix
/// that maps the ideal corner to the identity.
struct Corners {
  std::vector<Corner> list;
  Eigen::Matrix3d ideal_inverse;
};

bool HasFree(const Corner& c, const std::vector<Index>& slot) {
  return std::any_of(c.begin(), c.end(), [&](Index v) { return slot[v] >= 0; });
}

Corners CornersOf(const TetMesh& mesh, const std::vector<Index>& slot) {
  Corners out{{}, quality::RegularTetCornerInverse()};
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    const Tet& v = mesh.TetVertices(t);
    const Corner c = {v[0], v[1], v[2], v[3]};
    if (HasFree(c, slot)) out.list.push_back(c);
  }
  return out;
}

Corners CornersOf(const HexMesh& mesh, const std::vector<Index>& slot) {
  Corners out{{}, Eigen::Matrix3d::Identity()};
  for (Index h = 0; h < mesh.NumHexes(); ++h) {
    const HexCell& v = mesh.HexVertices(h);
    for (int k = 0; k < 8; ++k) {
      const auto& n = quality::kHexCornerNeighbors[k];
      const Corner c = {v[k], v[n[0]], v[n[1]], v[n[2]]};
      if (HasFree(c, slot)) out.list.push_back(c);
    }
  }
  return out;
}

/// f^p, exact for the usual powers.
double Power(double f, double p) { return p == 1.0 ? f : p == 2.0 ? f * f : std::pow(f, p); }

/// The barrier F(x) = sum over corners of f^p, x the free vertices'
/// coordinates (3 per slot); the other vertices sit at `fixed`.
class Barrier final : public ceres::FirstOrderFunction {
 public:
  Barrier(const std::vector<Eigen::Vector3d>& fixed, const std::vector<Index>& slot, const Corners& corners,
          int num_free, double power)
      : fixed_(fixed), slot_(slot), corners_(corners), num_free_(num_free), power_(power) {}

  bool Evaluate(const double* x, double* cost, double* gradient) const override {
    ++evaluations_;
    if (gradient != nullptr) std::fill(gradient, gradient + NumParameters(), 0.0);
    double total = 0.0;
    std::array<Eigen::Vector3d, 4> g;
    for (const Corner& c : corners_.list) {
      const Eigen::Vector3d p[4] = {At(x, c[0]), At(x, c[1]), At(x, c[2]), At(x, c[3])};
      const double f = quality::TetInverseMeanRatio(p[0], p[1], p[2], p[3], corners_.ideal_inverse,
                                                    gradient != nullptr ? &g : nullptr);
      if (!std::isfinite(f)) return false;  // flat or inverted: outside the barrier's domain
      total += Power(f, power_);
      if (gradient == nullptr) continue;
      const double w = power_ * Power(f, power_ - 1.0);
      for (int i = 0; i < 4; ++i) {
        const Index s = slot_[c[i]];
        if (s < 0) continue;
        for (int d = 0; d < 3; ++d) gradient[3 * s + d] += w * g[i][d];
      }
    }
    *cost = total;
    return std::isfinite(total);
  }

  int NumParameters() const override { return 3 * num_free_; }
  std::int64_t evaluations() const { return evaluations_; }

  Eigen::Vector3d At(const double* x, Index v) const {
    const Index s = slot_[v];
    return s < 0 ? fixed_[v] : Eigen::Vector3d(x[3 * s], x[3 * s + 1], x[3 * s + 2]);
  }

 private:
  const std::vector<Eigen::Vector3d>& fixed_;
  const std::vector<Index>& slot_;
  const Corners& corners_;
  int num_free_;
  double power_;
  mutable std::int64_t evaluations_ = 0;
};

/// Counts the accepted iterates at which some corner is not positive by the
/// exact predicate (Ceres writes each accepted iterate to the parameters),
/// and ends the solve when `stop` (may be null) says stop.
class ValidityCheck final : public ceres::IterationCallback {
 public:
  ValidityCheck(const Barrier& barrier, const Corners& corners, const double* x, StopCheck* stop)
      : barrier_(barrier), corners_(corners), x_(x), stop_(stop) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    for (const Corner& c : corners_.list) {
      if (Orient3d(barrier_.At(x_, c[0]), barrier_.At(x_, c[1]), barrier_.At(x_, c[2]), barrier_.At(x_, c[3])) <= 0) {
        ++invalid_;
        break;
      }
    }
    if (stop_ != nullptr && stop_->ShouldStop()) {
      stopped_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }
  Index invalid() const { return invalid_; }
  bool stopped() const { return stopped_; }

 private:
  const Barrier& barrier_;
  const Corners& corners_;
  const double* x_;
  StopCheck* stop_;
  Index invalid_ = 0;
  bool stopped_ = false;
};

/// The smallest and largest dihedral angle of every tet (radians), for the
/// angle band; unused for hexes.
struct TetAngles {
  double low, high;
};

TetAngles AnglesOf(const TetMesh& mesh, Index t) {
  const auto p = mesh.TetPoints(t);
  double a[6];
  quality::DihedralAngles(p[0], p[1], p[2], p[3], a);
  return {*std::min_element(a, a + 6), *std::max_element(a, a + 6)};
}

template <typename E>
double MovableMinimum(const typename E::Mesh& mesh, const SmoothTopology& topology,
                      typename E::Criterion criterion) {
  double minimum = std::numeric_limits<double>::infinity();
  for (Index t = 0; t < E::NumCellSlots(mesh); ++t) {
    if (!E::IsLive(mesh, t)) continue;
    const std::span<const Index> cell = E::CellVertices(mesh, t);
    if (std::none_of(cell.begin(), cell.end(), [&](Index v) { return topology.IsMovable(v); })) continue;
    minimum = std::min(minimum, E::CellQuality(mesh, t, criterion));
  }
  return minimum;
}

/// True if every movable tet that had its angles within the band still
/// has (tets only; `inside` holds the start's verdict per tet slot).
bool KeepsBand(const TetMesh& mesh, const AngleBand& band, const std::vector<char>& inside) {
  const double low = band.min_degrees * M_PI / 180.0 + 1e-9, high = band.max_degrees * M_PI / 180.0 - 1e-9;
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!inside[t]) continue;
    const TetAngles a = AnglesOf(mesh, t);
    if (a.low < low || a.high > high) return false;
  }
  return true;
}
bool KeepsBand(const HexMesh&, const AngleBand&, const std::vector<char>&) { return true; }

std::vector<char> InsideBand(const TetMesh& mesh, const AngleBand& band, const std::vector<Index>& slot) {
  std::vector<char> inside(mesh.NumTetSlots(), 0);
  if (!band.enabled) return inside;
  const double low = band.min_degrees * M_PI / 180.0 + 1e-9, high = band.max_degrees * M_PI / 180.0 - 1e-9;
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    const Tet& v = mesh.TetVertices(t);
    if (std::none_of(v.begin(), v.end(), [&](Index u) { return slot[u] >= 0; })) continue;
    const TetAngles a = AnglesOf(mesh, t);
    inside[t] = a.low >= low && a.high <= high;
  }
  return inside;
}
std::vector<char> InsideBand(const HexMesh&, const AngleBand&, const std::vector<Index>&) { return {}; }

template <typename E>
GlobalPassResult Pass(typename E::Mesh& mesh, const SmoothTopology& topology,
                      const BasicSmoothOptions<typename E::Criterion>& options) {
  GlobalPassResult result;
  const GlobalSmoothOptions& go = options.global;
  std::vector<Index> slot(mesh.NumVertices(), -1);
  std::vector<Index> free;
  for (Index v = 0; v < mesh.NumVertices(); ++v) {
    if (!topology.IsMovable(v)) continue;
    slot[v] = static_cast<Index>(free.size());
    free.push_back(v);
  }
  if (free.empty()) return result;
  std::vector<Eigen::Vector3d> start(mesh.NumVertices());
  for (Index v = 0; v < mesh.NumVertices(); ++v) start[v] = mesh.Point(v);
  const Corners corners = CornersOf(mesh, slot);

  std::vector<double> x(3 * free.size());
  for (std::size_t k = 0; k < free.size(); ++k) {
    for (int d = 0; d < 3; ++d) x[3 * k + d] = start[free[k]][d];
  }
  // Owned by the problem; read through `barrier` while the problem lives.
  auto* barrier = new Barrier(start, slot, corners, static_cast<int>(free.size()), go.barrier_power);
  ceres::GradientProblem problem(barrier);
  double cost = 0.0;
  if (!barrier->Evaluate(x.data(), &cost, nullptr)) {
    result.termination = GlobalTermination::kInfeasibleStart;
    return result;
  }
  result.objective_before = result.objective_after = cost;

  ceres::GradientProblemSolver::Options so;
  so.line_search_direction_type = ceres::LBFGS;
  so.max_lbfgs_rank = go.lbfgs_rank;
  so.max_num_iterations = go.max_iterations;
  so.function_tolerance = go.function_tolerance;
  so.gradient_tolerance = go.gradient_tolerance;
  so.parameter_tolerance = go.parameter_tolerance;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.update_state_every_iteration = true;
  ValidityCheck check(*barrier, corners, x.data(), options.stop);
  so.callbacks.push_back(&check);
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(so, problem, x.data(), &summary);
  result.iterations = static_cast<int>(summary.iterations.size()) - 1;
  result.evaluations = barrier->evaluations();
  result.invalid_iterates = check.invalid();

  // Never worse: the largest fraction 2^-h of the step that keeps every
  // corner valid (within the margin where it was), the angle band, and the
  // criterion's minimum over the movable cells.
  const SmoothOrient margin{options.flat_tolerance};
  std::vector<char> margin_ok(corners.list.size());
  for (std::size_t k = 0; k < corners.list.size(); ++k) {
    const Corner& c = corners.list[k];
    margin_ok[k] = margin(start[c[0]], start[c[1]], start[c[2]], start[c[3]]) > 0;
  }
  const std::vector<char> inside = InsideBand(mesh, options.angle_band, slot);
  const double before = MovableMinimum<E>(mesh, topology, options.spec.criterion);
  const auto valid = [&]() {
    for (std::size_t k = 0; k < corners.list.size(); ++k) {
      const Corner& c = corners.list[k];
      const auto& p0 = mesh.Point(c[0]);
      const auto& p1 = mesh.Point(c[1]);
      const auto& p2 = mesh.Point(c[2]);
      const auto& p3 = mesh.Point(c[3]);
      if ((margin_ok[k] ? margin(p0, p1, p2, p3) : Orient3d(p0, p1, p2, p3)) <= 0) return false;
    }
    return true;
  };
  double t = 1.0;
  for (int h = 0; h <= go.max_halvings; ++h, t *= 0.5) {
    for (std::size_t k = 0; k < free.size(); ++k) {
      const Eigen::Vector3d target(x[3 * k], x[3 * k + 1], x[3 * k + 2]);
      const Eigen::Vector3d& from = start[free[k]];
      mesh.SetPoint(free[k], t == 1.0 ? target : Eigen::Vector3d(from + t * (target - from)));
    }
    if (!valid() || !KeepsBand(mesh, options.angle_band, inside)) continue;
    if (!(MovableMinimum<E>(mesh, topology, options.spec.criterion) >= before)) continue;
    result.step_kept = t;
    break;
  }
  if (result.step_kept == 0.0) {
    for (const Index v : free) mesh.SetPoint(v, start[v]);
    result.termination = check.stopped() ? GlobalTermination::kStopped : GlobalTermination::kNoImprovement;
    return result;
  }
  for (const Index v : free) result.moved += mesh.Point(v) != start[v];
  std::vector<double> kept(x.size());
  for (std::size_t k = 0; k < free.size(); ++k) {
    for (int d = 0; d < 3; ++d) kept[3 * k + d] = mesh.Point(free[k])[d];
  }
  barrier->Evaluate(kept.data(), &result.objective_after, nullptr);
  result.termination = check.stopped()                                 ? GlobalTermination::kStopped
                       : summary.termination_type == ceres::NO_CONVERGENCE ? GlobalTermination::kIterationLimit
                                                                          : GlobalTermination::kConverged;
  return result;
}

}  // namespace

GlobalPassResult GlobalSmoothPass(TetMesh& mesh, const SmoothTopology& topology, const SmoothOptions& options) {
  return Pass<TetElement>(mesh, topology, options);
}

GlobalPassResult GlobalSmoothPass(HexMesh& mesh, const SmoothTopology& topology, const HexSmoothOptions& options) {
  return Pass<HexElement>(mesh, topology, options);
}

}  // namespace tetopt
