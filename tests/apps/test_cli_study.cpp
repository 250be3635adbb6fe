// `tetopt study` end to end on a small generated mesh: the report's files,
// tables and JSON keys, the paper's rows beside ours, one progress line per
// experiment, and its numbers against `tetopt quality` and `tetopt improve`
// run by hand on the same pipelines (with --allow-worse: the study measures
// the methods as published, without the never-worse rule).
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

fs::path Scratch() { return tetopt_test::ScratchDir("tetopt_cli_study"); }

Run Tetopt(const std::string& args) { return tetopt_test::RunTetopt("tetopt_cli_study", args); }

int CountLines(const std::string& text, const std::string& needle) {
  int n = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) n += line.find(needle) != std::string::npos;
  return n;
}

// The quality keys of `tetopt quality --json` compared one by one (exact:
// the same code computes both from the same mesh).
void CheckSameQuality(const Json& a, const Json& b) {
  REQUIRE(a.is_object());
  REQUIRE(b.is_object());
  for (const auto& [key, value] : b.items()) {
    INFO(key);
    REQUIRE(a.contains(key));
    CHECK(a[key] == value);
  }
  CHECK(a.size() == b.size());
}

const Json& FindRun(const Json& mesh, const std::string& swap, const std::string& smooth, int passes) {
  for (const Json& r : mesh["runs"])
    if (r["swap"] == swap && r["smooth"] == smooth && r["passes"] == passes) return r;
  FAIL("no run " << swap << " / " << smooth << " / " << passes);
  static const Json none;
  return none;
}

const Json& FindTable(const Json& report, const std::string& id) {
  for (const Json& t : report["tables"])
    if (t["id"] == id) return t;
  FAIL("no table " << id);
  static const Json none;
  return none;
}

}  // namespace

TEST_CASE("study writes every table and agrees with quality and improve") {
  const fs::path dir = Scratch();
  const std::string mesh = (dir / "rand1.mesh").string();
  const fs::path out = dir / "study";
  REQUIRE(Tetopt("generate rand1 --points 200 -o " + mesh).status == 0);
  const Run r = Tetopt("study " + mesh + " --out " + out.string() + " --passes 2 --timing-passes 1");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.empty());
  // One progress line per experiment.
  for (const char* e : {"swap", "smooth", "pipeline", "passes", "timing", "application"})
    CHECK(CountLines(r.err, std::string("tetopt: study rand1: ") + e + ":") == 1);

  for (const char* f : {"report.md", "report.json", "report.html"}) CHECK(fs::exists(out / f));
  const Json report = Json::parse(Slurp(out / "report.json"));
  for (const char* key : {"format", "command", "reference", "options", "seconds", "meshes", "tables"})
    CHECK(report.contains(key));
  REQUIRE(report["meshes"].size() == 1);
  const Json& m = report["meshes"][0];
  CHECK(m["name"] == "rand1");
  CHECK(m["paper_key"] == "rand1");

  // The input's row is `tetopt quality --json` of the input.
  const Run q = Tetopt("quality --json " + mesh);
  REQUIRE(q.status == 0);
  CheckSameQuality(m["initial"], Json::parse(q.out));
  CheckSameQuality(FindTable(report, "rand1-swap")["rows"][0]["quality"], Json::parse(q.out));

  // A swap row is `tetopt improve --swap` of the input.
  const Run sw = Tetopt("improve " + mesh + " -o " + (dir / "sw.mesh").string() + " --swap insphere,minmax --allow-worse --json -");
  REQUIRE(sw.status == 0);
  const Json swapped = Json::parse(sw.out);
  CheckSameQuality(FindRun(m, "insphere+minmax", "none", 0)["after"], swapped["after"]);
  const Json& swap_table = FindTable(report, "rand1-swap");
  REQUIRE(swap_table["rows"].size() == 5);
  CHECK(swap_table["rows"][3]["label"] == "In-sphere, then minmax");
  CheckSameQuality(swap_table["rows"][3]["quality"], swapped["after"]);
  const Json& run_swapped = FindRun(m, "insphere+minmax", "none", 0);
  REQUIRE(run_swapped["swap_stages"].size() == 2);
  for (int k = 0; k < 2; ++k)
    CHECK(run_swapped["swap_stages"][k]["total_swaps"] == swapped["swap"]["stages"][k]["total_swaps"]);

  // A pipeline row is `tetopt improve --swap ... --smooth ...`; the written
  // output's quality matches it to the precision of the mesh file.
  const std::string smoothed_mesh = (dir / "sm.mesh").string();
  const Run sm = Tetopt("improve " + mesh + " -o " + smoothed_mesh +
                        " --swap insphere,minmax --smooth opt:maxmin-sine --passes 2 --allow-worse --json -");
  REQUIRE(sm.status == 0);
  const Json smoothed = Json::parse(sm.out);
  const Json& run_smoothed = FindRun(m, "insphere+minmax", "opt:maxmin-sine", 2);
  CheckSameQuality(run_smoothed["after"], smoothed["after"]);
  CHECK(run_smoothed["smoothing"]["calls"] ==
        smoothed["smooth"]["interior_vertices"].get<long long>() * static_cast<long long>(smoothed["smooth"]["passes"].size()));
  const Json written = Json::parse(Tetopt("quality --json " + smoothed_mesh).out);
  CHECK(written["min_dihedral"].get<double>() == Approx(run_smoothed["after"]["min_dihedral"].get<double>()).epsilon(1e-9));
  CHECK(written["pct_below_12"].get<double>() == Approx(run_smoothed["after"]["pct_below_12"].get<double>()).margin(1e-9));

  // Smoothing-only rows, likewise.
  const Run lap = Tetopt("improve " + mesh + " -o " + (dir / "lap.mesh").string() + " --smooth lap --passes 2 --allow-worse --json -");
  REQUIRE(lap.status == 0);
  CheckSameQuality(FindRun(m, "none", "lap", 2)["after"], Json::parse(lap.out)["after"]);

  // Pass tables: pass 0 is after swapping, the last pass the run's result.
  const Json& passes = FindTable(report, "rand1-passes-swap-sine");
  REQUIRE(passes["rows"].size() == 3);
  CheckSameQuality(passes["rows"][0]["quality"], swapped["after"]);
  CheckSameQuality(passes["rows"][2]["quality"], smoothed["after"]);
  CHECK(passes["rows"][1]["paper"]["table"] == 8);

  // The paper's rows stand beside ours for rand1.
  CHECK(swap_table["rows"][0]["paper"]["table"] == 1);
  CHECK(swap_table["rows"][0]["paper"]["min_dihedral"] == Approx(0.32));
  CHECK(FindTable(report, "rand1-smooth")["rows"][1]["paper"]["table"] == 3);
  const Json& timing = FindTable(report, "rand1-timing");
  REQUIRE(timing["rows"].size() == 9);
  for (const Json& row : timing["rows"])
    for (const char* key : {"swap_seconds", "smooth_seconds", "smooth_calls", "us_per_call"}) CHECK(row.contains(key));
  CHECK(FindTable(report, "application")["paper_tables"] == Json::array({13}));

  // Every table is in the Markdown and the HTML; every picture exists.
  const std::string md = Slurp(out / "report.md");
  const std::string html = Slurp(out / "report.html");
  for (const Json& t : report["tables"]) {
    CHECK(md.find("### " + t["title"].get<std::string>()) != std::string::npos);
    CHECK(html.find("<table id=\"" + t["id"].get<std::string>() + "\"") != std::string::npos);
  }
  CHECK(md.find("| **paper** |") != std::string::npos);
  CHECK(md.find("generated anew") != std::string::npos);
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("http://") == html.find("http://www.w3.org/2000/svg"));
  int pictures = 0;
  for (const Json& run : m["runs"]) {
    if (run["histogram_svg"].is_null()) continue;
    const std::string svg = Slurp(out / run["histogram_svg"].get<std::string>());
    CHECK_THAT(svg, Catch::StartsWith("<svg") && Catch::Contains("before: rand1"));
    CHECK(md.find(run["histogram_svg"].get<std::string>()) != std::string::npos);
    ++pictures;
  }
  CHECK(pictures == static_cast<int>(m["runs"].size()) - 1);
  for (const char* id : {"rand1-smooth", "rand1-pipeline"}) {
    const Json& t = FindTable(report, id);
    REQUIRE(t["grid_svg"].is_string());
    CHECK_THAT(Slurp(out / t["grid_svg"].get<std::string>()), Catch::StartsWith("<svg"));
  }
}

TEST_CASE("study without a paper mesh name has no paper rows, and bad options are one-line errors") {
  const fs::path dir = Scratch();
  const std::string mesh = (dir / "cube.mesh").string();
  REQUIRE(Tetopt("generate uniform --points 150 -o " + mesh).status == 0);
  const fs::path out = dir / "plain";
  const Run r = Tetopt("study " + mesh + " --out " + out.string() + " --experiments swap,passes --passes 1");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const Json report = Json::parse(Slurp(out / "report.json"));
  CHECK(report["tables"].size() == 4);  // swap, and three pass tables
  for (const Json& t : report["tables"])
    for (const Json& row : t["rows"]) CHECK(row["paper"].is_null());
  CHECK(CountLines(r.err, "tetopt: study cube: ") == 2);

  for (const char* bad : {"--experiments swap,bogus", "--experiments swap,swap", "--passes -1",
                          "--reference /nonexistent/dir"}) {
    const Run e = Tetopt("study " + mesh + " --out " + (dir / "never").string() + " " + bad);
    INFO(bad << ": " << e.err);
    CHECK(e.status == 2);
    CHECK(CountLines(e.err, "") == 1);
    CHECK_FALSE(fs::exists(dir / "never" / "report.md"));
  }
}
