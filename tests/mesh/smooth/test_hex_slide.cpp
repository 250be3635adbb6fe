// Hex boundary sliding: the classification of a cube's boundary vertices,
// and smoothing with sliding on a grid whose boundary vertices were moved
// within their faces: boundary vertices stay on their planes and lines,
// corners stay put, the volume is kept, no corner inverts, and the worst
// hex gets better than with a fixed boundary. At three placements.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include <Eigen/Geometry>

#include "mesh/core/hex_mesh.h"
#include "mesh/generate/hex_grid.h"
#include "mesh/measure/hex_quality_report.h"
#include "mesh/smooth/hex_boundary_slide.h"
#include "mesh/smooth/smooth.h"

using namespace tetopt;
using Eigen::Vector3d;

namespace {

/// How many coordinates of p lie on the unit cube's faces (0 or 1).
int OnFaces(const Vector3d& p) {
  int n = 0;
  for (int d = 0; d < 3; ++d) n += p[d] == 0.0 || p[d] == 1.0;
  return n;
}

/// A perturbed grid whose boundary vertices are also moved: within their
/// face (one coordinate on a face) or along their edge (two), by up to a
/// 0.15 of the spacing; corners stay.
HexMesh GridWithMovedBoundary(int n, std::uint64_t seed) {
  HexGridOptions g;
  g.n = n;
  g.perturb = 0.05;
  g.seed = seed;
  MeshData d = GenerateHexGrid(g).ToData();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.22 / n, 0.22 / n);
  for (Vector3d& p : d.points) {
    const int on = OnFaces(p);
    if (on == 0 || on == 3) continue;
    for (int k = 0; k < 3; ++k) {
      if (p[k] != 0.0 && p[k] != 1.0) p[k] += u(rng);
    }
  }
  return HexMesh::Build(std::move(d));
}

/// The mesh rotated, scaled and translated, written with `digits` digits.
HexMesh Placed(const HexMesh& mesh, const Eigen::Matrix3d& r, double scale, const Vector3d& t, int digits) {
  MeshData d = mesh.ToData();
  for (Vector3d& p : d.points) {
    p = scale * (r * p) + t;
    for (int k = 0; k < 3; ++k) {
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "%.*g", digits, p[k]);
      p[k] = std::strtod(buffer, nullptr);
    }
  }
  return HexMesh::Build(std::move(d));
}

HexSmoothOptions Opt(bool slide) {
  HexSmoothOptions o;
  REQUIRE(FromString("opt:maxmin-scaled-jacobian", &o.spec));
  o.passes = 6;
  o.slide_boundary = slide;
  return o;
}

}  // namespace

TEST_CASE("hex sliding: a cube's face vertices slide in their planes, edge vertices along their edges") {
  HexGridOptions g;
  g.n = 4;
  const HexMesh m = GenerateHexGrid(g);
  const SlideConstraints c = HexSlideConstraints(m, 1e-5);
  int counts[4] = {0, 0, 0, 0};
  for (Index v = 0; v < m.NumVertices(); ++v) {
    const Vector3d& p = m.Point(v);
    const int on = OnFaces(p);
    CAPTURE(v, p.transpose());
    switch (on) {
      case 0: CHECK(c.kind[v] == SlideKind::kInterior); break;
      case 1: {
        REQUIRE(c.kind[v] == SlideKind::kFacet);
        // The facet's normal is the axis of the coordinate on a face.
        for (int d = 0; d < 3; ++d) {
          const bool axis = p[d] == 0.0 || p[d] == 1.0;
          CHECK(std::abs(c.direction[v][d]) == Approx(axis ? 1.0 : 0.0).margin(1e-12));
        }
        break;
      }
      case 2: {
        REQUIRE(c.kind[v] == SlideKind::kSegment);
        for (int d = 0; d < 3; ++d) {
          const bool along = !(p[d] == 0.0 || p[d] == 1.0);
          CHECK(std::abs(c.direction[v][d]) == Approx(along ? 1.0 : 0.0).margin(1e-12));
        }
        break;
      }
      default: CHECK(c.kind[v] == SlideKind::kFixed);
    }
    ++counts[on];
  }
  CHECK(counts[3] == 8);
  CHECK(counts[2] == 12 * 3);
  CHECK(counts[1] == 6 * 9);
  CHECK(HexDomainVolume(m) == Approx(1.0).epsilon(1e-14));
}

TEST_CASE("hex sliding keeps the domain and raises the worst hex above a fixed boundary's, at every placement") {
  const HexMesh unmoved = GridWithMovedBoundary(6, 4);
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.3, Vector3d::UnitZ()) * Eigen::AngleAxisd(0.7, Vector3d::UnitX())).toRotationMatrix();
  struct Case {
    const char* name;
    Eigen::Matrix3d r;
    double scale;
    Vector3d t;
    int digits;
  };
  const Case cases[] = {{"unmoved", Eigen::Matrix3d::Identity(), 1.0, Vector3d::Zero(), 17},
                        {"rotated, 17 digits", rotation, 1.0, Vector3d(1000, -2000, 500), 17},
                        {"rotated, scaled by 1e-3, 9 digits", rotation, 1e-3, Vector3d::Zero(), 9}};
  for (const Case& k : cases) {
    CAPTURE(k.name);
    const HexMesh input = Placed(unmoved, k.r, k.scale, k.t, k.digits);
    HexMesh fixed = input, slid = input;
    const HexSmoothSummary f = SmoothMesh(fixed, Opt(false));
    const HexSmoothSummary s = SmoothMesh(slid, Opt(true));
    std::int64_t moves = 0;
    for (const auto& p : s.passes) moves += p.slid;
    CHECK(moves > 0);
    // Every face and edge vertex of the cube may slide, at every placement.
    const SlideConstraints sc = HexSlideConstraints(input, 1e-5);
    int slidable = 0;
    for (Index v = 0; v < input.NumVertices(); ++v) slidable += sc.IsSlidable(v);
    CHECK(slidable == 6 * 25 + 12 * 5);
    CAPTURE(f.after.min_scaled_jacobian, s.after.min_scaled_jacobian);
    CHECK(slid.CountInverted() == 0);
    CHECK(s.criterion_minimum_after >= s.criterion_minimum_before);
    // The worst hexes touch the boundary: sliding lifts them far above a
    // fixed boundary's (measured: 0.97 against 0.50).
    CHECK(s.after.min_scaled_jacobian > f.after.min_scaled_jacobian + 0.2);
    // The domain: the volume to its budget (1e-12 of it, or the input's own
    // rounding), the corners, and every boundary vertex as close to its
    // face planes as the input's boundary vertices were (their rounding).
    double noise = 0.0;
    HexSlideConstraints(input, 1e-5, &noise);
    const double volume = HexDomainVolume(input);
    CHECK(std::abs(HexDomainVolume(slid) - volume) <= std::max(1e-12 * volume, noise) + 1e-15 * volume);
    const Eigen::Matrix3d back = k.r.transpose();
    double band = 0.0;  // the input's largest distance from a face plane (unit-cube units)
    for (Index v = 0; v < input.NumVertices(); ++v) {
      const Vector3d before = back * (input.Point(v) - k.t) / k.scale;
      for (int d = 0; d < 3; ++d) {
        const double c = unmoved.Point(v)[d];
        if (c == 0.0 || c == 1.0) band = std::max(band, std::abs(before[d] - c));
      }
    }
    CAPTURE(band);
    CHECK(band <= (k.digits == 17 ? 1e-12 : 1e-5));
    for (Index v = 0; v < input.NumVertices(); ++v) {
      const Vector3d after = back * (slid.Point(v) - k.t) / k.scale;
      if (OnFaces(unmoved.Point(v)) == 3) CHECK(slid.Point(v) == input.Point(v));
      for (int d = 0; d < 3; ++d) {
        const double c = unmoved.Point(v)[d];
        if (c == 0.0 || c == 1.0) CHECK(std::abs(after[d] - c) <= 2 * band + 1e-12);
      }
    }
  }
}
