#include "apps/smooth_report.h"

#include <cmath>
#include <cstdio>

#include "mesh/measure/hex_quality_report.h"
#include "mesh/measure/quality_report.h"

namespace tetopt::app {
namespace {

using Json = nlohmann::ordered_json;

Json CountersJson(const SmoothCounters& c) {
  Json results = Json::object();
  for (int k = 0; k < kNumMoveResults; ++k)
    results[ToString(static_cast<MoveResult>(k))] = c.results[k];
  Json terminations = Json::object();
  for (int k = 0; k < kNumSolverTerminations; ++k)
    terminations[minimax::ToString(static_cast<minimax::Termination>(k))] = c.terminations[k];
  Json j;
  j["move_results"] = std::move(results);
  j["terminations"] = std::move(terminations);
  j["solver_iterations"] = c.solver_iterations;
  j["function_evaluations"] = c.function_evaluations;
  j["gradient_evaluations"] = c.gradient_evaluations;
  return j;
}

void AddPassQuality(Json& pass, const QualityReport& q) {
  pass["min_dihedral"] = q.min_dihedral;
  pass["max_dihedral"] = q.max_dihedral;
  pass["pct_below_6"] = q.pct_below_6;
  pass["pct_above_174"] = q.pct_above_174;
}

void AddPassQuality(Json& pass, const HexQualityReport& q) {
  pass["min_scaled_jacobian"] = q.min_scaled_jacobian;
  pass["max_scaled_jacobian"] = q.max_scaled_jacobian;
  pass["pct_below_0_5"] = q.pct_below_0_5;
  pass["inverted"] = q.inverted;
}

Json FloorJson(const FixedTetFloor& f) {
  Json floor;
  floor["tets"] = f.tets;
  floor["min_dihedral"] = f.min_dihedral;
  floor["max_dihedral"] = f.max_dihedral;
  return floor;
}

Json FloorJson(const FixedHexFloor& f) {
  Json floor;
  floor["hexes"] = f.hexes;
  floor["min_scaled_jacobian"] = f.min_scaled_jacobian;
  floor["max_scaled_jacobian"] = f.max_scaled_jacobian;
  return floor;
}

template <typename Options, typename Summary>
Json ReportJson(const Options& options, const Summary& s) {
  Json j;
  j["spec"] = ToString(options.spec);
  j["passes_requested"] = options.passes;
  j["order"] = ToString(options.order);
  if (options.spec.method == SmoothMethod::kOptimize) {
    j["opt_start"] = ToString(options.opt_start);
    j["opt_step_search"] = minimax::ToString(options.solver.step_search);
    j["opt_kkt_tolerance"] = options.solver.kkt_tolerance;
  }
  if (options.spec.method == SmoothMethod::kGlobal) j["global_power"] = options.global.barrier_power;
  j["threads"] = options.threads;
  if (options.slide_boundary) j["slide_boundary"] = true;
  j["colours"] = s.colours;
  if (std::isfinite(options.min_pass_improvement))
    j["min_pass_improvement"] = options.min_pass_improvement;
  if (std::isfinite(options.focus_below)) j["focus_below"] = options.focus_below;
  if (options.focus_worst > 0.0) j["focus_worst"] = options.focus_worst;
  j["termination"] = ToString(s.termination);
  j["interior_vertices"] = s.interior_vertices;
  j["seconds"] = s.seconds;
  j["before"] = Json::parse(QualityReportJson(s.before));
  j["after"] = Json::parse(QualityReportJson(s.after));
  j["criterion_minimum_before"] = s.criterion_minimum_before;
  j["criterion_minimum_after"] = s.criterion_minimum_after;
  Json passes = Json::array();
  for (const auto& p : s.passes) {
    Json pass;
    pass["pass"] = p.pass;
    pass["calls"] = p.calls;
    pass["accepted"] = p.accepted;
    pass["seconds"] = p.seconds;
    pass["us_per_call"] = p.us_per_call;
    AddPassQuality(pass, p.quality);
    pass["criterion_minimum"] = p.criterion_minimum;
    if (options.slide_boundary) pass["slid"] = p.slid;
    passes.push_back(std::move(pass));
  }
  j["passes"] = std::move(passes);
  const Json counters = CountersJson(s.counters);
  for (const auto& [key, value] : counters.items()) j[key] = value;
  j["fixed_floor"] = FloorJson(s.fixed_floor);
  return j;
}

template <typename Options>
std::string Names(const std::vector<Options>& stages) {
  std::string name;
  for (const Options& o : stages) name += (name.empty() ? "" : ",") + ToString(o.spec);
  return name;
}

template <typename Options, typename Summary>
Json StagesJson(const std::vector<Options>& stages, const std::vector<Summary>& runs) {
  if (stages.size() == 1 && runs.size() == 1) return ReportJson(stages.front(), runs.front());
  Json j;
  j["spec"] = Names(stages);
  j["termination"] = runs.empty() ? "nothing_to_move" : ToString(runs.back().termination);
  double seconds = 0.0;
  for (const Summary& r : runs) seconds += r.seconds;
  j["seconds"] = seconds;
  if (!runs.empty()) {
    j["before"] = Json::parse(QualityReportJson(runs.front().before));
    j["after"] = Json::parse(QualityReportJson(runs.back().after));
  }
  Json list = Json::array();
  for (std::size_t k = 0; k < runs.size(); ++k) list.push_back(ReportJson(stages[k], runs[k]));
  j["stages"] = std::move(list);
  return j;
}

}  // namespace

nlohmann::ordered_json SmoothReportJson(const std::vector<SmoothOptions>& stages,
                                        const std::vector<SmoothSummary>& runs) {
  return StagesJson(stages, runs);
}
nlohmann::ordered_json SmoothReportJson(const std::vector<HexSmoothOptions>& stages,
                                        const std::vector<HexSmoothSummary>& runs) {
  return StagesJson(stages, runs);
}
std::string StagesName(const std::vector<SmoothOptions>& stages) { return Names(stages); }
std::string StagesName(const std::vector<HexSmoothOptions>& stages) { return Names(stages); }

nlohmann::ordered_json SmoothReportJson(const SmoothOptions& options, const SmoothSummary& s) {
  return ReportJson(options, s);
}

nlohmann::ordered_json SmoothReportJson(const HexSmoothOptions& options, const HexSmoothSummary& s) {
  return ReportJson(options, s);
}

std::string SmoothPassLine(const SmoothSpec& spec, int passes, const SmoothPassStats& p) {
  char line[320];
  std::snprintf(line, sizeof line,
                "tetopt: smooth %s pass %d/%d: %lld calls, %lld accepted, %.4f s (%.2f us/call); "
                "dihedral %.4g..%.4g deg, %.3g%% < 6 deg",
                ToString(spec).c_str(), p.pass, passes, static_cast<long long>(p.calls),
                static_cast<long long>(p.accepted), p.seconds, p.us_per_call, p.quality.min_dihedral,
                p.quality.max_dihedral, p.quality.pct_below_6);
  return line;
}

std::string SmoothPassLine(const HexSmoothSpec& spec, int passes, const HexSmoothPassStats& p) {
  char line[320];
  std::snprintf(line, sizeof line,
                "tetopt: smooth %s pass %d/%d: %lld calls, %lld accepted, %.4f s (%.2f us/call); "
                "scaled Jacobian %.4g..%.4g, %.3g%% < 0.5, %d inverted",
                ToString(spec).c_str(), p.pass, passes, static_cast<long long>(p.calls),
                static_cast<long long>(p.accepted), p.seconds, p.us_per_call, p.quality.min_scaled_jacobian,
                p.quality.max_scaled_jacobian, p.quality.pct_below_0_5, p.quality.inverted);
  return line;
}

}  // namespace tetopt::app
