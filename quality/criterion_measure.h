// A TetMeasure that evaluates one of the named criteria, chosen at run time.
#pragma once

#include <Eigen/Core>

#include "quality/concepts.h"
#include "quality/criterion.h"

namespace tetopt::quality {

/// The functions of a Criterion as a TetMeasure: 6 per tet for the
/// per-edge criteria and 1 for maxmin-aspect (see quality/criterion.h).
class CriterionMeasure {
 public:
  static constexpr int kNumValues = kMaxFunctionsPerTet;

  explicit CriterionMeasure(Criterion criterion) : criterion_(criterion) {}

  Criterion criterion() const { return criterion_; }
  int NumValues() const { return NumFunctionsPerTet(criterion_); }

  void Values(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
              const Eigen::Vector3d& c, double* f) const {
    TetCriterionValues(criterion_, x, a, b, c, f);
  }

  /// Values with the face's frame (see FramedTetMeasure).
  void Values(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
              const Eigen::Vector3d& c, const FaceFrame& frame, double* f) const {
    TetCriterionValues(criterion_, x, a, b, c, frame, f);
  }

  void ValuesAndGradients(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b, const Eigen::Vector3d& c, double* f,
                          Eigen::Vector3d* g) const {
    TetCriterionValuesAndGradients(criterion_, x, a, b, c, f, g);
  }

  /// Calls visit(FixedCriterionMeasure<criterion()>{}) and returns its
  /// result: a loop over many tets (VertexPatch's sweeps) chooses the
  /// criterion once, and the compiler can inline its functor into the loop.
  template <typename F>
  decltype(auto) Visit(F&& visit) const;

 private:
  Criterion criterion_;
};

/// CriterionMeasure with the criterion fixed at compile time: the same
/// functions, bit for bit.
template <Criterion C>
struct FixedCriterionMeasure {
  static constexpr int kNumValues = NumFunctionsPerTet(C);

  void Values(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
              const Eigen::Vector3d& c, double* f) const {
    TetCriterionValues(C, x, a, b, c, f);
  }

  void Values(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
              const Eigen::Vector3d& c, const FaceFrame& frame, double* f) const {
    TetCriterionValues(C, x, a, b, c, frame, f);
  }

  void ValuesAndGradients(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b, const Eigen::Vector3d& c, double* f,
                          Eigen::Vector3d* g) const {
    TetCriterionValuesAndGradients(C, x, a, b, c, f, g);
  }
};

template <typename F>
decltype(auto) CriterionMeasure::Visit(F&& visit) const {
  switch (criterion_) {
    case Criterion::kMaxMinAngle: return visit(FixedCriterionMeasure<Criterion::kMaxMinAngle>{});
    case Criterion::kMinMaxAngle: return visit(FixedCriterionMeasure<Criterion::kMinMaxAngle>{});
    case Criterion::kMaxMinCosine: return visit(FixedCriterionMeasure<Criterion::kMaxMinCosine>{});
    case Criterion::kMinMaxCosine: return visit(FixedCriterionMeasure<Criterion::kMinMaxCosine>{});
    case Criterion::kMaxMinSine: return visit(FixedCriterionMeasure<Criterion::kMaxMinSine>{});
    case Criterion::kMaxMinAspect: break;
  }
  return visit(FixedCriterionMeasure<Criterion::kMaxMinAspect>{});
}

static_assert(FramedTetMeasure<CriterionMeasure>);
static_assert(FramedTetMeasure<FixedCriterionMeasure<Criterion::kMaxMinSine>>);

}  // namespace tetopt::quality
