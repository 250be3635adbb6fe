// tetopt improve: reads the mesh, improves it (apps/improve_command.h: the
// stages, progress lines and report) and writes it, with the report or
// the quality table.
//
// --time-limit, --max-memory and SIGINT stop the stages at their next safe
// point (between two swaps or two vertex moves, mesh/core/run_limits.h), where
// the mesh is valid. A time or memory limit still writes that mesh (exit
// 0); an interrupt writes it only with --on-interrupt save and exits 130.
#include <cstdio>
#include <memory>
#include <string>
#include <utility>

#include "apps/commands.h"
#include "apps/element_option.h"
#include "apps/improve_command.h"
#include "apps/interrupt.h"
#include "mesh/core/error.h"
#include "mesh/core/run_limits.h"
#include "mesh/io/atomic_file.h"
#include "mesh/io/mesh_io.h"

namespace tetopt::app {
namespace {

// The one-line note on stderr of a stopped run.
void PrintStopped(const ImproveArgs& a, StopReason reason, const StopCheck& stop) {
  const double t = stop.ElapsedSeconds();
  switch (reason) {
    case StopReason::kNone: return;
    case StopReason::kTimeLimit:
      std::fprintf(stderr,
                   "tetopt: stopped: time limit of %g s reached after %.3f s; "
                   "writing the mesh improved so far to %s\n",
                   a.time_limit, t, a.output.c_str());
      return;
    case StopReason::kMemoryLimit:
      std::fprintf(stderr,
                   "tetopt: stopped: resident memory %.1f MB over the limit of %g MB after %.3f s; "
                   "writing the mesh improved so far to %s\n",
                   static_cast<double>(stop.peak_resident_bytes()) / 1048576.0, a.max_memory, t,
                   a.output.c_str());
      return;
    case StopReason::kInterrupted:
      if (a.on_interrupt == "save")
        std::fprintf(stderr, "tetopt: interrupted after %.3f s; wrote the mesh improved so far to %s\n", t,
                     a.output.c_str());
      else
        std::fprintf(stderr,
                     "tetopt: interrupted after %.3f s; wrote nothing "
                     "(--on-interrupt save keeps the mesh improved so far)\n",
                     t);
      return;
  }
}

// The hex path's own notes (it has always said less than the tet path).
void PrintHexStopped(const ImproveArgs& a, StopReason reason) {
  if (reason == StopReason::kInterrupted && a.on_interrupt != "save")
    std::fprintf(stderr, "tetopt: interrupted; wrote nothing (--on-interrupt save keeps the mesh improved so far)\n");
  else if (reason != StopReason::kNone)
    std::fprintf(stderr, "tetopt: stopped (%s); writing the mesh improved so far to %s\n", ToString(reason),
                 a.output.c_str());
}

void RunImprove(const ImproveArgs& a) {
  ScopedInterruptFlag interrupt;
  StopCheck stop(ParseLimits(a, interrupt));
  AnyMesh any = ReadAnyMesh(a.input, ParseElementOption(a.element));
  const bool hex = any.kind == ElementKind::kHex;
  const ImproveOutcome outcome =
      hex ? ImproveHexes(any.hexes, a, stop) : ImproveTets(any.tets, any.tet_report, a, stop, interrupt);
  if (hex) PrintHexStopped(a, outcome.reason);
  if (outcome.keep) {
    if (hex) WriteMesh(any.hexes, a.output);
    else WriteMesh(any.tets, a.output);
  }
  if (!hex) PrintStopped(a, outcome.reason, stop);
  if (outcome.keep) {
    if (a.json == "-") {
      std::printf("%s\n", outcome.report.dump(2).c_str());
    } else {
      if (!a.json.empty()) WriteFileAtomically(a.json, outcome.report.dump(2) + "\n");
      std::fputs(outcome.table.c_str(), stdout);
    }
  }
  if (outcome.reason == StopReason::kInterrupted) throw ExitStatus{130};
}

}  // namespace

void RegisterImprove(CLI::App& app) {
  auto args = std::make_shared<ImproveArgs>();
  CLI::App* cmd = app.add_subcommand("improve", "Improve a mesh by face swapping (then smoothing)");
  cmd->add_option("mesh", args->input, "Input mesh (.mesh .msh .vtk .vtu .node/.ele)")->required();
  cmd->add_option("-o,--output", args->output, "Output mesh")->required();
  cmd->add_option("--json", args->json, "Write the JSON report to this file ('-': stdout, nothing else)");
  cmd->add_option("--element", args->element, kElementOptionHelp);
  AddImproveOptions(cmd, args.get());
  cmd->callback([args, cmd] {
    NoteScheduleFlags(*cmd, args.get());
    RunImprove(*args);
  });
}

}  // namespace tetopt::app
