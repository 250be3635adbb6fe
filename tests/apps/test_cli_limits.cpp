// `tetopt improve --time-limit / --max-memory / --on-interrupt`: a stopped
// run writes a valid mesh (or, on an interrupt without `save`, nothing),
// says why on one stderr line and in the JSON report, exits 0 for a limit
// and 130 for an interrupt, and never touches the input. Interrupts come
// from the TETOPT_TEST_SIGINT_AFTER hook (SIGINT raised at a fixed check,
// so the test is deterministic) and from a real kill(SIGINT).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include <sstream>
#include <string>
#include <thread>

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using tetopt_test::Run;
using tetopt_test::Slurp;

fs::path Scratch() { return tetopt_test::ScratchDir("tetopt_cli_limits"); }

// Runs tetopt with args; env is prepended to the command (e.g. "VAR=1").
Run Tetopt(const std::string& args, const std::string& env = "") {
  return tetopt_test::RunTetopt("tetopt_cli_limits", args, env);
}

int CountLines(const std::string& text) {
  int n = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// The quality report of a mesh file; `tetopt quality` rejects invalid meshes.
Json Quality(const std::string& mesh) {
  const Run q = Tetopt("quality --json " + mesh);
  INFO(q.err);
  REQUIRE(q.status == 0);
  return Json::parse(q.out);
}

// Temporary files (mesh/io/atomic_file.cpp: NAME.XXXXXXXXXXXXXXXX.tmp) left in dir.
int CountTemporaryFiles(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".tmp";
  return n;
}

struct Input {
  std::string path, bytes;
  Json quality;
};

// A generated mesh that takes a while to improve.
Input MakeInput(const fs::path& dir, const std::string& name, int points) {
  Input in;
  in.path = (dir / name).string();
  REQUIRE(Tetopt("generate rand1 --seed 3 --points " + std::to_string(points) + " -o " + in.path).status ==
          0);
  in.bytes = Slurp(in.path);
  in.quality = Quality(in.path);
  return in;
}

// Swapping and a cheap smoother (the stop checks are the same for every one),
// so that the test stays short under the sanitizers.
const char* kWork = " --swap insphere,minmax --smooth smartlap:maxmin-sine --passes 3";

}  // namespace

TEST_CASE("improve --time-limit and --max-memory write a valid mesh and say why they stopped") {
  const fs::path dir = Scratch() / "limits";
  fs::create_directories(dir);
  const Input in = MakeInput(dir, "in.mesh", 1000);
  struct Case {
    const char* option;
    const char* termination;
    const char* message;
  };
  SECTION("each limit") {
    for (const Case c : {Case{"--time-limit 0.001", "time-limit", "tetopt: stopped: time limit of 0.001 s"},
                         Case{"--time-limit 0", "time-limit", "tetopt: stopped: time limit of 0 s"},
                         Case{"--max-memory 1", "memory-limit", "tetopt: stopped: resident memory"}}) {
      INFO(c.option);
      const std::string out = (dir / "out.mesh").string(), json = (dir / "report.json").string();
      fs::remove(out);
      const Run r = Tetopt("improve " + in.path + " -o " + out + kWork + " --json " + json + " " + c.option);
      INFO(r.err);
      CHECK(r.status == 0);
      CHECK(r.err.find(c.message) != std::string::npos);
      CHECK(r.err.find("tetopt: stopped:") == r.err.rfind("tetopt: stopped:"));  // one line
      const Json report = Json::parse(Slurp(json));
      CHECK(report["limits"]["termination"] == c.termination);
      CHECK(report["swap"]["termination"] == "stopped");
      CHECK(report["smooth"]["termination"] == "stopped");
      const Json q = Quality(out);
      CHECK(q["inverted"] == 0);
      CHECK(q["tets"].get<long long>() > 0);
      CHECK(q["volume"].get<double>() == Approx(in.quality["volume"].get<double>()).epsilon(1e-11));
      CHECK(q["min_dihedral"] == report["after"]["min_dihedral"]);
      CHECK(Slurp(in.path) == in.bytes);
    }
  }
  SECTION("a generous limit changes nothing") {
    const std::string out = (dir / "free.mesh").string();
    const Run r =
        Tetopt("improve " + in.path + " -o " + out + kWork + " --json - --time-limit 1e6 --max-memory 1e6");
    REQUIRE(r.status == 0);
    const Json report = Json::parse(r.out);
    CHECK(report["limits"]["termination"] == "completed");
    CHECK(report["limits"]["time_limit_seconds"] == 1e6);
    CHECK(report["swap"]["termination"] == "converged");
    CHECK(report["smooth"]["termination"] != "stopped");
    CHECK(r.err.find("stopped") == std::string::npos);
  }
  SECTION("bad values are one-line errors") {
    for (const char* bad : {"--time-limit -1", "--time-limit nan", "--max-memory 0", "--max-memory -5",
                            "--on-interrupt maybe"}) {
      INFO(bad);
      const fs::path out = dir / "never.mesh";
      const Run r = Tetopt("improve " + in.path + " -o " + out.string() + " --swap minmax " + bad);
      CHECK(r.status == 2);
      CHECK(CountLines(r.err) == 1);
      CHECK_FALSE(fs::exists(out));
    }
  }
}

TEST_CASE(
    "SIGINT at a fixed safe point: --on-interrupt save writes the improved mesh, discard writes nothing") {
  const fs::path dir = Scratch() / "hook";
  fs::create_directories(dir);
  const Input in = MakeInput(dir, "in.mesh", 1000);
  // The check count picks where the signal arrives: early in the first
  // swap stage, in the second, during the second smoothing pass. There is
  // one check per tried face and, in the coloured smoothing schedule of
  // the CLI, one per colour, so the counts of a run to the end place them.
  const Run full = Tetopt("improve " + in.path + " -o " + (dir / "full.mesh").string() + kWork + " --json -");
  REQUIRE(full.status == 0);
  const Json done = Json::parse(full.out);
  const long long first = done["swap"]["stages"][0]["faces_tried"].get<long long>();
  const long long second = done["swap"]["stages"][1]["faces_tried"].get<long long>();
  const long long interior = done["smooth"]["interior_vertices"].get<long long>();
  const long long colours = done["smooth"]["colours"].get<long long>();
  REQUIRE(done["smooth"]["passes"].size() >= 2);
  SECTION("at three points") {
    for (const long long k : {50LL, first + second / 2, first + second + colours + colours / 2}) {
      const std::string env = "TETOPT_TEST_SIGINT_AFTER=" + std::to_string(k);
      INFO(env);
      const std::string out = (dir / "out.mesh").string(), json = (dir / "report.json").string();
      fs::remove(out);
      fs::remove(json);
      {
        const Run r = Tetopt("improve " + in.path + " -o " + out + kWork + " --json " + json, env);
        INFO(r.err);
        CHECK(r.status == 130);
        CHECK(r.err.find("tetopt: interrupted after") != std::string::npos);
        CHECK(r.err.find("wrote nothing") != std::string::npos);
        CHECK(r.out.empty());
        CHECK_FALSE(fs::exists(out));
        CHECK_FALSE(fs::exists(json));
        CHECK(CountTemporaryFiles(dir) == 0);
        CHECK(Slurp(in.path) == in.bytes);
      }
      {
        const Run r = Tetopt(
            "improve " + in.path + " -o " + out + kWork + " --json " + json + " --on-interrupt save", env);
        INFO(r.err);
        CHECK(r.status == 130);
        CHECK(r.err.find("tetopt: interrupted after") != std::string::npos);
        CHECK(r.err.find("wrote the mesh improved so far to " + out) != std::string::npos);
        const Json report = Json::parse(Slurp(json));
        CHECK(report["limits"]["termination"] == "interrupted");
        const Json q = Quality(out);
        CHECK(q["inverted"] == 0);
        CHECK(q["volume"].get<double>() == Approx(in.quality["volume"].get<double>()).epsilon(1e-11));
        CHECK(q["min_dihedral"] == report["after"]["min_dihedral"]);
        // Improved so far: swaps were made before the signal, and the mesh is written as it was then.
        CHECK(report["swap"]["stages"][0]["total_swaps"].get<long long>() > 0);
        CHECK(Slurp(out) != in.bytes);
        CHECK(Slurp(in.path) == in.bytes);
        if (k > first + second) {
          CHECK(report["smooth"]["passes"].size() == 2);
          // Stopped before colour colours / 2 of the second pass: some of its moves, not all.
          CHECK(report["smooth"]["passes"][1]["calls"].get<long long>() > 0);
          CHECK(report["smooth"]["passes"][1]["calls"].get<long long>() < interior);
        }
      }
    }
  }
  SECTION("-o may name the input: it is replaced only by a complete mesh") {
    const std::string same = (dir / "same.mesh").string();
    fs::copy_file(in.path, same, fs::copy_options::overwrite_existing);
    const Run discard = Tetopt("improve " + same + " -o " + same + kWork, "TETOPT_TEST_SIGINT_AFTER=5000");
    CHECK(discard.status == 130);
    CHECK(Slurp(same) == in.bytes);
    const Run save = Tetopt("improve " + same + " -o " + same + kWork + " --on-interrupt save",
                            "TETOPT_TEST_SIGINT_AFTER=5000");
    CHECK(save.status == 130);
    CHECK(Quality(same)["inverted"] == 0);
    CHECK(Slurp(same) != in.bytes);
  }
}

TEST_CASE("a real SIGINT during smoothing stops the run at the next safe point") {
  const fs::path dir = Scratch() / "kill";
  fs::create_directories(dir);
  const Input in = MakeInput(dir, "in.mesh", 2000);
  for (const bool save : {false, true}) {
    INFO("save " << save);
    const std::string out = (dir / "out.mesh").string(), err = (dir / "err.txt").string();
    fs::remove(out);
    fs::remove(err);
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      // 100 passes of opt smoothing: far longer than the wait below.
      const std::string cmd = std::string("exec ") + TETOPT_EXE + " improve " + in.path + " -o " + out +
                              " --swap minmax --smooth opt:maxmin-sine --passes 100" +
                              (save ? " --on-interrupt save" : "") + " >/dev/null 2>" + err;
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    // Wait until swapping has ended (its line), so that the signal
    // arrives during smoothing, then interrupt.
    bool smoothing = false;
    for (int i = 0; i < 30000 && !smoothing; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      smoothing = Slurp(err).find("tetopt: swap minmax:") != std::string::npos;
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) FAIL("tetopt ended before the signal: " << Slurp(err));
    }
    REQUIRE(smoothing);
    REQUIRE(kill(pid, SIGINT) == 0);
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    const std::string log = Slurp(err);
    INFO(log);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    CHECK(log.find("tetopt: interrupted after") != std::string::npos);
    CHECK(log.find("tetopt: smooth opt:maxmin-sine: stopped") != std::string::npos);
    CHECK(fs::exists(out) == save);
    if (save) CHECK(Quality(out)["inverted"] == 0);
    CHECK(Slurp(in.path) == in.bytes);
  }
}
