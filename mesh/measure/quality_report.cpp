#include "mesh/measure/quality_report.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "mesh/core/parallel_for.h"
#include "mesh/core/predicates.h"

namespace tetopt {
namespace {

// std::ldexp without the library call (which was 6 % of a whole `improve`
// run): the product with an exact power of two is the same correctly
// rounded value, subnormal and overflowing results included.
inline double Ldexp(double x, int e) {
  if (e >= -1022 && e <= 1023)
    return x * std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52);
  return std::ldexp(x, e);
}

// v times the power of two (an exact scaling) that puts its largest
// component in [0.5, 1); *exponent gets e with v = ldexp(result, e). A zero
// or non-finite v is returned as it is, with e = 0.
Eigen::Vector3d Pow2Normalized(const Eigen::Vector3d& v, int* exponent = nullptr) {
  const double largest = v.cwiseAbs().maxCoeff();
  int e = 0;
  if (largest != 0.0 && std::isfinite(largest)) std::frexp(largest, &e);
  if (exponent) *exponent = e;
  return {Ldexp(v[0], -e), Ldexp(v[1], -e), Ldexp(v[2], -e)};
}

// The edges p[i] - p[0] (i = 1, 2, 3), all scaled by one power of two so
// that their largest component lies in [0.5, 1): the angles do not depend
// on the scale, and products of edges can neither overflow (coordinates of
// 1e200) nor underflow (tets of volume 1e-300). Returns the exponent of the
// scale: the true edges are ldexp(edge, exponent).
int ScaledEdges(const std::array<Eigen::Vector3d, 4>& p, Eigen::Vector3d e[3]) {
  int shift = 0;  // nonzero only if the differences could overflow
  double big = 0.0;
  for (const Eigen::Vector3d& q : p) big = std::max(big, q.cwiseAbs().maxCoeff());
  if (big > 0x1p1000) std::frexp(big, &shift);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) e[i][k] = Ldexp(p[i + 1][k], -shift) - Ldexp(p[0][k], -shift);
  const Eigen::Vector3d largest(e[0].cwiseAbs().maxCoeff(), e[1].cwiseAbs().maxCoeff(), e[2].cwiseAbs().maxCoeff());
  int exponent = 0;
  Pow2Normalized(largest, &exponent);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) e[i][k] = Ldexp(e[i][k], -exponent);
  return shift + exponent;
}

// Signed volume of tet p, det[b - a, c - a, d - a] / 6, with each edge
// scaled on its own (the determinant is linear in each): it overflows to
// infinity or underflows to zero, but is never NaN.
double SignedVolume(const std::array<Eigen::Vector3d, 4>& p) {
  Eigen::Vector3d e[3];
  int exponent = 3 * ScaledEdges(p, e);
  for (Eigen::Vector3d& edge : e) {
    int own = 0;
    edge = Pow2Normalized(edge, &own);
    exponent += own;
  }
  return Ldexp(e[0].cross(e[1]).dot(e[2]) / 6.0, exponent);
}

// The six dihedral angles of tet p, in degrees, edge by edge (kEdgeCorners):
// the angle at edge (i, j) lies between the faces opposite the other two
// corners. atan2 keeps it accurate near 0 and 180 degrees. It only needs the
// directions of the face normals, so each face's edges and each normal are
// scaled on their own: a needle whose edges differ by a factor of 1e300
// still gets its true angles. A face's edges are differences of its own
// corners (a difference of two edges from p[0] would lose a short edge
// next to long ones), and its normal is the cross product of its two
// shorter edges, which meet at the face's largest angle.
void DihedralAnglesDegrees(const std::array<Eigen::Vector3d, 4>& p, double out[6]) {
  int shift = 0;  // nonzero only if the differences could overflow
  double big = 0.0;
  for (const Eigen::Vector3d& q : p) big = std::max(big, q.cwiseAbs().maxCoeff());
  if (big > 0x1p1000) std::frexp(big, &shift);
  std::array<Eigen::Vector3d, 4> q;
  for (int i = 0; i < 4; ++i) q[i] = {Ldexp(p[i][0], -shift), Ldexp(p[i][1], -shift), Ldexp(p[i][2], -shift)};
  Eigen::Vector3d n[4];
  for (int f = 0; f < 4; ++f) {
    const int* c = kFaceCorners[f];
    // d[k] and d[k + 1] (mod 3) give the same normal for every k.
    const Eigen::Vector3d d[3] = {q[c[1]] - q[c[0]], q[c[2]] - q[c[1]], q[c[0]] - q[c[2]]};
    int longest = 0;
    for (int k = 1; k < 3; ++k)
      if (d[k].cwiseAbs().maxCoeff() > d[longest].cwiseAbs().maxCoeff()) longest = k;
    n[f] = Pow2Normalized(Pow2Normalized(d[(longest + 1) % 3]).cross(Pow2Normalized(d[(longest + 2) % 3])));
  }
  for (int e = 0; e < 6; ++e) {
    const int* o = kEdgeCorners[5 - e];  // the corners not on edge e
    const Eigen::Vector3d& a = n[o[0]];
    const Eigen::Vector3d& b = n[o[1]];
    out[e] = std::atan2(a.cross(b).norm(), -a.dot(b)) * (180.0 / M_PI);
  }
}

}  // namespace

namespace {

/// The sums of one chunk of tets; chunks are reduced in order, so the
/// floating-point volume sum does not depend on the thread count.
struct PartialReport {
  Index inverted = 0;
  double min_dihedral = std::numeric_limits<double>::infinity();
  double max_dihedral = -std::numeric_limits<double>::infinity();
  std::int64_t below[3] = {0, 0, 0}, above[3] = {0, 0, 0};
  double volume = 0.0;
  std::array<std::int64_t, 180> histogram{};
};

void AddTets(const TetMesh& mesh, Index begin, Index end, PartialReport& r) {
  for (Index t = begin; t < end; ++t) {
    if (!mesh.IsLive(t)) continue;
    const auto p = mesh.TetPoints(t);
    const int orientation = Orient3d(p[0], p[1], p[2], p[3]);
    if (orientation <= 0) ++r.inverted;
    // Rounding must not give a volume the sign the exact test denies: at
    // 1e200 it would be -inf against +inf elsewhere, and the sum NaN.
    const double v = SignedVolume(p);
    r.volume += (orientation > 0 && v > 0) || (orientation < 0 && v < 0) ? v : 0.0;
    double a[6];
    DihedralAnglesDegrees(p, a);
    for (double x : a) {
      r.min_dihedral = std::min(r.min_dihedral, x);
      r.max_dihedral = std::max(r.max_dihedral, x);
      r.below[0] += x < 6.0;
      r.below[1] += x < 12.0;
      r.below[2] += x < 18.0;
      r.above[0] += x > 162.0;
      r.above[1] += x > 168.0;
      r.above[2] += x > 174.0;
      const int bin = std::clamp(static_cast<int>(std::floor(x)), 0, 179);
      ++r.histogram[bin];
    }
  }
}

/// Tets per chunk: a fixed size, so that the result is the same for every
/// thread count.
constexpr Index kReportChunk = 8192;

}  // namespace

QualityReport ComputeQualityReport(const TetMesh& mesh, int threads) {
  QualityReport r;
  r.vertices = mesh.NumVertices();
  r.tets = mesh.NumTets();
  r.boundary_faces = mesh.NumBoundaryFaces();
  const Index slots = mesh.NumTetSlots();
  std::vector<PartialReport> parts((slots + kReportChunk - 1) / kReportChunk);
  ParallelFor(slots, threads, kReportChunk, [&](std::int64_t begin, std::int64_t end, int) {
    AddTets(mesh, static_cast<Index>(begin), static_cast<Index>(end), parts[begin / kReportChunk]);
  });
  PartialReport sum;
  for (const PartialReport& p : parts) {
    sum.inverted += p.inverted;
    sum.min_dihedral = std::min(sum.min_dihedral, p.min_dihedral);
    sum.max_dihedral = std::max(sum.max_dihedral, p.max_dihedral);
    for (int k = 0; k < 3; ++k) {
      sum.below[k] += p.below[k];
      sum.above[k] += p.above[k];
    }
    sum.volume += p.volume;
    for (int k = 0; k < 180; ++k) sum.histogram[k] += p.histogram[k];
  }
  r.inverted = sum.inverted;
  r.min_dihedral = sum.min_dihedral;
  r.max_dihedral = sum.max_dihedral;
  r.histogram = sum.histogram;
  r.volume = sum.volume;
  const std::int64_t* below = sum.below;
  const std::int64_t* above = sum.above;
  const double total = 6.0 * static_cast<double>(r.tets);
  if (r.tets == 0) {
    r.min_dihedral = r.max_dihedral = 0.0;
    return r;
  }
  r.pct_below_6 = 100.0 * below[0] / total;
  r.pct_below_12 = 100.0 * below[1] / total;
  r.pct_below_18 = 100.0 * below[2] / total;
  r.pct_above_162 = 100.0 * above[0] / total;
  r.pct_above_168 = 100.0 * above[1] / total;
  r.pct_above_174 = 100.0 * above[2] / total;
  return r;
}

std::string QualityReportJson(const QualityReport& r, int indent) {
  nlohmann::ordered_json j;
  j["vertices"] = r.vertices;
  j["tets"] = r.tets;
  j["inverted"] = r.inverted;
  j["min_dihedral"] = r.min_dihedral;
  j["max_dihedral"] = r.max_dihedral;
  j["pct_below_6"] = r.pct_below_6;
  j["pct_below_12"] = r.pct_below_12;
  j["pct_below_18"] = r.pct_below_18;
  j["pct_above_162"] = r.pct_above_162;
  j["pct_above_168"] = r.pct_above_168;
  j["pct_above_174"] = r.pct_above_174;
  j["volume"] = r.volume;
  j["boundary_faces"] = r.boundary_faces;
  j["histogram"] = r.histogram;
  return j.dump(indent);
}

std::string QualityTableHeader() {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-22s %8s %8s %9s %9s %7s %7s %7s %7s %7s %7s %8s",
                "case", "vertices", "tets", "min dihed", "max dihed", "<6", "<12", "<18", ">162",
                ">168", ">174", "inverted");
  return buf;
}

std::string QualityTableRow(const std::string& label, const QualityReport& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%-22s %8d %8d %9.4g %9.5g %7.3g %7.3g %7.3g %7.3g %7.3g %7.3g %8d", label.c_str(),
                r.vertices, r.tets, r.min_dihedral, r.max_dihedral, r.pct_below_6, r.pct_below_12,
                r.pct_below_18, r.pct_above_162, r.pct_above_168, r.pct_above_174, r.inverted);
  return buf;
}

std::vector<double> MinDihedralPerTet(const TetMesh& mesh) {
  std::vector<double> out;
  out.reserve(mesh.NumTets());
  for (Index t = 0; t < mesh.NumTetSlots(); ++t) {
    if (!mesh.IsLive(t)) continue;
    double a[6];
    DihedralAnglesDegrees(mesh.TetPoints(t), a);
    out.push_back(*std::min_element(a, a + 6));
  }
  return out;
}

}  // namespace tetopt
