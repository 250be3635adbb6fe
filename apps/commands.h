// The tetopt subcommands. Each Register* adds its options to the CLI11 app
// and sets a callback that does the work. Errors are thrown as tetopt::Error
// and turned into a one-line message and exit status 2 by main().
#pragma once

#include <CLI/CLI.hpp>

namespace tetopt::app {

void RegisterQuality(CLI::App& app);
void RegisterConvert(CLI::App& app);
void RegisterGenerate(CLI::App& app);
void RegisterImprove(CLI::App& app);
void RegisterStudy(CLI::App& app);

}  // namespace tetopt::app
