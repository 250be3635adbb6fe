// Hex meshes on the command line: generate hexgrid, quality (table, JSON,
// SVG), convert, improve (smoothing only), mixed files and inverted input.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using tetopt_test::Run;
using tetopt_test::Slurp;

fs::path Scratch() { return tetopt_test::ScratchDir("tetopt_cli_hex"); }

Run Tetopt(const std::string& args, const std::string& env = "") {
  return tetopt_test::RunTetopt("tetopt_cli_hex", args, env);
}

std::string Bad(const std::string& name) { return std::string(TETOPT_TEST_DATA) + "/bad/" + name; }

}  // namespace

TEST_CASE("generate hexgrid, quality and improve a hex mesh") {
  const std::string grid = (Scratch() / "grid.vtu").string();
  Run g = Tetopt("generate hexgrid --n 6 --perturb 0.4 --seed 2 -o " + grid);
  REQUIRE(g.status == 0);
  CHECK_THAT(g.err, Catch::Contains("216 hexes"));

  Run q = Tetopt("quality " + grid + " --json --svg " + (Scratch() / "sj.svg").string());
  REQUIRE(q.status == 0);
  const Json before = Json::parse(q.out);
  CHECK(before["element"] == "hex");
  CHECK(before["hexes"] == 216);
  CHECK(before["inverted"] == 0);
  CHECK(before["histogram"].size() == 100);
  CHECK(before["min_scaled_jacobian"].get<double>() < before["max_scaled_jacobian"].get<double>());
  for (const char* key : {"pct_below_0_2", "pct_below_0_5", "pct_below_0_8"}) CHECK(before.contains(key));
  CHECK_THAT(Slurp(Scratch() / "sj.svg"), Catch::StartsWith("<svg") && Catch::Contains("corner scaled Jacobian"));

  Run t = Tetopt("quality " + grid);
  CHECK(t.status == 0);
  CHECK_THAT(t.out, Catch::Contains("min sJ") && Catch::Contains("inverted"));

  const std::string out = (Scratch() / "better.mesh").string();
  Run i = Tetopt("improve " + grid + " -o " + out + " --smooth opt:maxmin-scaled-jacobian --passes 3 --json -");
  REQUIRE(i.status == 0);
  const Json report = Json::parse(i.out);
  CHECK(report["element"] == "hex");
  CHECK(report["after"]["inverted"] == 0);
  CHECK(report["after"]["min_scaled_jacobian"].get<double>() > before["min_scaled_jacobian"].get<double>());
  CHECK(report["smooth"]["spec"] == "opt:maxmin-scaled-jacobian");
  CHECK(report["smooth"]["passes"].size() == 3);
  CHECK(report["smooth"]["fixed_floor"].contains("hexes"));
  CHECK_THAT(i.err, Catch::Contains("pass 3/3") && Catch::Contains("scaled Jacobian"));
  Run q2 = Tetopt("quality " + out + " --json");
  REQUIRE(q2.status == 0);
  CHECK(Json::parse(q2.out)["min_scaled_jacobian"] == report["after"]["min_scaled_jacobian"]);

  Run c = Tetopt("improve " + grid + " -o " + out +
                 " --smooth opt:maxmin-inverse-condition --opt-start laplacian --passes 2 --json -");
  REQUIRE(c.status == 0);
  const Json condition = Json::parse(c.out);
  CHECK(condition["smooth"]["spec"] == "opt:maxmin-inverse-condition");
  CHECK(condition["smooth"]["opt_start"] == "laplacian");
  CHECK(condition["after"]["inverted"] == 0);
  CHECK(condition["after"]["min_scaled_jacobian"].get<double>() > before["min_scaled_jacobian"].get<double>());
}

// The hex path honours the same limits and Ctrl-C policy as the tet path.
// The hook raises SIGINT at the 10th stop check: smoothing checks once per
// colour, so that is during the second pass.
TEST_CASE("improve on a hex mesh stops at a time limit and on Ctrl-C") {
  const std::string grid = (Scratch() / "limits_grid.mesh").string();
  REQUIRE(Tetopt("generate hexgrid --n 8 --perturb 0.4 --seed 3 -o " + grid).status == 0);
  const std::string out = (Scratch() / "limits_out.mesh").string();
  const std::string smooth = " --smooth opt:maxmin-scaled-jacobian --passes 6 --json -";

  fs::remove(out);
  const Run t = Tetopt("improve " + grid + " -o " + out + smooth + " --time-limit 0");
  INFO(t.err);
  REQUIRE(t.status == 0);
  const Json limited = Json::parse(t.out);
  CHECK(limited["limits"]["termination"] == "time-limit");
  CHECK(limited["smooth"]["termination"] == "stopped");
  CHECK(fs::exists(out));
  const Run q = Tetopt("quality " + out + " --json");
  REQUIRE(q.status == 0);
  CHECK(Json::parse(q.out)["inverted"] == 0);

  fs::remove(out);
  const Run discard = Tetopt("improve " + grid + " -o " + out + smooth, "TETOPT_TEST_SIGINT_AFTER=10");
  CHECK(discard.status == 130);
  CHECK_THAT(discard.err, Catch::Contains("wrote nothing"));
  CHECK_FALSE(fs::exists(out));

  const Run save =
      Tetopt("improve " + grid + " -o " + out + smooth + " --on-interrupt save", "TETOPT_TEST_SIGINT_AFTER=10");
  CHECK(save.status == 130);
  REQUIRE(fs::exists(out));
  const Run q2 = Tetopt("quality " + out + " --json");
  REQUIRE(q2.status == 0);
  CHECK(Json::parse(q2.out)["inverted"] == 0);
}

TEST_CASE("improve --boundary slide on a Gmsh hex mesh: boundary vertices slide, the worst hex rises") {
  const std::string mesh = std::string(TETOPT_TEST_DATA) + "/box_hole_hex.msh";
  const std::string fixed_out = (Scratch() / "fixed.vtu").string(), slid_out = (Scratch() / "slid.vtu").string();
  const std::string common = " --smooth opt:maxmin-scaled-jacobian --passes 3 --threads 1 --json -";
  const Run f = Tetopt("improve " + mesh + " -o " + fixed_out + common);
  const Run s = Tetopt("improve " + mesh + " -o " + slid_out + common + " --boundary slide");
  REQUIRE(f.status == 0);
  REQUIRE(s.status == 0);
  const Json fixed = Json::parse(f.out), slid = Json::parse(s.out);
  CHECK(slid["smooth"]["slide_boundary"] == true);
  long long moves = 0;
  for (const Json& p : slid["smooth"]["passes"]) moves += p["slid"].get<long long>();
  CHECK(moves > 100);
  CHECK(slid["after"]["inverted"] == 0);
  // Measured: 0.2981 with sliding, 0.2592 with a fixed boundary.
  CHECK(slid["after"]["min_scaled_jacobian"].get<double>() > fixed["after"]["min_scaled_jacobian"].get<double>());
  CHECK_FALSE(fixed["smooth"].contains("slide_boundary"));
}

TEST_CASE("hex command errors are one line with exit status 2") {
  const std::string grid = (Scratch() / "g.mesh").string();
  REQUIRE(Tetopt("generate hexgrid --n 3 --perturb 0.2 -o " + grid).status == 0);
  const std::string out = (Scratch() / "never.mesh").string();
  for (const std::string& args :
       {"improve " + grid + " -o " + out + " --smooth opt:maxmin-sine",
        "improve " + grid + " -o " + out + " --smooth opt:maxmin-scaled-jacobian --opt-start mean",
        "improve " + grid + " -o " + out + " --swap insphere",
        "improve " + grid + " -o " + out + " --smooth lap --cycles 2",
        "improve " + grid + " -o " + out + " --smooth lap --boundary glide",
        "improve " + Bad("medit_hex_inverted.mesh") + " -o " + out + " --smooth lap",
        "improve " + Bad("medit_hexahedra.mesh") + " -o " + out + " --smooth lap",
        "quality " + grid + " --element tri",
        "generate hexgrid --n 0 -o " + out,
        "generate hexgrid --n 3 --bend 1.5 -o " + out}) {
    INFO(args);
    fs::remove(out);
    const Run r = Tetopt(args);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::StartsWith("tetopt: error: "));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(out));
  }
  const Run inverted = Tetopt("improve " + Bad("medit_hex_inverted.mesh") + " -o " + out + " --smooth lap");
  CHECK_THAT(inverted.err, Catch::Contains("hex 0 (0-based): corner 0 has a non-positive Jacobian"));
}

TEST_CASE("quality counts inverted hexes instead of refusing them") {
  const Run r = Tetopt("quality " + Bad("medit_hex_inverted.mesh") + " --json");
  REQUIRE(r.status == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["inverted"] == 1);
  CHECK(j["inverted_corners"] == 8);
  CHECK(j["min_scaled_jacobian"].get<double>() < 0);
  CHECK_THAT(r.err, Catch::Contains("warning") && Catch::Contains("non-positive Jacobian"));
}

TEST_CASE("the element option picks one type from a mixed file") {
  const std::string mixed = Bad("medit_hexahedra.mesh");
  const Run hex = Tetopt("quality " + mixed + " --element hex --json");
  REQUIRE(hex.status == 0);
  CHECK(Json::parse(hex.out)["hexes"] == 1);
  const Run tet = Tetopt("quality " + mixed + " --element tet --json");
  REQUIRE(tet.status == 0);
  CHECK(Json::parse(tet.out)["tets"] == 6);
  const std::string vtu = (Scratch() / "one_hex.vtu").string();
  REQUIRE(Tetopt("convert " + mixed + " " + vtu + " --element hex --cell-quality").status == 0);
  CHECK_THAT(Slurp(vtu), Catch::Contains("min_scaled_jacobian"));
  const Run back = Tetopt("quality " + vtu + " --json");
  REQUIRE(back.status == 0);
  CHECK(Json::parse(back.out)["min_scaled_jacobian"] == 1.0);
}
