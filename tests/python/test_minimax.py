"""tetopt.minimax.minimize_max on the seven public problems of the minimax
issue (issue 3), to the accuracy the C++ known-answer test holds the solver
to (and, with method="quasi-newton", to issue 18's 1e-6), and its handling
of sizes and bad callbacks."""
import math

import numpy as np
import pytest

from tetopt import minimax

# The C++ suite's kKnownAnswerTolerance (tests/minimax/known_answers_test.cpp).
TOLERANCE = 2e-7


def cb2(x):
    a, b = x
    f = [a * a + b ** 4, (2 - a) ** 2 + (2 - b) ** 2, 2 * math.exp(b - a)]
    g = [[2 * a, 4 * b ** 3], [-2 * (2 - a), -2 * (2 - b)], [-2 * math.exp(b - a), 2 * math.exp(b - a)]]
    return f, g


def cb3(x):
    a, b = x
    f = [a ** 4 + b * b, (2 - a) ** 2 + (2 - b) ** 2, 2 * math.exp(b - a)]
    g = [[4 * a ** 3, 2 * b], [-2 * (2 - a), -2 * (2 - b)], [-2 * math.exp(b - a), 2 * math.exp(b - a)]]
    return f, g


def dem(x):
    a, b = x
    return [5 * a + b, -5 * a + b, a * a + b * b + 4 * b], [[5, 1], [-5, 1], [2 * a, 2 * b + 4]]


def ql(x):
    a, b = x
    s = a * a + b * b
    f = [s, s + 10 * (-4 * a - b + 4), s + 10 * (-a - 2 * b + 6)]
    g = [[2 * a, 2 * b], [2 * a - 40, 2 * b - 10], [2 * a - 10, 2 * b - 20]]
    return f, g


def lq(x):
    a, b = x
    return [-a - b, -a - b + a * a + b * b - 1], [[-1, -1], [-1 + 2 * a, -1 + 2 * b]]


def mifflin1(x):
    a, b = x
    return [-a, -a + 20 * (a * a + b * b - 1)], [[-1, 0], [-1 + 40 * a, 40 * b]]


def rosen_suzuki(x):
    x1, x2, x3, x4 = x
    f1 = x1 * x1 + x2 * x2 + 2 * x3 * x3 + x4 * x4 - 5 * x1 - 5 * x2 - 21 * x3 + 7 * x4
    g1 = np.array([2 * x1 - 5, 2 * x2 - 5, 4 * x3 - 21, 2 * x4 + 7])
    c2 = x1 * x1 + x2 * x2 + x3 * x3 + x4 * x4 + x1 - x2 + x3 - x4 - 8
    d2 = np.array([2 * x1 + 1, 2 * x2 - 1, 2 * x3 + 1, 2 * x4 - 1])
    c3 = x1 * x1 + 2 * x2 * x2 + x3 * x3 + 2 * x4 * x4 - x1 - x4 - 10
    d3 = np.array([2 * x1 - 1, 4 * x2, 2 * x3, 4 * x4 - 1])
    c4 = x1 * x1 + x2 * x2 + x3 * x3 + 2 * x1 - x2 - x4 - 5
    d4 = np.array([2 * x1 + 2, 2 * x2 - 1, 2 * x3, -1])
    return [f1, f1 + 10 * c2, f1 + 10 * c3, f1 + 10 * c4], [g1, g1 + 10 * d2, g1 + 10 * d3, g1 + 10 * d4]


PROBLEMS = {
    "CB2": (cb2, [2, 2], 1.9522245),
    "CB3": (cb3, [2, 2], 2.0),
    "DEM": (dem, [1, 1], -3.0),
    "QL": (ql, [-1, 5], 7.2),
    "LQ": (lq, [-0.5, -0.5], -math.sqrt(2)),
    "Mifflin1": (mifflin1, [0.8, 0.6], -1.0),
    "Rosen-Suzuki": (rosen_suzuki, [0, 0, 0, 0], -44.0),
}


def split(problem):
    return (lambda x: np.array(problem(x)[0], dtype=float)), (lambda x: np.array(problem(x)[1], dtype=float))


@pytest.mark.parametrize("name", sorted(PROBLEMS))
def test_public_problems_quasi_newton(name):
    """The SQP mode to issue 18's accuracy, in fewer calls of fun."""
    problem, x0, optimum = PROBLEMS[name]
    fun, jac = split(problem)
    res = minimax.minimize_max(fun, jac, x0, method="quasi-newton")
    assert abs(res.fun - optimum) <= 1e-6 * max(1.0, abs(optimum)), res
    assert res.nfev <= minimax.minimize_max(fun, jac, x0).nfev


@pytest.mark.parametrize("name", sorted(PROBLEMS))
def test_public_problems(name):
    problem, x0, optimum = PROBLEMS[name]
    fun, jac = split(problem)
    res = minimax.minimize_max(fun, jac, x0)
    # Mifflin1 ends at the iteration limit, 6e-8 from F* (as in the C++ test).
    assert res.message in ("kuhn_tucker", "small_improvement", "step_too_small", "max_iterations")
    assert abs(res.fun - optimum) <= TOLERANCE * max(1.0, abs(optimum)), res
    assert res.fun == pytest.approx(max(fun(res.x)), abs=0)
    assert res.nfev >= res.nit and res.njev >= 1
    assert res.x.shape == (len(x0),)


def test_finite_difference_check_of_the_python_gradients():
    rng = np.random.default_rng(3)
    for name, (problem, x0, _) in PROBLEMS.items():
        fun, jac = split(problem)
        x = np.asarray(x0, float) + 0.1 * rng.standard_normal(len(x0))
        h = 1e-6
        fd = np.array([(fun(x + h * e) - fun(x - h * e)) / (2 * h) for e in np.eye(len(x))]).T
        assert np.allclose(fd, jac(x), rtol=1e-5, atol=1e-5), name


@pytest.mark.parametrize("n", [1, 7, 50, 128])
def test_any_dimension_up_to_128(n):
    c = np.linspace(-1.0, 2.0, n)
    fun = lambda x: np.concatenate([x - c, c - x])
    jac = lambda x: np.vstack([np.eye(n), -np.eye(n)])
    res = minimax.minimize_max(fun, jac, np.zeros(n))
    assert res.padded_dimension >= n
    assert res.fun <= 1e-9 and np.allclose(res.x, c, atol=1e-9)


def test_bad_calls_raise():
    fun, jac = split(cb2)
    with pytest.raises(ValueError, match="up to 128"):
        minimax.minimize_max(lambda x: x, lambda x: np.eye(len(x)), np.zeros(129))
    with pytest.raises(ValueError, match="shape"):
        minimax.minimize_max(fun, lambda x: np.zeros((3, 3)), [2, 2])
    class Shrinking:  # three values at the start, two after
        calls = 0

        def __call__(self, x):
            self.calls += 1
            return fun(x) if self.calls == 1 else fun(x)[:2]

    with pytest.raises(ValueError, match="returned 2 values, and 3 at the start"):
        minimax.minimize_max(Shrinking(), jac, [2, 2])
    with pytest.raises(ValueError, match="unknown method"):
        minimax.minimize_max(fun, jac, [2, 2], method="newton")
    with pytest.raises(ValueError, match="method must be"):
        minimax._tetopt._minimize_max(fun, jac, [2.0, 2.0], {"method": "newton"})  # the binding's own check
    with pytest.raises(TypeError, match="unexpected option 'tolerance'"):
        minimax.minimize_max(fun, jac, [2, 2], tolerance=1.0)
    with pytest.raises(ZeroDivisionError):
        minimax.minimize_max(lambda x: np.array([1 / 0]), jac, [2, 2])
    with pytest.raises(ValueError, match="1-D"):
        minimax.minimize_max(fun, jac, [[2, 2]])


def test_infeasible_points_are_halved_away():
    # The fence x0 <= 1.5, as NaN values: CB2's optimum (1.139, 0.899) lies inside.
    fun, jac = split(cb2)
    fenced = lambda x: fun(x) if x[0] <= 1.5 else np.full(3, np.nan)
    res = minimax.minimize_max(fenced, jac, [1.0, 1.0])
    assert abs(res.fun - 1.9522245) <= 1e-6
    assert minimax.minimize_max(fenced, jac, [2.0, 2.0]).message == "infeasible_start"
