// Runs the tetopt executable (TETOPT_EXE, set by tests/apps/CMakeLists.txt)
// for the CLI tests, with stdout and stderr captured through files in a
// per-process scratch directory.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tetopt_test {

/// What one tetopt run did: its exit status (-1 if it did not exit) and output.
struct Run {
  int status = -1;
  std::string out, err;
};

/// The whole file, or "" if it cannot be read.
inline std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// TMPDIR/<name>_<pid>, created if needed.
inline std::filesystem::path ScratchDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `env tetopt args` (args already shell-quoted; env e.g. "VAR=1" or
/// empty), capturing its output in ScratchDir(scratch).
inline Run RunTetopt(const std::string& scratch, const std::string& args, const std::string& env = "") {
  static int counter = 0;
  const std::filesystem::path dir = ScratchDir(scratch);
  const std::filesystem::path out = dir / ("out" + std::to_string(counter) + ".txt");
  const std::filesystem::path err = dir / ("err" + std::to_string(counter++) + ".txt");
  const std::string cmd = env + (env.empty() ? "" : " ") + std::string(TETOPT_EXE) + " " + args + " >" +
                          out.string() + " 2>" + err.string();
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, Slurp(out), Slurp(err)};
}

}  // namespace tetopt_test
