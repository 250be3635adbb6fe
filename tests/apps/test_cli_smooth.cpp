// `tetopt improve --smooth`: the JSON report's smoothing items, progress on
// stderr with stdout clean under `--json -`, and one-line errors.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using tetopt_test::Run;
using tetopt_test::Slurp;

fs::path Scratch() { return tetopt_test::ScratchDir("tetopt_cli_smooth"); }

Run Tetopt(const std::string& args) { return tetopt_test::RunTetopt("tetopt_cli_smooth", args); }

std::set<std::string> Keys(const Json& j) {
  std::set<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.insert(k);
  return keys;
}

int CountLines(const std::string& text, const std::string& needle) {
  int n = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) n += line.find(needle) != std::string::npos;
  return n;
}

}  // namespace

TEST_CASE("improve --smooth writes the smoothing report and keeps stdout clean") {
  const fs::path dir = Scratch();
  const std::string mesh = (dir / "r1.mesh").string();
  const std::string out = (dir / "r1s.mesh").string();
  REQUIRE(Tetopt("generate rand1 --points 400 -o " + mesh).status == 0);

  const Run r = Tetopt("improve " + mesh + " -o " + out + " --swap insphere,minmax --smooth opt:maxmin-sine --passes 3 --json -");
  REQUIRE(r.status == 0);
  const Json report = Json::parse(r.out);  // throws (fails) if anything else is on stdout
  REQUIRE(report.contains("swap"));
  REQUIRE(report.contains("smooth"));
  const Json& s = report["smooth"];
  CHECK(s["spec"] == "opt:maxmin-sine");
  CHECK(s["passes_requested"] == 3);
  CHECK(s["opt_start"] == "current");
  CHECK(s["opt_step_search"] == "halving");
  CHECK(s["opt_kkt_tolerance"] == 1e-9);

  const Run q = Tetopt("quality --json " + mesh);
  REQUIRE(q.status == 0);
  const std::set<std::string> quality_keys = Keys(Json::parse(q.out));
  CHECK(Keys(s["before"]) == quality_keys);
  CHECK(Keys(s["after"]) == quality_keys);

  REQUIRE(s["passes"].is_array());
  const std::size_t passes = s["passes"].size();
  CHECK(passes >= 1);
  CHECK(passes <= 3);
  for (const Json& p : s["passes"]) {
    for (const char* key : {"calls", "accepted", "seconds", "us_per_call", "min_dihedral", "max_dihedral"})
      CHECK(p.contains(key));
    CHECK(p["calls"] == s["interior_vertices"]);
    CHECK(p["accepted"].get<long long>() <= p["calls"].get<long long>());
  }
  // Outcomes and solver terminations are counted once per call.
  long long outcomes = 0, solves = 0;
  for (const auto& [k, v] : s["move_results"].items()) outcomes += v.get<long long>();
  for (const auto& [k, v] : s["terminations"].items()) solves += v.get<long long>();
  CHECK(outcomes == static_cast<long long>(passes) * s["interior_vertices"].get<long long>());
  CHECK(solves == outcomes);
  // Smoothing ran after swapping, on the swapped mesh, and its result is the final one.
  CHECK(s["before"]["min_dihedral"] == report["swap"]["stages"].back()["quality"]["min_dihedral"]);
  CHECK(s["after"]["min_dihedral"] == report["after"]["min_dihedral"]);
  CHECK(s["after"]["inverted"] == 0);
  // Progress: one stderr line per pass.
  CHECK(CountLines(r.err, "smooth opt:maxmin-sine pass") == static_cast<int>(passes));
  const Run written = Tetopt("quality --json " + out);
  REQUIRE(written.status == 0);
  CHECK(Json::parse(written.out)["min_dihedral"].get<double>() ==
        Approx(s["after"]["min_dihedral"].get<double>()).epsilon(1e-9));
}

TEST_CASE("improve --cycles repeats swapping and smoothing and writes the best cycle's mesh") {
  const fs::path dir = Scratch();
  const std::string mesh = (dir / "rc.mesh").string();
  const std::string out = (dir / "rc_out.mesh").string();
  REQUIRE(Tetopt("generate rand2 --points 600 -o " + mesh).status == 0);
  const Run r = Tetopt("improve " + mesh + " -o " + out +
                       " --swap insphere,minmax --smooth opt:maxmin-sine --passes 3 --cycles 3 --json -");
  REQUIRE(r.status == 0);
  const Json report = Json::parse(r.out);
  CHECK_FALSE(report.contains("swap"));
  CHECK_FALSE(report.contains("smooth"));
  const Json& cycles = report["cycles"];
  CHECK(cycles["requested"] == 3);
  REQUIRE(cycles["list"].size() == 3);
  const int kept = cycles["kept_cycle"].get<int>();
  REQUIRE(kept >= 1);
  REQUIRE(kept <= 3);
  for (const Json& c : cycles["list"]) {
    CHECK(c["swap"]["sequence"].size() == 2);
    CHECK(c["smooth"]["spec"] == "opt:maxmin-sine");
    CHECK(c["after"]["inverted"] == 0);
    CHECK(c["worst_end_angle"].get<double>() <= cycles["list"][kept - 1]["worst_end_angle"].get<double>());
  }
  CHECK(report["after"] == cycles["list"][kept - 1]["after"]);
  const Run written = Tetopt("quality --json " + out);
  REQUIRE(written.status == 0);
  CHECK(Json::parse(written.out)["min_dihedral"].get<double>() ==
        Approx(report["after"]["min_dihedral"].get<double>()).epsilon(1e-12));
  CHECK_THAT(r.err, Catch::Contains("kept the mesh of cycle"));
}

TEST_CASE("improve --smooth rejects bad specs with a one-line error") {
  const fs::path dir = Scratch();
  const std::string mesh = (dir / "r.mesh").string();
  REQUIRE(Tetopt("generate rand1 --points 200 -o " + mesh).status == 0);
  for (const char* bad : {"--smooth opt", "--smooth lap:maxmin-angle", "--smooth opt:bogus",
                          "--smooth opt:maxmin-sine --order sideways",
                          "--smooth opt:maxmin-sine --opt-start centroid",
                          "--smooth opt:maxmin-sine --opt-step-search golden",
                          "--smooth opt:maxmin-sine --opt-kkt-tolerance -1",
                          "--smooth global:maxmin-sine --global-power 0.5",
                          "--smooth global",
                          "--smooth opt:maxmin-sine --cycles 0",
                          "--smooth opt:maxmin-sine --passes -1",
                          "--smooth opt:maxmin-sine --threads -1"}) {
    const fs::path out = dir / "never.mesh";
    const Run r = Tetopt("improve " + mesh + " -o " + out.string() + " " + bad);
    INFO(bad << ": " << r.err);
    CHECK(r.status != 0);
    CHECK(r.out.empty());
    CHECK(CountLines(r.err, "") == 1);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("improve --opt-step-search parabolic: recorded, valid, and as good as the paper's search") {
  const fs::path dir = Scratch();
  const std::string mesh = (dir / "r.mesh").string();
  REQUIRE(Tetopt("generate rand1 --points 600 -o " + mesh).status == 0);
  const std::string common = " --swap insphere,minmax --smooth opt:maxmin-sine --json -";
  const Run paper = Tetopt("improve " + mesh + " -o " + (dir / "h.mesh").string() + common);
  const Run fast = Tetopt("improve " + mesh + " -o " + (dir / "p.mesh").string() + common +
                          " --opt-step-search parabolic --opt-kkt-tolerance 3e-4");
  REQUIRE(paper.status == 0);
  REQUIRE(fast.status == 0);
  const Json h = Json::parse(paper.out), p = Json::parse(fast.out);
  CHECK(p["smooth"]["opt_step_search"] == "parabolic");
  CHECK(p["smooth"]["opt_kkt_tolerance"] == 3e-4);
  CHECK(p["smooth"]["after"]["inverted"] == 0);
  CHECK(p["after"]["min_dihedral"].get<double>() >= p["before"]["min_dihedral"].get<double>());
  // Both searches climb to about the same local optima (measured on this
  // mesh: within 0.1 degree); 1 degree leaves room for other compilers.
  const double paper_min = h["after"]["min_dihedral"].get<double>();
  CAPTURE(paper_min, p["after"]["min_dihedral"].get<double>());
  CHECK(std::abs(p["after"]["min_dihedral"].get<double>() - paper_min) <= 1.0);
}

TEST_CASE("improve --smooth global:<criterion>, alone and as a stage before opt") {
  const fs::path dir = Scratch();
  const std::string mesh = (dir / "r.mesh").string();
  REQUIRE(Tetopt("generate rand1 --points 600 -o " + mesh).status == 0);
  const Run r = Tetopt("improve " + mesh + " -o " + (dir / "g.mesh").string() +
                       " --swap insphere,minmax --smooth global:maxmin-sine,opt:maxmin-sine --passes 3,6"
                       " --global-power 4 --json -");
  REQUIRE(r.status == 0);
  const Json j = Json::parse(r.out);
  const Json& stages = j["smooth"]["stages"];
  REQUIRE(stages.size() == 2);
  CHECK(stages[0]["spec"] == "global:maxmin-sine");
  CHECK(stages[0]["global_power"] == 4.0);
  CHECK(stages[0]["after"]["inverted"] == 0);
  CHECK(stages[0]["criterion_minimum_after"].get<double>() >= stages[0]["criterion_minimum_before"].get<double>());
  CHECK(j["after"]["min_dihedral"].get<double>() >= j["before"]["min_dihedral"].get<double>());
  CHECK(j["after"]["max_dihedral"].get<double>() <= j["before"]["max_dihedral"].get<double>());
}

TEST_CASE("improve --threads 1, 2 and 3 write byte-identical meshes") {
  const fs::path dir = Scratch();
  const std::string mesh = (dir / "t.mesh").string();
  REQUIRE(Tetopt("generate rand2 --points 1500 -o " + mesh).status == 0);
  for (const char* smooth : {"opt:maxmin-sine --order worst-first", "smartlap:maxmin-angle"}) {
    INFO(smooth);
    std::string first;
    for (const char* threads : {"1", "2", "3"}) {
      const fs::path out = dir / (std::string("t") + threads + ".mesh");
      const Run r = Tetopt("improve " + mesh + " -o " + out.string() +
                           " --swap insphere,minmax --passes 3 --smooth " + smooth + " --threads " +
                           threads + " --json -");
      REQUIRE(r.status == 0);
      const Json s = Json::parse(r.out)["smooth"];
      CHECK(s["threads"] == std::stoi(threads));
      CHECK(s["colours"].get<int>() > 1);
      const std::string written = Slurp(out);
      REQUIRE(!written.empty());
      if (first.empty()) {
        first = written;
        CHECK(written != Slurp(mesh));
      } else {
        CHECK(written == first);
      }
    }
  }
}
