// CLI flags that change a result, each checked against the run without it:
// improve --freeze-boundary, --min-pass-improvement and --sharpness,
// convert --gmsh22, generate --snap, study --no-reference, --linear and
// --reference DIR, and the text table of `tetopt quality`.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using tetopt_test::Run;
using tetopt_test::Slurp;

fs::path Scratch() { return tetopt_test::ScratchDir("tetopt_cli_flags"); }

Run Tetopt(const std::string& args) { return tetopt_test::RunTetopt("tetopt_cli_flags", args); }

// tetopt with a JSON report on stdout (`json`: the flag that asks for it);
// fails the test if it does not succeed.
Json TetoptJson(const std::string& args, const std::string& json = "--json -") {
  const Run r = Tetopt(args + " " + json);
  INFO("tetopt " << args << "\n" << r.err);
  REQUIRE(r.status == 0);
  return Json::parse(r.out);
}

// A generated rand1 mesh of `points` points in the scratch directory.
std::string Generated(const std::string& name, int points, int seed) {
  const std::string mesh = (Scratch() / name).string();
  REQUIRE(Tetopt("generate rand1 --points " + std::to_string(points) + " --seed " + std::to_string(seed) +
                 " -o " + mesh)
              .status == 0);
  return mesh;
}

// The boundary triangles of a Medit file, each with its vertices sorted
// and its tag, read by this test's own parser.
std::set<std::array<long, 4>> MeditTriangles(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  while (in >> word && word != "Triangles") {
  }
  REQUIRE(word == "Triangles");
  long count = 0;
  in >> count;
  std::set<std::array<long, 4>> triangles;
  for (long k = 0; k < count; ++k) {
    std::array<long, 4> t{};
    in >> t[0] >> t[1] >> t[2] >> t[3];
    std::sort(t.begin(), t.begin() + 3);
    triangles.insert(t);
  }
  REQUIRE(in.good());
  REQUIRE(!triangles.empty());
  return triangles;
}

std::int64_t StageSwaps(const Json& report, const char* kind) {
  std::int64_t n = 0;
  for (const Json& stage : report["swap"]["stages"]) n += stage["swaps"][kind].get<std::int64_t>();
  return n;
}

}  // namespace

TEST_CASE("improve --freeze-boundary keeps every boundary triangle, and without it 2-2 swaps change them") {
  const std::string mesh = Generated("freeze_in.mesh", 1000, 3);
  const std::string loose = (Scratch() / "loose.mesh").string();
  const std::string frozen = (Scratch() / "frozen.mesh").string();
  const std::string common = " --swap insphere,minmax --allow-worse";
  const Json l = TetoptJson("improve " + mesh + " -o " + loose + common);
  const Json f = TetoptJson("improve " + mesh + " -o " + frozen + common + " --freeze-boundary");
  CHECK(l["swap"]["freeze_boundary"] == false);
  CHECK(f["swap"]["freeze_boundary"] == true);
  CHECK(StageSwaps(l, "2-2") > 0);
  CHECK(StageSwaps(f, "2-2") == 0);
  CHECK(StageSwaps(f, "2-3") > 0);
  const auto before = MeditTriangles(mesh);
  CHECK(MeditTriangles(frozen) == before);
  CHECK(MeditTriangles(loose) != before);
  CHECK(f["after"]["volume"].get<double>() == Approx(f["before"]["volume"].get<double>()).epsilon(1e-12));
}

TEST_CASE("improve --min-pass-improvement stops smoothing once a pass gains less") {
  const std::string mesh = Generated("passes_in.mesh", 300, 2);
  const std::string out = (Scratch() / "passes_out.mesh").string();
  const std::string smooth = "improve " + mesh + " -o " + out + " --smooth opt:maxmin-sine --passes 6";
  const Json all = TetoptJson(smooth);
  CHECK(all["smooth"]["passes"].size() == 6);
  CHECK(all["smooth"]["termination"] == "passes_done");
  // No pass can raise a sine minimum by 1: the run stops after its first.
  const Json one = TetoptJson(smooth + " --min-pass-improvement 1");
  CHECK(one["smooth"]["passes"].size() == 1);
  CHECK(one["smooth"]["termination"] == "converged");
  // A negative threshold never stops a pass that accepted a move.
  const Json never = TetoptJson(smooth + " --min-pass-improvement -1");
  CHECK(never["smooth"]["passes"].size() == all["smooth"]["passes"].size());
}

TEST_CASE("improve --sharpness sets the Ceres soft minimum, 1000 by default") {
  const std::string mesh = Generated("sharp_in.mesh", 200, 2);
  const fs::path dir = Scratch();
  auto smooth = [&](const std::string& out, const std::string& flag) {
    const Run r = Tetopt("improve " + mesh + " -o " + (dir / out).string() +
                         " --smooth ceres:maxmin-sine --passes 1 --allow-worse " + flag);
    INFO(r.err);
    REQUIRE(r.status == 0);
    return Slurp(dir / out);
  };
  const std::string soft = smooth("sharp10.mesh", "--sharpness 10");
  const std::string sharp = smooth("sharp1000.mesh", "--sharpness 1000");
  const std::string plain = smooth("sharp_default.mesh", "");
  const std::string input = Slurp(mesh);
  CHECK(soft != sharp);
  CHECK(plain == sharp);
  CHECK(soft != input);
}

TEST_CASE("convert --gmsh22 writes Gmsh 2.2, otherwise 4.1, and both read back the same") {
  const std::string mesh = Generated("gmsh_in.mesh", 200, 4);
  const fs::path dir = Scratch();
  REQUIRE(Tetopt("convert " + mesh + " " + (dir / "v22.msh").string() + " --gmsh22").status == 0);
  REQUIRE(Tetopt("convert " + mesh + " " + (dir / "v41.msh").string()).status == 0);
  CHECK_THAT(Slurp(dir / "v22.msh"), Catch::StartsWith("$MeshFormat\n2.2 0 8\n"));
  CHECK_THAT(Slurp(dir / "v41.msh"), Catch::StartsWith("$MeshFormat\n4.1 0 8\n"));
  const Json original = TetoptJson("quality " + mesh, "--json");
  for (const char* name : {"v22.msh", "v41.msh"}) {
    INFO(name);
    const Json j = TetoptJson("quality " + (dir / name).string(), "--json");
    CHECK(j == original);
  }
}

TEST_CASE("generate --snap sets the snap distance; 0 means the default") {
  const fs::path dir = Scratch();
  auto generate = [&](const std::string& name, const std::string& flag) {
    const Run r = Tetopt("generate uniform --points 500 --seed 3 " + flag + " -o " + (dir / name).string());
    INFO(r.err);
    REQUIRE(r.status == 0);
    return std::make_pair(Slurp(dir / name), r.err);
  };
  const auto [fine, fine_log] = generate("snap_fine.mesh", "--snap 0.01");
  const auto [standard, standard_log] = generate("snap_standard.mesh", "--snap 0.2");
  const auto [plain, plain_log] = generate("snap_default.mesh", "");
  const auto [zero, zero_log] = generate("snap_zero.mesh", "--snap 0");
  CHECK(plain == standard);
  CHECK(zero == standard);
  CHECK(fine != standard);
  // A small snap distance keeps points inside tets; the default snaps them all.
  CHECK_THAT(standard_log, Catch::Contains("(0 interior"));
  CHECK_THAT(fine_log, !Catch::Contains("(0 interior"));
}

TEST_CASE("quality prints a table whose row holds the figures of --json") {
  const std::string mesh = Generated("table_in.mesh", 200, 5);
  const Run r = Tetopt("quality " + mesh);
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  std::istringstream lines(r.out);
  std::string header, row, footer;
  std::getline(lines, header);
  std::getline(lines, row);
  std::getline(lines, footer);
  for (const char* column : {"case", "vertices", "tets", "min dihed", "max dihed", "<6", "<12", "<18", ">162", ">168",
                             ">174", "inverted"})
    CHECK_THAT(header, Catch::Contains(column));
  const Json j = TetoptJson("quality " + mesh, "--json");
  std::istringstream cells(row);
  std::string name;
  long vertices = 0, tets = 0, inverted = -1;
  std::array<double, 8> figures{};
  cells >> name >> vertices >> tets;
  for (double& f : figures) cells >> f;
  cells >> inverted;
  REQUIRE_FALSE(cells.fail());
  CHECK(name == mesh);
  CHECK(vertices == j["vertices"].get<long>());
  CHECK(tets == j["tets"].get<long>());
  CHECK(inverted == j["inverted"].get<long>());
  const char* keys[] = {"min_dihedral", "max_dihedral", "pct_below_6",   "pct_below_12",
                        "pct_above_162", "pct_above_168", "pct_above_174", "pct_below_18"};
  const int order[] = {0, 1, 2, 3, 7, 4, 5, 6};  // the table's column order
  for (int k = 0; k < 8; ++k) {
    INFO(keys[order[k]]);
    const double expected = j[keys[order[k]]].get<double>();
    CHECK(figures[k] == Approx(expected).epsilon(5e-3).margin(5e-3));
  }
  CHECK_THAT(footer, Catch::Contains("boundary faces " + std::to_string(j["boundary_faces"].get<long>())));
}

TEST_CASE("study --no-reference drops the paper's rows, --linear the log axis, --reference reads a directory") {
  const fs::path dir = Scratch();
  const std::string mesh = Generated("rand1.mesh", 150, 1);
  auto study = [&](const std::string& out, const std::string& flags) {
    const Run r = Tetopt("study " + mesh + " --out " + (dir / out).string() + " --experiments swap --passes 1 " + flags);
    INFO(r.err);
    REQUIRE(r.status == 0);
    return Json::parse(Slurp(dir / out / "report.json"));
  };
  auto first_paper_row = [](const Json& report) {
    for (const Json& t : report["tables"])
      if (t["id"] == "rand1-swap") return t["rows"][0]["paper"];
    FAIL("no table rand1-swap");
    return Json();
  };
  auto pictures = [&](const std::string& out, const Json& report) {
    std::vector<std::string> svgs;
    for (const Json& run : report["meshes"][0]["runs"])
      if (run["histogram_svg"].is_string()) svgs.push_back(Slurp(dir / out / run["histogram_svg"].get<std::string>()));
    REQUIRE(!svgs.empty());
    return svgs;
  };

  const Json plain = study("plain", "");
  CHECK(first_paper_row(plain)["min_dihedral"] == Approx(0.32));
  for (const std::string& svg : pictures("plain", plain)) CHECK_THAT(svg, Catch::Contains("(log scale)"));

  const Json bare = study("bare", "--no-reference --linear");
  for (const Json& t : bare["tables"])
    for (const Json& row : t["rows"]) CHECK(row["paper"].is_null());
  for (const std::string& svg : pictures("bare", bare)) {
    CHECK_THAT(svg, Catch::StartsWith("<svg") && !Catch::Contains("log scale"));
  }

  // A copy of the built-in tables with Table 1's rand1 input row changed.
  const fs::path reference = dir / "reference";
  fs::create_directories(reference);
  const fs::path source = fs::path(TETOPT_SOURCE_DIR) / "docs" / "reference";
  fs::copy_file(source / "paper-timings.csv", reference / "paper-timings.csv", fs::copy_options::overwrite_existing);
  std::string tables = Slurp(source / "paper-tables.csv");
  const std::string row = "1,rand1,none,none,0,0.32,";
  REQUIRE(tables.find(row) != std::string::npos);
  tables.replace(tables.find(row), row.size(), "1,rand1,none,none,0,0.77,");
  std::ofstream(reference / "paper-tables.csv") << tables;
  const Json mine = study("mine", "--reference " + reference.string());
  CHECK(first_paper_row(mine)["min_dihedral"] == Approx(0.77));
  CHECK_THAT(Slurp(dir / "mine" / "report.html"), Catch::Contains(reference.string()));
}
