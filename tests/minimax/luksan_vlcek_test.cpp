// The Luksan-Vlcek V-798 minimax problems (tests/minimax/luksan_vlcek.h and
// the classic problems of classic_problems.h that come from the same
// report): analytic gradients against central differences, the quasi-Newton
// mode's accuracy from the standard starts with default options, and its
// cost against the first-order mode's.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <tuple>
#include <vector>

#include <catch2/catch.hpp>

#include "minimax/minimize_max.h"
#include "minimax/solver.h"
#include "tests/minimax/classic_problems.h"
#include "tests/minimax/luksan_vlcek.h"
#include "tests/minimax/problem_ref.h"

namespace tetopt::minimax {
namespace {

// The acceptance: |F - F*| <= 1e-6 max(1, |F*|).
constexpr double kAccuracy = 1e-6;

/// Every V-798 problem in luksan_vlcek.h but Osborne 2 (below).
using Solved = std::tuple<test::Wf, test::Spiral, test::Evd52, test::Polak6, test::Pbc3,
                          test::Bard, test::KowalikOsborne, test::Davidon2, test::Oet5,
                          test::Oet6, test::Exp, test::Pbc1, test::Evd61, test::Polak2,
                          test::Polak3, test::Watson, test::Gill, test::Mxhilb>;

template <typename T>
Summary SolveWith(Method method, typename T::Vector* x) {
  const T raw;
  const test::ProblemRef<T::kDim> ref(raw);
  Options options;
  options.method = method;
  *x = T::Start();
  return Minimize(ref, *x, options);
}

template <typename T>
double RelativeError(const Summary& summary) {
  return std::abs(summary.final_value - T::kOptimum) / std::max(1.0, std::abs(T::kOptimum));
}

TEMPLATE_LIST_TEST_CASE("V-798 gradients match central differences", "[minimax][v798]",
                        test::LuksanVlcekProblems) {
  const TestType problem;
  using Vector = typename TestType::Vector;
  const int m = problem.NumFunctions();
  std::mt19937 random(19);
  std::normal_distribution<double> normal(0.0, 0.05);
  Vector x = TestType::Start();
  for (int i = 0; i < TestType::kDim; ++i) x[i] += normal(random) * std::max(1.0, std::abs(x[i]));
  std::vector<int> all(m);
  for (int i = 0; i < m; ++i) all[i] = i;
  std::vector<Vector> gradients(m);
  problem.Gradients(x, all.data(), m, gradients.data());
  std::vector<double> plus(m), minus(m);
  for (int j = 0; j < TestType::kDim; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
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

TEMPLATE_LIST_TEST_CASE("The quasi-Newton mode solves the V-798 problems to 1e-6",
                        "[minimax][v798]", Solved) {
  typename TestType::Vector x;
  const Summary summary = SolveWith<TestType>(Method::kQuasiNewton, &x);
  const double error = RelativeError<TestType>(summary);
  std::cout << TestType::kName << " (quasi_newton): F = " << summary.final_value
            << ", relative error = " << error << ", iterations = " << summary.iterations
            << ", values = " << summary.function_evaluations << ", "
            << ToString(summary.termination) << "\n";
  INFO(TestType::kName << ": " << ToString(summary.termination));
  CHECK(error <= kAccuracy);
  CHECK(summary.final_value <= summary.initial_value);
}

// Osborne 2 (n = 11, 130 pieces) is the hardest: the quasi-Newton mode
// crawls along a flat valley of the exponents x7, x8 and meets 1e-6 only at
// the iteration limit (measured: relative error 5.8e-7 after 500 iterations
// and 1591 Values calls; the first-order mode: 4.7e-2). Its own test case so
// that a regression shows by name.
TEST_CASE("Osborne 2 with the quasi-Newton mode", "[minimax][v798]") {
  test::Osborne2::Vector x;
  const Summary summary = SolveWith<test::Osborne2>(Method::kQuasiNewton, &x);
  const double error = RelativeError<test::Osborne2>(summary);
  std::cout << "Osborne2 (quasi_newton): relative error = " << error
            << ", iterations = " << summary.iterations << ", "
            << ToString(summary.termination) << "\n";
  CHECK(error <= kAccuracy);
}

/// Values calls of both methods on problem T, appended to the lists.
template <typename T>
void CountEvaluations(std::vector<double>* first_order, std::vector<double>* quasi_newton) {
  typename T::Vector x;
  first_order->push_back(SolveWith<T>(Method::kFirstOrder, &x).function_evaluations);
  quasi_newton->push_back(SolveWith<T>(Method::kQuasiNewton, &x).function_evaluations);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

TEST_CASE("The quasi-Newton mode needs at most a fifth of the first-order Values calls",
          "[minimax][v798]") {
  // The whole V-798 set in the project: the new problems and the classic
  // ones from the same report (all of classic_problems.h but Ball600).
  using FromClassic = std::tuple<test::Cb2, test::Cb3, test::Dem, test::Ql, test::Lq,
                                 test::Mifflin1, test::RosenSuzuki, test::Crescent,
                                 test::Mifflin2, test::Shor, test::Maxquad, test::MaxQ,
                                 test::MaxL, test::Goffin, test::Wong1, test::Wong2>;
  std::vector<double> first_order, quasi_newton;
  auto count = [&](auto... problems) {
    (CountEvaluations<decltype(problems)>(&first_order, &quasi_newton), ...);
  };
  std::apply(count, test::LuksanVlcekProblems{});
  std::apply(count, FromClassic{});
  const double median_first = Median(first_order), median_quasi = Median(quasi_newton);
  std::cout << "median Values calls over " << first_order.size()
            << " problems: first order " << median_first << ", quasi-Newton " << median_quasi
            << "\n";
  CHECK(first_order.size() == 35);
  CHECK(median_quasi <= median_first / 5);
}

}  // namespace
}  // namespace tetopt::minimax
