// Smoothing speed and quality on the generated rand1 and rand2 meshes.
//
// For each mesh and smoother spec it runs `passes` passes twice on fresh
// copies of the mesh: once through SmoothMesh (the whole run's wall time,
// statistics included, and the quality reached), once with every call timed
// on its own (the median, 90th percentile and mean microseconds per call;
// the per-call clock reads add about 0.05 us). It prints one Markdown row
// per mesh and spec. The target of issue 5 is a median of at most 20 us per
// opt:maxmin-sine call on rand2, single-threaded; that of issue 18 a timed
// mean of at most 20 us after `--swap insphere,minmax`.
//
// Usage: bench_smooth [--passes K] [--seed S] [--mesh rand1|rand2]... [--swap C,C...]
//                     [solver options] [spec]...
//   --swap insphere,minmax: swap faces with these criteria, in this order,
//   before smoothing (issue 18 measures opt:maxmin-sine after both);
//   solver options (opt): --max-iterations N, --improvement-tolerance X,
//   --active-tolerance X, --kkt-tolerance X, --acceptance-ratio X,
//   --step-search halving|parabolic,
//   --slopes analytic|forward_difference,
//   --method first_order|quasi_newton;
//   (ceres): --sharpness P; visiting order: --order mesh|worst-first (the
//   per-call timing always visits in mesh order); --threads N: the whole
//   run on the coloured schedule with N threads (default 0: serial; the
//   per-call timing is always serial).
//   default meshes: rand1 rand2; default specs: lap smartlap:maxmin-sine
//   opt:maxmin-sine ceres:maxmin-sine. `--table` runs every smoother the
//   paper's Tables 3 and 4 list (quality columns only matter there).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "mesh/measure/quality_report.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/smooth/smooth.h"
#include "mesh/swap/swap.h"

using namespace tetopt;

namespace {

using Clock = std::chrono::steady_clock;

struct CallTimes {
  double median_us = 0.0;
  double p90_us = 0.0;
  double mean_us = 0.0;
  std::int64_t calls = 0;
};

/// Runs the passes in mesh order with every Move timed on its own.
CallTimes TimeCalls(TetMesh mesh, const SmoothOptions& options) {
  const SmoothTopology topology = SmoothTopology::Build(mesh);
  const auto smoother = MakeVertexSmoother(options, mesh, topology);
  std::vector<double> us;
  for (int pass = 0; pass < options.passes; ++pass) {
    for (Index v = 0; v < mesh.NumVertices(); ++v) {
      if (!topology.IsMovable(v)) continue;
      const Clock::time_point t0 = Clock::now();
      smoother->Move(v);
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
  }
  CallTimes t;
  t.calls = static_cast<std::int64_t>(us.size());
  if (us.empty()) return t;
  double total = 0.0;
  for (const double u : us) total += u;
  t.mean_us = total / static_cast<double>(us.size());
  std::sort(us.begin(), us.end());
  t.median_us = us[us.size() / 2];
  t.p90_us = us[us.size() * 9 / 10];
  return t;
}

void Row(const char* mesh_name, const TetMesh& mesh, const SmoothOptions& options) {
  TetMesh copy = mesh;
  const SmoothSummary s = SmoothMesh(copy, options);
  const CallTimes t = TimeCalls(mesh, options);
  const double calls = static_cast<double>(std::max<std::int64_t>(1, s.counters.Calls()));
  double move_seconds = 0.0;
  for (const SmoothPassStats& p : s.passes) move_seconds += p.seconds;
  std::printf("| %s | %s | %zu | %lld | %lld | %.2f | %.2f | %.2f | %.2f | %.3f | %.3f | %.1f | %.1f | %.4g | %.2f | %.3f | %.2f |\n",
              mesh_name, ToString(options.spec).c_str(), s.passes.size(),
              static_cast<long long>(s.counters.Calls()),
              static_cast<long long>(s.counters.Accepted()), t.median_us, t.p90_us, t.mean_us,
              1e6 * move_seconds / calls, move_seconds, s.seconds,
              static_cast<double>(s.counters.function_evaluations) / calls,
              static_cast<double>(s.counters.gradient_evaluations) / calls,
              s.after.min_dihedral, s.after.max_dihedral, s.after.pct_below_6,
              s.after.pct_above_174);
  std::fprintf(stderr, "%s %s: iterations/call %.2f; outcomes", mesh_name,
               ToString(options.spec).c_str(),
               static_cast<double>(s.counters.solver_iterations) / calls);
  for (int k = 0; k < kNumMoveResults; ++k)
    std::fprintf(stderr, " %s %lld", ToString(static_cast<MoveResult>(k)),
                 static_cast<long long>(s.counters.results[k]));
  std::fprintf(stderr, "; solver");
  for (int k = 0; k < kNumSolverTerminations; ++k)
    std::fprintf(stderr, " %s %lld", minimax::ToString(static_cast<minimax::Termination>(k)),
                 static_cast<long long>(s.counters.terminations[k]));
  std::fprintf(stderr, "\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int passes = 6;
  std::uint64_t seed = 1;
  std::vector<std::string> meshes;
  std::vector<std::string> specs;
  SmoothOptions base;
  std::vector<SwapCriterion> swaps;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--passes" && has_value) {
      passes = std::atoi(argv[++i]);
    } else if (arg == "--max-iterations" && has_value) {
      base.solver.max_iterations = std::atoi(argv[++i]);
    } else if (arg == "--improvement-tolerance" && has_value) {
      base.solver.improvement_tolerance = std::atof(argv[++i]);
    } else if (arg == "--step-search" && has_value) {
      if (!minimax::FromString(argv[++i], &base.solver.step_search)) {
        std::fprintf(stderr, "bench_smooth: bad --step-search '%s'\n", argv[i]);
        return 2;
      }
    } else if (arg == "--kkt-tolerance" && has_value) {
      base.solver.kkt_tolerance = std::atof(argv[++i]);
    } else if (arg == "--acceptance-ratio" && has_value) {
      base.solver.acceptance_ratio = std::atof(argv[++i]);
    } else if (arg == "--active-tolerance" && has_value) {
      base.solver.active_tolerance = std::atof(argv[++i]);
    } else if (arg == "--seed" && has_value) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (arg == "--order" && has_value) {
      if (!FromString(argv[++i], &base.order)) {
        std::fprintf(stderr, "bench_smooth: bad --order '%s' (mesh, worst-first)\n", argv[i]);
        return 2;
      }
    } else if (arg == "--threads" && has_value) {
      base.threads = std::atoi(argv[++i]);
    } else if (arg == "--sharpness" && has_value) {
      base.ceres.sharpness = std::atof(argv[++i]);
    } else if (arg == "--slopes" && has_value) {
      if (!minimax::FromString(argv[++i], &base.solver.slopes)) {
        std::fprintf(stderr, "bench_smooth: bad --slopes '%s'\n", argv[i]);
        return 2;
      }
    } else if (arg == "--method" && has_value) {
      if (!minimax::FromString(argv[++i], &base.solver.method)) {
        std::fprintf(stderr, "bench_smooth: bad --method '%s'\n", argv[i]);
        return 2;
      }
    } else if (arg == "--swap" && has_value) {
      const std::string list = argv[++i];
      for (std::size_t begin = 0; begin <= list.size();) {
        const std::size_t end = std::min(list.find(',', begin), list.size());
        SwapCriterion criterion;
        if (!FromString(std::string_view(list).substr(begin, end - begin), &criterion)) {
          std::fprintf(stderr, "bench_smooth: bad --swap '%s'\n", list.c_str());
          return 2;
        }
        swaps.push_back(criterion);
        begin = end + 1;
      }
    } else if (arg == "--mesh" && i + 1 < argc) {
      meshes.push_back(argv[++i]);
    } else if (arg == "--table") {
      specs = {"lap", "smartlap:maxmin-angle", "smartlap:minmax-angle", "opt:maxmin-angle",
               "opt:minmax-angle", "opt:maxmin-cosine", "opt:minmax-cosine", "opt:maxmin-sine",
               "opt:maxmin-aspect"};
    } else {
      specs.push_back(arg);
    }
  }
  if (meshes.empty()) meshes = {"rand1", "rand2"};
  if (specs.empty()) specs = {"lap", "smartlap:maxmin-sine", "opt:maxmin-sine", "ceres:maxmin-sine"};

  std::printf("| mesh | spec | passes | calls | accepted | median us/call | p90 us/call | timed mean us/call "
              "| run mean us/call | move s | run s | values/call | gradients/call | min dihed | max dihed | <6 %% | >174 %% |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& name : meshes) {
    RandomMeshOptions mo;
    mo.seed = seed;
    if (!FromString(name, &mo.kind)) {
      std::fprintf(stderr, "bench_smooth: unknown mesh '%s' (rand1, rand2)\n", name.c_str());
      return 2;
    }
    TetMesh mesh = GenerateRandomMesh(mo);
    if (!swaps.empty()) {
      SwapOptions so;
      so.criteria = swaps;
      SwapFaces(mesh, so);
    }
    const QualityReport q = ComputeQualityReport(mesh);
    std::printf("| %s | initial | 0 | | | | | | | | | | | %.4g | %.2f | %.3f | %.2f |\n", name.c_str(),
                q.min_dihedral, q.max_dihedral, q.pct_below_6, q.pct_above_174);
    for (const std::string& text : specs) {
      SmoothOptions options = base;
      if (!FromString(text, &options.spec)) {
        std::fprintf(stderr, "bench_smooth: bad spec '%s'\n", text.c_str());
        return 2;
      }
      options.passes = passes;
      Row(name.c_str(), mesh, options);
    }
  }
  return 0;
}
