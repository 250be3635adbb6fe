// tetopt study: the paper's comparison study on the given meshes, written
// as a report directory (mesh/report/study.h runs it, mesh/report/study_report.h renders it).
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "mesh/io/atomic_file.h"
#include "mesh/core/error.h"
#include "mesh/io/mesh_io.h"
#include "mesh/report/paper_reference.h"
#include "mesh/core/parallel_for.h"
#include "mesh/report/study.h"
#include "mesh/report/study_report.h"

namespace tetopt::app {
namespace {

struct StudyArgs {
  std::vector<std::string> inputs;
  std::string out;
  std::string experiments = "swap,smooth,pipeline,passes,timing,application,beyond";
  int passes = StudyOptions{}.passes;
  int timing_passes = StudyOptions{}.timing_passes;
  std::string reference;  ///< directory with the paper's CSVs; empty: the compiled-in copy
  bool no_reference = false;
  bool linear = false;
  int threads = 0;        ///< smoothing threads; 0: one per core (as tetopt improve)
  std::string command;    ///< the command line, for the report
};

void RunStudyCommand(const StudyArgs& a) {
  StudyOptions options;
  if (!ParseStudyExperiments(a.experiments, &options.experiments))
    throw Error("unknown or repeated experiment in --experiments " + a.experiments +
                " (swap, smooth, pipeline, passes, timing, application)");
  if (a.passes < 0 || a.timing_passes < 0) throw Error("--passes and --timing-passes must be >= 0");
  options.passes = a.passes;
  options.timing_passes = a.timing_passes;
  if (a.threads < 0) throw Error("--threads must be >= 0");
  // The coloured schedule, as in tetopt improve, so that every row equals
  // what improve writes for the same pipeline (whatever the thread count).
  options.smooth.threads = a.threads > 0 ? a.threads : DefaultThreadCount();

  PaperReference reference;
  StudyReportOptions report;
  report.command = a.command;
  report.log_scale = !a.linear;
  if (a.no_reference) {
    report.reference = nullptr;
  } else if (!a.reference.empty()) {
    reference = ReadPaperReference(a.reference);
    report.reference = &reference;
    report.reference_source = a.reference;
  }

  std::vector<StudyInput> inputs;
  for (const std::string& path : a.inputs) {
    BuildReport build;
    StudyInput in;
    in.mesh = ReadMesh(path, &build);
    if (build.flipped_all)
      std::fprintf(stderr, "tetopt: note: %s: every tet was negatively oriented; all were flipped\n", path.c_str());
    in.name = std::filesystem::path(path).stem().string();
    in.paper_key = PaperMeshKey(in.name);
    inputs.push_back(std::move(in));
  }
  const StudySummary summary = RunStudy(inputs, options, [](const StudyProgress& p) {
    std::fprintf(stderr, "tetopt: study %s: %s: %d runs, %.2f s\n", p.mesh.c_str(), ToString(p.experiment),
                 p.new_runs, p.seconds);
  });

  const std::filesystem::path dir(a.out);
  std::filesystem::create_directories(dir / "svg");
  for (const StudyReportFile& f : StudyReportFiles(summary, report))
    WriteFileAtomically((dir / f.path).string(), f.content);
  std::fprintf(stderr, "tetopt: study: %zu meshes, %zu tables, %.2f s; report in %s/report.md\n",
               summary.meshes.size(), summary.tables.size(), summary.seconds, a.out.c_str());
}

}  // namespace

void RegisterStudy(CLI::App& app) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* cmd = app.add_subcommand("study", "Run the paper's comparison study and write a report directory");
  cmd->add_option("meshes", args->inputs, "Input meshes (.mesh .msh .vtk .vtu .node/.ele)")->required();
  cmd->add_option("--out", args->out, "Report directory (report.md, report.json, report.html, svg/)")->required();
  cmd->add_option("--experiments", args->experiments,
                  "Comma-separated subset of swap, smooth, pipeline, passes, timing, application, beyond (the paper's "
                  "pipeline, its cycles and the aggressive preset side by side)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Smoothing threads (0: one per core); every count gives the same figures");
  cmd->add_option("--passes", args->passes, "Smoothing passes of every run")->capture_default_str();
  cmd->add_option("--timing-passes", args->timing_passes, "Smoothing passes of the timing runs (Table 10)")
      ->capture_default_str();
  cmd->add_option("--reference", args->reference,
                  "Directory with paper-tables.csv and paper-timings.csv (default: the copy built in)");
  cmd->add_flag("--no-reference", args->no_reference, "Leave out the paper's rows");
  cmd->add_flag("--linear", args->linear, "Linear count axis in the histograms (default: log)");
  cmd->callback([args] {
    args->command = "tetopt study";
    for (const std::string& m : args->inputs) args->command += " " + std::filesystem::path(m).filename().string();
    args->command += " --out " + args->out + " --experiments " + args->experiments + " --passes " +
                     std::to_string(args->passes) + " --timing-passes " + std::to_string(args->timing_passes);
    RunStudyCommand(*args);
  });
}

}  // namespace tetopt::app
