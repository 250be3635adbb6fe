// The minimax problem restricted to an affine subspace: chained gradients
// equal finite differences, and the solver finds a known optimum in a plane
// and on a line.
#include <catch2/catch.hpp>

#include <array>
#include <vector>

#include "minimax/affine_subspace.h"
#include "minimax/solver.h"

namespace {

using Eigen::Vector3d;

// f_i(x) = -|x - c_i|^2: maximizing the minimum finds the point nearest to
// the farthest of the c_i.
struct FarthestPoint {
  static constexpr int kDim = 3;
  std::array<Vector3d, 3> c;
  int NumFunctions() const { return 3; }
  void Values(const Vector3d& x, double* f) const {
    for (int i = 0; i < 3; ++i) f[i] = -(x - c[i]).squaredNorm();
  }
  void Gradients(const Vector3d& x, const int* which, int count, Vector3d* g) const {
    for (int k = 0; k < count; ++k) g[k] = -2.0 * (x - c[which[k]]);
  }
};

}  // namespace

TEST_CASE("affine subspace: chained gradients equal finite differences", "[subspace]") {
  const FarthestPoint p{{Vector3d(-1, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 2, 0)}};
  const Vector3d origin(0.3, -0.2, 1.0);
  Eigen::Matrix<double, 3, 2> basis;
  basis.col(0) = Vector3d(1, 1, 0).normalized();
  basis.col(1) = Vector3d(0, 0.6, 0.8);
  std::vector<Vector3d> scratch;
  const tetopt::minimax::AffineSubspace<FarthestPoint, 2> s(p, origin, basis, scratch);
  const Eigen::Vector2d u(0.4, -0.7);
  const int which[3] = {0, 1, 2};
  Eigen::Vector2d g[3];
  s.Gradients(u, which, 3, g);
  const double h = 1e-6;
  for (int d = 0; d < 2; ++d) {
    Eigen::Vector2d up = u, down = u;
    up[d] += h;
    down[d] -= h;
    double fu[3], fd[3];
    s.Values(up, fu);
    s.Values(down, fd);
    for (int i = 0; i < 3; ++i) CHECK(g[i][d] == Approx((fu[i] - fd[i]) / (2 * h)).epsilon(1e-7));
  }
  CHECK((s.Point(u) - (origin + basis * u)).norm() == 0.0);
}

TEST_CASE("affine subspace: the solver finds the optimum in a plane and on a line", "[subspace]") {
  // In the plane z = 1 the optimum is the circumcentre (0, 0.75) of the
  // acute triangle's projection.
  const FarthestPoint p{{Vector3d(-1, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 2, 0)}};
  std::vector<Vector3d> scratch;
  {
    const Vector3d origin(0.5, 0.5, 1.0);
    Eigen::Matrix<double, 3, 2> basis;
    basis << 1, 0, 0, 1, 0, 0;
    const tetopt::minimax::AffineSubspace<FarthestPoint, 2> s(p, origin, basis, scratch);
    tetopt::minimax::Solver<tetopt::minimax::AffineSubspace<FarthestPoint, 2>> solver;
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
    const auto summary = solver.Solve(s, u);
    CHECK(summary.final_value > summary.initial_value);
    const Vector3d x = s.Point(u);
    CHECK(x.x() == Approx(0.0).margin(1e-6));
    CHECK(x.y() == Approx(0.75).margin(1e-6));
    CHECK(x.z() == 1.0);  // never leaves the plane
  }
  {
    // On the line y = 0, z = 0 the farthest point is (0, 2, 0) everywhere: the optimum is x = 0.
    const Vector3d origin(0.7, 0.0, 0.0);
    const Vector3d direction(1, 0, 0);
    const tetopt::minimax::AffineSubspace<FarthestPoint, 1> s(p, origin, direction, scratch);
    tetopt::minimax::Solver<tetopt::minimax::AffineSubspace<FarthestPoint, 1>> solver;
    Eigen::Matrix<double, 1, 1> u = Eigen::Matrix<double, 1, 1>::Zero();
    solver.Solve(s, u);
    const Vector3d x = s.Point(u);
    CHECK(x.x() == Approx(0.0).margin(1e-6));
    CHECK(x.y() == 0.0);
    CHECK(x.z() == 0.0);
  }
}
