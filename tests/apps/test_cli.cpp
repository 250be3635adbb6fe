// The tetopt executable, end to end: exit codes, one-line errors, no
// partial output, JSON on stdout.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "mesh/exact_dihedral.h"

namespace fs = std::filesystem;

namespace {

using tetopt_test::Run;
using tetopt_test::Slurp;

// Runs tetopt with the given arguments (already shell-quoted).
Run Tetopt(const std::string& args) { return tetopt_test::RunTetopt("tetopt_cli", args); }

fs::path Scratch() { return tetopt_test::ScratchDir("tetopt_cli_scratch"); }

/// The smallest and largest dihedral angle (degrees) of a TetGen .node/.ele
/// pair, read by this test's own parser and measured exactly.
std::pair<double, double> ExactExtremeAngles(const std::string& node_file) {
  std::ifstream node(node_file);
  std::ifstream ele(node_file.substr(0, node_file.size() - 5) + ".ele");
  REQUIRE(node.good());
  REQUIRE(ele.good());
  int vertices = 0, dim = 0, attributes = 0, markers = 0;
  node >> vertices >> dim >> attributes >> markers;
  REQUIRE(dim == 3);
  std::vector<Eigen::Vector3d> points(vertices);
  for (int i = 0; i < vertices; ++i) {
    int id = 0;
    double skip = 0;
    node >> id >> points[i].x() >> points[i].y() >> points[i].z();
    for (int k = 0; k < attributes + markers; ++k) node >> skip;
    REQUIRE(id == i + 1);  // house2 numbers from 1
  }
  int tets = 0, corners = 0, regions = 0;
  ele >> tets >> corners >> regions;
  REQUIRE(corners == 4);
  double lowest = 180.0, highest = 0.0;
  for (int t = 0; t < tets; ++t) {
    int id = 0, region = 0;
    std::array<int, 4> v{};
    ele >> id >> v[0] >> v[1] >> v[2] >> v[3];
    for (int k = 0; k < regions; ++k) ele >> region;
    REQUIRE(ele.good());
    const std::array<Eigen::Vector3d, 4> p = {points[v[0] - 1], points[v[1] - 1], points[v[2] - 1], points[v[3] - 1]};
    for (const double a : tetopt::test::ExactDihedralDegrees(p)) {
      lowest = std::min(lowest, a);
      highest = std::max(highest, a);
    }
  }
  return {lowest, highest};
}

}  // namespace

TEST_CASE("generate, quality and convert work end to end") {
  const fs::path dir = Scratch();
  const fs::path mesh = dir / "rand1.mesh";
  Run g = Tetopt("generate rand1 --seed 3 -o " + mesh.string());
  REQUIRE(g.status == 0);
  REQUIRE(fs::exists(mesh));
  Run q = Tetopt("quality " + mesh.string() + " --json");
  REQUIRE(q.status == 0);
  const auto j = nlohmann::json::parse(q.out);  // stdout holds only the JSON
  CHECK(j["vertices"] == 1086);
  CHECK(j["inverted"] == 0);
  CHECK(j["volume"].get<double>() == Approx(1.0));
  const fs::path vtu = dir / "rand1.vtu";
  Run c = Tetopt("convert " + mesh.string() + " " + vtu.string() + " --cell-quality");
  REQUIRE(c.status == 0);
  Run q2 = Tetopt("quality " + vtu.string() + " --json");
  REQUIRE(q2.status == 0);
  const auto j2 = nlohmann::json::parse(q2.out);
  CHECK(j2["tets"] == j["tets"]);
  CHECK(j2["min_dihedral"].get<double>() == Approx(j["min_dihedral"].get<double>()).epsilon(1e-12));
  const fs::path svg = dir / "hist.svg";
  Run s = Tetopt("quality " + mesh.string() + " --svg " + svg.string() + " --log");
  REQUIRE(s.status == 0);
  const std::string picture = Slurp(svg);
  CHECK_THAT(picture, Catch::StartsWith("<svg") && Catch::Contains("dihedral angle (degrees)") &&
                          Catch::Contains("log scale"));
}

TEST_CASE("house2 (negatively oriented) is flipped with one note") {
  const std::string node = std::string(TETOPT_TEST_DATA) + "/house2/house2.node";
  Run q = Tetopt("quality " + node + " --json");
  REQUIRE(q.status == 0);
  const auto j = nlohmann::json::parse(q.out);
  CHECK(j["vertices"] == 400);
  CHECK(j["tets"] == 1389);
  CHECK(j["inverted"] == 0);
  // The expected extremes come from the files themselves, read here and
  // measured with exact rationals (tests/mesh/exact_dihedral.h).
  const auto [lowest, highest] = ExactExtremeAngles(node);
  CHECK(j["min_dihedral"].get<double>() == Approx(lowest).epsilon(1e-12));
  CHECK(j["max_dihedral"].get<double>() == Approx(highest).epsilon(1e-12));
  CHECK_THAT(q.err, Catch::Contains("negatively oriented"));
  CHECK(std::count(q.err.begin(), q.err.end(), '\n') == 1);
}

// house2's boundary locks 266 tets: the pipeline must keep them, the
// volume and the boundary, and may only raise the minimum angle.
TEST_CASE("house2 through the paper's pipeline keeps volume and validity and raises the minimum") {
  const std::string node = std::string(TETOPT_TEST_DATA) + "/house2/house2.node";
  const fs::path out = Scratch() / "house2_improved.mesh";
  const Run r = Tetopt("improve " + node + " -o " + out.string() +
                       " --swap insphere,minmax --smooth opt:maxmin-sine --passes 3 --json -");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& before = j["before"];
  const auto& after = j["after"];
  CHECK(after["inverted"] == 0);
  CHECK(after["vertices"] == before["vertices"]);
  CHECK(after["volume"].get<double>() == Approx(before["volume"].get<double>()).epsilon(1e-12));
  CHECK(after["min_dihedral"].get<double>() > before["min_dihedral"].get<double>());
  CHECK(after["max_dihedral"].get<double>() < before["max_dihedral"].get<double>());
  const Run q = Tetopt("quality " + out.string() + " --json");
  REQUIRE(q.status == 0);
  const auto written = nlohmann::json::parse(q.out);
  CHECK(written["min_dihedral"] == after["min_dihedral"]);
  CHECK(written["inverted"] == 0);
}

TEST_CASE("every hostile file gives exit 2, one line naming the file, and no output") {
  const fs::path bad = fs::path(TETOPT_TEST_DATA) / "bad";
  std::ifstream manifest(bad / "EXPECTED.txt");
  REQUIRE(manifest.good());
  const fs::path out = Scratch() / "never.mesh";
  std::string line;
  int cases = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    REQUIRE(tab != std::string::npos);
    const std::string file = line.substr(0, tab), expected = line.substr(tab + 1);
    const fs::path input = bad / file;
    INFO(file);
    fs::remove(out);
    Run r = Tetopt("convert '" + input.string() + "' " + out.string());
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::StartsWith("tetopt: error: ") && Catch::Contains(expected));
    CHECK_THAT(r.err, Catch::Contains(input.filename().string()) || Catch::Contains(input.stem().string()));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(out));
    ++cases;
  }
  CHECK(cases >= 40);
}

TEST_CASE("bad command lines fail with exit status 2 and one line on stderr") {
  const fs::path never = Scratch() / "never_written.mesh";
  for (const std::string& args :
       {std::string(""), std::string("quality"), std::string("bogus"), std::string("quality --bogus x.mesh"),
        "improve " + never.string(), "generate rand9 -o " + never.string(),
        "generate rand1 --points -5 -o " + never.string(), "generate rand1 --points 3 -o " + never.string(), std::string("quality /nonexistent/file.mesh"),
        std::string("quality file.unknownext")}) {
    INFO("tetopt " << args);
    const Run r = Tetopt(args);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::StartsWith("tetopt: error: "));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.out.empty());
    CHECK_FALSE(fs::exists(never));
  }
  // --help is not an error.
  const Run help = Tetopt("--help");
  CHECK(help.status == 0);
  CHECK_THAT(help.out, Catch::Contains("improve"));
}

// The aggressive preset on house2 (many tets locked by the boundary): the
// schedule runs, keeps volume, vertices and validity, and ends above the
// paper's pipeline on the same mesh.
TEST_CASE("improve --preset aggressive runs the schedule and beats the paper's pipeline on house2") {
  const std::string node = std::string(TETOPT_TEST_DATA) + "/house2/house2.node";
  const fs::path dir = Scratch();
  const Run paper = Tetopt("improve " + node + " -o " + (dir / "house2_paper.mesh").string() +
                           " --swap insphere,minmax --smooth opt:maxmin-sine --json -");
  REQUIRE(paper.status == 0);
  const Run r = Tetopt("improve " + node + " -o " + (dir / "house2_aggressive.mesh").string() +
                       " --preset aggressive --threads 1 --json -");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto p = nlohmann::json::parse(paper.out);
  const auto& before = j["before"];
  const auto& after = j["after"];
  CHECK(after["inverted"] == 0);
  CHECK(after["vertices"] == before["vertices"]);
  CHECK(after["volume"].get<double>() == Approx(before["volume"].get<double>()).epsilon(1e-12));
  REQUIRE(j.contains("schedule"));
  CHECK(j["schedule"]["reconnections"].get<long long>() > 0);
  CHECK(j["schedule"]["worst_after"].get<double>() >= j["schedule"]["worst_before"].get<double>());
  // The lookahead's counts, in total and by round; --schedule-lookahead 0 turns it off.
  long long by_round = 0;
  for (const auto& round : j["schedule"]["rounds"]) by_round += round["lookahead_applied"].get<long long>();
  CHECK(by_round == j["schedule"]["lookahead_applied"].get<long long>());
  CHECK(j["schedule"]["lookahead_applied"].get<long long>() <= 24 * j["schedule"]["lookahead_passes"].get<long long>());
  const Run off = Tetopt("improve " + node + " -o " + (dir / "house2_no_lookahead.mesh").string() +
                         " --preset aggressive --schedule-lookahead 0 --threads 1 --json -");
  REQUIRE(off.status == 0);
  CHECK(nlohmann::json::parse(off.out)["schedule"]["lookahead_passes"] == 0);
  // The tets in the swaps' slot order instead of Morton order: the same
  // guarantees, and the report says which.
  CHECK(j["schedule"]["spatial_order"] == true);
  const Run unsorted = Tetopt("improve " + node + " -o " + (dir / "house2_unsorted.mesh").string() +
                              " --preset aggressive --schedule-spatial-order false --threads 1 --json -");
  INFO(unsorted.err);
  REQUIRE(unsorted.status == 0);
  const auto u = nlohmann::json::parse(unsorted.out);
  CHECK(u["schedule"]["spatial_order"] == false);
  CHECK(u["after"]["inverted"] == 0);
  CHECK(u["after"]["vertices"] == before["vertices"]);
  CHECK(u["after"]["volume"].get<double>() == Approx(before["volume"].get<double>()).epsilon(1e-12));
  CHECK(u["schedule"]["worst_after"].get<double>() >= u["schedule"]["worst_before"].get<double>());
  CHECK(j["swap"]["sequence"] == nlohmann::json::array({"insphere", "minmax"}));
  CHECK(after["min_dihedral"].get<double>() >= p["after"]["min_dihedral"].get<double>());
  CHECK(after["max_dihedral"].get<double>() <= before["max_dihedral"].get<double>());
  // The table names the schedule's row.
  const Run table = Tetopt("improve " + node + " -o " + (dir / "house2_table.mesh").string() +
                           " --preset aggressive --swap none --boundary slide --threads 1");
  REQUIRE(table.status == 0);
  CHECK_THAT(table.out, Catch::Contains("schedule"));
  CHECK_THAT(table.out, !Catch::Contains("swap insphere"));
}

TEST_CASE("bad presets and decision criteria are one-line errors") {
  const fs::path dir = Scratch();
  const fs::path mesh = dir / "preset_in.mesh";
  REQUIRE(Tetopt("generate rand1 --seed 2 -o " + mesh.string()).status == 0);
  const fs::path out = dir / "preset_out.mesh";
  for (const std::string flags : {"--preset fast", "--preset aggressive --quality best", "--boundary slide",
                                  "--preset aggressive --boundary sliding", "--swap none,minmax",
                                  "--schedule-threshold 0.5", "--preset aggressive --schedule-rounds -1",
                                  "--preset aggressive --schedule-window 0", "--preset aggressive --schedule-threshold nan",
                                  "--preset aggressive --schedule-lookahead -1", "--schedule-lookahead 4",
                                  "--preset aggressive --schedule-round-lookahead -1", "--schedule-round-lookahead 4",
                                  "--schedule-spatial-order false", "--preset aggressive --schedule-spatial-order maybe",
                                  "--coplanar-tolerance 1", "--coplanar-tolerance -1e-9",
                                  "--smooth ceres:maxmin-sine --sharpness 0"}) {
    const Run r = Tetopt("improve " + mesh.string() + " -o " + out.string() + " " + flags);
    INFO(flags);
    CHECK(r.status == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(!fs::exists(out));
  }
}
