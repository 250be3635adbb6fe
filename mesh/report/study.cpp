#include "mesh/report/study.h"

#include <chrono>
#include <map>
#include <set>
#include <utility>

#include "mesh/core/error.h"
#include "mesh/improve/improve.h"

namespace tetopt {
namespace {

constexpr const char* kExperimentNames[kNumStudyExperiments] = {"swap",   "smooth",      "pipeline", "passes",
                                                               "timing", "application", "beyond"};

SmoothSpec Spec(SmoothMethod method, quality::Criterion criterion) { return SmoothSpec{method, criterion}; }

const SmoothSpec kOptSine = Spec(SmoothMethod::kOptimize, quality::Criterion::kMaxMinSine);
const SmoothSpec kOptAngle = Spec(SmoothMethod::kOptimize, quality::Criterion::kMaxMinAngle);
const std::vector<SwapCriterion> kNoSwap = {};
const std::vector<SwapCriterion> kBestSwap = {SwapCriterion::kInSphere, SwapCriterion::kMinMax};

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Builds one mesh's tables; runs each distinct pipeline once.
class MeshStudy {
 public:
  MeshStudy(const StudyInput& input, int index, const StudyOptions& options, StudyMeshResult& result)
      : input_(input), index_(index), options_(options), result_(result) {
    result_.name = input.name;
    result_.paper_key = input.paper_key;
    Run({});  // run 0: the input as it is
    result_.initial = result_.runs.front().after;
    new_runs_ = 0;
  }

  // Index of the run of this pipeline, running it if it is new.
  int Run(const StudyPipeline& p) {
    const std::string key = SwapSequenceName(p.swap) + "|" + (p.smooth ? ToString(*p.smooth) : "none") + "|" +
                            std::to_string(p.smooth ? p.passes : 0) + "|" + std::to_string(static_cast<int>(p.mode)) +
                            "|" + std::to_string(p.cycles);
    const auto it = index_of_.find(key);
    if (it != index_of_.end()) return it->second;
    result_.runs.push_back(RunStudyPipeline(input_.mesh, p, options_));
    ++new_runs_;
    const int run = static_cast<int>(result_.runs.size()) - 1;
    index_of_.emplace(key, run);
    return run;
  }
  int Run(const std::vector<SwapCriterion>& swap, const SmoothSpec& smooth, int passes) {
    return Run(StudyPipeline{swap, smooth, passes});
  }
  int SwapOnly(const std::vector<SwapCriterion>& swap) { return Run(StudyPipeline{swap, std::nullopt, 0}); }

  StudyRow Row(std::string label, int run, int pass = -1) const { return {std::move(label), index_, run, pass}; }

  StudyTable Table(StudyExperiment e, const std::string& suffix, const std::string& title) const {
    StudyTable t;
    t.experiment = e;
    t.id = input_.name + "-" + suffix;
    t.title = title + ": " + input_.name;
    t.mesh = index_;
    return t;
  }

  // The paper's tables of this layout for this mesh: {rand1, rand2, tfire}.
  std::vector<int> PaperTables(std::vector<int> rand1, std::vector<int> rand2, std::vector<int> tfire = {}) const {
    if (input_.paper_key == "rand1") return rand1;
    if (input_.paper_key == "rand2") return rand2;
    if (input_.paper_key == "tfire") return tfire;
    return {};
  }

  void Swap(std::vector<StudyTable>& tables) {
    StudyTable t = Table(StudyExperiment::kSwap, "swap", "Swapping only");
    t.paper_tables = PaperTables({1}, {2});
    t.rows.push_back(Row("Initial", 0));
    t.rows.push_back(Row("In-sphere", SwapOnly({SwapCriterion::kInSphere})));
    t.rows.push_back(Row("Minmax", SwapOnly({SwapCriterion::kMinMax})));
    t.rows.push_back(Row("In-sphere, then minmax", SwapOnly(kBestSwap)));
    t.rows.push_back(Row("Minmax, then in-sphere", SwapOnly({SwapCriterion::kMinMax, SwapCriterion::kInSphere})));
    tables.push_back(std::move(t));
  }

  void Smooth(std::vector<StudyTable>& tables) {
    StudyTable t = Table(StudyExperiment::kSmooth, "smooth", "Smoothing only");
    t.paper_tables = PaperTables({3}, {4}, {11});
    t.rows.push_back(Row("Initial", 0));
    for (const SmoothSpec& s : options_.smoothers) t.rows.push_back(Row(ToString(s), Run(kNoSwap, s, options_.passes)));
    tables.push_back(std::move(t));
  }

  void Pipeline(std::vector<StudyTable>& tables) {
    StudyTable t = Table(StudyExperiment::kPipeline, "pipeline", "Swapping (in-sphere, then minmax), then smoothing");
    t.paper_tables = PaperTables({6, 5}, {7});
    t.rows.push_back(Row("Initial", 0));
    t.rows.push_back(Row("In-sphere, then minmax", SwapOnly(kBestSwap)));
    for (const SmoothSpec& s : options_.smoothers)
      t.rows.push_back(Row("+ " + ToString(s), Run(kBestSwap, s, options_.passes)));
    // Table 5 also smooths after minmax swapping alone.
    const std::vector<SwapCriterion> minmax = {SwapCriterion::kMinMax};
    t.rows.push_back(Row("Minmax, then opt:maxmin-angle", Run(minmax, kOptAngle, options_.passes)));
    t.rows.push_back(Row("Minmax, then opt:maxmin-sine", Run(minmax, kOptSine, options_.passes)));
    tables.push_back(std::move(t));
  }

  void Passes(std::vector<StudyTable>& tables) {
    struct Layout {
      const char* suffix;
      const char* title;
      const std::vector<SwapCriterion>* swap;
      SmoothSpec spec;
      std::vector<int> paper;
    };
    const Layout layouts[] = {
        {"passes-swap-sine", "Passes of opt:maxmin-sine after in-sphere, minmax swapping", &kBestSwap, kOptSine,
         PaperTables({8}, {})},
        {"passes-swap-angle", "Passes of opt:maxmin-angle after in-sphere, minmax swapping", &kBestSwap, kOptAngle,
         PaperTables({}, {9})},
        {"passes-sine", "Passes of opt:maxmin-sine without swapping", &kNoSwap, kOptSine, PaperTables({}, {}, {12})},
    };
    for (const Layout& l : layouts) {
      StudyTable t = Table(StudyExperiment::kPasses, l.suffix, l.title);
      t.paper_tables = l.paper;
      t.by_pass = true;
      const int run = Run(*l.swap, l.spec, options_.passes);
      for (int p = 0; p <= options_.passes; ++p) t.rows.push_back(Row(std::to_string(p), run, p));
      tables.push_back(std::move(t));
    }
  }

  // Rows are labelled as the paper's Table 10 cases (paper-timings.csv).
  void Timing(std::vector<StudyTable>& tables) {
    StudyTable t = Table(StudyExperiment::kTiming, "timing", "Timing");
    t.paper_tables = PaperTables({}, {10});
    const SmoothSpec specs[] = {SmoothSpec{SmoothMethod::kLaplacian, quality::Criterion::kMaxMinAngle},
                                Spec(SmoothMethod::kSmartLaplacian, quality::Criterion::kMaxMinSine), kOptSine,
                                Spec(SmoothMethod::kCeres, quality::Criterion::kMaxMinSine)};
    t.rows.push_back(Row("swap only", SwapOnly(kBestSwap)));
    for (const SmoothSpec& s : specs) t.rows.push_back(Row(ToString(s), Run(kNoSwap, s, options_.timing_passes)));
    for (const SmoothSpec& s : specs)
      t.rows.push_back(Row("swap+" + ToString(s), Run(kBestSwap, s, options_.timing_passes)));
    tables.push_back(std::move(t));
  }

  // This mesh's rows of the one Table 13 layout table.
  void Application(StudyTable& table) {
    table.rows.push_back(Row(input_.name + " before", 0));
    for (const SmoothSpec& s : options_.smoothers)
      table.rows.push_back(Row(input_.name + " after " + ToString(s), Run(kNoSwap, s, options_.passes)));
    table.rows.push_back(
        Row(input_.name + " after in-sphere, minmax + opt:maxmin-sine", Run(kBestSwap, kOptSine, options_.passes)));
  }

  // Beyond the paper: its best pipeline, four cycles of it, and the
  // aggressive preset with a fixed and with a sliding boundary.
  void Beyond(std::vector<StudyTable>& tables) {
    StudyTable t = Table(StudyExperiment::kBeyond, "beyond", "The paper's pipeline, its cycles and the aggressive preset");
    t.rows.push_back(Row("Initial", 0));
    t.rows.push_back(Row("In-sphere, minmax + opt:maxmin-sine (the paper)", Run(kBestSwap, kOptSine, options_.passes)));
    t.rows.push_back(Row("The same, 4 cycles", Run({kBestSwap, kOptSine, options_.passes, StudyMode::kCycles, 4})));
    t.rows.push_back(Row("Aggressive, boundary fixed", Run({kBestSwap, std::nullopt, 0, StudyMode::kAggressive})));
    t.rows.push_back(
        Row("Aggressive, boundary sliding", Run({kBestSwap, std::nullopt, 0, StudyMode::kAggressiveSlide})));
    tables.push_back(std::move(t));
  }

  int TakeNewRuns() { return std::exchange(new_runs_, 0); }

 private:
  const StudyInput& input_;
  int index_;
  const StudyOptions& options_;
  StudyMeshResult& result_;
  std::map<std::string, int> index_of_;
  int new_runs_ = 0;
};

int BestRun(const std::vector<StudyRun>& runs) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(runs.size()); ++i) {
    const QualityReport &a = runs[i].after, &b = runs[best].after;
    if (a.min_dihedral > b.min_dihedral || (a.min_dihedral == b.min_dihedral && a.max_dihedral < b.max_dihedral))
      best = i;
  }
  return best;
}

}  // namespace

const char* ToString(StudyExperiment e) { return kExperimentNames[static_cast<int>(e)]; }

bool FromString(std::string_view name, StudyExperiment* e) {
  for (int k = 0; k < kNumStudyExperiments; ++k)
    if (name == kExperimentNames[k]) {
      *e = static_cast<StudyExperiment>(k);
      return true;
    }
  return false;
}

bool ParseStudyExperiments(std::string_view list, std::vector<StudyExperiment>* experiments) {
  std::vector<StudyExperiment> out;
  std::set<StudyExperiment> seen;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    StudyExperiment e;
    if (!FromString(list.substr(start, comma - start), &e) || !seen.insert(e).second) return false;
    out.push_back(e);
    if (comma == list.size()) break;
    start = comma + 1;
  }
  *experiments = std::move(out);
  return true;
}

std::vector<StudyExperiment> AllStudyExperiments() {
  std::vector<StudyExperiment> all;
  for (int k = 0; k < kNumStudyExperiments; ++k) all.push_back(static_cast<StudyExperiment>(k));
  return all;
}

std::vector<SmoothSpec> StudySmoothers() {
  std::vector<SmoothSpec> s = {SmoothSpec{SmoothMethod::kLaplacian, quality::Criterion::kMaxMinAngle}};
  for (const SmoothMethod m : {SmoothMethod::kSmartLaplacian, SmoothMethod::kOptimize})
    for (const quality::Criterion c : quality::kAllCriteria) s.push_back(Spec(m, c));
  s.push_back(Spec(SmoothMethod::kCeres, quality::Criterion::kMaxMinSine));
  return s;
}

std::string PaperMeshKey(std::string_view name) {
  if (name.starts_with("rand1")) return "rand1";
  if (name.starts_with("rand2")) return "rand2";
  if (name.find("boiler") != std::string_view::npos) return "tfire";
  if (name.find("tire") != std::string_view::npos) return "tire";
  if (name.find("wing") != std::string_view::npos) return "m6wing";
  return "";
}

std::string SwapSequenceName(const std::vector<SwapCriterion>& criteria) {
  if (criteria.empty()) return "none";
  std::string name;
  for (const SwapCriterion c : criteria) name += (name.empty() ? "" : "+") + std::string(ToString(c));
  return name;
}

const QualityReport& StudyRun::AfterPass(int p) const {
  if (p <= 0 || !smoothed || smoothing.passes.empty()) return after_swap;
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(p), smoothing.passes.size());
  return smoothing.passes[k - 1].quality;
}

double StudyRun::MicrosecondsPerCall() const {
  return smooth_calls > 0 ? 1e6 * smooth_seconds / static_cast<double>(smooth_calls) : 0.0;
}

namespace {

// A run of ImproveMesh (the cycles and the aggressive preset): the figures
// the tables and histograms need, and the first cycle's stages.
StudyRun RunImprovePipeline(const TetMesh& input, const StudyPipeline& p, const StudyOptions& options) {
  StudyRun r;
  r.swap = SwapSequenceName(p.swap);
  r.passes = p.smooth ? p.passes : 0;
  ImproveOptions o;
  if (p.mode == StudyMode::kCycles) {
    o.cycles = p.cycles;
    o.smooth = p.smooth.has_value();
    o.smooth_options = options.smooth;
    if (p.smooth) o.smooth_options.spec = *p.smooth;
    o.smooth_options.passes = p.passes;
    r.smooth = "cycles" + std::to_string(p.cycles) + ":" + (p.smooth ? ToString(*p.smooth) : "none");
  } else {
    o = AggressiveOptions();
    o.smooth_options.threads = options.smooth.threads;
    if (p.mode == StudyMode::kAggressiveSlide) o.schedule_options.boundary = BoundaryMode::kSlide;
    r.smooth = p.mode == StudyMode::kAggressiveSlide ? "aggressive-slide" : "aggressive";
  }
  o.swap = p.swap;
  o.swap_options.freeze_boundary = options.swap.freeze_boundary;
  TetMesh mesh = input;
  const ImproveSummary s = ImproveMesh(mesh, o);
  r.before = s.before;
  const ImproveCycle& first = s.cycles.front();
  for (const ImproveSwapStage& stage : first.swap_stages) {
    r.swap_seconds += stage.summary.seconds;
    r.swap_stages.push_back(stage.summary);
    r.swap_quality.push_back(stage.quality);
  }
  r.after_swap = r.swap_quality.empty() ? r.before : r.swap_quality.back();
  r.after = s.after;
  return r;
}

}  // namespace

StudyRun RunStudyPipeline(const TetMesh& input, const StudyPipeline& p, const StudyOptions& options) {
  if (p.mode != StudyMode::kPaper) return RunImprovePipeline(input, p, options);
  StudyRun r;
  r.swap = SwapSequenceName(p.swap);
  r.smooth = p.smooth ? ToString(*p.smooth) : "none";
  r.passes = p.smooth ? p.passes : 0;
  TetMesh mesh = input;
  r.before = ComputeQualityReport(mesh);
  // One SwapFaces call per criterion, as `tetopt improve` does, so that the
  // mesh is compacted between stages exactly as there.
  SwapOptions so = options.swap;
  for (const SwapCriterion c : p.swap) {
    so.criteria = {c};
    const SwapStageSummary stage = SwapFaces(mesh, so).stages.front();
    r.swap_seconds += stage.seconds;
    r.swap_stages.push_back(stage);
    r.swap_quality.push_back(ComputeQualityReport(mesh));
  }
  r.after_swap = r.swap_quality.empty() ? r.before : r.swap_quality.back();
  if (p.smooth) {
    SmoothOptions o = options.smooth;
    o.spec = *p.smooth;
    o.passes = p.passes;
    r.smoothing = SmoothMesh(mesh, o);
    r.smoothed = true;
    for (const SmoothPassStats& s : r.smoothing.passes) {
      r.smooth_calls += s.calls;
      r.smooth_accepted += s.accepted;
      r.smooth_seconds += s.seconds;
    }
  }
  r.after = ComputeQualityReport(mesh);
  return r;
}

StudySummary RunStudy(const std::vector<StudyInput>& meshes, const StudyOptions& options,
                      const StudyProgressCallback& on_progress) {
  if (meshes.empty()) throw Error("study: no mesh");
  if (options.passes < 0 || options.timing_passes < 0) throw Error("study: passes must be >= 0");
  std::set<std::string> names;
  for (const StudyInput& m : meshes)
    if (!names.insert(m.name).second) throw Error("study: mesh name '" + m.name + "' given twice");
  std::set<StudyExperiment> seen;
  for (const StudyExperiment e : options.experiments)
    if (!seen.insert(e).second) throw Error(std::string("study: experiment '") + ToString(e) + "' given twice");

  const auto start = std::chrono::steady_clock::now();
  StudySummary summary;
  summary.options = options;
  summary.meshes.resize(meshes.size());
  std::vector<MeshStudy> studies;
  studies.reserve(meshes.size());
  for (std::size_t i = 0; i < meshes.size(); ++i)
    studies.emplace_back(meshes[i], static_cast<int>(i), summary.options, summary.meshes[i]);

  for (const StudyExperiment e : options.experiments) {
    StudyTable application;
    if (e == StudyExperiment::kApplication) {
      application.experiment = e;
      application.id = "application";
      application.title = "Smoothing the meshes, before and after";
      application.paper_tables = {13};
    }
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      MeshStudy& s = studies[i];
      switch (e) {
        case StudyExperiment::kSwap: s.Swap(summary.tables); break;
        case StudyExperiment::kSmooth: s.Smooth(summary.tables); break;
        case StudyExperiment::kPipeline: s.Pipeline(summary.tables); break;
        case StudyExperiment::kPasses: s.Passes(summary.tables); break;
        case StudyExperiment::kTiming: s.Timing(summary.tables); break;
        case StudyExperiment::kApplication: s.Application(application); break;
        case StudyExperiment::kBeyond: s.Beyond(summary.tables); break;
      }
      if (on_progress) on_progress({e, meshes[i].name, s.TakeNewRuns(), Seconds(t0)});
    }
    if (e == StudyExperiment::kApplication) summary.tables.push_back(std::move(application));
  }
  for (StudyMeshResult& m : summary.meshes) m.best_run = BestRun(m.runs);
  summary.seconds = Seconds(start);
  return summary;
}

}  // namespace tetopt
