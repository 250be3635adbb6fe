// tetopt.improve: the CLI's own `improve` (apps/improve_command.h) on a mesh
// in memory. The keyword arguments become the command's flags and are parsed
// by the same option table, so every option is reachable, with the same
// defaults, checks and messages, and the result is the CLI's, bit for bit.
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "apps/improve_command.h"
#include "apps/interrupt.h"
#include "mesh/core/run_limits.h"
#include "python/bindings.h"

namespace tetopt::python {
namespace {

namespace py = pybind11;

// Parses the flags (as the command line would spell them) into args; the
// option table is app's, which must outlive args' use.
void ParseFlags(CLI::App& app, app::ImproveArgs* args, const std::vector<std::string>& flags) {
  app.set_help_flag();
  app::AddImproveOptions(&app, args);
  std::vector<std::string> reversed(flags.rbegin(), flags.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    std::string message = e.what();
    for (char& c : message)
      if (c == '\n') c = ' ';
    throw py::value_error(message);
  }
  app::NoteScheduleFlags(app, args);
}

// One run at a time: each run owns the process's SIGINT handler while it
// lasts (apps/interrupt.h), and handlers must be restored in order.
std::mutex& RunMutex() {
  static std::mutex mutex;
  return mutex;
}

// Runs `improve` on a copy of mesh with the GIL released, so the input stays
// whole if the run throws or is interrupted under discard. Returns the JSON
// report and whether Ctrl-C stopped the run.
template <typename MeshT, typename Run>
py::tuple RunOnCopy(MeshT& mesh, app::ImproveArgs& args, Run run) {
  auto work = mesh;
  app::ImproveOutcome outcome;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(RunMutex());
    app::ScopedInterruptFlag interrupt;
    StopCheck stop(app::ParseLimits(args, interrupt));
    outcome = run(work, stop, interrupt);
  }
  if (outcome.keep) mesh = std::move(work);
  return py::make_tuple(outcome.report.dump(), outcome.reason == StopReason::kInterrupted);
}

}  // namespace

void BindImprove(py::module_& m) {
  m.def(
      "_improve",
      [](PyTetMesh& p, const std::vector<std::string>& flags, bool verbose) {
        CLI::App app;
        app::ImproveArgs args;
        ParseFlags(app, &args, flags);
        args.input = p.source;
        args.progress = verbose;
        const BuildReport build = p.build;
        return RunOnCopy(p.mesh, args, [&](TetMesh& work, StopCheck& stop, app::ScopedInterruptFlag& interrupt) {
          return app::ImproveTets(work, build, args, stop, interrupt);
        });
      },
      py::arg("mesh"), py::arg("flags"), py::arg("verbose"));
  m.def(
      "_improve",
      [](PyHexMesh& p, const std::vector<std::string>& flags, bool verbose) {
        CLI::App app;
        app::ImproveArgs args;
        ParseFlags(app, &args, flags);
        args.input = p.source;
        args.progress = verbose;
        return RunOnCopy(p.mesh, args, [&](HexMesh& work, StopCheck& stop, app::ScopedInterruptFlag&) {
          return app::ImproveHexes(work, args, stop);
        });
      },
      py::arg("mesh"), py::arg("flags"), py::arg("verbose"));
  m.def(
      "_improve_options",
      [] {
        CLI::App app;
        app.set_help_flag();
        app::ImproveArgs args;
        app::AddImproveOptions(&app, &args);
        py::list out;
        for (const CLI::Option* opt : app.get_options()) {
          if (opt->get_lnames().empty()) continue;
          out.append(py::make_tuple(opt->get_lnames().front(), opt->get_expected_max() == 0,
                                    opt->get_default_str(), opt->get_description()));
        }
        return out;
      },
      "(name, is_flag, default, help) of every option of improve, as the CLI names them");
}

}  // namespace tetopt::python
