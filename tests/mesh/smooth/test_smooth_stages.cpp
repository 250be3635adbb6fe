// Smoothing stages in one run (SmoothStages, CombineStages), the focused
// pass (BasicSmoothOptions::focus_below) and the default hex pipeline.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "mesh/core/error.h"
#include "mesh/core/hex_mesh.h"
#include "mesh/generate/hex_grid.h"
#include "mesh/generate/random_mesh.h"
#include "mesh/measure/hex_quality_report.h"
#include "mesh/smooth/default_hex_smoothing.h"
#include "mesh/smooth/smooth.h"
#include "quality/hex_criterion.h"

using namespace tetopt;

namespace {

HexMesh Grid(double perturb, double bend = 0.0) {
  HexGridOptions o;
  o.n = 6;
  o.perturb = perturb;
  o.bend = bend;
  o.seed = 5;
  return GenerateHexGrid(o);
}

HexSmoothOptions Stage(SmoothMethod method, int passes, double focus = std::numeric_limits<double>::infinity()) {
  HexSmoothOptions o;
  o.spec = {method, quality::HexCriterion::kMaxMinScaledJacobian};
  o.passes = passes;
  o.focus_below = focus;
  o.threads = 1;
  return o;
}

// Interior vertices with a hex whose scaled Jacobian is below t.
std::int64_t VerticesBelow(const HexMesh& mesh, double t) {
  const std::vector<char> boundary = mesh.BoundaryVertexFlags();
  std::vector<char> hit(mesh.NumVertices(), 0);
  for (Index h = 0; h < mesh.NumHexes(); ++h) {
    if (!(HexMinScaledJacobian(mesh, h) < t)) continue;
    for (const Index v : mesh.HexVertices(h)) hit[v] = 1;
  }
  std::int64_t n = 0;
  for (Index v = 0; v < mesh.NumVertices(); ++v) n += hit[v] && !boundary[v];
  return n;
}

}  // namespace

TEST_CASE("a focused pass visits exactly the interior vertices of the cells below the focus") {
  HexMesh mesh = Grid(0.4);
  const double t = 0.5;
  const std::int64_t expected = VerticesBelow(mesh, t);
  REQUIRE(expected > 0);
  REQUIRE(expected < 125);  // not every interior vertex: the focus must leave some out
  const HexSmoothSummary s = SmoothMesh(mesh, Stage(SmoothMethod::kOptimize, 1, t));
  REQUIRE(s.passes.size() == 1);
  CHECK(s.passes[0].calls == expected);
  CHECK(s.after.min_scaled_jacobian >= s.before.min_scaled_jacobian);
}

TEST_CASE("a worst-fraction focus visits the interior vertices of that share of the cells") {
  HexMesh mesh = Grid(0.4);
  // The 5 % quantile of the hexes' minimum scaled Jacobian (every hex of
  // this grid has an interior vertex, so all are movable).
  std::vector<double> q;
  for (Index h = 0; h < mesh.NumHexes(); ++h) q.push_back(HexMinScaledJacobian(mesh, h));
  std::sort(q.begin(), q.end());
  const std::size_t k = static_cast<std::size_t>(0.05 * static_cast<double>(q.size()));
  const double t = std::nextafter(q[k], std::numeric_limits<double>::infinity());
  HexSmoothOptions o = Stage(SmoothMethod::kOptimize, 1);
  o.focus_worst = 0.05;
  const std::int64_t expected = VerticesBelow(mesh, t);
  const HexSmoothSummary s = SmoothMesh(mesh, o);
  REQUIRE(s.passes.size() == 1);
  CHECK(s.passes[0].calls == expected);
  CHECK(expected > 0);
  CHECK(expected < static_cast<std::int64_t>(s.interior_vertices));
  // Bad fractions are errors at the API boundary.
  for (const double bad : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    o.focus_worst = bad;
    CHECK_THROWS_AS(SmoothMesh(mesh, o), Error);
  }
}

TEST_CASE("a focus below every cell moves nothing") {
  HexMesh mesh = Grid(0.4);
  const std::vector<Eigen::Vector3d> before = mesh.Points();
  const double floor = ComputeQualityReport(mesh).min_scaled_jacobian;
  const HexSmoothSummary s = SmoothMesh(mesh, Stage(SmoothMethod::kLaplacian, 3, floor));
  CHECK(s.termination == SmoothTermination::kConverged);
  CHECK(s.passes.size() == 1);
  CHECK(s.passes[0].calls == 0);
  CHECK(mesh.Points() == before);
  CHECK_THROWS_AS(SmoothMesh(mesh, Stage(SmoothMethod::kLaplacian, 1, std::nan(""))), Error);
}

TEST_CASE("stages run in order, as separate runs would, and combine into one summary") {
  const std::vector<HexSmoothOptions> stages = {Stage(SmoothMethod::kLaplacian, 2),
                                                Stage(SmoothMethod::kOptimize, 2, 0.6),
                                                Stage(SmoothMethod::kSmartLaplacian, 1)};
  HexMesh staged = Grid(0.4, 1.0);
  const std::vector<HexSmoothSummary> runs = SmoothStages(staged, stages);
  HexMesh manual = Grid(0.4, 1.0);
  for (const HexSmoothOptions& o : stages) SmoothMesh(manual, o);
  CHECK(staged.Points() == manual.Points());  // bit for bit
  REQUIRE(runs.size() == 3);
  for (int k = 0; k < 3; ++k)
    for (const HexSmoothPassStats& p : runs[k].passes) CHECK(p.stage == k);
  const HexSmoothSummary all = CombineStages(runs);
  CHECK(all.passes.size() == runs[0].passes.size() + runs[1].passes.size() + runs[2].passes.size());
  CHECK(all.before.min_scaled_jacobian == runs[0].before.min_scaled_jacobian);
  CHECK(all.after.min_scaled_jacobian == runs[2].after.min_scaled_jacobian);
  CHECK(all.counters.Calls() == runs[0].counters.Calls() + runs[1].counters.Calls() + runs[2].counters.Calls());
  CHECK(all.spec.method == SmoothMethod::kSmartLaplacian);
  CHECK_THROWS_AS(CombineStages(std::vector<HexSmoothSummary>{}), Error);
}

TEST_CASE("the default hex pipeline raises the worst corner and keeps the boundary") {
  for (const double bend : {0.0, 1.0}) {
    HexMesh mesh = Grid(0.4, bend);
    const HexMesh input = mesh;
    const std::vector<char> boundary = mesh.BoundaryVertexFlags();
    const std::vector<HexSmoothSummary> runs = SmoothStages(mesh, DefaultHexSmoothing(1));
    REQUIRE(runs.size() == 5);
    CHECK(runs[1].spec.method == SmoothMethod::kOptimize);
    CHECK(runs[3].spec.method == SmoothMethod::kOptimize);
    // The worst-fraction stage visits few vertices: 0.7 % of the hexes' vertices at most.
    for (const auto& p : runs[3].passes) CHECK(p.calls <= static_cast<std::int64_t>(0.007 * 8 * mesh.NumHexes()) + 8);
    // Issue 20's target for the perturbed and the bent grid (docs/HEX.md).
    CHECK(ComputeQualityReport(mesh).min_scaled_jacobian >= (bend == 0.0 ? 0.99 : 0.9));
    const HexQualityReport after = ComputeQualityReport(mesh);
    CHECK(after.inverted == 0);
    CHECK(after.min_scaled_jacobian > 2 * ComputeQualityReport(input).min_scaled_jacobian);
    for (Index v = 0; v < mesh.NumVertices(); ++v)
      if (boundary[v]) CHECK(mesh.Point(v) == input.Point(v));
    // Opt alone, six passes from the perturbed grid, ends far lower (the
    // Laplacian stage does most of the work here; docs/HEX.md).
    HexMesh opt = input;
    SmoothMesh(opt, Stage(SmoothMethod::kOptimize, 6));
    CHECK(after.min_scaled_jacobian > ComputeQualityReport(opt).min_scaled_jacobian);
  }
}

TEST_CASE("the default hex pipeline gives the same figures on rotated, translated and scaled copies", "[placement]") {
  const HexMesh unmoved = Grid(0.4);
  HexMesh reference = unmoved;
  SmoothStages(reference, DefaultHexSmoothing(1));
  const double reference_min = ComputeQualityReport(reference).min_scaled_jacobian;
  const Eigen::Matrix3d tilt =
      (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  struct Placement {
    const char* name;
    double scale;
    Eigen::Vector3d shift;
    int digits;
  };
  for (const Placement& p : {Placement{"rotated, 17 digits", 1.0, Eigen::Vector3d::Zero(), 17},
                             Placement{"rotated, scaled by 1e-3, translated, 9 digits", 1e-3, {1.0, -2.0, 0.5}, 9}}) {
    INFO(p.name);
    MeshData d = unmoved.ToData();
    for (Eigen::Vector3d& x : d.points) {
      x = p.scale * (tilt * x) + p.shift;
      for (int k = 0; k < 3; ++k) {
        char text[40];
        std::snprintf(text, sizeof text, "%.*e", p.digits - 1, x[k]);
        x[k] = std::strtod(text, nullptr);
      }
    }
    const HexMesh input = HexMesh::Build(std::move(d));
    const std::vector<char> boundary = input.BoundaryVertexFlags();
    HexMesh mesh = input;
    SmoothStages(mesh, DefaultHexSmoothing(1));
    const HexQualityReport after = ComputeQualityReport(mesh);
    CHECK(after.inverted == 0);
    CHECK(after.min_scaled_jacobian >= ComputeQualityReport(input).min_scaled_jacobian);
    CHECK(after.min_scaled_jacobian >= 0.99);  // issue 20's target, as unmoved
    CHECK(after.min_scaled_jacobian == Approx(reference_min).margin(1e-3));
    for (Index v = 0; v < mesh.NumVertices(); ++v)
      if (boundary[v]) CHECK(mesh.Point(v) == input.Point(v));
  }
}
