// `tetopt improve` as a function over a mesh in memory: the options as the
// command line spells them, the run, its JSON report and its table. The
// command (cmd_improve.cpp) reads and writes around it, and the Python module
// (python/) calls it on its own meshes, so both give the same mesh, bit for
// bit, and the same report.
#pragma once

#include <limits>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/interrupt.h"
#include "apps/smooth_args.h"
#include "mesh/core/hex_mesh.h"
#include "mesh/core/run_limits.h"
#include "mesh/core/tet_mesh.h"
#include "mesh/improve/improve.h"
#include "mesh/swap/swap.h"

namespace tetopt::app {

/// The options of `tetopt improve`, as the command line gives them.
struct ImproveArgs {
  std::string input, output;  ///< paths; they only label the report when the mesh is in memory
  std::string swap;  ///< comma-separated criteria, e.g. "insphere,minmax"; empty: no swapping
  bool freeze_boundary = false;
  bool allow_worse = false;  ///< --allow-worse: the paper's methods as published, no never-worse rule
  bool strict_volume = false;  ///< --strict-volume: no allowance for the input's rounding
  CoplanarRules coplanar;  ///< --coplanar-tolerance, --volume-budget
  std::string json;  ///< report path, "-" for stdout, empty for none
  SmoothArgs smoothing;
  std::string element;  ///< "tet", "hex" or empty (the file's type)
  int threads = 0;  ///< smoothing threads; 0: hardware concurrency
  double time_limit = std::numeric_limits<double>::infinity();  ///< seconds
  double max_memory = std::numeric_limits<double>::infinity();  ///< MiB of resident memory
  std::string on_interrupt = "discard";                         ///< "save" or "discard"
  int cycles = ImproveOptions{}.cycles;  ///< swap-then-smooth cycles
  std::string preset = "paper";  ///< --preset: paper (the flags alone) or aggressive
  std::string quality = "maxmin-sine";  ///< --quality: the reconnection decisions' criterion
  ScheduleOptions schedule;  ///< --schedule-* overrides of the aggressive preset
  std::string boundary = "fixed";  ///< --boundary: fixed or slide (aggressive preset)
  std::string schedule_flag;  ///< the first --quality / --schedule-* flag given, if any
  bool progress = true;  ///< one line per stage on stderr
};

/// Adds every option of `tetopt improve` except those about files (the
/// mesh, -o, --json and --element) to cmd; parsing writes them to *args,
/// which must outlive cmd. Call NoteScheduleFlags after parsing.
void AddImproveOptions(CLI::App* cmd, ImproveArgs* args);

/// Records in args->schedule_flag the first schedule flag that cmd parsed:
/// those flags need --preset aggressive.
void NoteScheduleFlags(const CLI::App& cmd, ImproveArgs* args);

/// The limits of the options (Ctrl-C through interrupt); throws Error on a
/// bad value.
RunLimits ParseLimits(const ImproveArgs& a, ScopedInterruptFlag& interrupt);

/// What one improve run gives back besides the mesh.
struct ImproveOutcome {
  nlohmann::ordered_json report;  ///< the --json report
  std::string table;  ///< the quality table the command prints without --json, lines ending in '\n'
  StopReason reason = StopReason::kNone;  ///< what stopped the run (a Ctrl-C after the last safe point too)
  bool keep = true;  ///< false: interrupted under --on-interrupt discard, so the input is to be kept
};

/// Improves a tet mesh in place, as `tetopt improve` does, under the limits
/// of `stop`. `build` is what TetMesh::Build reported for it. Throws Error
/// for a bad option before the mesh changes.
ImproveOutcome ImproveTets(TetMesh& mesh, const BuildReport& build, const ImproveArgs& a, StopCheck& stop,
                           ScopedInterruptFlag& interrupt);

/// Smooths a hex mesh in place (hex meshes have no swapping). Throws Error
/// for an option that only tets have, or a tet criterion.
ImproveOutcome ImproveHexes(HexMesh& mesh, const ImproveArgs& a, StopCheck& stop);

}  // namespace tetopt::app
