// Exact predicates (mesh/core/predicates.h) against an independent exact
// evaluation with boost::multiprecision::cpp_rational, on random, nearly
// degenerate, huge, tiny and mixed-magnitude inputs. Every stage entry point
// is checked.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <boost/multiprecision/cpp_int.hpp>

#include "mesh/core/predicate_stage.h"
#include "mesh/core/predicates.h"

#include "exact_rational.h"
#include "test_budget.h"

namespace {

using boost::multiprecision::cpp_int;
using boost::multiprecision::cpp_rational;
using tetopt::PredicateStage;
using Vec = Eigen::Vector3d;
using Rng = std::mt19937_64;

// ------------------------------------------------------------- reference
using tetopt::test::Exact;

int Sign(const cpp_rational& x) { return x.sign(); }

// Determinant by fraction-exact Gaussian elimination (no cofactor formula).
template <int N>
cpp_rational Determinant(std::array<std::array<cpp_rational, N>, N> m) {
  cpp_rational det = 1;
  for (int col = 0; col < N; ++col) {
    int pivot = col;
    while (pivot < N && m[pivot][col] == 0) ++pivot;
    if (pivot == N) return 0;
    if (pivot != col) {
      std::swap(m[pivot], m[col]);
      det = -det;
    }
    det *= m[col][col];
    for (int row = col + 1; row < N; ++row) {
      const cpp_rational f = m[row][col] / m[col][col];
      for (int k = col; k < N; ++k) m[row][k] -= f * m[col][k];
    }
  }
  return det;
}

int RefOrient3d(const std::array<Vec, 4>& p) {
  std::array<std::array<cpp_rational, 3>, 3> m;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) m[i][k] = Exact(p[i + 1][k]) - Exact(p[0][k]);
  }
  return Sign(Determinant<3>(m));
}

// det[[|p - e|^2, p - e]] over the rows p = a, b, c, d.
int RefInSphere(const std::array<Vec, 5>& p) {
  std::array<std::array<cpp_rational, 4>, 4> m;
  for (int i = 0; i < 4; ++i) {
    m[i][0] = 0;
    for (int k = 0; k < 3; ++k) {
      m[i][k + 1] = Exact(p[i][k]) - Exact(p[4][k]);
      m[i][0] += m[i][k + 1] * m[i][k + 1];
    }
  }
  return Sign(Determinant<4>(m));
}

// Component `axis` of (b - a) x (c - a).
int RefOrient2d(const std::array<Vec, 3>& p, int axis) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  const cpp_rational ux = Exact(p[1][i]) - Exact(p[0][i]), uy = Exact(p[1][j]) - Exact(p[0][j]);
  const cpp_rational vx = Exact(p[2][i]) - Exact(p[0][i]), vy = Exact(p[2][j]) - Exact(p[0][j]);
  return Sign(ux * vy - uy * vx);
}

// --------------------------------------------------------------- tallies
// Mismatches are counted (with the first one described) so that a failure
// prints one readable case instead of thousands.
struct Tally {
  int cases = 0;
  int mismatches = 0;
  int zeros = 0;  // cases whose exact sign is 0
  std::array<int, tetopt::kAllPredicateStages.size()> stage{};  // decided by each stage
  std::string first;

  int Count(PredicateStage s) const { return stage[static_cast<int>(s)]; }

  template <std::size_t N>
  void Fail(const char* what, const std::array<Vec, N>& p, int expected, int got) {
    if (mismatches++ > 0) return;
    std::ostringstream s;
    s.precision(17);
    s << what << ": expected " << expected << ", got " << got << " for";
    for (const Vec& v : p) s << " (" << v[0] << ", " << v[1] << ", " << v[2] << ")";
    first = s.str();
  }
};

void CheckOrient3d(const std::array<Vec, 4>& p, Tally* t) {
  const int ref = RefOrient3d(p);
  ++t->cases;
  if (ref == 0) ++t->zeros;
  const auto& [a, b, c, d] = p;
  const int got = tetopt::Orient3d(a, b, c, d);
  if (got != ref) t->Fail("Orient3d", p, ref, got);
  for (const PredicateStage first : tetopt::kAllPredicateStages) {
    const tetopt::PredicateOutcome o = tetopt::Orient3dStaged(a, b, c, d, first);
    if (first == PredicateStage::kFilter) ++t->stage[static_cast<int>(o.stage)];
    if (o.sign != ref) t->Fail(tetopt::ToString(first), p, ref, o.sign);
    if (static_cast<int>(o.stage) < static_cast<int>(first)) t->Fail("stage order", p, 0, 1);
  }
  // Odd permutations flip the sign, even ones keep it.
  if (tetopt::Orient3d(b, a, c, d) != -ref)
    t->Fail("swap ab", p, -ref, tetopt::Orient3d(b, a, c, d));
  if (tetopt::Orient3d(a, b, d, c) != -ref)
    t->Fail("swap cd", p, -ref, tetopt::Orient3d(a, b, d, c));
  if (tetopt::Orient3d(b, c, a, d) != ref)
    t->Fail("cycle abc", p, ref, tetopt::Orient3d(b, c, a, d));
}

void CheckInSphere(const std::array<Vec, 5>& p, Tally* t) {
  const int ref = RefInSphere(p);
  ++t->cases;
  if (ref == 0) ++t->zeros;
  const auto& [a, b, c, d, e] = p;
  const int got = tetopt::InSphere(a, b, c, d, e);
  if (got != ref) t->Fail("InSphere", p, ref, got);
  for (const PredicateStage first : tetopt::kAllPredicateStages) {
    const tetopt::PredicateOutcome o = tetopt::InSphereStaged(a, b, c, d, e, first);
    if (first == PredicateStage::kFilter) ++t->stage[static_cast<int>(o.stage)];
    if (o.sign != ref) t->Fail(tetopt::ToString(first), p, ref, o.sign);
  }
  // Swapping two tet corners flips the orientation and so the sign.
  if (tetopt::InSphere(b, a, c, d, e) != -ref)
    t->Fail("swap ab", p, -ref, tetopt::InSphere(b, a, c, d, e));
  if (tetopt::InSphere(a, c, b, d, e) != -ref)
    t->Fail("swap bc", p, -ref, tetopt::InSphere(a, c, b, d, e));
  // The fan around segment ae (shared differences) gives each Orient3d sign.
  const Vec* const fan[3] = {&b, &c, &d};
  int signs[3];
  tetopt::Orient3dFan(a, e, fan, signs);
  for (int i = 0; i < 3; ++i) {
    const int want = RefOrient3d({a, *fan[i], *fan[(i + 1) % 3], e});
    if (signs[i] != want) t->Fail("Orient3dFan", p, want, signs[i]);
  }
}

void CheckOrient2d(const std::array<Vec, 3>& p, Tally* t) {
  for (int axis = 0; axis < 3; ++axis) {
    const int ref = RefOrient2d(p, axis);
    ++t->cases;
    if (ref == 0) ++t->zeros;
    for (const PredicateStage first : tetopt::kAllPredicateStages) {
      const tetopt::PredicateOutcome o =
          tetopt::Orient2dProjectedStaged(p[0], p[1], p[2], axis, first);
      if (first == PredicateStage::kFilter) ++t->stage[static_cast<int>(o.stage)];
      if (o.sign != ref) t->Fail(tetopt::ToString(first), p, ref, o.sign);
    }
    const int swapped = tetopt::Orient2dProjected(p[1], p[0], p[2], axis);
    if (swapped != -ref) t->Fail("swap ab", p, -ref, swapped);
  }
}

void RequireClean(const Tally& t) {
  INFO(t.first);
  CHECK(t.mismatches == 0);
}

// ------------------------------------------------------------ generators
Vec Uniform(Rng& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vec(u(rng), u(rng), u(rng)) * scale;
}

// A random multiple of 2^-bits in [-range, range].
double Dyadic(Rng& rng, int bits, int range) {
  const std::int64_t n = std::int64_t{range} << bits;
  std::uniform_int_distribution<std::int64_t> u(-n, n);
  return std::ldexp(static_cast<double>(u(rng)), -bits);
}

Vec DyadicPoint(Rng& rng, int bits, int range) {
  return Vec(Dyadic(rng, bits, range), Dyadic(rng, bits, range), Dyadic(rng, bits, range));
}

// Moves one random coordinate of one random point by 1 to 3 ulps, half of
// the time; the other half leaves the degenerate configuration exact.
template <std::size_t N>
void MaybePerturb(Rng& rng, std::array<Vec, N>* p) {
  std::uniform_int_distribution<int> coin(0, 1), point(0, N - 1), axis(0, 2), ulps(1, 3);
  if (coin(rng) == 0) return;
  double& x = (*p)[point(rng)][axis(rng)];
  const double toward = coin(rng) == 0 ? -std::numeric_limits<double>::infinity()
                                       : std::numeric_limits<double>::infinity();
  for (int k = ulps(rng); k > 0; --k) x = std::nextafter(x, toward);
}

// Exactly coplanar: d = a + s (b - a) + t (c - a) with every operation exact
// (a, b, c on a 2^-20 grid, s, t on a 2^-10 grid), shifted by an offset.
std::array<Vec, 4> DyadicCoplanar(Rng& rng) {
  const Vec offset = DyadicPoint(rng, 0, 1000);
  const Vec a = DyadicPoint(rng, 20, 1), b = DyadicPoint(rng, 20, 1), c = DyadicPoint(rng, 20, 1);
  const double s = Dyadic(rng, 10, 2), t = Dyadic(rng, 10, 2);
  const Vec d = a + s * (b - a) + t * (c - a);
  return {a + offset, b + offset, c + offset, d + offset};
}

// Exactly coplanar integer points.
std::array<Vec, 4> IntegerCoplanar(Rng& rng) {
  std::uniform_int_distribution<int> u(-20, 20), w(-3, 3);
  auto point = [&] { return Vec(u(rng), u(rng), u(rng)); };
  const Vec a = point(), b = point(), c = point();
  return {a, b, c, a + w(rng) * (b - a) + w(rng) * (c - a)};
}

// Integer points on spheres x^2 + y^2 + z^2 = r^2 (sign patterns and
// permutations of (3, 4, 0), (5, 0, 0), Pythagorean quadruples ...).
std::vector<Vec> SpherePoints(int r) {
  std::vector<Vec> points;
  for (int x = -r; x <= r; ++x) {
    for (int y = -r; y <= r; ++y) {
      for (int z = -r; z <= r; ++z) {
        if (x * x + y * y + z * z == r * r) points.emplace_back(x, y, z);
      }
    }
  }
  return points;
}

// Five distinct points of one sphere, scaled by 2^k and shifted by a dyadic
// centre (both exact), so that they stay exactly cospherical.
std::array<Vec, 5> Cospherical(Rng& rng, const std::vector<Vec>& sphere, int log2_scale) {
  std::uniform_int_distribution<std::size_t> pick(0, sphere.size() - 1);
  std::array<std::size_t, 5> idx;
  for (int i = 0; i < 5; ++i) {
    bool fresh = false;
    while (!fresh) {
      idx[i] = pick(rng);
      fresh = true;
      for (int j = 0; j < i; ++j) fresh = fresh && idx[j] != idx[i];
    }
  }
  const Vec centre = DyadicPoint(rng, 8, 100) * std::ldexp(1.0, log2_scale);
  std::array<Vec, 5> p;
  for (int i = 0; i < 5; ++i) p[i] = centre + sphere[idx[i]] * std::ldexp(1.0, log2_scale);
  return p;
}

// Five corners of one cell of a regular grid with spacing 2^-6: cospherical.
std::array<Vec, 5> GridCellCorners(Rng& rng) {
  std::uniform_int_distribution<int> cell(-500, 500), corner(0, 7);
  const Vec origin(cell(rng), cell(rng), cell(rng));
  std::array<int, 5> c;
  for (int i = 0; i < 5; ++i) {
    bool fresh = false;
    while (!fresh) {
      c[i] = corner(rng);
      fresh = true;
      for (int j = 0; j < i; ++j) fresh = fresh && c[j] != c[i];
    }
  }
  std::array<Vec, 5> p;
  for (int i = 0; i < 5; ++i) {
    p[i] = (origin + Vec(c[i] & 1, (c[i] >> 1) & 1, (c[i] >> 2) & 1)) * 0x1p-6;
  }
  return p;
}

template <std::size_t N>
std::array<Vec, N> Scaled(std::array<Vec, N> p, int log2_scale) {
  for (Vec& v : p) {
    for (int k = 0; k < 3; ++k) v[k] = std::ldexp(v[k], log2_scale);
  }
  return p;
}

// Coordinates that are 1e-200 times a random value half of the time.
Vec Mixed(Rng& rng) {
  std::uniform_int_distribution<int> coin(0, 1);
  Vec v = Uniform(rng, 1.0);
  for (int k = 0; k < 3; ++k) {
    if (coin(rng) == 1) v[k] *= 1e-200;
  }
  return v;
}

}  // namespace

TEST_CASE("known answers fix the sign conventions", "[predicates]") {
  const Vec o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  CHECK(tetopt::Orient3d(o, x, y, z) == 1);
  CHECK(tetopt::Orient3d(o, y, x, z) == -1);
  CHECK(tetopt::Orient3d(o, x, y, Vec(3, -7, 0)) == 0);
  CHECK(tetopt::InSphere(o, x, y, z, Vec(0.5, 0.5, 0.5)) == 1);
  CHECK(tetopt::InSphere(o, x, y, z, Vec(2, 2, 2)) == -1);
  CHECK(tetopt::InSphere(o, x, y, z, Vec(1, 1, 1)) == 0);  // a cube corner
  CHECK(tetopt::InSphere(o, y, x, z, Vec(0.5, 0.5, 0.5)) == -1);
  // Component k of (b - a) x (c - a): the triangle o, x, y is CCW seen from +z.
  CHECK(tetopt::Orient2dProjected(o, x, y, 2) == 1);
  CHECK(tetopt::Orient2dProjected(o, y, z, 0) == 1);
  CHECK(tetopt::Orient2dProjected(o, z, x, 1) == 1);
  CHECK(tetopt::Orient2dProjected(o, x, y, 0) == 0);
  CHECK(tetopt::Orient2dProjected(o, x, y, 3) == 0);
}

TEST_CASE("stage names round-trip", "[predicates]") {
  for (const PredicateStage s : tetopt::kAllPredicateStages) {
    PredicateStage parsed = PredicateStage::kRational;
    REQUIRE(tetopt::FromString(tetopt::ToString(s), &parsed));
    CHECK(parsed == s);
  }
  PredicateStage unchanged = PredicateStage::kExpansion;
  CHECK_FALSE(tetopt::FromString("exact", &unchanged));
  CHECK(unchanged == PredicateStage::kExpansion);
}

TEST_CASE("random inputs agree with exact rationals", "[predicates]") {
  Rng rng(1);
  Tally orient, sphere, flat;
  for (int i = 0; i < tetopt::test::RandomCases(100000); ++i) {
    CheckOrient3d({Uniform(rng, 1), Uniform(rng, 1), Uniform(rng, 1), Uniform(rng, 1)}, &orient);
  }
  for (int i = 0; i < tetopt::test::RandomCases(30000); ++i) {
    CheckInSphere(
        {Uniform(rng, 1), Uniform(rng, 1), Uniform(rng, 1), Uniform(rng, 1), Uniform(rng, 1)},
        &sphere);
  }
  for (int i = 0; i < tetopt::test::RandomCases(20000); ++i)
    CheckOrient2d({Uniform(rng, 1), Uniform(rng, 1), Uniform(rng, 1)}, &flat);
  RequireClean(orient);
  RequireClean(sphere);
  RequireClean(flat);
  // Well-conditioned random inputs are the filter's job.
  CHECK(orient.Count(PredicateStage::kFilter) > 99 * orient.cases / 100);
  CHECK(sphere.Count(PredicateStage::kFilter) > 99 * sphere.cases / 100);
}

TEST_CASE("coplanar points, exact and perturbed by ulps", "[predicates]") {
  Rng rng(2);
  Tally orient, flat;
  for (int i = 0; i < tetopt::test::RandomCases(20000); ++i) {
    std::array<Vec, 4> p = (i % 2 == 0) ? DyadicCoplanar(rng) : IntegerCoplanar(rng);
    MaybePerturb(rng, &p);
    CheckOrient3d(p, &orient);
    CheckOrient2d({p[0], p[1], p[3]}, &flat);
  }
  RequireClean(orient);
  RequireClean(flat);
  CHECK(orient.zeros > orient.cases / 4);  // the exact half really is degenerate
  CHECK(orient.Count(PredicateStage::kDifferences) > 0);
  CHECK(flat.Count(PredicateStage::kDifferences) > 0);
}

TEST_CASE("cospherical points, exact and perturbed by ulps", "[predicates]") {
  Rng rng(3);
  const std::vector<std::vector<Vec>> spheres = {SpherePoints(3), SpherePoints(5), SpherePoints(9),
                                                 SpherePoints(15)};
  Tally sphere, orient;
  for (int i = 0; i < tetopt::test::RandomCases(20000); ++i) {
    std::array<Vec, 5> p =
        (i % 5 == 4) ? GridCellCorners(rng) : Cospherical(rng, spheres[i % 4], (i % 3) - 1);
    const bool perturbed = (i % 2 == 1);
    if (perturbed) MaybePerturb(rng, &p);
    if (!perturbed) CHECK(tetopt::InSphere(p[0], p[1], p[2], p[3], p[4]) == 0);
    CheckInSphere(p, &sphere);
    CheckOrient3d({p[0], p[1], p[2], p[3]}, &orient);
  }
  RequireClean(sphere);
  RequireClean(orient);
  CHECK(sphere.Count(PredicateStage::kDifferences) + sphere.Count(PredicateStage::kExpansion) >
        sphere.cases / 2);
  CHECK(sphere.Count(PredicateStage::kDifferences) > 0);
  CHECK(sphere.Count(PredicateStage::kExpansion) > 0);
}

TEST_CASE("huge, tiny and subnormal coordinates", "[predicates]") {
  Rng rng(4);
  const std::vector<Vec> sphere = SpherePoints(5);
  Tally orient, sphere_tally, flat;
  // 2^665 ~ 1e200, 2^1020 ~ 1e307 (differences overflow), 2^-333 ~ 1e-100
  // (volumes ~ 1e-300), 2^-665 ~ 1e-200, 2^-1040 (subnormal).
  for (const int log2_scale : {665, 1010, -333, -665, -1040}) {
    for (int i = 0; i < tetopt::test::RandomCases(2000); ++i) {
      std::array<Vec, 4> tet =
          Scaled((i % 2 == 0) ? DyadicCoplanar(rng) : IntegerCoplanar(rng), log2_scale);
      if (i % 3 == 0) {
        // At 2^1023 the coordinate differences overflow.
        tet = Scaled(
            std::array<Vec, 4>{Uniform(rng, 1), Uniform(rng, 1), Uniform(rng, 1), Uniform(rng, 1)},
            log2_scale == 1010 ? 1023 : log2_scale);
      }
      MaybePerturb(rng, &tet);
      CheckOrient3d(tet, &orient);
      CheckOrient2d({tet[0], tet[1], tet[3]}, &flat);
      std::array<Vec, 5> p = (i % 2 == 0) ? Scaled(Cospherical(rng, sphere, 0), log2_scale)
                                          : Scaled(GridCellCorners(rng), log2_scale);
      MaybePerturb(rng, &p);
      CheckInSphere(p, &sphere_tally);
    }
  }
  // Uniformly huge inputs are rescaled exactly and stay on expansions.
  Tally huge_orient, huge_sphere;
  for (int i = 0; i < tetopt::test::RandomCases(2000); ++i) {
    const std::array<Vec, 5> p = {Uniform(rng, 1e200), Uniform(rng, 1e200), Uniform(rng, 1e200),
                                  Uniform(rng, 1e200), Uniform(rng, 1e200)};
    CheckInSphere(p, &huge_sphere);
    CheckOrient3d({p[0], p[1], p[2], p[3]}, &huge_orient);
  }
  RequireClean(orient);
  RequireClean(sphere_tally);
  RequireClean(flat);
  RequireClean(huge_orient);
  RequireClean(huge_sphere);
  CHECK(huge_orient.Count(PredicateStage::kDifferences) +
            huge_orient.Count(PredicateStage::kExpansion) ==
        huge_orient.cases);
  CHECK(huge_sphere.Count(PredicateStage::kDifferences) +
            huge_sphere.Count(PredicateStage::kExpansion) ==
        huge_sphere.cases);
  CHECK(huge_orient.Count(PredicateStage::kExpansion) > 0);
  const Vec big(1e200, 2e200, -3e200);
  const tetopt::PredicateOutcome o =
      tetopt::Orient3dStaged(big, Vec(1e200, 0, 0), Vec(0, 1e200, 0), Vec(0, 0, 1e200));
  CHECK(o.stage == PredicateStage::kDifferences);  // every difference is exact
}

TEST_CASE("mixed magnitudes: 1e-200 offsets around 1", "[predicates]") {
  Rng rng(5);
  const std::vector<Vec> sphere = SpherePoints(5);
  Tally orient, sphere_tally, flat;
  for (int i = 0; i < tetopt::test::RandomCases(1500); ++i) {
    CheckOrient3d({Mixed(rng), Mixed(rng), Mixed(rng), Mixed(rng)}, &orient);
    CheckInSphere({Mixed(rng), Mixed(rng), Mixed(rng), Mixed(rng), Mixed(rng)}, &sphere_tally);
    CheckOrient2d({Mixed(rng), Mixed(rng), Mixed(rng)}, &flat);
    // A point 1e-200 off a plane of unit-size points, and one 1e-200 off a
    // sphere (tangentially: outside by only ~1e-400).
    std::array<Vec, 4> tet = IntegerCoplanar(rng);
    tet[3][i % 3] += (i % 2 == 0 ? 1e-200 : -1e-200) * (1 + i % 7);
    CheckOrient3d(tet, &orient);
    std::array<Vec, 5> p = Cospherical(rng, sphere, 0);
    p[4][i % 3] += (i % 2 == 0 ? 1e-200 : -3e-200);
    CheckInSphere(p, &sphere_tally);
  }
  RequireClean(orient);
  RequireClean(sphere_tally);
  RequireClean(flat);
  CHECK(orient.Count(PredicateStage::kRational) > 0);
  CHECK(sphere_tally.Count(PredicateStage::kRational) > 0);
  const Vec a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  CHECK(tetopt::Orient3d(a, b, c, Vec(0.25, 0.25, 1e-200)) == 1);
  CHECK(tetopt::Orient3d(a, b, c, Vec(0.25, 0.25, -1e-300)) == -1);
  CHECK(tetopt::Orient3dStaged(a, b, c, Vec(0.25, 0.25, 1e-300)).stage ==
        PredicateStage::kRational);
  // (0, 0, 5) moved tangentially by 1e-200 leaves the radius-5 sphere.
  const Vec s0(5, 0, 0), s1(0, 5, 0), s2(-5, 0, 0), s3(0, 0, 5);
  const int orientation = tetopt::Orient3d(s0, s1, s2, s3);
  REQUIRE(orientation != 0);
  CHECK(tetopt::InSphere(s0, s1, s2, s3, Vec(1e-200, 0, -5)) == -orientation);
}

TEST_CASE("translation by exactly representable offsets keeps signs", "[predicates]") {
  Rng rng(6);
  int bad = 0;
  for (int i = 0; i < tetopt::test::RandomCases(5000); ++i) {
    std::array<Vec, 4> tet = IntegerCoplanar(rng);
    MaybePerturb(rng, &tet);
    std::array<Vec, 5> p = GridCellCorners(rng);
    MaybePerturb(rng, &p);
    // Integer and grid coordinates stay exact under integer shifts.
    const Vec shift = DyadicPoint(rng, 0, 1 << 20);
    const int o = tetopt::Orient3d(tet[0], tet[1], tet[2], tet[3]);
    const int s = tetopt::InSphere(p[0], p[1], p[2], p[3], p[4]);
    const bool exact_shift = [&] {
      for (const Vec& v : tet) {
        if ((v + shift) - shift != v) return false;
      }
      for (const Vec& v : p) {
        if ((v + shift) - shift != v) return false;
      }
      return true;
    }();
    if (!exact_shift) continue;
    bad += tetopt::Orient3d(tet[0] + shift, tet[1] + shift, tet[2] + shift, tet[3] + shift) != o;
    bad +=
        tetopt::InSphere(p[0] + shift, p[1] + shift, p[2] + shift, p[3] + shift, p[4] + shift) != s;
  }
  CHECK(bad == 0);
}

TEST_CASE("non-finite coordinates give 0", "[predicates]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vec o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  for (const double bad : {inf, -inf, nan}) {
    const Vec v(bad, 0, 1);
    CHECK(tetopt::Orient3d(o, x, y, v) == 0);
    CHECK(tetopt::Orient3d(v, x, y, z) == 0);
    CHECK(tetopt::InSphere(o, x, y, z, v) == 0);
    CHECK(tetopt::InSphere(v, x, y, z, o) == 0);
    CHECK(tetopt::Orient2dProjected(o, v, y, 2) == 0);
  }
}

TEST_CASE("exponent spans across the expansion windows", "[predicates]") {
  // a = B (1, 1, 1) with B = 1 and b, c, d ~ t = 2^-k on a plane parallel
  // to (1, 1, 1): the B t^2 terms cancel exactly and the sign is that of
  // the t^3 terms, which underflow if the exponent window is too wide. The
  // same points with e ~ t on that plane make InSphere hinge on high-order
  // terms in t.
  Rng rng(8);
  std::uniform_int_distribution<int> small(1, 9);
  Tally orient, sphere;
  for (int k = 1; k <= 1060; k += 3) {
    const double t = std::ldexp(1.0, -k);
    const Vec a(1, 1, 1);
    const Vec b = Vec(small(rng), 0, 0) * t;
    const Vec c = Vec(0, small(rng), 0) * t;
    const Vec d = b + Vec(1, 1, 1) * (small(rng) * t);
    const Vec e = c + Vec(1, 1, 1) * (small(rng) * t) + (c - b) * 2.0;
    CheckOrient3d({a, b, c, d}, &orient);
    CheckOrient3d({b, c, d, a}, &orient);
    CheckInSphere({a, b, c, d, e}, &sphere);
    CheckInSphere({b, c, d, e, a}, &sphere);
    CheckInSphere({b, c, d, a, e}, &sphere);
  }
  RequireClean(orient);
  RequireClean(sphere);
  CHECK(orient.zeros == 0);
  CHECK(orient.Count(PredicateStage::kDifferences) + orient.Count(PredicateStage::kExpansion) > 0);
  CHECK(orient.Count(PredicateStage::kRational) > 0);
}

TEST_CASE("filter guards against underflowing products", "[predicates]") {
  // Orient3d: u_z (v_x w_y) with v_x w_y = 0.75 * 2^-1074 rounding up to
  // 2^-1074 and a huge u_z: the absolute underflow error, times u_z, flips
  // the computed sign unless the filter refuses huge differences.
  const Vec o(0, 0, 0);
  for (const int log2_b : {0, 100, 128, 129, 500, 1000}) {
    const double big = std::ldexp(1.0, log2_b);
    const Vec u(0.875 * big, 0, big), v(3 * 0x1p-538, 0, 0x1p-536), w(0, 0x1p-538, 0);
    CHECK(RefOrient3d({o, u, v, w}) == -1);
    CHECK(tetopt::Orient3d(o, u, v, w) == -1);
  }
  // InSphere: e at the origin, a = (0, 0, 2^100), and b, c, d tiny on a
  // circle through e in the plane z = 0 (then nudged by ulps): the sign is
  // that of a degree-4 term whose products are subnormal, so the filter
  // must refuse tiny permanents.
  const std::vector<std::array<int, 2>> circle = {
      {3, 1}, {4, 2}, {5, 5}, {4, 8}, {3, 9}, {0, 10}, {-3, 1}, {-4, 2}, {-5, 5}, {-4, 8}, {-3, 9}};
  Rng rng(9);
  std::uniform_int_distribution<std::size_t> pick(0, circle.size() - 1);
  Tally sphere;
  for (int i = 0; i < tetopt::test::RandomCases(3000); ++i) {
    const double t = std::ldexp(1.0, -280 - i % 20);
    std::array<Vec, 5> p;
    p[0] = Vec(0, 0, std::ldexp(1.0, 60 + i % 68));
    std::array<std::size_t, 3> idx = {pick(rng), pick(rng), pick(rng)};
    if (idx[0] == idx[1] || idx[1] == idx[2] || idx[0] == idx[2]) continue;
    for (int j = 0; j < 3; ++j) p[j + 1] = Vec(circle[idx[j]][0] * t, circle[idx[j]][1] * t, 0);
    p[4] = o;
    for (int k = i % 4; k > 0; --k) p[1][0] = std::nextafter(p[1][0], 1.0);
    CheckInSphere(p, &sphere);
  }
  RequireClean(sphere);
  CHECK(sphere.cases > tetopt::test::RandomCases(1000));
}

TEST_CASE("sparse powers of two spread over the exponent window", "[predicates]") {
  // Coordinates +-2^k with k in [-150, 180]: every difference has two
  // far-apart components and products do not compress, so InSphere's
  // expansion lengths exceed their caps and the raw-coordinate evaluation
  // runs.
  Rng rng(10);
  std::uniform_int_distribution<int> exponent(-150, 180), coin(0, 1);
  auto coordinate = [&] { return std::ldexp(coin(rng) == 0 ? 1.0 : -1.0, exponent(rng)); };
  auto point = [&] { return Vec(coordinate(), coordinate(), coordinate()); };
  Tally sphere, orient;
  for (int i = 0; i < tetopt::test::RandomCases(300); ++i) {
    const std::array<Vec, 5> p = {point(), point(), point(), point(), point()};
    CheckInSphere(p, &sphere);
    CheckOrient3d({p[0], p[1], p[2], p[3]}, &orient);
  }
  RequireClean(sphere);
  RequireClean(orient);
  CHECK(sphere.Count(PredicateStage::kExpansion) > 0);
}

TEST_CASE("points on the faces and edges of a box, exact and nearly coplanar", "[predicates]") {
  // The case of rand2, whose points were projected onto the unit box's faces
  // and edges: coordinates exactly 0 or 1 next to random doubles. Four points
  // on one face are exactly coplanar; a random fourth point off the face, or
  // one nudged by an ulp, is nearly so. Some sets have only exact differences
  // (shared coordinates, Sterbenz), the rest have rounded ones.
  Rng rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> axis(0, 2), side(0, 1), kind(0, 3);
  Tally orient, sphere, flat;
  for (int i = 0; i < tetopt::test::RandomCases(20000); ++i) {
    const int a = axis(rng);
    const double plane = side(rng);
    std::array<Vec, 5> p;
    for (std::size_t j = 0; j < p.size(); ++j) {
      Vec& v = p[j];
      v = Vec(u(rng), u(rng), u(rng));
      const int k = kind(rng);
      switch (j == 0 && k == 2 ? 0 : k) {
        case 0:  // on the face
          v[a] = plane;
          break;
        case 1:  // on an edge of the face
          v[a] = plane;
          v[(a + 1) % 3] = side(rng);
          break;
        case 2:  // close to the first point: differences exact by Sterbenz
          v = p[0] + Vec(u(rng), u(rng), u(rng)) * 0x1p-30;
          v[a] = plane;
          break;
        default:  // a box corner
          v = Vec(side(rng), side(rng), side(rng));
          v[a] = plane;
          break;
      }
    }
    MaybePerturb(rng, &p);
    CheckOrient3d({p[0], p[1], p[2], p[3]}, &orient);
    CheckInSphere(p, &sphere);
    CheckOrient2d({p[0], p[1], p[2]}, &flat);
  }
  RequireClean(orient);
  RequireClean(sphere);
  RequireClean(flat);
  CHECK(orient.zeros > orient.cases / 4);
  for (const Tally* t : {&orient, &sphere, &flat}) {
    CHECK(t->Count(PredicateStage::kDifferences) > 0);
    CHECK(t->Count(PredicateStage::kExpansion) > 0);
  }
}
