// What to smooth with: a method and the criterion it serves, as the CLI
// spells it ("lap", "smartlap:<criterion>", "opt:<criterion>",
// "ceres:<criterion>"), plus the order in which a pass visits vertices and
// where an opt solve starts.
// The spec is a template over the criterion type: quality::Criterion for
// tet meshes (SmoothSpec), quality::HexCriterion for hex meshes
// (HexSmoothSpec).
#pragma once

#include <string>
#include <string_view>

#include "quality/criterion.h"
#include "quality/hex_criterion.h"

namespace tetopt {

/// How a vertex's new position is chosen (section 3 and 4.2 of the paper).
enum class SmoothMethod {
  kLaplacian,       ///< mean of the neighbours (eq. 1), kept unless a tet would invert
  kSmartLaplacian,  ///< the same move, kept only if it raises the criterion's local minimum
  kOptimize,        ///< the active-set minimax solver on the vertex patch
  kCeres,           ///< the Ceres smooth-surrogate baseline on the same patch
  kGlobal,          ///< every free vertex at once: a barrier by Ceres L-BFGS (mesh/smooth/global_smooth.h)
};

/// Stable name: "lap", "smartlap", "opt", "ceres" or "global".
const char* ToString(SmoothMethod method);
/// Parses a name written by ToString; false (and *method unchanged) otherwise.
bool FromString(std::string_view name, SmoothMethod* method);

/// The default criterion of a spec (kDefault) and the one "lap" parses
/// with (kLaplacian), per criterion type.
template <typename C>
struct SmoothCriterionDefaults;
template <>
struct SmoothCriterionDefaults<quality::Criterion> {
  static constexpr quality::Criterion kDefault = quality::Criterion::kMaxMinSine;
  static constexpr quality::Criterion kLaplacian = quality::Criterion::kMaxMinAngle;
};
template <>
struct SmoothCriterionDefaults<quality::HexCriterion> {
  static constexpr quality::HexCriterion kDefault = quality::HexCriterion::kMaxMinScaledJacobian;
  static constexpr quality::HexCriterion kLaplacian = quality::HexCriterion::kMaxMinScaledJacobian;
};

/// A smoother: method plus criterion. Plain Laplacian does not use the
/// criterion to accept moves; "lap" parses with maxmin-angle (tets) or
/// maxmin-scaled-jacobian (hexes), which the driver then uses only for its
/// per-pass statistics and early stop.
template <typename C>
struct BasicSmoothSpec {
  SmoothMethod method = SmoothMethod::kOptimize;
  C criterion = SmoothCriterionDefaults<C>::kDefault;

  /// True for the methods that accept a move only if it raises the local
  /// minimum of the criterion (everything but plain Laplacian).
  bool RequiresImprovement() const { return method != SmoothMethod::kLaplacian; }
};
using SmoothSpec = BasicSmoothSpec<quality::Criterion>;
using HexSmoothSpec = BasicSmoothSpec<quality::HexCriterion>;

/// "lap" for plain Laplacian, otherwise "<method>:<criterion>", e.g.
/// "opt:maxmin-sine".
std::string ToString(const SmoothSpec& spec);
/// Parses "lap", "smartlap:<c>", "opt:<c>", "ceres:<c>" or "global:<c>" with c one of the
/// criterion names of quality/criterion.h. Returns false (and leaves *spec
/// unchanged) for anything else, including "lap:<c>" and a missing criterion.
bool FromString(std::string_view text, SmoothSpec* spec);
/// The same for hex meshes, e.g. "opt:maxmin-scaled-jacobian".
std::string ToString(const HexSmoothSpec& spec);
bool FromString(std::string_view text, HexSmoothSpec* spec);

/// The order in which a pass visits the interior vertices.
enum class SmoothOrder {
  kMeshOrder,   ///< increasing vertex index
  kWorstFirst,  ///< increasing local minimum of the criterion, ranked at the start of each pass
};

/// Stable name: "mesh" or "worst-first".
const char* ToString(SmoothOrder order);
/// Parses a name written by ToString; false (and *order unchanged) otherwise.
bool FromString(std::string_view name, SmoothOrder* order);

/// Where optimization-based smoothing (opt:<criterion>) starts each local solve.
enum class OptStart {
  kCurrent,    ///< the vertex's current position (the paper)
  kLaplacian,  ///< the mean of the edge neighbours if it is valid and raises the local
               ///< minimum, otherwise the current position
};

/// Stable name: "current" or "laplacian".
const char* ToString(OptStart start);
/// Parses a name written by ToString; false (and *start unchanged) otherwise.
bool FromString(std::string_view name, OptStart* start);

}  // namespace tetopt
