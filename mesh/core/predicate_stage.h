// Introspection of the exact predicates in predicates.h: which evaluation
// stage decided a sign, and entry points that start at a later stage. Used
// by the predicate tests (to check every stage against exact rationals) and
// by bench_predicates (to count how often each stage runs). Ordinary code
// calls Orient3d, InSphere and Orient2dProjected instead.
#pragma once

#include <array>
#include <string_view>

#include <Eigen/Core>

namespace tetopt {

/// Evaluation stages, cheapest first.
enum class PredicateStage {
  kFilter,       ///< double arithmetic with a certified forward error bound
  kDifferences,  ///< exact expansions of products of the coordinate differences, when
                 ///< every difference is an exact double (points on a common axis-aligned
                 ///< plane or a grid, close points by Sterbenz); after the scaling of kExpansion
  kExpansion,    ///< exact floating-point expansions (after exact power-of-two scaling)
  kRational,     ///< exact big-integer arithmetic (any finite input)
};

inline constexpr std::array<PredicateStage, 4> kAllPredicateStages = {
    PredicateStage::kFilter, PredicateStage::kDifferences, PredicateStage::kExpansion,
    PredicateStage::kRational};

/// The stage's name: "filter", "differences", "expansion" or "rational".
constexpr const char* ToString(PredicateStage stage) {
  switch (stage) {
    case PredicateStage::kFilter: return "filter";
    case PredicateStage::kDifferences: return "differences";
    case PredicateStage::kExpansion: return "expansion";
    case PredicateStage::kRational: return "rational";
  }
  return "unknown";
}

/// Parses a name written by ToString. Returns false (and leaves *stage
/// unchanged) for an unknown name.
constexpr bool FromString(std::string_view name, PredicateStage* stage) {
  for (const PredicateStage s : kAllPredicateStages) {
    if (name == ToString(s)) {
      *stage = s;
      return true;
    }
  }
  return false;
}

/// A predicate's sign and the stage that decided it. Inputs with a
/// non-finite coordinate give sign 0, decided by kFilter.
struct PredicateOutcome {
  int sign = 0;
  PredicateStage stage = PredicateStage::kFilter;
};

/// Orient3d, skipping the stages before `first`; the sign is the same.
PredicateOutcome Orient3dStaged(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                                PredicateStage first = PredicateStage::kFilter);

/// InSphere, skipping the stages before `first`; the sign is the same.
PredicateOutcome InSphereStaged(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                                const Eigen::Vector3d& e,
                                PredicateStage first = PredicateStage::kFilter);

/// Orient2dProjected, skipping the stages before `first`; the sign is the same.
PredicateOutcome Orient2dProjectedStaged(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                         const Eigen::Vector3d& c, int drop_axis,
                                         PredicateStage first = PredicateStage::kFilter);

}  // namespace tetopt
