// The concepts that a per-tet quality measure and an orientation predicate
// satisfy, so that user-written measures plug into VertexPatch (and through
// it into the minimax solver) exactly like the built-in criteria.
#pragma once

#include <concepts>

#include <Eigen/Core>

#include "quality/face_frame.h"

namespace tetopt::quality {

/// A per-tet quality measure: a fixed number of functions of the free vertex
/// x of a tet (x, a, b, c), each of which should be large for a good tet. A
/// patch maximizes the minimum of all of them over all incident tets.
///
/// Required members:
///  - `static constexpr int kNumValues`: the number of functions per tet
///    (>= 1), or an upper bound on it when NumValues() is given. Patches use
///    it to size stack buffers.
///  - `void Values(x, a, b, c, double* f) const`: writes the functions of tet
///    (x, a, b, c) to f[0 .. NumValues-1].
///  - `void ValuesAndGradients(x, a, b, c, double* f, Eigen::Vector3d* g)
///    const`: writes the same values and g[i] = d f[i] / dx.
/// All points are `const Eigen::Vector3d&`. The tet is positively oriented
/// when dot(cross(a - x, b - x), c - x) > 0; a patch only evaluates measures
/// at positions where every incident tet is positive.
///
/// Optional member:
///  - `int NumValues() const`: the actual number of functions per tet when it
///    is chosen at run time (<= kNumValues), as for CriterionMeasure.
///
/// Measures are called in the smoother's inner loop: they must not allocate,
/// print or throw, and should use fixed-size Eigen types.
template <typename M>
concept TetMeasure = requires(const M& m, const Eigen::Vector3d& p, double* f,
                              Eigen::Vector3d* g) {
  { M::kNumValues } -> std::convertible_to<int>;
  requires M::kNumValues >= 1;
  m.Values(p, p, p, p, f);
  m.ValuesAndGradients(p, p, p, p, f, g);
};

/// Optional, for speed: a measure that also offers `void Values(x, a, b, c,
/// const FaceFrame& frame, double* f) const`, the same values computed with
/// the fixed face's quantities given (frame = MakeFaceFrame(a, b, c)). A
/// patch built with frames calls it at every trial point.
template <typename M>
concept FramedTetMeasure = TetMeasure<M> && requires(const M& m, const Eigen::Vector3d& p,
                                                     const FaceFrame& frame, double* f) {
  m.Values(p, p, p, p, frame, f);
};

/// True when the measure chooses its number of functions at run time.
template <typename M>
concept HasRuntimeNumValues = requires(const M& m) {
  { m.NumValues() } -> std::convertible_to<int>;
};

/// The number of functions per tet that measure m produces.
template <TetMeasure M>
constexpr int NumValuesOf(const M& m) {
  if constexpr (HasRuntimeNumValues<M>) {
    return m.NumValues();
  } else {
    return M::kNumValues;
  }
}

/// An orientation predicate: `int orient(a, b, c, d)` returns the sign (+1,
/// 0, -1) of dot(cross(b - a, c - a), d - a), i.e. +1 when tet (a, b, c, d) is
/// positively oriented. Pass the exact predicate (tetopt::Orient3d from
/// mesh/core/predicates.h) wrapped in a lambda; quality/ does not depend on mesh/.
template <typename O>
concept OrientPredicate = requires(const O& orient, const Eigen::Vector3d& p) {
  { orient(p, p, p, p) } -> std::convertible_to<int>;
};

namespace detail {
/// Stands for any OrientPredicate in static checks of the patch types.
struct OrientArchetype {
  int operator()(const Eigen::Vector3d&, const Eigen::Vector3d&, const Eigen::Vector3d&,
                 const Eigen::Vector3d&) const;
};
static_assert(OrientPredicate<OrientArchetype>);
}  // namespace detail

}  // namespace tetopt::quality
