// Solver behaviour beyond the classic problems: affine max-min against an
// independent LP vertex enumeration, degenerate active sets, optimal and
// infeasible starts, feasibility callbacks, the MinimizeMax adapter and
// workspace reuse.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include "minimax/minimax_qp.h"
#include "minimax/minimize_max.h"
#include "minimax/nearest_intersection.h"
#include "minimax/solver.h"
#include "tests/minimax/classic_problems.h"

namespace tetopt::minimax {
namespace {

/// phi(x) = min_i (a_i . x + b_i).
template <int N>
struct Affine {
  static constexpr int kDim = N;
  using Vector = Eigen::Matrix<double, N, 1>;
  std::vector<Vector> a;
  std::vector<double> b;

  void Add(const Vector& slope, double offset) {
    a.push_back(slope);
    b.push_back(offset);
  }
  int NumFunctions() const { return static_cast<int>(a.size()); }
  void Values(const Vector& x, double* f) const {
    for (std::size_t i = 0; i < a.size(); ++i) f[i] = a[i].dot(x) + b[i];
  }
  void Gradients(const Vector&, const int* which, int count, Vector* g) const {
    for (int k = 0; k < count; ++k) g[k] = a[which[k]];
  }
  double Phi(const Vector& x) const {
    double phi = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < a.size(); ++i) phi = std::min(phi, a[i].dot(x) + b[i]);
    return phi;
  }
};

/// max t subject to t <= a_i . x + b_i, by enumerating the vertices of the
/// polyhedron in (x, t): every choice of N+1 constraints made tight.
template <int N>
double LpOptimumByVertices(const Affine<N>& problem) {
  const int m = problem.NumFunctions();
  double best = -std::numeric_limits<double>::infinity();
  std::vector<int> pick(N + 1);
  for (int k = 0; k <= N; ++k) pick[k] = k;
  for (;;) {
    Eigen::Matrix<double, N + 1, N + 1> rows;
    Eigen::Matrix<double, N + 1, 1> rhs;
    for (int k = 0; k <= N; ++k) {
      rows.row(k).head(N) = problem.a[pick[k]].transpose();
      rows(k, N) = -1.0;
      rhs[k] = -problem.b[pick[k]];
    }
    const Eigen::FullPivLU<Eigen::Matrix<double, N + 1, N + 1>> lu(rows);
    if (lu.isInvertible()) {
      const Eigen::Matrix<double, N + 1, 1> vertex = lu.solve(rhs);
      const Eigen::Matrix<double, N, 1> x = vertex.head(N);
      if (problem.Phi(x) >= vertex[N] - 1e-9) best = std::max(best, vertex[N]);
    }
    int k = N;
    while (k >= 0 && pick[k] == m - 1 - (N - k)) --k;
    if (k < 0) break;
    ++pick[k];
    for (int l = k + 1; l <= N; ++l) pick[l] = pick[l - 1] + 1;
  }
  return best;
}

/// A bounded random affine max-min: a scaled simplex of slopes around the
/// origin (so the maximum exists) plus random pieces.
template <int N>
Affine<N> RandomAffine(std::mt19937& random, int extra) {
  using Vector = Eigen::Matrix<double, N, 1>;
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> scale(0.5, 2.0);
  Affine<N> problem;
  Vector sum = Vector::Zero();
  for (int k = 0; k < N; ++k) {
    problem.Add(Vector::Unit(k) * scale(random), normal(random));
    sum += Vector::Unit(k);
  }
  problem.Add(-sum * scale(random), normal(random));
  for (int k = 0; k < extra; ++k) {
    problem.Add(Vector::NullaryExpr([&] { return normal(random); }), normal(random));
  }
  return problem;
}

template <int N>
void CheckAffineAgainstLp(unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal(0.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Affine<N> problem = RandomAffine<N>(random, 6 + trial % 5);
    const double optimum = LpOptimumByVertices(problem);
    Eigen::Matrix<double, N, 1> x =
        Eigen::Matrix<double, N, 1>::NullaryExpr([&] { return normal(random); });
    Options options;
    options.method = trial % 2 == 0 ? Method::kFirstOrder : Method::kQuasiNewton;
    const Summary summary = Maximize(problem, x, options);
    INFO("dimension " << N << " trial " << trial << " (" << ToString(options.method)
                      << "): " << ToString(summary.termination));
    CHECK(summary.final_value == Approx(optimum).margin(1e-7));
    CHECK(problem.Phi(x) == summary.final_value);
    CHECK(summary.active_set_size >= 1);
  }
}

TEST_CASE("Affine max-min matches the LP optimum found by vertex enumeration",
          "[minimax][solver]") {
  CheckAffineAgainstLp<2>(11);
  CheckAffineAgainstLp<3>(12);
}

/// -s u_k . x for directions u_k around the circle and scales s: phi = 0 at
/// x = 0 with every piece active, duplicated, parallel and dependent.
Affine<2> Pyramid() {
  Affine<2> problem;
  for (int k = 0; k < 12; ++k) {
    const double angle = 2 * std::numbers::pi * k / 12;
    const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
    for (double s : {1.0, 1.0, 2.0, 0.5}) problem.Add(-s * u, 0.0);
  }
  return problem;
}

/// -DEM (for maximization) with every piece three times.
struct TripleDem {
  static constexpr int kDim = 2;
  using Vector = Eigen::Vector2d;
  test::Dem dem;
  int NumFunctions() const { return 9; }
  void Values(const Vector& x, double* f) const {
    for (int i = 0; i < 9; ++i) f[i] = -dem.Piece(x, i % 3, nullptr);
  }
  void Gradients(const Vector& x, const int* which, int count, Vector* g) const {
    for (int k = 0; k < count; ++k) {
      dem.Piece(x, which[k] % 3, &g[k]);
      g[k] = -g[k];
    }
  }
};

/// min(x1, 2 x1, -x1, -3 x1, 1 - x2^2): phi* = 0 on x1 = 0, |x2| <= 1.
struct Wedge {
  static constexpr int kDim = 2;
  using Vector = Eigen::Vector2d;
  int NumFunctions() const { return 5; }
  void Values(const Vector& x, double* f) const {
    f[0] = x[0];
    f[1] = 2 * x[0];
    f[2] = -x[0];
    f[3] = -3 * x[0];
    f[4] = 1 - x[1] * x[1];
  }
  void Gradients(const Vector& x, const int* which, int count, Vector* g) const {
    for (int k = 0; k < count; ++k) {
      const int i = which[k];
      g[k] = i == 4 ? Vector(0, -2 * x[1]) : Vector(i == 0 ? 1 : i == 1 ? 2 : i == 2 ? -1 : -3, 0);
    }
  }
};

TEST_CASE("Degenerate active sets: duplicated, parallel and more than n + 1", "[minimax][solver]") {
  const Method method = GENERATE(Method::kFirstOrder, Method::kQuasiNewton);
  INFO(ToString(method));
  Options options;
  options.method = method;
  SECTION("48 pieces meeting at the optimum of a 2-D problem") {
    const Affine<2> problem = Pyramid();
    Eigen::Vector2d x(0.3, -0.2);
    const Summary summary = Maximize(problem, x, options);
    CHECK(summary.final_value >= -1e-9);
    CHECK(x.norm() < 1e-8);
    CHECK(summary.termination == Termination::kKuhnTucker);
    CHECK(summary.active_set_size == 48);
  }
  SECTION("every piece of DEM three times") {
    Eigen::Vector2d x = test::Dem::Start();
    const Summary summary = Maximize(TripleDem{}, x, options);
    CHECK(-summary.final_value == Approx(test::Dem::kOptimum).margin(1e-7));
    CHECK(summary.active_set_size == 9);
    CHECK(summary.termination == Termination::kKuhnTucker);
  }
  SECTION("pieces with parallel gradients that meet on a line") {
    Eigen::Vector2d x(0.7, 0.4);
    const Summary summary = Maximize(Wedge{}, x, options);
    CHECK(summary.final_value == Approx(0.0).margin(1e-9));
    CHECK(std::abs(x[0]) < 1e-9);
    CHECK(summary.active_set_size == 4);
  }
}

TEST_CASE("An optimal start stops at once with the Kuhn-Tucker termination", "[minimax][solver]") {
  const Method method = GENERATE(Method::kFirstOrder, Method::kQuasiNewton);
  INFO(ToString(method));
  Options options;
  options.method = method;
  auto check_immediate = [&options](const auto& problem, auto x) {
    const auto start = x;
    const Summary summary = Maximize(problem, x, options);
    CHECK(summary.termination == Termination::kKuhnTucker);
    CHECK(summary.iterations == 0);
    CHECK(summary.function_evaluations == 1);
    CHECK(summary.final_value == summary.initial_value);
    CHECK(x == start);
    return summary;
  };
  const test::Dem dem;
  CHECK(check_immediate(MinimizeMax(dem), Eigen::Vector2d(0, -3)).active_set_size == 3);
  const test::Lq lq;
  const double r = std::sqrt(0.5);
  CHECK(check_immediate(MinimizeMax(lq), Eigen::Vector2d(r, r)).active_set_size == 2);
  const test::RosenSuzuki rosen;
  CHECK(check_immediate(MinimizeMax(rosen), Eigen::Vector4d(0, 1, 2, -1)).active_set_size == 3);
  CHECK(check_immediate(Pyramid(), Eigen::Vector2d(0, 0)).active_set_size == 48);
}

/// Two concave pieces peaking at (2, 0.5); IsFeasible blocks x1 > 1, so the
/// constrained optimum is (1, 0.5) with phi = -1.25. Counts every Values call
/// and every call at an infeasible point.
struct Blocked {
  static constexpr int kDim = 2;
  using Vector = Eigen::Vector2d;
  mutable int values_calls = 0;
  mutable int infeasible_calls = 0;

  int NumFunctions() const { return 2; }
  bool IsFeasible(const Vector& x) const { return x[0] <= 1.0; }
  void Values(const Vector& x, double* f) const {
    ++values_calls;
    if (!IsFeasible(x)) ++infeasible_calls;
    f[0] = -(x[0] - 2) * (x[0] - 2) - x[1] * x[1];
    f[1] = -(x[0] - 2) * (x[0] - 2) - (x[1] - 1) * (x[1] - 1);
  }
  void Gradients(const Vector& x, const int* which, int count, Vector* g) const {
    for (int k = 0; k < count; ++k) {
      g[k] = Vector(-2 * (x[0] - 2), which[k] == 0 ? -2 * x[1] : -2 * (x[1] - 1));
    }
  }
};

// How close the solver comes to Blocked's optimum from (-4, 2), with either
// slope source: measured within 1.7e-12 of x and 3.3e-12 of F; the
// tolerance keeps a margin of about 30.
constexpr double kBlockedTolerance = 1e-10;

TEST_CASE("A feasibility callback keeps every trial point feasible", "[minimax][solver]") {
  static_assert(HasFeasibility<Blocked>);
  for (const auto& [method, slopes] :
       {std::pair(Method::kFirstOrder, SlopeSource::kAnalytic),
        std::pair(Method::kFirstOrder, SlopeSource::kForwardDifference),
        std::pair(Method::kQuasiNewton, SlopeSource::kAnalytic)}) {
    // From (-4, 2) the ascent meets the ridge x1 = 0.5 before the fence and
    // then runs along it to the optimum. From (-1, 3) it meets the fence
    // first and stops there (a refused trial point is a failed step; the
    // solver does not project onto the fence), so only the guarantees hold.
    for (const Eigen::Vector2d& start : {Eigen::Vector2d(-4.0, 2.0), Eigen::Vector2d(-1.0, 3.0)}) {
      INFO(ToString(method) << ", " << ToString(slopes) << " from (" << start[0] << ", "
                            << start[1] << ")");
      Blocked problem;
      Options options;
      options.method = method;
      options.slopes = slopes;
      Eigen::Vector2d x = start;
      const Summary summary = Maximize(problem, x, options);
      INFO("x = (" << x[0] << ", " << x[1] << "), F = " << summary.final_value << ", "
                   << ToString(summary.termination));
      CHECK(problem.infeasible_calls == 0);
      CHECK(problem.values_calls == summary.function_evaluations);
      CHECK(problem.IsFeasible(x));
      CHECK(summary.final_value > summary.initial_value);
      CHECK(summary.final_value <= -1.25);
      // The quasi-Newton mode's first QP step (B = I knows no length scale)
      // crosses the fence from either start; the refused point turns that
      // iteration into a first-order one, which meets the ridge first from
      // (-4, 2). (Halving along the QP direction instead stopped on the
      // fence at x = (1, 0.69), F = -1.48.)
      if (start[0] != -4.0) continue;
      // The constrained optimum: x = (1, 0.5), phi = -1.25.
      CHECK(x[0] == Approx(1.0).margin(kBlockedTolerance));
      CHECK(x[1] == Approx(0.5).margin(kBlockedTolerance));
      CHECK(summary.final_value == Approx(-1.25).margin(kBlockedTolerance));
    }
  }
}

/// Blocked with the fused evaluation: the solver must make the same moves.
struct FusedBlocked : Blocked {
  mutable int fused_calls = 0;
  bool EvaluateIfFeasible(const Vector& x, double* f, double* phi) const {
    ++fused_calls;
    if (!IsFeasible(x)) return false;
    Values(x, f);
    *phi = std::min(f[0], f[1]);
    return true;
  }
};
static_assert(HasFusedEvaluation<FusedBlocked>);
static_assert(!HasFusedEvaluation<Blocked>);

TEST_CASE("The fused evaluation gives the same solve as IsFeasible and Values", "[minimax][solver]") {
  for (const SlopeSource slopes : {SlopeSource::kAnalytic, SlopeSource::kForwardDifference}) {
    for (const Eigen::Vector2d& start : {Eigen::Vector2d(-4.0, 2.0), Eigen::Vector2d(-1.0, 3.0)}) {
      INFO(ToString(slopes) << " from (" << start[0] << ", " << start[1] << ")");
      Options options;
      options.slopes = slopes;
      Blocked separate;
      FusedBlocked fused;
      Eigen::Vector2d x_separate = start, x_fused = start;
      const Summary a = Maximize(separate, x_separate, options);
      const Summary b = Maximize(fused, x_fused, options);
      CHECK(x_fused == x_separate);
      CHECK(b.final_value == a.final_value);
      CHECK(b.iterations == a.iterations);
      CHECK(b.function_evaluations == a.function_evaluations);
      CHECK(b.termination == a.termination);
      // Every point went through the fused call; Values only from inside it.
      CHECK(fused.values_calls == b.function_evaluations);
      CHECK(fused.fused_calls >= b.function_evaluations);
      CHECK(fused.infeasible_calls == 0);
    }
  }
}

TEST_CASE("An infeasible start returns at once", "[minimax][solver]") {
  const Method method = GENERATE(Method::kFirstOrder, Method::kQuasiNewton);
  Options options;
  options.method = method;
  Blocked problem;
  Eigen::Vector2d x(1.5, 0.0);
  const Summary summary = Maximize(problem, x, options);
  CHECK(summary.termination == Termination::kInfeasibleStart);
  CHECK(problem.values_calls == 0);
  CHECK(x == Eigen::Vector2d(1.5, 0.0));
  CHECK(summary.initial_value == -std::numeric_limits<double>::infinity());
  CHECK(summary.iterations == 0);
}

/// min(x1, sqrt(1 - |x|^2)): NaN outside the unit disk; phi* = 1/sqrt(2).
struct Cap {
  static constexpr int kDim = 2;
  using Vector = Eigen::Vector2d;
  int NumFunctions() const { return 2; }
  void Values(const Vector& x, double* f) const {
    f[0] = x[0];
    f[1] = std::sqrt(1 - x.squaredNorm());
  }
  void Gradients(const Vector& x, const int* which, int count, Vector* g) const {
    for (int k = 0; k < count; ++k) {
      g[k] = which[k] == 0 ? Vector(1, 0) : Vector(-x / std::sqrt(1 - x.squaredNorm()));
    }
  }
};

TEST_CASE("Non-finite values act as infeasible trial points", "[minimax][solver]") {
  const Method method = GENERATE(Method::kFirstOrder, Method::kQuasiNewton);
  INFO(ToString(method));
  Options options;
  options.method = method;
  Eigen::Vector2d x(0.0, 0.2);
  const Summary summary = Maximize(Cap{}, x, options);
  CHECK(summary.final_value == Approx(std::sqrt(0.5)).margin(1e-6));
  CHECK(x.norm() < 1.0);

  Eigen::Vector2d outside(2.0, 0.0);
  CHECK(Maximize(Cap{}, outside, options).termination == Termination::kInfeasibleStart);
}

TEST_CASE("MinimizeMax negates values and gradients and forwards feasibility",
          "[minimax][solver]") {
  const test::Cb2 cb2;
  const MinimizeMax<test::Cb2> negated(cb2);
  static_assert(Problem<MinimizeMax<test::Cb2>>);
  static_assert(!HasFeasibility<MinimizeMax<test::Cb2>>);
  static_assert(HasFeasibility<MinimizeMax<Blocked>>);
  const Eigen::Vector2d x(0.3, -1.2);
  double f[3], g[3];
  cb2.Values(x, f);
  negated.Values(x, g);
  const int which[2] = {2, 0};
  Eigen::Vector2d gf[2], gg[2];
  cb2.Gradients(x, which, 2, gf);
  negated.Gradients(x, which, 2, gg);
  for (int i = 0; i < 3; ++i) CHECK(g[i] == -f[i]);
  for (int k = 0; k < 2; ++k) CHECK(gg[k] == -gf[k]);

  const Blocked blocked;
  CHECK(MinimizeMax(blocked).IsFeasible(Eigen::Vector2d(0.5, 0)));
  CHECK_FALSE(MinimizeMax(blocked).IsFeasible(Eigen::Vector2d(1.5, 0)));

  // Minimize reports F = max f_i, the negation of what Maximize reports.
  Eigen::Vector2d a = test::Cb2::Start(), b = test::Cb2::Start();
  const Summary minimized = Minimize(cb2, a);
  const Summary maximized = Maximize(negated, b);
  CHECK(a == b);
  CHECK(minimized.final_value == -maximized.final_value);
  CHECK(minimized.initial_value == 20.0);
}

TEST_CASE("A reused solver gives the results of a fresh one", "[minimax][solver]") {
  const Method method = GENERATE(Method::kFirstOrder, Method::kQuasiNewton);
  INFO(ToString(method));
  Options options;
  options.method = method;
  std::mt19937 random(21);
  Solver<Affine<2>> reused(options);
  for (int extra : {2, 40, 3, 40}) {
    const Affine<2> problem = RandomAffine<2>(random, extra);
    Eigen::Vector2d x1(0.5, -0.5), x2 = x1;
    const Summary first = reused.Solve(problem, x1);
    const Summary second = Solver<Affine<2>>(options).Solve(problem, x2);
    CHECK(x1 == x2);
    CHECK(first.final_value == second.final_value);
    CHECK(first.iterations == second.iterations);
    CHECK(first.function_evaluations == second.function_evaluations);
  }
}

TEST_CASE("The iteration limit is honoured", "[minimax][solver]") {
  Options options;
  options.max_iterations = 3;
  const test::Mifflin1 problem;
  Eigen::Vector2d x = test::Mifflin1::Start();
  const Summary summary = Minimize(problem, x, options);
  CHECK(summary.termination == Termination::kMaxIterations);
  CHECK(summary.iterations == 3);
  CHECK(summary.final_value < summary.initial_value);
}

TEST_CASE("Termination and SlopeSource names round-trip", "[minimax][solver]") {
  for (Termination t :
       {Termination::kStepTooSmall, Termination::kMaxIterations, Termination::kSmallImprovement,
        Termination::kKuhnTucker, Termination::kInfeasibleStart}) {
    Termination parsed = Termination::kKuhnTucker;
    CHECK(FromString(ToString(t), &parsed));
    CHECK(parsed == t);
  }
  Termination t = Termination::kStepTooSmall;
  CHECK_FALSE(FromString("kuhn-tucker", &t));
  CHECK(t == Termination::kStepTooSmall);
  for (StepSearch s : {StepSearch::kHalving, StepSearch::kParabolic}) {
    StepSearch parsed = StepSearch::kHalving;
    CHECK(FromString(ToString(s), &parsed));
    CHECK(parsed == s);
  }
  StepSearch search = StepSearch::kParabolic;
  CHECK_FALSE(FromString("Parabolic", &search));
  CHECK(search == StepSearch::kParabolic);
  for (SlopeSource s : {SlopeSource::kAnalytic, SlopeSource::kForwardDifference}) {
    SlopeSource parsed = SlopeSource::kAnalytic;
    CHECK(FromString(ToString(s), &parsed));
    CHECK(parsed == s);
  }
  SlopeSource s = SlopeSource::kForwardDifference;
  CHECK_FALSE(FromString("", &s));
  CHECK(s == SlopeSource::kForwardDifference);
  for (Method m : {Method::kFirstOrder, Method::kQuasiNewton}) {
    Method parsed = Method::kFirstOrder;
    CHECK(FromString(ToString(m), &parsed));
    CHECK(parsed == m);
  }
  Method m = Method::kQuasiNewton;
  CHECK_FALSE(FromString("sqp", &m));
  CHECK(m == Method::kQuasiNewton);
  for (QpStatus q : {QpStatus::kOptimal, QpStatus::kDegenerate, QpStatus::kMaxIterations}) {
    QpStatus parsed = QpStatus::kOptimal;
    CHECK(FromString(ToString(q), &parsed));
    CHECK(parsed == q);
  }
}

/// min 1/2 |e|^2 + t s.t. c_i + u_i . e <= t, checked by its optimality
/// certificate: feasibility, multipliers >= 0 summing to 1 on constraints
/// that are tight, e = -sum l_i u_i, and a zero duality gap against the
/// dual objective sum l_i c_i - 1/2 |e|^2.
template <int N>
void CheckQp(const std::vector<Eigen::Matrix<double, N, 1>>& u, const std::vector<double>& c) {
  MinimaxQp<N> qp;
  const int count = static_cast<int>(u.size());
  REQUIRE(qp.Solve(u.data(), c.data(), count) == QpStatus::kOptimal);
  const Eigen::Matrix<double, N, 1>& e = qp.Step();
  const double t = qp.Level();
  double scale = 1.0;
  for (int i = 0; i < count; ++i) scale = std::max(scale, u[i].norm() * (1.0 + e.norm()));
  for (int i = 0; i < count; ++i) CHECK(c[i] + u[i].dot(e) <= t + 1e-10 * scale);
  Eigen::Matrix<double, N, 1> combination = Eigen::Matrix<double, N, 1>::Zero();
  double sum = 0.0, dual = 0.0;
  for (int k = 0; k < qp.WorkingSize(); ++k) {
    const int i = qp.WorkingIndex(k);
    CHECK(qp.Multiplier(k) >= 0.0);
    CHECK(c[i] + u[i].dot(e) == Approx(t).margin(1e-10 * scale));
    combination += qp.Multiplier(k) * u[i];
    sum += qp.Multiplier(k);
    dual += qp.Multiplier(k) * c[i];
  }
  CHECK(sum == Approx(1.0).margin(1e-12));
  CHECK((e + combination).norm() <= 1e-10 * scale);
  dual -= 0.5 * e.squaredNorm();
  CHECK(0.5 * e.squaredNorm() + t == Approx(dual).margin(1e-10 * scale * scale));
}

TEST_CASE("The direction QP of the quasi-Newton mode meets its optimality certificate",
          "[minimax][qp]") {
  std::mt19937 random(31);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int count = 1 + trial % 12;
    std::vector<Eigen::Vector3d> u(count);
    std::vector<double> c(count);
    for (int i = 0; i < count; ++i) {
      u[i] = Eigen::Vector3d(normal(random), normal(random), normal(random));
      c[i] = -std::abs(normal(random));
    }
    // Degenerate copies: duplicated, parallel and dependent gradients.
    if (trial % 3 == 0 && count >= 3) {
      u[1] = u[0];
      u[2] = 0.5 * (u[0] + u[1]);
    }
    if (trial % 5 == 0 && count >= 2) {
      u[count - 1] = -2.0 * u[0];
      c[count - 1] = c[0];
    }
    INFO("trial " << trial);
    CheckQp<3>(u, c);
  }
  // 48 pieces through the origin in 2-D, all tight at e = 0.
  std::vector<Eigen::Vector2d> pyramid;
  for (int k = 0; k < 12; ++k) {
    const double angle = 2 * std::numbers::pi * k / 12;
    for (double s : {1.0, 1.0, 2.0, 0.5}) pyramid.emplace_back(s * std::cos(angle), s * std::sin(angle));
  }
  CheckQp<2>(pyramid, std::vector<double>(pyramid.size(), 0.0));
}

}  // namespace
}  // namespace tetopt::minimax

TEST_CASE("The branch-free nearest intersection equals a plain loop", "[minimax][solver]") {
  // The plain definition: over the usable j, the smallest fraction.
  const auto reference = [](const std::vector<double>& f, const std::vector<double>& probe,
                            double threshold, double h_rate, double phi) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < f.size(); ++j) {
      const double den = h_rate - (probe[j] - f[j]);
      if (f[j] > threshold && den > 0.0 && std::isfinite(den))
        nearest = std::min(nearest, (f[j] - phi) / den);
    }
    return nearest;
  };
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double specials[] = {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), 0.0};
  int finite_answers = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int m = 1 + trial % 37;  // odd and even counts: the SIMD tail too
    const double phi = unit(rng), threshold = phi + 1e-4, h_rate = 1e-8 * unit(rng);
    std::vector<double> f(m), probe(m);
    for (int j = 0; j < m; ++j) {
      f[j] = phi + (unit(rng) < 0.2 ? 0.0 : unit(rng));
      probe[j] = f[j] + 2e-8 * (unit(rng) - 0.5);
      if (unit(rng) < 0.05) probe[j] = specials[rng() % 4];
    }
    const double got = tetopt::minimax::NearestIntersectionRatio(f.data(), probe.data(), m, threshold, h_rate, phi);
    const double want = reference(f, probe, threshold, h_rate, phi);
    CAPTURE(trial, m);
    REQUIRE(got == want);
    finite_answers += std::isfinite(want);
  }
  CHECK(finite_answers > 1000);
}
