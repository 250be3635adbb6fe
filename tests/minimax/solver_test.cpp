// Solver behaviour beyond the classic problems: affine max-min against an
// independent LP vertex enumeration, degenerate active sets, optimal and
// infeasible starts, feasibility callbacks, the MinimizeMax adapter and
// workspace reuse.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include "minimax/minimize_max.h"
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
    const Summary summary = Maximize(problem, x);
    INFO("dimension " << N << " trial " << trial << ": " << ToString(summary.termination));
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
  SECTION("48 pieces meeting at the optimum of a 2-D problem") {
    const Affine<2> problem = Pyramid();
    Eigen::Vector2d x(0.3, -0.2);
    const Summary summary = Maximize(problem, x);
    CHECK(summary.final_value >= -1e-9);
    CHECK(x.norm() < 1e-8);
    CHECK(summary.termination == Termination::kKuhnTucker);
    CHECK(summary.active_set_size == 48);
  }
  SECTION("every piece of DEM three times") {
    Eigen::Vector2d x = test::Dem::Start();
    const Summary summary = Maximize(TripleDem{}, x);
    CHECK(-summary.final_value == Approx(test::Dem::kOptimum).margin(1e-7));
    CHECK(summary.active_set_size == 9);
    CHECK(summary.termination == Termination::kKuhnTucker);
  }
  SECTION("pieces with parallel gradients that meet on a line") {
    Eigen::Vector2d x(0.7, 0.4);
    const Summary summary = Maximize(Wedge{}, x);
    CHECK(summary.final_value == Approx(0.0).margin(1e-9));
    CHECK(std::abs(x[0]) < 1e-9);
    CHECK(summary.active_set_size == 4);
  }
}

TEST_CASE("An optimal start stops at once with the Kuhn-Tucker termination", "[minimax][solver]") {
  auto check_immediate = [](const auto& problem, auto x) {
    const auto start = x;
    const Summary summary = Maximize(problem, x);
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
  for (SlopeSource slopes : {SlopeSource::kAnalytic, SlopeSource::kForwardDifference}) {
    // From (-4, 2) the ascent meets the ridge x1 = 0.5 before the fence and
    // then runs along it to the optimum. From (-1, 3) it meets the fence
    // first and stops there (a refused trial point is a failed step; the
    // solver does not project onto the fence), so only the guarantees hold.
    for (const Eigen::Vector2d start : {Eigen::Vector2d(-4.0, 2.0), Eigen::Vector2d(-1.0, 3.0)}) {
      INFO(ToString(slopes) << " from (" << start[0] << ", " << start[1] << ")");
      Blocked problem;
      Options options;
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
      if (start[0] != -4.0) continue;
      // The constrained optimum: x = (1, 0.5), phi = -1.25.
      CHECK(x[0] == Approx(1.0).margin(kBlockedTolerance));
      CHECK(x[1] == Approx(0.5).margin(kBlockedTolerance));
      CHECK(summary.final_value == Approx(-1.25).margin(kBlockedTolerance));
    }
  }
}

TEST_CASE("An infeasible start returns at once", "[minimax][solver]") {
  Blocked problem;
  Eigen::Vector2d x(1.5, 0.0);
  const Summary summary = Maximize(problem, x);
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
  Eigen::Vector2d x(0.0, 0.2);
  const Summary summary = Maximize(Cap{}, x);
  CHECK(summary.final_value == Approx(std::sqrt(0.5)).margin(1e-6));
  CHECK(x.norm() < 1.0);

  Eigen::Vector2d outside(2.0, 0.0);
  CHECK(Maximize(Cap{}, outside).termination == Termination::kInfeasibleStart);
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
  std::mt19937 random(21);
  Solver<Affine<2>> reused;
  for (int extra : {2, 40, 3, 40}) {
    const Affine<2> problem = RandomAffine<2>(random, extra);
    Eigen::Vector2d x1(0.5, -0.5), x2 = x1;
    const Summary first = reused.Solve(problem, x1);
    const Summary second = Solver<Affine<2>>().Solve(problem, x2);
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
  for (SlopeSource s : {SlopeSource::kAnalytic, SlopeSource::kForwardDifference}) {
    SlopeSource parsed = SlopeSource::kAnalytic;
    CHECK(FromString(ToString(s), &parsed));
    CHECK(parsed == s);
  }
  SlopeSource s = SlopeSource::kForwardDifference;
  CHECK_FALSE(FromString("", &s));
  CHECK(s == SlopeSource::kForwardDifference);
}

}  // namespace
}  // namespace tetopt::minimax
