// tetopt: command-line front end. Thin: parsing and printing only.
#include <cstdio>
#include <exception>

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
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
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
