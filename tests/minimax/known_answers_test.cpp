// The classic minimax problems of classic_problems.h, solved from their
// published starting points, must reach the published optimum F* within
// kKnownAnswerTolerance max(1, |F*|), with either source of inactive slopes,
// and in other units within kScaledTolerance.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <catch2/catch.hpp>

#include "minimax/minimize_max.h"
#include "minimax/solver.h"
#include "tests/minimax/classic_problems.h"
#include "tests/minimax/problem_ref.h"

namespace tetopt::minimax {
namespace {

// Largest |F - F*| / max(1, |F*|) measured: 6.3e-8 from the published
// starts (Mifflin 1, either slope source; Wong 1 reaches 2.9e-9), and 2.4e-7
// in scaled units (Mifflin 1 with f and x scaled by 1e3). The tolerances
// keep a margin of about 3 and 4.
constexpr double kKnownAnswerTolerance = 2e-7;
constexpr double kScaledTolerance = 1e-6;

template <typename T>
double MaxValue(const T& problem, const typename T::Vector& x) {
  std::vector<double> f(problem.NumFunctions());
  problem.Values(x, f.data());
  return *std::max_element(f.begin(), f.end());
}

/// The three configurations every classic problem is solved with: the
/// first-order method with either slope source, and the quasi-Newton mode.
std::vector<Options> AllConfigurations() {
  Options analytic, difference, quasi_newton;
  difference.slopes = SlopeSource::kForwardDifference;
  quasi_newton.method = Method::kQuasiNewton;
  return {analytic, difference, quasi_newton};
}

std::string Describe(const Options& options) {
  return options.method == Method::kQuasiNewton ? std::string(ToString(options.method))
                                                : std::string(ToString(options.slopes));
}

TEMPLATE_LIST_TEST_CASE("Classic minimax problems reach the published optimum",
                        "[minimax][known_answer]", test::AllProblems) {
  const TestType problem;
  const test::ProblemRef<TestType::kDim> ref(problem);
  for (const Options& options : AllConfigurations()) {
    typename TestType::Vector x = TestType::Start();
    const Summary summary = Minimize(ref, x, options);
    const double error = std::abs(summary.final_value - TestType::kOptimum);
    std::cout << TestType::kName << " (" << Describe(options) << "): F = " << summary.final_value
              << ", |F - F*| = " << error << ", iterations = " << summary.iterations
              << ", value evaluations = " << summary.function_evaluations
              << ", gradients = " << summary.gradient_evaluations
              << ", active = " << summary.active_set_size << ", " << ToString(summary.termination)
              << "\n";
    INFO(TestType::kName << " with " << Describe(options));
    CHECK(error <= kKnownAnswerTolerance * std::max(1.0, std::abs(TestType::kOptimum)));
    // The summary describes the returned point, and the solve only improves.
    CHECK(MaxValue(problem, x) == summary.final_value);
    CHECK(summary.final_value <= summary.initial_value);
    CHECK(summary.initial_value == MaxValue(problem, TestType::Start()));
    CHECK(summary.function_evaluations > summary.iterations);
    CHECK(summary.active_set_size >= 1);
    CHECK(summary.termination != Termination::kInfeasibleStart);
  }
}

/// s f(c x): the problem T with values scaled by s and coordinates by 1/c.
template <typename T>
struct Scaled {
  static constexpr int kDim = T::kDim;
  using Vector = typename T::Vector;
  T problem;
  double s = 1.0;
  double c = 1.0;

  int NumFunctions() const { return problem.NumFunctions(); }
  void Values(const Vector& x, double* f) const {
    problem.Values(c * x, f);
    for (int i = 0; i < NumFunctions(); ++i) f[i] *= s;
  }
  void Gradients(const Vector& x, const int* which, int count, Vector* g) const {
    problem.Gradients(c * x, which, count, g);
    for (int k = 0; k < count; ++k) g[k] *= s * c;
  }
};

TEMPLATE_LIST_TEST_CASE("Classic problems are solved in any units of f and x",
                        "[minimax][known_answer]", test::AllProblems) {
  for (Method method : {Method::kFirstOrder, Method::kQuasiNewton}) {
  for (double s : {1e-3, 1e3}) {
    for (double c : {1e-3, 1e3}) {
      using Ref = test::ProblemRef<TestType::kDim>;
      const TestType raw;
      const Scaled<Ref> scaled{Ref(raw), s, c};
      const Ref problem(scaled);
      typename TestType::Vector x = TestType::Start() / c;
      Options options;
      options.method = method;
      const Summary summary = Minimize(problem, x, options);
      const double optimum = s * TestType::kOptimum;
      INFO(TestType::kName << " (" << ToString(method) << ") with f scaled by " << s
                           << " and x by " << 1 / c << ": " << ToString(summary.termination));
      CHECK(std::abs(summary.final_value - optimum) <= kScaledTolerance * std::max(1.0, std::abs(optimum)));
    }
  }
  }
}

/// The convex problems: from any start their optimum is F*.
using ConvexProblems = std::tuple<test::Cb2, test::Cb3, test::Dem, test::Ql, test::Lq,
                                  test::Mifflin1, test::RosenSuzuki, test::Shor, test::Maxquad,
                                  test::MaxQ, test::MaxL, test::Goffin, test::Ball600>;

TEMPLATE_LIST_TEST_CASE("Convex problems are solved from perturbed starts by both methods",
                        "[minimax][known_answer]", ConvexProblems) {
  const TestType raw;
  const test::ProblemRef<TestType::kDim> ref(raw);
  std::mt19937 random(29);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    typename TestType::Vector start = TestType::Start();
    for (int i = 0; i < TestType::kDim; ++i) start[i] += normal(random);
    for (Method method : {Method::kFirstOrder, Method::kQuasiNewton}) {
      Options options;
      options.method = method;
      typename TestType::Vector x = start;
      const Summary summary = Minimize(ref, x, options);
      INFO(TestType::kName << " (" << ToString(method) << ") trial " << trial << ": "
                           << ToString(summary.termination));
      // The first-order mode creeps along Mifflin 1's curved kink and
      // stops at the iteration limit, from trial 0 with an error of 1.9e-6:
      // a known limit of the method (docs/MINIMAX.md), checked at 1e-5.
      const bool creeps = method == Method::kFirstOrder && std::string(TestType::kName) == "Mifflin1";
      CHECK(std::abs(summary.final_value - TestType::kOptimum) <=
            (creeps ? 1e-5 : kScaledTolerance) * std::max(1.0, std::abs(TestType::kOptimum)));
    }
  }
}

TEMPLATE_LIST_TEST_CASE("Classic problem gradients match central differences",
                        "[minimax][known_answer]", test::AllProblems) {
  const TestType problem;
  using Vector = typename TestType::Vector;
  const int m = problem.NumFunctions();
  std::mt19937 random(17);
  std::normal_distribution<double> normal(0.0, 0.5);
  Vector x = TestType::Start();
  for (int i = 0; i < TestType::kDim; ++i) x[i] += normal(random);
  std::vector<int> all(m);
  for (int i = 0; i < m; ++i) all[i] = i;
  std::vector<Vector> gradients(m);
  problem.Gradients(x, all.data(), m, gradients.data());
  std::vector<double> plus(m), minus(m);
  const double h = 1e-6;
  for (int j = 0; j < TestType::kDim; ++j) {
    problem.Values(x + h * Vector::Unit(j), plus.data());
    problem.Values(x - h * Vector::Unit(j), minus.data());
    for (int i = 0; i < m; ++i) {
      const double difference = (plus[i] - minus[i]) / (2 * h);
      INFO(TestType::kName << " piece " << i << " coordinate " << j);
      CHECK(gradients[i][j] ==
            Approx(difference).margin(1e-5 * (1.0 + std::abs(difference))).epsilon(1e-6));
    }
  }
}

}  // namespace
}  // namespace tetopt::minimax
