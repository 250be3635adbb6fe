// bench_minimax_compare: the comparison table of docs/MINIMAX.md. Every
// minimax test problem (the classic ones of tests/minimax/classic_problems.h
// and the Luksan-Vlcek V-798 set of tests/minimax/luksan_vlcek.h) is solved
// from its standard start by the first-order mode, the quasi-Newton mode
// (both with default options) and the Ceres soft-min baseline (p = 1000).
// Prints one Markdown row per problem: iterations, Values calls, single
// gradients and |F - F*| / max(1, |F*|) per method, then the medians.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include <glog/logging.h>

#include "minimax/ceres_smooth.h"
#include "minimax/minimize_max.h"
#include "minimax/solver.h"
#include "tests/minimax/classic_problems.h"
#include "tests/minimax/luksan_vlcek.h"

namespace tetopt::minimax {
namespace {

struct Row {
  Summary summary[3];
  double error[3] = {0, 0, 0};
};

std::vector<double> g_values[3], g_iterations[3], g_gradients[3];
int g_solved[3] = {0, 0, 0};
int g_count = 0;

template <typename T>
void Compare() {
  const T raw;
  const MinimizeMax<T> problem(raw);
  Row row;
  for (int method = 0; method < 3; ++method) {
    typename T::Vector x = T::Start();
    if (method == 2) {
      SmoothOptions smooth;
      smooth.sharpness = 1000.0;
      row.summary[method] = MaximizeSmooth(problem, x, smooth);
    } else {
      Options options;
      options.method = method == 0 ? Method::kFirstOrder : Method::kQuasiNewton;
      row.summary[method] = Solver<MinimizeMax<T>>(options).Solve(problem, x);
    }
    const double f = -row.summary[method].final_value;
    row.error[method] = std::abs(f - T::kOptimum) / std::max(1.0, std::abs(T::kOptimum));
    g_values[method].push_back(row.summary[method].function_evaluations);
    g_iterations[method].push_back(row.summary[method].iterations);
    g_gradients[method].push_back(row.summary[method].gradient_evaluations);
    if (row.error[method] <= 1e-6) ++g_solved[method];
  }
  ++g_count;
  std::printf("| %s | %d | %d |", T::kName, T::kDim, raw.NumFunctions());
  for (int method = 0; method < 3; ++method) {
    const Summary& s = row.summary[method];
    std::printf(" %d / %d / %d / %.1e |", s.iterations, s.function_evaluations,
                s.gradient_evaluations, row.error[method]);
  }
  std::printf(" %s / %s |\n", ToString(row.summary[0].termination),
              ToString(row.summary[1].termination));
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace
}  // namespace tetopt::minimax

int main() {
  using namespace tetopt::minimax;
  FLAGS_minloglevel = 2;  // Ceres' line-search warnings would swamp the table.
  std::printf(
      "| problem | n | m | first order: it / values / gradients / error | quasi-Newton: it / "
      "values / gradients / error | Ceres soft-min p=1000: it / values / gradients / error | "
      "termination (first order / quasi-Newton) |\n");
  std::printf("|---|---:|---:|---|---|---|---|\n");
  std::apply([](auto... problems) { (Compare<decltype(problems)>(), ...); }, test::AllProblems{});
  std::apply([](auto... problems) { (Compare<decltype(problems)>(), ...); },
             test::LuksanVlcekProblems{});
  std::printf("\n| | first order | quasi-Newton | Ceres soft-min |\n|---|---:|---:|---:|\n");
  std::printf("| median Values calls | %g | %g | %g |\n", Median(g_values[0]), Median(g_values[1]),
              Median(g_values[2]));
  std::printf("| median iterations | %g | %g | %g |\n", Median(g_iterations[0]),
              Median(g_iterations[1]), Median(g_iterations[2]));
  std::printf("| median gradients | %g | %g | %g |\n", Median(g_gradients[0]),
              Median(g_gradients[1]), Median(g_gradients[2]));
  std::printf("| problems within 1e-6 | %d of %d | %d of %d | %d of %d |\n", g_solved[0], g_count,
              g_solved[1], g_count, g_solved[2], g_count);
  return 0;
}
