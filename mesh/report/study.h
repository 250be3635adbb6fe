// The paper's comparison study (Freitag & Ollivier-Gooch, section 4) as a
// library call: each experiment runs improvement pipelines (face swapping by
// some criteria, then smoothing by one smoother) on copies of each input mesh
// and arranges their quality figures as the paper's tables. A pipeline runs
// exactly as `tetopt improve` runs it (one SwapFaces call per criterion,
// then SmoothMesh), so every row equals `tetopt quality` of improve's output.
// Pipelines shared by several experiments run once. Rendering the tables
// (Markdown, HTML, JSON, SVG) is mesh/report/study_report.h.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/measure/quality_report.h"
#include "mesh/smooth/smooth.h"
#include "mesh/swap/swap.h"
#include "mesh/core/tet_mesh.h"

namespace tetopt {

/// The experiments of section 4, each with the paper's table layout.
enum class StudyExperiment {
  kSwap,         ///< the four swap options (Tables 1, 2)
  kSmooth,       ///< every smoother and criterion, no swapping (Tables 3, 4, 11)
  kPipeline,     ///< swapping, then every smoother (Tables 5, 6, 7)
  kPasses,       ///< quality after smoothing passes 0..n (Tables 8, 9, 12)
  kTiming,       ///< swap and smoothing times (Table 10)
  kApplication,  ///< before and after each smoother, all meshes in one table (Table 13)
  kBeyond,       ///< the paper's pipeline, its cycles and the aggressive preset side by side (docs/RECONNECT.md)
};
inline constexpr int kNumStudyExperiments = 7;

/// Stable names: "swap", "smooth", "pipeline", "passes", "timing", "application", "beyond".
const char* ToString(StudyExperiment experiment);
/// Parses a name written by ToString; false (and *experiment unchanged) otherwise.
bool FromString(std::string_view name, StudyExperiment* experiment);
/// Parses a comma-separated list such as "swap,smooth"; false on any unknown
/// or repeated name (and *experiments unchanged).
bool ParseStudyExperiments(std::string_view list, std::vector<StudyExperiment>* experiments);
/// Every experiment, in the order above.
std::vector<StudyExperiment> AllStudyExperiments();

/// The smoothers of the smoothing experiments: lap, smartlap and opt with
/// each of the six criteria, and ceres:maxmin-sine.
std::vector<SmoothSpec> StudySmoothers();

/// The paper's name of a mesh for its reference rows, from a mesh name (a
/// file stem): "rand1", "rand2", and for our stand-ins of its application
/// meshes "tfire" (a name containing "boiler"), "tire" ("tire") and
/// "m6wing" ("wing"). Empty if none applies.
std::string PaperMeshKey(std::string_view mesh_name);

struct StudyOptions {
  /// The experiments to run (each at most once), reported in this order.
  std::vector<StudyExperiment> experiments = AllStudyExperiments();
  /// Smoothing passes of every smoothing run but the timing runs (the paper
  /// uses up to 6; the passes tables show 0..passes).
  int passes = 6;
  /// Smoothing passes of the timing runs. Table 10's 14,382 calls are about
  /// 3 passes over the paper's rand2.
  int timing_passes = 3;
  /// The smoothers of the smoothing, pipeline and application experiments.
  std::vector<SmoothSpec> smoothers = StudySmoothers();
  /// Smoothing options other than spec and passes (order, margin, solver).
  SmoothOptions smooth;
  /// Swapping options other than the criteria (freeze_boundary, limits).
  SwapOptions swap;
};

/// One input mesh: its name in the report (e.g. the file stem) and the paper
/// mesh whose rows stand beside ours (see PaperMeshKey; empty for none).
struct StudyInput {
  std::string name;
  std::string paper_key;
  TetMesh mesh;
};

/// How a pipeline runs beyond the paper's single swap-then-smooth pass.
enum class StudyMode {
  kPaper,             ///< the swap stages, then smoothing (SwapFaces, SmoothMesh)
  kCycles,            ///< ImproveMesh with `cycles` swap-then-smooth cycles, the best kept
  kAggressive,        ///< ImproveMesh with AggressiveOptions() (boundary fixed)
  kAggressiveSlide,   ///< the same with boundary sliding
};

/// An improvement pipeline: swapping by these criteria in order, then
/// (optionally) smoothing.
struct StudyPipeline {
  std::vector<SwapCriterion> swap;
  std::optional<SmoothSpec> smooth;
  int passes = 0;  ///< smoothing passes (0 without smoothing)
  StudyMode mode = StudyMode::kPaper;
  int cycles = 1;  ///< cycles of StudyMode::kCycles
};

/// "none", or the criteria joined by '+' (the reference CSV's spelling),
/// e.g. "insphere+minmax".
std::string SwapSequenceName(const std::vector<SwapCriterion>& criteria);

/// What one pipeline did to one mesh.
struct StudyRun {
  std::string swap;    ///< SwapSequenceName of the criteria
  std::string smooth;  ///< "none" or ToString of the spec; "aggressive", "aggressive-slide" or "cyclesN:<spec>" beyond the paper
  int passes = 0;      ///< smoothing passes requested
  std::vector<SwapStageSummary> swap_stages;   ///< one per criterion
  std::vector<QualityReport> swap_quality;     ///< the mesh after each swap stage
  double swap_seconds = 0.0;                   ///< sum of the stages' times
  bool smoothed = false;                       ///< false: the fields below are unset
  SmoothSummary smoothing;                     ///< SmoothMesh's summary
  std::int64_t smooth_calls = 0;               ///< vertex calls over all passes
  std::int64_t smooth_accepted = 0;            ///< moves applied over all passes
  double smooth_seconds = 0.0;                 ///< time of the moves, summed over passes
  QualityReport before;      ///< the input mesh
  QualityReport after_swap;  ///< after swapping (= before without swapping); pass 0
  QualityReport after;       ///< after the whole pipeline

  /// The quality after smoothing pass p (0: after swapping). A run that
  /// stopped early keeps its last quality for the later passes.
  const QualityReport& AfterPass(int p) const;
  /// Microseconds per smoothing call (0 without calls).
  double MicrosecondsPerCall() const;
};

/// Runs one pipeline on a copy of mesh.
StudyRun RunStudyPipeline(const TetMesh& mesh, const StudyPipeline& pipeline, const StudyOptions& options);

/// One row of a table: run `run` of mesh `mesh`, after pass `pass` of its
/// smoothing (-1: after the whole run).
struct StudyRow {
  std::string label;
  int mesh = 0;
  int run = 0;
  int pass = -1;
};

/// One table in the paper's layout.
struct StudyTable {
  StudyExperiment experiment = StudyExperiment::kSwap;
  std::string id;      ///< unique, usable as a file name and an HTML id, e.g. "rand1-swap"
  std::string title;   ///< e.g. "Swapping only: rand1"
  int mesh = -1;       ///< the mesh of every row, -1 if the rows come from several meshes
  /// The paper's tables with this layout for this mesh, searched in order
  /// for the reference row of each of ours; empty if none.
  std::vector<int> paper_tables;
  /// True for the pass tables: a reference row must have the same pass.
  bool by_pass = false;
  std::vector<StudyRow> rows;
};

/// One mesh's runs. Run 0 is the input itself (no swapping, no smoothing).
struct StudyMeshResult {
  std::string name;
  std::string paper_key;
  QualityReport initial;
  std::vector<StudyRun> runs;
  int best_run = 0;  ///< the run with the largest minimum dihedral angle (ties: smallest maximum)
};

struct StudySummary {
  StudyOptions options;
  std::vector<StudyMeshResult> meshes;
  std::vector<StudyTable> tables;  ///< by experiment, then by mesh
  double seconds = 0.0;            ///< wall time of the whole study
};

/// Reported after each experiment on each mesh (RunStudy never prints).
struct StudyProgress {
  StudyExperiment experiment = StudyExperiment::kSwap;
  std::string mesh;     ///< the mesh's name
  int new_runs = 0;     ///< pipelines this experiment had to run (the others were shared)
  double seconds = 0.0; ///< wall time of this experiment on this mesh
};
using StudyProgressCallback = std::function<void(const StudyProgress&)>;

/// Runs the experiments on every mesh. Throws tetopt::Error if there is no
/// mesh, a name repeats, or passes or timing_passes is negative.
StudySummary RunStudy(const std::vector<StudyInput>& meshes, const StudyOptions& options,
                      const StudyProgressCallback& on_progress = {});

}  // namespace tetopt
