// The minimax problem of one free vertex and its incident tets: maximize,
// over the vertex position x, the minimum of a TetMeasure's functions over
// every incident tet. It satisfies minimax::Problem with kDim = 3.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "minimax/problem.h"
#include "quality/concepts.h"
#include "quality/criterion_measure.h"

namespace tetopt::quality {

/// The face of an incident tet opposite the free vertex, ordered so that
/// (x, face[0], face[1], face[2]) is positively oriented for a valid x
/// (for a positive mesh tet with x at corner f, take kFaceCorners[f]).
using OppositeFace = std::array<Eigen::Vector3d, 3>;

/// A vertex patch: tet t of the patch is (x, faces[t][0], faces[t][1],
/// faces[t][2]). Function i of the patch is value i % n of tet i / n, with n
/// = NumValuesOf(measure).
///
/// Class template argument deduction works:
/// `VertexPatch patch(faces, CriterionMeasure(c), orient);`.
///
/// The patch holds a view of the faces; the caller owns them and keeps them
/// alive while the patch is used. Building and evaluating a patch allocates
/// nothing.
template <TetMeasure M, OrientPredicate O>
class VertexPatch {
 public:
  static constexpr int kDim = 3;
  using Vector = Eigen::Vector3d;

  /// `orient(a, b, c, d)` must return the exact sign of
  /// dot(cross(b - a, c - a), d - a) (see OrientPredicate).
  VertexPatch(std::span<const OppositeFace> faces, M measure, O orient)
      : faces_(faces), measure_(std::move(measure)), orient_(std::move(orient)),
        values_per_tet_(NumValuesOf(measure_)) {}

  /// The same patch, faster to evaluate: frames[t] = MakeFaceFrame of
  /// faces[t] (the caller computes them once per patch, and owns them as it
  /// owns the faces). Measures that read frames (FramedTetMeasure) then get
  /// them at every trial point; their values do not change.
  VertexPatch(std::span<const OppositeFace> faces, std::span<const FaceFrame> frames, M measure,
              O orient)
      : VertexPatch(faces, std::move(measure), std::move(orient)) {
    frames_ = frames;
  }

  int NumTets() const { return static_cast<int>(faces_.size()); }
  int ValuesPerTet() const { return values_per_tet_; }
  int NumFunctions() const { return values_per_tet_ * NumTets(); }
  std::span<const OppositeFace> faces() const { return faces_; }
  /// Empty when the patch was built without frames.
  std::span<const FaceFrame> frames() const { return frames_; }
  const M& measure() const { return measure_; }

  /// All functions at x, tet by tet: f[t * ValuesPerTet() + j].
  void Values(const Vector& x, double* f) const {
    WithMeasure([&](const auto& measure) {
      for (int t = 0; t < NumTets(); ++t) {
        TetValues(measure, t, x, f);
        f += values_per_tet_;
      }
    });
  }

  /// Gradients of the requested functions only. Consecutive requests for
  /// the same tet share one evaluation of that tet.
  void Gradients(const Vector& x, const int* which, int count, Vector* g) const {
    double f[M::kNumValues];
    Vector tet_g[M::kNumValues];
    int evaluated = -1;
    for (int k = 0; k < count; ++k) {
      const int tet = which[k] / values_per_tet_;
      if (tet != evaluated) {
        const OppositeFace& face = faces_[tet];
        measure_.ValuesAndGradients(x, face[0], face[1], face[2], f, tet_g);
        evaluated = tet;
      }
      g[k] = tet_g[which[k] - tet * values_per_tet_];
    }
  }

  /// False when any incident tet would have non-positive volume at x, by
  /// the exact orientation predicate.
  bool IsFeasible(const Vector& x) const {
    for (const OppositeFace& face : faces_) {
      if (orient_(x, face[0], face[1], face[2]) <= 0) return false;
    }
    return true;
  }

  /// IsFeasible, Values and their minimum in one walk over the tets (the
  /// solver's fused evaluation): false as soon as a tet would have
  /// non-positive volume at x (f is then partly written); otherwise every
  /// f as Values writes them and *phi = their minimum, or NaN if one is not
  /// finite.
  bool EvaluateIfFeasible(const Vector& x, double* f, double* phi) const {
    return WithMeasure([&](const auto& measure) {
      double lowest = std::numeric_limits<double>::infinity();
      bool finite = true;
      // A compile-time count of values per tet unrolls the minimum.
      using Measure = std::decay_t<decltype(measure)>;
      constexpr bool kFixedCount = !HasRuntimeNumValues<Measure>;
      const int n = kFixedCount ? Measure::kNumValues : values_per_tet_;
      for (int t = 0; t < NumTets(); ++t) {
        const OppositeFace& face = faces_[t];
        if (orient_(x, face[0], face[1], face[2]) <= 0) return false;
        TetValues(measure, t, x, f);
        for (int j = 0; j < n; ++j) {
          lowest = std::min(lowest, f[j]);
          finite &= std::isfinite(f[j]);
        }
        f += n;
      }
      *phi = finite ? lowest : std::numeric_limits<double>::quiet_NaN();
      return true;
    });
  }

  /// min over all functions at x (+infinity for an empty patch).
  double MinValue(const Vector& x) const {
    double result = std::numeric_limits<double>::infinity();
    double f[M::kNumValues];
    WithMeasure([&](const auto& measure) {
      for (int t = 0; t < NumTets(); ++t) {
        TetValues(measure, t, x, f);
        result = std::min(result, *std::min_element(f, f + values_per_tet_));
      }
    });
    return result;
  }

 private:
  /// The values of tet t at x, through its frame when there is one.
  template <typename Measure>
  void TetValues(const Measure& measure, int t, const Vector& x, double* f) const {
    const OppositeFace& face = faces_[t];
    if constexpr (FramedTetMeasure<Measure>) {
      if (!frames_.empty()) {
        measure.Values(x, face[0], face[1], face[2], frames_[t], f);
        return;
      }
    }
    measure.Values(x, face[0], face[1], face[2], f);
  }

  /// Runs sweep(measure) with the measure's compile-time form when it has
  /// one (CriterionMeasure::Visit): the criterion is then chosen once per
  /// sweep instead of once per tet.
  template <typename F>
  decltype(auto) WithMeasure(F&& sweep) const {
    if constexpr (requires { measure_.Visit(sweep); }) {
      return measure_.Visit(sweep);
    } else {
      return sweep(measure_);
    }
  }

  std::span<const OppositeFace> faces_;
  std::span<const FaceFrame> frames_;  ///< Empty, or one per face.
  M measure_;
  O orient_;
  int values_per_tet_;
};

/// A patch for one of the named criteria.
template <OrientPredicate O>
using CriterionPatch = VertexPatch<CriterionMeasure, O>;

static_assert(minimax::Problem<CriterionPatch<detail::OrientArchetype>>);
static_assert(minimax::HasFeasibility<CriterionPatch<detail::OrientArchetype>>);
static_assert(minimax::HasFusedEvaluation<CriterionPatch<detail::OrientArchetype>>);

}  // namespace tetopt::quality
