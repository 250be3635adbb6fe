// tetopt.minimax.minimize_max: the minimax solver templates on Python
// functions. The solver's dimension is fixed at compile time, so the call
// dispatches to the smallest instantiated size N >= n (kSizes) and pads x
// with N - n coordinates that no function depends on: their gradients are
// zero, so the direction, the steps and the stopping tests are those of the
// n-dimensional problem.
//
// Python's fun and jac are called with the GIL held. The solver asks for
// values at each trial point and for a few gradients at accepted points;
// jac is called at most once per point (its rows are cached), and fun once
// per point (the start's values are reused).
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "minimax/minimize_max.h"
#include "minimax/options.h"
#include "python/bindings.h"

namespace tetopt::python {
namespace {

namespace py = pybind11;

/// minimize max_i fun(x)_i, with jac(x) the (m, n) matrix of gradients, as
/// a minimax::Problem of dimension N >= n.
template <int N>
class PythonMaxProblem {
 public:
  static constexpr int kDim = N;
  using Vector = Eigen::Matrix<double, N, 1>;

  PythonMaxProblem(py::object fun, py::object jac, int n) : fun_(std::move(fun)), jac_(std::move(jac)), n_(n) {}

  /// Calls fun at x to learn m; the values are kept for the solver's first call.
  void Start(const Vector& x) {
    const py::array_t<double> f = CallFun(x);
    m_ = static_cast<int>(f.shape(0));
    if (m_ < 1) throw py::value_error("fun(x) returned no values");
    Keep(x, f);
  }

  int NumFunctions() const { return m_; }

  void Values(const Vector& x, double* f) const {
    if (!(values_valid_ && x == values_x_)) {
      const py::array_t<double> a = CallFun(x);
      if (a.shape(0) != m_)
        throw py::value_error("fun(x) returned " + std::to_string(a.shape(0)) + " values, and " +
                              std::to_string(m_) + " at the start");
      Keep(x, a);
    }
    for (int i = 0; i < m_; ++i) f[i] = values_[i];
  }

  void Gradients(const Vector& x, const int* which, int count, Vector* g) const {
    if (!(jac_valid_ && x == jac_x_)) {
      const py::object r = jac_(Head(x));
      const auto a = py::array_t<double, py::array::forcecast>::ensure(r);
      if (!a || a.ndim() != 2 || a.shape(0) != m_ || a.shape(1) != n_)
        throw py::value_error("jac(x) must return an array of shape (" + std::to_string(m_) + ", " +
                              std::to_string(n_) + ")");
      const auto u = a.unchecked<2>();
      jacobian_.resize(static_cast<std::size_t>(m_) * n_);
      for (int i = 0; i < m_; ++i)
        for (int j = 0; j < n_; ++j) jacobian_[static_cast<std::size_t>(i) * n_ + j] = u(i, j);
      jac_x_ = x;
      jac_valid_ = true;
      ++jacobian_calls_;
    }
    for (int k = 0; k < count; ++k) {
      g[k].setZero();
      for (int j = 0; j < n_; ++j) g[k][j] = jacobian_[static_cast<std::size_t>(which[k]) * n_ + j];
    }
  }

  int function_calls() const { return function_calls_; }
  int jacobian_calls() const { return jacobian_calls_; }

 private:
  py::array_t<double> Head(const Vector& x) const {
    py::array_t<double> a(n_);
    auto w = a.mutable_unchecked<1>();
    for (int j = 0; j < n_; ++j) w(j) = x[j];
    return a;
  }

  py::array_t<double> CallFun(const Vector& x) const {
    const py::object r = fun_(Head(x));
    ++function_calls_;
    auto a = py::array_t<double, py::array::forcecast>::ensure(r);
    if (!a || a.ndim() != 1) throw py::value_error("fun(x) must return a 1-D array of the m values f_i(x)");
    return a;
  }

  void Keep(const Vector& x, const py::array_t<double>& f) const {
    const auto u = f.unchecked<1>();
    values_.resize(static_cast<std::size_t>(u.shape(0)));
    for (py::ssize_t i = 0; i < u.shape(0); ++i) values_[i] = u(i);
    values_x_ = x;
    values_valid_ = true;
  }

  py::object fun_, jac_;
  int n_ = 0;
  int m_ = 0;
  mutable std::vector<double> values_, jacobian_;
  mutable Vector values_x_, jac_x_;
  mutable bool values_valid_ = false, jac_valid_ = false;
  mutable int function_calls_ = 0, jacobian_calls_ = 0;
};

minimax::Options ReadOptions(const py::dict& d) {
  minimax::Options o;
  for (const auto& item : d) {
    const std::string key = py::str(item.first);
    const py::handle v = item.second;
    if (key == "active_tolerance") o.active_tolerance = v.cast<double>();
    else if (key == "max_iterations") o.max_iterations = v.cast<int>();
    else if (key == "min_step") o.min_step = v.cast<double>();
    else if (key == "improvement_tolerance") o.improvement_tolerance = v.cast<double>();
    else if (key == "kkt_tolerance") o.kkt_tolerance = v.cast<double>();
    else if (key == "acceptance_ratio") o.acceptance_ratio = v.cast<double>();
    else if (key == "unbounded_step") o.unbounded_step = v.cast<double>();
    else if (key == "hull_tolerance") o.hull_tolerance = v.cast<double>();
    else if (key == "method") {
      if (!minimax::FromString(v.cast<std::string>(), &o.method))
        throw py::value_error("method must be 'first-order' or 'quasi-newton'");
    } else if (key == "slopes") {
      if (!minimax::FromString(v.cast<std::string>(), &o.slopes))
        throw py::value_error("slopes must be 'analytic' or 'forward_difference'");
    } else {
      throw py::type_error("minimize_max() got an unexpected option '" + key + "'");
    }
  }
  if (o.max_iterations < 0) throw py::value_error("max_iterations must be >= 0");
  return o;
}

template <int N>
py::dict SolveFixed(py::object fun, py::object jac, const std::vector<double>& x0, const minimax::Options& options) {
  const int n = static_cast<int>(x0.size());
  Eigen::Matrix<double, N, 1> x = Eigen::Matrix<double, N, 1>::Zero();
  for (int j = 0; j < n; ++j) x[j] = x0[j];
  PythonMaxProblem<N> problem(std::move(fun), std::move(jac), n);
  problem.Start(x);
  const minimax::Summary s = minimax::Minimize(problem, x, options);
  py::array_t<double> xs(n);
  auto w = xs.mutable_unchecked<1>();
  for (int j = 0; j < n; ++j) w(j) = x[j];
  py::dict r;
  r["x"] = xs;
  r["fun"] = s.final_value;
  r["initial_fun"] = s.initial_value;
  r["nit"] = s.iterations;
  r["nfev"] = problem.function_calls();
  r["njev"] = problem.jacobian_calls();
  r["gradient_evaluations"] = s.gradient_evaluations;
  r["active_set_size"] = s.active_set_size;
  r["status"] = static_cast<int>(s.termination);
  r["message"] = minimax::ToString(s.termination);
  r["success"] = s.termination != minimax::Termination::kMaxIterations &&
                 s.termination != minimax::Termination::kInfeasibleStart;
  r["padded_dimension"] = N;
  return r;
}

// The instantiated sizes, ascending; n above the last is refused.
template <int N, int... Rest>
py::dict Dispatch(py::object fun, py::object jac, const std::vector<double>& x0, const minimax::Options& options) {
  if (static_cast<int>(x0.size()) <= N) return SolveFixed<N>(std::move(fun), std::move(jac), x0, options);
  if constexpr (sizeof...(Rest) > 0) {
    return Dispatch<Rest...>(std::move(fun), std::move(jac), x0, options);
  } else {
    throw py::value_error("minimize_max handles up to " + std::to_string(N) + " variables, got " +
                          std::to_string(x0.size()));
  }
}

}  // namespace

void BindMinimax(py::module_& m) {
  m.def(
      "_minimize_max",
      [](py::object fun, py::object jac, const std::vector<double>& x0, const py::dict& options) {
        if (x0.empty()) throw py::value_error("x0 must hold at least one variable");
        for (double v : x0)
          if (!std::isfinite(v)) throw py::value_error("x0 must be finite");
        return Dispatch<2, 4, 8, 16, 32, 64, 128>(
            std::move(fun), std::move(jac), x0, ReadOptions(options));
      },
      py::arg("fun"), py::arg("jac"), py::arg("x0"), py::arg("options"));
}

}  // namespace tetopt::python
