// The minimax problem of one free hex-mesh vertex: maximize the minimum
// corner quality (the scaled Jacobian or the inverse condition number, by
// HexCriterion) over the hexes that share it. It satisfies minimax::Problem
// with kDim = 3.
#pragma once

#include <algorithm>
#include <limits>
#include <span>
#include <utility>

#include <Eigen/Core>

#include "minimax/problem.h"
#include "quality/concepts.h"
#include "quality/hex_corner.h"
#include "quality/hex_criterion.h"

namespace tetopt::quality {

/// One hex incident to the free vertex. corners[free_corner] is ignored: the
/// patch substitutes the trial position x for it.
struct HexAroundVertex {
  Hex corners;
  int free_corner = 0;  ///< which corner (0..7, VTK order) is the free vertex
};

/// A hex vertex patch. Only the four corners of each hex whose quality
/// depends on the free vertex are functions: function 4 h + j of
/// hex h is the free corner's value for j = 0 and the value at neighbor
/// kHexCornerNeighbors[free_corner][j - 1] for j = 1..3. The other four
/// corners cannot change and are left out.
///
/// The patch holds a view of the hexes, owned by the caller. Evaluating it
/// allocates nothing.
template <OrientPredicate O>
class HexVertexPatch {
 public:
  static constexpr int kDim = 3;
  static constexpr int kValuesPerHex = 4;
  using Vector = Eigen::Vector3d;

  /// `orient(a, b, c, d)` must return the exact sign of
  /// dot(cross(b - a, c - a), d - a) (see OrientPredicate); the feasibility
  /// test applies it to each dependent corner and its three neighbors.
  HexVertexPatch(std::span<const HexAroundVertex> hexes, O orient,
                 HexCriterion criterion = HexCriterion::kMaxMinScaledJacobian)
      : hexes_(hexes), orient_(std::move(orient)), criterion_(criterion) {}

  int NumHexes() const { return static_cast<int>(hexes_.size()); }
  int NumFunctions() const { return kValuesPerHex * NumHexes(); }

  void Values(const Vector& x, double* f) const {
    for (const HexAroundVertex& hex : hexes_) {
      for (int j = 0; j < kValuesPerHex; ++j) {
        Vector e[3];
        CornerEdges(hex, x, j, e);
        *f++ = CornerValue(e);
      }
    }
  }

  void Gradients(const Vector& x, const int* which, int count, Vector* g) const {
    for (int k = 0; k < count; ++k) {
      const HexAroundVertex& hex = hexes_[which[k] / kValuesPerHex];
      const int j = which[k] % kValuesPerHex;
      Vector e[3], d[3];
      const int slot = CornerEdges(hex, x, j, e);
      CornerValueAndPartials(e, d);
      g[k] = slot < 0 ? Vector(-(d[0] + d[1] + d[2])) : d[slot];
    }
  }

  /// False when any corner Jacobian that depends on x would be <= 0, by the
  /// exact orientation predicate.
  bool IsFeasible(const Vector& x) const {
    for (const HexAroundVertex& hex : hexes_) {
      for (int j = 0; j < kValuesPerHex; ++j) {
        const int corner = DependentCorner(hex, j);
        const auto& n = kHexCornerNeighbors[corner];
        if (orient_(Point(hex, x, corner), Point(hex, x, n[0]), Point(hex, x, n[1]),
                    Point(hex, x, n[2])) <= 0) {
          return false;
        }
      }
    }
    return true;
  }

  /// The minimum corner quality over the dependent corners at x
  /// (+infinity for an empty patch).
  double MinValue(const Vector& x) const {
    double result = std::numeric_limits<double>::infinity();
    for (const HexAroundVertex& hex : hexes_) {
      for (int j = 0; j < kValuesPerHex; ++j) {
        Vector e[3];
        CornerEdges(hex, x, j, e);
        result = std::min(result, CornerValue(e));
      }
    }
    return result;
  }

 private:
  double CornerValue(const Vector* e) const { return HexCornerCriterionValue(criterion_, e[0], e[1], e[2]); }
  double CornerValueAndPartials(const Vector* e, Vector* d) const {
    return HexCornerCriterionValueAndPartials(criterion_, e[0], e[1], e[2], d);
  }

  static int DependentCorner(const HexAroundVertex& hex, int j) {
    return j == 0 ? hex.free_corner : kHexCornerNeighbors[hex.free_corner][j - 1];
  }

  static const Vector& Point(const HexAroundVertex& hex, const Vector& x, int corner) {
    return corner == hex.free_corner ? x : hex.corners[corner];
  }

  /// Edge vectors of dependent corner j with x in place. Returns -1 when the
  /// corner is the free vertex itself, else the slot (0..2) of the edge that
  /// ends at x.
  static int CornerEdges(const HexAroundVertex& hex, const Vector& x, int j, Vector* e) {
    const int corner = DependentCorner(hex, j);
    const auto& n = kHexCornerNeighbors[corner];
    const Vector& origin = Point(hex, x, corner);
    int slot = -1;
    for (int i = 0; i < 3; ++i) {
      e[i] = Point(hex, x, n[i]) - origin;
      if (n[i] == hex.free_corner) slot = i;
    }
    return slot;
  }

  std::span<const HexAroundVertex> hexes_;
  O orient_;
  HexCriterion criterion_;
};

static_assert(minimax::Problem<HexVertexPatch<detail::OrientArchetype>>);
static_assert(minimax::HasFeasibility<HexVertexPatch<detail::OrientArchetype>>);

}  // namespace tetopt::quality
