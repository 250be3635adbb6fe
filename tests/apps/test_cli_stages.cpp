// Smoothing stages on the command line (--smooth a,b --passes 3,6
// --focus-below inf,0.25), for tets and hexes, and the default hex
// pipeline on a Gmsh all-hex mesh (tests/data/box_hole_hex.msh: Gmsh's
// subdivision of the plate with a hole, data/geo/hex/box_hole.geo at
// -clscale 2.5).
#include <catch2/catch.hpp>

#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "mesh/io/mesh_io.h"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

fs::path Scratch() { return tetopt_test::ScratchDir("tetopt_cli_stages"); }

tetopt_test::Run Tetopt(const std::string& args) { return tetopt_test::RunTetopt("tetopt_cli_stages", args, ""); }

const std::string kPlate = std::string(TETOPT_TEST_DATA) + "/box_hole_hex.msh";

Json Improve(const std::string& mesh, const std::string& out, const std::string& flags) {
  const tetopt_test::Run r = Tetopt("improve " + mesh + " -o " + out + " --threads 1 --json - " + flags);
  REQUIRE(r.status == 0);
  return Json::parse(r.out);
}

double MinSj(const Json& report) { return report["after"]["min_scaled_jacobian"].get<double>(); }

}  // namespace

TEST_CASE("stages: one run lists every stage with its passes and focus") {
  const std::string mesh = (Scratch() / "r1.mesh").string();
  REQUIRE(Tetopt("generate rand1 --points 300 -o " + mesh).status == 0);
  const Json r = Improve(mesh, (Scratch() / "s.mesh").string(),
                         "--swap insphere,minmax --smooth lap,opt:maxmin-sine --passes 2,3 --focus-below inf,0.5");
  const Json& smooth = r["smooth"];
  CHECK(smooth["spec"] == "lap,opt:maxmin-sine");
  REQUIRE(smooth["stages"].size() == 2);
  CHECK(smooth["stages"][0]["spec"] == "lap");
  CHECK(smooth["stages"][0]["passes_requested"] == 2);
  CHECK_FALSE(smooth["stages"][0].contains("focus_below"));
  CHECK(smooth["stages"][1]["passes_requested"] == 3);
  CHECK(smooth["stages"][1]["focus_below"] == 0.5);
  // The focused stage visits fewer vertices than the whole-mesh one.
  CHECK(smooth["stages"][1]["passes"][0]["calls"].get<int>() < smooth["stages"][0]["passes"][0]["calls"].get<int>());
  CHECK(r["after"]["min_dihedral"].get<double>() >= r["before"]["min_dihedral"].get<double>());
  CHECK(r["after"]["inverted"] == 0);
}

TEST_CASE("stages: mismatched lists and bad values are one-line errors") {
  const std::string out = (Scratch() / "bad.vtu").string();
  for (const auto& [flags, message] : {std::pair<std::string, std::string>{"--smooth lap,opt:maxmin-scaled-jacobian --passes 1,2,3", "--passes 1,2,3 gives 3 values for 2 smoothing stages"},
                                       {"--smooth lap --focus-below 0.1,0.2", "--focus-below 0.1,0.2 gives 2 values for 1 smoothing stages"},
                                       {"--smooth lap --focus-below low", "--focus-below: 'low' is not a number"},
                                       {"--smooth lap,bogus", "unknown smoother 'bogus' in --smooth"},
                                       {"--smooth lap,lap --passes 2,x", "--passes: 'x' is not a whole number of passes"}}) {
    const tetopt_test::Run r = Tetopt("improve " + kPlate + " -o " + out + " " + flags);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains(message));
    CHECK_FALSE(fs::exists(out));
  }
}

// What the default pipeline does hold here; docs/HEX.md gives what it does
// not (on this plate its worst corner stays below opt alone's, and its share
// below 0.5 above half the input's).
TEST_CASE("the default hex pipeline on a Gmsh all-hex mesh: worst corner up, boundary kept") {
  const Json lap = Improve(kPlate, (Scratch() / "lap.vtu").string(), "--smooth lap");
  const Json opt = Improve(kPlate, (Scratch() / "opt.vtu").string(), "--smooth opt:maxmin-scaled-jacobian");
  const std::string out = (Scratch() / "default.vtu").string();
  const Json def = Improve(kPlate, out, "");
  REQUIRE(def["smooth"]["stages"].size() == 5);
  CHECK(def["smooth"]["spec"] ==
        "lap,opt:maxmin-scaled-jacobian,smartlap:maxmin-scaled-jacobian,opt:maxmin-scaled-jacobian,"
        "smartlap:maxmin-scaled-jacobian");
  CHECK(def["smooth"]["stages"][3]["focus_worst"] == 0.007);
  const double before = def["before"]["min_scaled_jacobian"].get<double>();
  CHECK(MinSj(def) >= 1.5 * before);
  CHECK(def["after"]["pct_below_0_5"].get<double>() < def["before"]["pct_below_0_5"].get<double>());
  CHECK(def["after"]["inverted"] == 0);
  CHECK(MinSj(def) >= MinSj(lap));
  CHECK(def["after"]["pct_below_0_5"].get<double>() < opt["after"]["pct_below_0_5"].get<double>());
  // The boundary stays where it was, to the bit.
  const tetopt::HexMesh in = tetopt::ReadHexMesh(kPlate);
  const tetopt::HexMesh res = tetopt::ReadHexMesh(out);
  const std::vector<char> boundary = in.BoundaryVertexFlags();
  int checked = 0;
  for (tetopt::Index v = 0; v < in.NumVertices(); ++v) {
    if (!boundary[v]) continue;
    ++checked;
    CHECK(res.Point(v) == in.Point(v));
  }
  CHECK(checked > 500);
}
