// The quality of one whole tet, as reconnection decisions need it: the
// minimum of a measure's functions over the tet. The measure is either a
// named criterion (quality/criterion.h) or any user-written TetMeasure
// (quality/concepts.h), the same measures smoothing optimizes, so that a
// custom measure drives edge removal and multi-face removal exactly as it
// drives smoothing.
#pragma once

#include <algorithm>

#include <Eigen/Core>

#include "quality/concepts.h"
#include "quality/criterion.h"

namespace tetopt::quality {

class TetQuality {
 public:
  /// The minimum of the criterion's functions (default: maxmin-sine) (for maxmin-sine, the smallest
  /// dihedral sine; for the angle criteria, radians).
  TetQuality() = default;
  explicit TetQuality(Criterion criterion) : criterion_(criterion) {}

  /// A user measure; `measure` is not owned and must outlive the TetQuality
  /// and its copies.
  template <TetMeasure M>
  static TetQuality FromMeasure(const M& measure) {
    TetQuality q;
    q.measure_ = &measure;
    q.evaluate_ = [](const void* m, const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
      const M& typed = *static_cast<const M*>(m);
      double f[M::kNumValues] = {};
      typed.Values(x, a, b, c, f);
      return *std::min_element(f, f + NumValuesOf(typed));
    };
    return q;
  }

  /// The quality of the positively oriented tet (x, a, b, c): larger is
  /// better. Only meaningful for positive tets; callers test orientation
  /// exactly first.
  double operator()(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::Vector3d& c) const {
    if (evaluate_ != nullptr) return evaluate_(measure_, x, a, b, c);
    double f[kMaxFunctionsPerTet];
    TetCriterionValues(criterion_, x, a, b, c, f);
    return *std::min_element(f, f + NumFunctionsPerTet(criterion_));
  }

  /// True when a user measure is plugged in (criterion() is then unused).
  bool is_custom() const { return evaluate_ != nullptr; }
  Criterion criterion() const { return criterion_; }

 private:
  using Evaluate = double (*)(const void*, const Eigen::Vector3d&, const Eigen::Vector3d&,
                              const Eigen::Vector3d&, const Eigen::Vector3d&);
  Criterion criterion_ = Criterion::kMaxMinSine;
  const void* measure_ = nullptr;
  Evaluate evaluate_ = nullptr;
};

}  // namespace tetopt::quality
