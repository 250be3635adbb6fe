#include "mesh/smooth/smooth_element.h"

#include <algorithm>
#include <cmath>

#include "quality/tet_dihedral.h"

namespace tetopt {
namespace {

struct CosineExtremes {
  double largest = -1.0;  // of the smallest angle
  double smallest = 1.0;  // of the largest angle
};

CosineExtremes PatchCosines(const TetElement::Patch& patch, const Eigen::Vector3d& x) {
  CosineExtremes e;
  for (const quality::OppositeFace& face : patch.faces()) {
    double cosines[6];
    quality::DihedralCosines(x, face[0], face[1], face[2], cosines);
    for (const double c : cosines) {
      e.largest = std::max(e.largest, c);
      e.smallest = std::min(e.smallest, c);
    }
  }
  return e;
}

}  // namespace

bool TetElement::KeepsAngleBand(const Patch& patch, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                const AngleBand& band) {
  // The band is narrowed by 1e-9 radians, far above the rounding of the
  // angles, so that the quality report (which computes them its own way)
  // never finds an angle just outside it.
  constexpr double kMargin = 1e-9;
  const double low = band.min_degrees * M_PI / 180.0 + kMargin;
  const double high = band.max_degrees * M_PI / 180.0 - kMargin;
  // How far the patch's extreme angles reach outside the band (radians).
  const auto excursion = [&](const Eigen::Vector3d& x) {
    const CosineExtremes e = PatchCosines(patch, x);
    const double smallest = std::acos(std::clamp(e.largest, -1.0, 1.0));
    const double largest = std::acos(std::clamp(e.smallest, -1.0, 1.0));
    return std::max({0.0, low - smallest, largest - high});
  };
  // A patch outside the band is left to the criterion: insisting that its
  // excursion never grows blocks the moves that repair a sliver at one end
  // while its patch's other end is out of the band as well (measured on
  // rand1 with 600 points: 0.37 instead of 4.9 degrees).
  return excursion(from) > 0.0 || excursion(to) == 0.0;
}

}  // namespace tetopt
