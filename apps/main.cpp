// tetopt: command-line front end. Thin: parsing and printing only.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "mesh/core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"tetopt: tetrahedral mesh quality improvement (swapping and smoothing)"};
  app.require_subcommand(1);
  tetopt::app::RegisterQuality(app);
  tetopt::app::RegisterConvert(app);
  tetopt::app::RegisterGenerate(app);
  tetopt::app::RegisterImprove(app);
  tetopt::app::RegisterStudy(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print through CLI11; an error is one line, like every other error.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::string message = e.what();
    std::replace(message.begin(), message.end(), '\n', ' ');
    std::fprintf(stderr, "tetopt: error: %s (see tetopt --help)\n", message.c_str());
    return 2;
  } catch (const tetopt::app::ExitStatus& e) {
    return e.code;
  } catch (const tetopt::Error& e) {
    std::fprintf(stderr, "tetopt: error: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "tetopt: error: out of memory\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tetopt: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
