// The tetopt subcommands. Each Register* adds its options to the CLI11 app
// and sets a callback that does the work. Errors are thrown as tetopt::Error
// and turned into a one-line message and exit status 2 by main().
#pragma once

#include <CLI/CLI.hpp>

namespace tetopt::app {

/// Thrown by a command that has done its work but must exit with a status
/// other than 0 (e.g. 130 after an interrupt); main() returns code.
struct ExitStatus {
  int code = 0;
};

void RegisterQuality(CLI::App& app);
void RegisterConvert(CLI::App& app);
void RegisterGenerate(CLI::App& app);
void RegisterImprove(CLI::App& app);
void RegisterStudy(CLI::App& app);

}  // namespace tetopt::app
