// The same quality on any placement (issue 16): the paper's pipeline on
// rand1 and rand2, and on rotated, translated and scaled copies of them
// written with 17 and with 9 significant digits. A rotated cube's faces are
// planar only up to rounding; the pipeline must treat them as planes and
// reach nearly the result of the unmoved mesh: a minimum dihedral angle of
// at least 0.9 times it and a maximum at most 2 degrees above it, with
// every created tet positive in doubles and the domain's volume kept.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <Eigen/Geometry>

#include "mesh/improve/improve.h"
#include "mesh/generate/random_mesh.h"
#include "test_budget.h"

#include "mesh_invariants.h"
#include "placement.h"

using namespace tetopt;
using Eigen::Vector3d;

namespace {

// A placement of the unit cube's mesh: x -> scale * R x + shift, each
// coordinate then written with `digits` significant digits and read back.
struct Placement {
  std::string name;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vector3d shift = Vector3d::Zero();
  double scale = 1.0;
  int digits = 17;
};

TetMesh Place(const TetMesh& mesh, const Placement& p) {
  return test::Placed(mesh, p.rotation, p.shift, p.scale, p.digits);
}

// Five rotations, uniformly random (unit quaternions), the same every run.
std::vector<Placement> Placements() {
  std::mt19937_64 rng(20261216);
  std::normal_distribution<double> gauss;
  std::vector<Placement> out;
  const int rotations = tetopt::test::RandomCases(5);
  for (int r = 0; r < rotations; ++r) {
    Eigen::Quaterniond q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    q.normalize();
    for (const int digits : {17, 9})
      out.push_back({"rotation " + std::to_string(r) + ", " + std::to_string(digits) + " digits",
                     q.toRotationMatrix(), Vector3d::Zero(), 1.0, digits});
  }
  out.push_back({"translated by (1000, -2000, 500)", Eigen::Matrix3d::Identity(), {1000, -2000, 500}, 1.0, 17});
  out.push_back({"scaled by 1e-3", Eigen::Matrix3d::Identity(), Vector3d::Zero(), 1e-3, 17});
  out.push_back({"scaled by 1e-3, 9 digits", Eigen::Matrix3d::Identity(), Vector3d::Zero(), 1e-3, 9});
  return out;
}

ImproveOptions PaperPipeline() {
  ImproveOptions o;  // in-sphere then minmax, then six passes of opt:maxmin-sine
  o.smooth_options.threads = 1;  // the coloured schedule, as the command line runs it
  return o;
}

// Runs the pipeline on a copy and checks what every run must keep.
QualityReport Improve(const TetMesh& input, ImproveSummary* summary) {
  TetMesh m = input;
  *summary = ImproveMesh(m, PaperPipeline());
  const double volume_tolerance = std::max(1e-12, summary->volume_budget / input.Volume() + 1e-14);
  test::CheckMeshInvariants(input, m, volume_tolerance);
  CHECK(test::CountCreatedNotPositiveInDoubles(input, m) == 0);
  CHECK(NoWorseThan(summary->after, summary->before));
  // The volume changes only by the near-coplanar boundary swaps, and by at
  // most their budget (1e-12 of the volume, or the input's own rounding).
  CHECK(std::abs(m.Volume() - input.Volume()) <= summary->volume_budget + 1e-14 * input.Volume());
  return ComputeQualityReport(m);
}

void CheckPlacements(RandomMeshKind kind, std::int64_t points, std::uint64_t seed) {
  RandomMeshOptions o;
  o.kind = kind;
  o.num_points = points;
  o.seed = seed;
  const TetMesh unmoved = GenerateRandomMesh(o);
  ImproveSummary s;
  const QualityReport reference = Improve(unmoved, &s);
  CAPTURE(reference.min_dihedral, reference.max_dihedral);
  REQUIRE(reference.min_dihedral > 2.0);  // the pipeline did its work
  const std::vector<Placement> placements = Placements();
  // Under the sanitizers (test_budget.h) seeds 2 and 3 check only the first
  // rotation, in both digit counts; seed 1 checks every placement.
  const std::size_t count = seed == 1 || test::kBudgetDivisor == 1 ? placements.size() : 2;
  for (std::size_t k = 0; k < count; ++k) {
    const Placement& p = placements[k];
    CAPTURE(p.name);
    const QualityReport q = Improve(Place(unmoved, p), &s);
    CAPTURE(q.min_dihedral, q.max_dihedral, s.volume_change, s.volume_budget);
    CHECK(q.min_dihedral >= 0.9 * reference.min_dihedral);
    CHECK(q.max_dihedral <= reference.max_dihedral + 2.0);
    // With 17 digits the faces are planar to rounding: the volume moves by
    // far less than 1e-12 of itself.
    if (p.digits == 17) CHECK(std::abs(s.volume_change) <= 1e-12 * s.before.volume);
  }
}

}  // namespace

TEST_CASE("with --strict-volume a 9-digit rotated mesh keeps its volume to 1e-12", "[placement]") {
  RandomMeshOptions o;
  o.seed = 1;
  const TetMesh unmoved = GenerateRandomMesh(o);
  Placement p = Placements().front();
  p.digits = 9;
  const TetMesh input = Place(unmoved, p);
  for (const bool strict : {false, true}) {
    CAPTURE(strict);
    TetMesh m = input;
    ImproveOptions options = PaperPipeline();
    options.swap_options.coplanar.budget_within_rounding = !strict;
    const ImproveSummary s = ImproveMesh(m, options);
    const double change = std::abs(m.Volume() - input.Volume()) / input.Volume();
    if (strict) {
      CHECK(s.volume_budget == Approx(1e-12 * input.Volume()));
      CHECK(change <= 1e-12);
    } else {
      // The rounding of 9 digits leaves far more than 1e-12 undefined.
      CHECK(s.volume_budget > 1e-11 * input.Volume());
      CHECK(change <= s.volume_budget / input.Volume() + 1e-14);
    }
  }
}

TEST_CASE("rand1 seed 1 gives the same quality on any placement", "[placement]") {
  CheckPlacements(RandomMeshKind::kRand1, 0, 1);
}
TEST_CASE("rand1 seed 2 gives the same quality on any placement", "[placement]") {
  CheckPlacements(RandomMeshKind::kRand1, 0, 2);
}
TEST_CASE("rand1 seed 3 gives the same quality on any placement", "[placement]") {
  CheckPlacements(RandomMeshKind::kRand1, 0, 3);
}
// rand2 at a third of the paper's size, so that the suite fits in CI; the
// full-size figures are in docs/SWAPPING.md (scripts/placement_table.py).
TEST_CASE("rand2 seed 1 gives the same quality on any placement", "[placement]") {
  CheckPlacements(RandomMeshKind::kRand2, 1700, 1);
}
TEST_CASE("rand2 seed 2 gives the same quality on any placement", "[placement]") {
  CheckPlacements(RandomMeshKind::kRand2, 1700, 2);
}
TEST_CASE("rand2 seed 3 gives the same quality on any placement", "[placement]") {
  CheckPlacements(RandomMeshKind::kRand2, 1700, 3);
}
