// Minimax test problems of Luksan and Vlcek, "Test Problems for Nonsmooth
// Unconstrained and Linearly Constrained Optimization", report V-798, ICS AS
// CR, Prague, 2000: section 2 (nonlinear minimax) and two of section 3 that
// are maxima of smooth functions (Gill, MXHILB). Problems already in
// classic_problems.h (CB2, Rosen-Suzuki, Wong 1 and 2, and the section-3
// ones) are not repeated. Where the report minimizes max_i |f_i|, the pieces
// are +f_i and -f_i (2m pieces), so every problem is "minimize max_i f_i".
// kOptimum is the report's F*, to its 8 digits; the solvers never see it.
//
// Each problem has kName, kOptimum, Start(), NumFunctions() and
// Piece(x, i, gradient), as in classic_problems.h.
#pragma once

#include <array>
#include <cmath>
#include <tuple>

#include <Eigen/Core>

#include "tests/minimax/classic_problems.h"

namespace tetopt::minimax::test {

/// max_i |r_i| as the 2 m pieces +r_i, -r_i, for a Derived that defines
/// kResiduals and Residual(x, i, gradient).
template <typename Derived, int N>
struct AbsPieces : PieceProblem<Derived, N> {
  using Vector = Eigen::Matrix<double, N, 1>;
  int NumFunctions() const { return 2 * Derived::kResiduals; }
  double Piece(const Vector& x, int k, Vector* g) const {
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    const double r = static_cast<const Derived&>(*this).Residual(x, k / 2, g);
    if (g) *g *= sign;
    return sign * r;
  }
};

/// 2.2 WF (Wong-Fun): n = 2, m = 3.
struct Wf : PieceProblem<Wf, 2> {
  static constexpr const char* kName = "WF";
  static constexpr double kOptimum = 0.0;
  static Vector Start() { return Vector(3.0, 1.0); }
  int NumFunctions() const { return 3; }
  double Piece(const Vector& x, int i, Vector* g) const {
    const double a = 10 * x[0] / (x[0] + 0.1);
    const double da = 1.0 / ((x[0] + 0.1) * (x[0] + 0.1));
    const double b = 2 * x[1] * x[1];
    const double s0 = i == 1 ? -1.0 : 1.0;  // sign of x1
    const double sa = i == 2 ? -1.0 : 1.0;  // sign of a
    if (g) *g << 0.5 * (s0 + sa * da), 2 * x[1];
    return 0.5 * (s0 * x[0] + sa * a + b);
  }
};

/// 2.3 SPIRAL: n = 2, m = 2; the optimum x = 0 is at the centre of the spiral.
struct Spiral : PieceProblem<Spiral, 2> {
  static constexpr const char* kName = "SPIRAL";
  static constexpr double kOptimum = 0.0;
  static Vector Start() { return Vector(1.41831, -4.79462); }
  int NumFunctions() const { return 2; }
  double Piece(const Vector& x, int i, Vector* g) const {
    const double r2 = x.squaredNorm();
    const double r = std::sqrt(r2);
    const Vector dr = r > 0.0 ? Vector(x / r) : Vector::Zero();
    const double c = std::cos(r), s = std::sin(r);
    // i = 0: x1 - r cos r; i = 1: x2 - r sin r.
    const double w = i == 0 ? x[0] - r * c : x[1] - r * s;
    const double dw_dr = i == 0 ? -(c - r * s) : -(s + r * c);
    if (g) *g = 2 * w * (Vector::Unit(i) + dw_dr * dr) + 0.01 * x;
    return w * w + 0.005 * r2;
  }
};

/// 2.4 EVD52: n = 3, m = 6.
struct Evd52 : PieceProblem<Evd52, 3> {
  static constexpr const char* kName = "EVD52";
  static constexpr double kOptimum = 3.5997193;
  static Vector Start() { return Vector(1.0, 1.0, 1.0); }
  int NumFunctions() const { return 6; }
  double Piece(const Vector& x, int i, Vector* g) const {
    switch (i) {
      case 0:
        if (g) *g = 2 * x;
        return x.squaredNorm() - 1;
      case 1:
        if (g) *g << 2 * x[0], 2 * x[1], 2 * (x[2] - 2);
        return x[0] * x[0] + x[1] * x[1] + (x[2] - 2) * (x[2] - 2);
      case 2:
        if (g) *g << 1, 1, 1;
        return x[0] + x[1] + x[2] - 1;
      case 3:
        if (g) *g << 1, 1, -1;
        return x[0] + x[1] - x[2] + 1;
      case 4: {
        const double w = 5 * x[2] - x[0] + 1;
        if (g) *g << 2 * (3 * x[0] * x[0] - 2 * w), 12 * x[1], 20 * w;
        return 2 * (x[0] * x[0] * x[0] + 3 * x[1] * x[1] + w * w);
      }
      default:
        if (g) *g << 2 * x[0], 0, -9;
        return x[0] * x[0] - 9 * x[2];
    }
  }
};

/// 2.6 Polak 6: Rosen-Suzuki in y = (x1 - (x4 + 1)^4, y1... see below).
/// y1 = x1 - (x4 + 1)^4, y2 = x2 - y1^4, y3 = x3, y4 = x4.
struct Polak6 : PieceProblem<Polak6, 4> {
  static constexpr const char* kName = "Polak6";
  static constexpr double kOptimum = -44.0;
  static Vector Start() { return Vector::Zero(); }
  int NumFunctions() const { return 4; }
  double Piece(const Vector& x, int i, Vector* g) const {
    const double a = x[3] + 1;
    const double y1 = x[0] - a * a * a * a;
    const double y2 = x[1] - y1 * y1 * y1 * y1;
    const Vector y(y1, y2, x[2], x[3]);
    Vector gy;
    const double f = rosen_.Piece(y, i, g ? &gy : nullptr);
    if (g) {
      // Chain rule: dy1/dx = (1, 0, 0, -4 a^3), dy2/dx = e2 - 4 y1^3 dy1/dx.
      const Vector dy1(1, 0, 0, -4 * a * a * a);
      const Vector dy2 = Vector::Unit(1) - 4 * y1 * y1 * y1 * dy1;
      *g = gy[0] * dy1 + gy[1] * dy2 + gy[2] * Vector::Unit(2) + gy[3] * Vector::Unit(3);
    }
    return f;
  }

 private:
  RosenSuzuki rosen_;
};

/// 2.7 PBC3: n = 3, 21 residuals.
struct Pbc3 : AbsPieces<Pbc3, 3> {
  static constexpr const char* kName = "PBC3";
  static constexpr double kOptimum = 0.42021427e-2;
  static constexpr int kResiduals = 21;
  static Vector Start() { return Vector(1.0, 1.0, 1.0); }
  double Residual(const Vector& x, int i, Vector* g) const {
    const double t = 10.0 * i / 20.0;
    const double y = 0.15 * std::exp(-t) + std::exp(-5 * t) / 52 -
                     std::exp(-2 * t) * (3 * std::sin(2 * t) + 11 * std::cos(2 * t)) / 65;
    const double e = std::exp(-x[0] * t), s = std::sin(x[1] * t), c = std::cos(x[1] * t);
    if (g) *g << -t * x[2] * e * s / x[1], x[2] * e * (t * c * x[1] - s) / (x[1] * x[1]), e * s / x[1];
    return x[2] / x[1] * e * s - y;
  }
};

/// 2.8 Bard: n = 3, 15 residuals.
struct Bard : AbsPieces<Bard, 3> {
  static constexpr const char* kName = "Bard";
  static constexpr double kOptimum = 0.50816327e-1;
  static constexpr int kResiduals = 15;
  static Vector Start() { return Vector(1.0, 1.0, 1.0); }
  double Residual(const Vector& x, int i, Vector* g) const {
    static constexpr std::array<double, 15> kY = {0.14, 0.18, 0.22, 0.25, 0.29, 0.32, 0.35, 0.39,
                                                  0.37, 0.58, 0.73, 0.96, 1.34, 2.10, 4.39};
    const double u = i + 1, v = 15 - i, w = std::min(u, v);
    const double d = v * x[1] + w * x[2];
    if (g) *g << -1, u * v / (d * d), u * w / (d * d);
    return kY[i] - x[0] - u / d;
  }
};

/// 2.9 Kowalik-Osborne: n = 4, 11 residuals.
struct KowalikOsborne : AbsPieces<KowalikOsborne, 4> {
  static constexpr const char* kName = "Kowalik-Osborne";
  static constexpr double kOptimum = 0.80843684e-2;
  static constexpr int kResiduals = 11;
  static Vector Start() { return Vector(0.25, 0.39, 0.415, 0.39); }
  double Residual(const Vector& x, int i, Vector* g) const {
    static constexpr std::array<double, 11> kY = {0.1957, 0.1947, 0.1735, 0.1600, 0.0844, 0.0627,
                                                  0.0456, 0.0342, 0.0323, 0.0235, 0.0246};
    static constexpr std::array<double, 11> kU = {4.0,   2.0,   1.0,    0.5,    0.25,  0.167,
                                                  0.125, 0.1,   0.0833, 0.0714, 0.0625};
    const double t = kU[i];
    const double num = t * (t + x[1]), den = t * t + x[2] * t + x[3];
    if (g) *g << -num / den, -x[0] * t / den, x[0] * num * t / (den * den), x[0] * num / (den * den);
    return kY[i] - x[0] * num / den;
  }
};

/// 2.10 Davidon 2: n = 4, 20 residuals (sums of squares, so never negative).
struct Davidon2 : AbsPieces<Davidon2, 4> {
  static constexpr const char* kName = "Davidon2";
  static constexpr double kOptimum = 115.70644;
  static constexpr int kResiduals = 20;
  static Vector Start() { return Vector(25.0, 5.0, -5.0, -1.0); }
  double Residual(const Vector& x, int i, Vector* g) const {
    const double t = 0.2 * (i + 1);
    const double a = x[0] + x[1] * t - std::exp(t);
    const double b = x[2] + x[3] * std::sin(t) - std::cos(t);
    if (g) *g << 2 * a, 2 * a * t, 2 * b, 2 * b * std::sin(t);
    return a * a + b * b;
  }
};

/// 2.11 OET5: n = 4, 21 residuals (sqrt(t) by x4 - (x1 t^2 + x2 t + x3)^2).
struct Oet5 : AbsPieces<Oet5, 4> {
  static constexpr const char* kName = "OET5";
  static constexpr double kOptimum = 0.26359735e-2;
  static constexpr int kResiduals = 21;
  static Vector Start() { return Vector(1.0, 1.0, 1.0, 1.0); }
  double Residual(const Vector& x, int i, Vector* g) const {
    const double t = 0.75 * i / 20.0 + 0.25;
    const double p = (x[0] * t + x[1]) * t + x[2];
    if (g) *g << -2 * p * t * t, -2 * p * t, -2 * p, 1;
    return x[3] - p * p - std::sqrt(t);
  }
};

/// 2.12 OET6: n = 4, 21 residuals (1 / (1 + t) by two exponentials).
struct Oet6 : AbsPieces<Oet6, 4> {
  static constexpr const char* kName = "OET6";
  static constexpr double kOptimum = 0.20160753e-2;
  static constexpr int kResiduals = 21;
  static Vector Start() { return Vector(1.0, 1.0, -3.0, -1.0); }
  double Residual(const Vector& x, int i, Vector* g) const {
    const double t = i / 20.0 - 0.5;
    const double e3 = std::exp(x[2] * t), e4 = std::exp(x[3] * t);
    if (g) *g << e3, e4, x[0] * t * e3, x[1] * t * e4;
    return x[0] * e3 + x[1] * e4 - 1.0 / (1.0 + t);
  }
};

/// 2.14 EXP: n = 5, 21 residuals (exp(t) by a rational function).
struct Exp : AbsPieces<Exp, 5> {
  static constexpr const char* kName = "EXP";
  static constexpr double kOptimum = 0.12237125e-3;
  static constexpr int kResiduals = 21;
  static Vector Start() { return (Vector() << 0.5, 0, 0, 0, 0).finished(); }
  double Residual(const Vector& x, int i, Vector* g) const {
    const double t = 0.1 * i - 1.0;
    const double num = x[0] + t * x[1];
    const double den = 1.0 + t * (x[2] + t * (x[3] + t * x[4]));
    const double q = num / (den * den);
    if (g) *g << 1 / den, t / den, -q * t, -q * t * t, -q * t * t * t;
    return num / den - std::exp(t);
  }
};

/// 2.15 PBC1: n = 5, 30 residuals.
struct Pbc1 : AbsPieces<Pbc1, 5> {
  static constexpr const char* kName = "PBC1";
  static constexpr double kOptimum = 0.22340496e-1;
  static constexpr int kResiduals = 30;
  static Vector Start() { return (Vector() << 0, -1, 10, 1, 10).finished(); }
  double Residual(const Vector& x, int i, Vector* g) const {
    const double t = 2.0 * i / 29.0 - 1.0;
    const double s = 8 * t;
    const double y = std::sqrt((s - 1) * (s - 1) + 1) * std::atan(s) / s;
    const double num = x[0] + t * (x[1] + t * x[2]);
    const double den = 1.0 + t * (x[3] + t * x[4]);
    const double q = num / (den * den);
    if (g) *g << 1 / den, t / den, t * t / den, -q * t, -q * t * t;
    return num / den - y;
  }
};

/// 2.16 EVD61: n = 6, 51 residuals.
struct Evd61 : AbsPieces<Evd61, 6> {
  static constexpr const char* kName = "EVD61";
  static constexpr double kOptimum = 0.34904926e-1;
  static constexpr int kResiduals = 51;
  static Vector Start() { return (Vector() << 2, 2, 7, 0, -2, 1).finished(); }
  double Residual(const Vector& x, int i, Vector* g) const {
    const double t = 0.1 * i;
    const double y = 0.5 * std::exp(-t) - std::exp(-2 * t) + 0.5 * std::exp(-3 * t) +
                     1.5 * std::exp(-1.5 * t) * std::sin(7 * t) +
                     std::exp(-2.5 * t) * std::sin(5 * t);
    const double e = std::exp(-x[1] * t), c = std::cos(x[2] * t + x[3]),
                 s = std::sin(x[2] * t + x[3]), e6 = std::exp(-x[5] * t);
    if (g) *g << e * c, -t * x[0] * e * c, -t * x[0] * e * s, -x[0] * e * s, e6, -t * x[4] * e6;
    return x[0] * e * c + x[4] * e6 - y;
  }
};

/// 2.22 Polak 2: n = 10, m = 2; F* = e^4.
struct Polak2 : PieceProblem<Polak2, 10> {
  static constexpr const char* kName = "Polak2";
  static constexpr double kOptimum = 54.598150;
  static Vector Start() {
    Vector x = Vector::Constant(0.1);
    x[0] = 100.0;
    return x;
  }
  int NumFunctions() const { return 2; }
  double Piece(const Vector& x, int i, Vector* g) const {
    Vector z = x;
    z[1] += i == 0 ? 2.0 : -2.0;
    Vector w = Vector::Ones();
    w[0] = 1e-8;
    w[3] = 4.0;
    const double f = std::exp(z.dot(w.cwiseProduct(z)));
    if (g) *g = 2 * f * w.cwiseProduct(z);
    return f;
  }
};

/// 2.23 Polak 3: n = 11, m = 10.
struct Polak3 : PieceProblem<Polak3, 11> {
  static constexpr const char* kName = "Polak3";
  static constexpr double kOptimum = 261.08258;
  static Vector Start() { return Vector::Ones(); }
  int NumFunctions() const { return 10; }
  double Piece(const Vector& x, int k, Vector* g) const {
    double f = 0.0;
    for (int i = 0; i < 11; ++i) {
      // Report indices i = 1..11, k = 1..10: weight i + k - 1, shift sin(2i + k - 3).
      const double weight = i + k + 1;
      const double z = x[i] - std::sin(2.0 * (i + 1) + (k + 1) - 3);
      const double e = weight * std::exp(z * z);
      f += e;
      if (g) (*g)[i] = 2 * z * e;
    }
    return f;
  }
};

/// 2.24 Watson: n = 20, 31 residuals.
struct Watson : AbsPieces<Watson, 20> {
  static constexpr const char* kName = "Watson";
  static constexpr double kOptimum = 0.14743027e-7;
  static constexpr int kResiduals = 31;
  static Vector Start() { return Vector::Zero(); }
  double Residual(const Vector& x, int i, Vector* g) const {
    if (i == 0) {
      if (g) *g = Vector::Unit(0);
      return x[0];
    }
    if (i == 1) {
      if (g) *g = Vector::Unit(1) - 2 * x[0] * Vector::Unit(0);
      return x[1] - x[0] * x[0] - 1;
    }
    const double t = (i - 1) / 29.0;
    // a = sum_{j>=2} (j-1) x_j t^(j-2), b = sum_j x_j t^(j-1) (report indices).
    double a = 0.0, b = 0.0, power = 1.0;  // power = t^(j-1) for 0-based j
    Vector db;
    for (int j = 0; j < 20; ++j) {
      db[j] = power;
      b += x[j] * power;
      power *= t;
    }
    Vector da = Vector::Zero();
    power = 1.0;  // t^(j-1) for 0-based j >= 1
    for (int j = 1; j < 20; ++j) {
      da[j] = j * power;
      a += j * x[j] * power;
      power *= t;
    }
    if (g) *g = da - 2 * b * db;
    return a - b * b - 1;
  }
};

/// 2.25 Osborne 2: n = 11, 65 residuals (sum of four exponentials).
struct Osborne2 : AbsPieces<Osborne2, 11> {
  static constexpr const char* kName = "Osborne2";
  static constexpr double kOptimum = 0.48027401e-1;
  static constexpr int kResiduals = 65;
  static Vector Start() {
    return (Vector() << 1.3, 0.65, 0.65, 0.7, 0.6, 3, 5, 7, 2, 4.5, 5.5).finished();
  }
  double Residual(const Vector& x, int i, Vector* g) const {
    static constexpr std::array<double, 65> kY = {
        1.366, 1.191, 1.112, 1.013, 0.991, 0.885, 0.831, 0.847, 0.786, 0.725, 0.746, 0.679, 0.608,
        0.655, 0.616, 0.606, 0.602, 0.626, 0.651, 0.724, 0.649, 0.649, 0.694, 0.644, 0.624, 0.661,
        0.612, 0.558, 0.553, 0.495, 0.500, 0.423, 0.395, 0.375, 0.372, 0.391, 0.396, 0.405, 0.428,
        0.429, 0.523, 0.562, 0.607, 0.653, 0.672, 0.708, 0.633, 0.668, 0.645, 0.632, 0.591, 0.559,
        0.597, 0.625, 0.739, 0.710, 0.729, 0.720, 0.636, 0.581, 0.428, 0.292, 0.162, 0.098, 0.054};
    const double t = 0.1 * i;
    const double e1 = std::exp(-x[4] * t);
    double r = kY[i] - x[0] * e1;
    if (g) {
      g->setZero();
      (*g)[0] = -e1;
      (*g)[4] = x[0] * t * e1;
    }
    for (int k = 0; k < 3; ++k) {
      const double u = t - x[8 + k];
      const double e = std::exp(-x[5 + k] * u * u);
      r -= x[1 + k] * e;
      if (g) {
        (*g)[1 + k] = -e;
        (*g)[5 + k] = x[1 + k] * u * u * e;
        (*g)[8 + k] = -2 * x[1 + k] * x[5 + k] * u * e;
      }
    }
    return r;
  }
};

/// 3.17 Gill: the largest of a penalty function, Watson's sum of squares
/// and the extended Rosenbrock function, n = 10.
struct Gill : PieceProblem<Gill, 10> {
  static constexpr const char* kName = "Gill";
  static constexpr double kOptimum = 9.7857721;
  static Vector Start() { return Vector::Constant(-0.1); }
  int NumFunctions() const { return 3; }
  double Piece(const Vector& x, int i, Vector* g) const {
    if (i == 0) {
      const double s = x.squaredNorm() - 0.25;
      if (g) *g = 2 * (x - Vector::Ones()) + 0.004 * s * x;
      return (x - Vector::Ones()).squaredNorm() + 1e-3 * s * s;
    }
    if (i == 1) {
      double f = 0.0;
      if (g) g->setZero();
      for (int k = 2; k <= 30; ++k) {
        const double t = (k - 1) / 29.0;
        double a = 0.0, b = 0.0, power = 1.0;
        Vector dr;
        for (int j = 0; j < 10; ++j) {  // power = t^j
          b += x[j] * power;
          dr[j] = 0.0;
          power *= t;
        }
        power = 1.0;
        for (int j = 1; j < 10; ++j) {  // power = t^(j-1)
          a += j * x[j] * power;
          dr[j] = j * power;
          power *= t;
        }
        const double r = a - b * b - 1;
        f += r * r;
        if (g) {
          power = 1.0;
          for (int j = 0; j < 10; ++j) {
            dr[j] -= 2 * b * power;
            power *= t;
          }
          *g += 2 * r * dr;
        }
      }
      const double q = x[1] - x[0] * x[0] - 1;
      if (g) {
        (*g)[0] += 2 * x[0] - 4 * x[0] * q;
        (*g)[1] += 2 * q;
      }
      return f + x[0] * x[0] + q * q;
    }
    double f = 0.0;
    if (g) g->setZero();
    for (int j = 1; j < 10; ++j) {
      const double w = x[j] - x[j - 1] * x[j - 1];
      f += 100 * w * w + (1 - x[j]) * (1 - x[j]);
      if (g) {
        (*g)[j] += 200 * w - 2 * (1 - x[j]);
        (*g)[j - 1] -= 400 * x[j - 1] * w;
      }
    }
    return f;
  }
};

/// 3.23 MXHILB: max_i |sum_j x_j / (i + j - 1)| with the 50 x 50 Hilbert
/// matrix: badly conditioned, F* = 0 at x = 0.
struct Mxhilb : AbsPieces<Mxhilb, 50> {
  static constexpr const char* kName = "MXHILB";
  static constexpr double kOptimum = 0.0;
  static constexpr int kResiduals = 50;
  static Vector Start() { return Vector::Ones(); }
  double Residual(const Vector& x, int i, Vector* g) const {
    double r = 0.0;
    for (int j = 0; j < 50; ++j) {
      const double h = 1.0 / (i + j + 1);
      r += h * x[j];
      if (g) (*g)[j] = h;
    }
    return r;
  }
};

/// The V-798 problems implemented here.
using LuksanVlcekProblems =
    std::tuple<Wf, Spiral, Evd52, Polak6, Pbc3, Bard, KowalikOsborne, Davidon2, Oet5, Oet6, Exp,
               Pbc1, Evd61, Polak2, Polak3, Watson, Osborne2, Gill, Mxhilb>;

}  // namespace tetopt::minimax::test
