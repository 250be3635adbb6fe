"""tetopt.minimax: the nonsmooth minimax solver of tetopt's mesh smoothing.

    res = tetopt.minimax.minimize_max(fun, jac, x0)

minimizes F(x) = max_i f_i(x), with fun(x) -> (m,) values and jac(x) ->
(m, n) gradients. method="first-order" is the active-set method of Freitag
and Ollivier-Gooch (the min-norm point of the hull of the active gradients
as the direction); method="quasi-newton" is the solver's SQP mode (a damped
BFGS model of the Lagrangian's curvature in the same QP; docs/MINIMAX.md),
which converges in far fewer evaluations on curved kinks.
The solver is a C++ template of fixed dimension: the call runs the smallest
compiled size N >= n (2, 4, 8, 16, 32, 64 or 128;
res.padded_dimension) with N - n coordinates that no function sees, so any
n up to 128 works and gives the n-dimensional solve.
"""
import numpy as _np

from . import _tetopt

__all__ = ["minimize_max", "OptimizeResult", "METHODS"]

METHODS = ("first-order", "quasi-newton")


class OptimizeResult(dict):
    """The result, as scipy.optimize.OptimizeResult: a dict with attribute access.

    x: the best point; fun: F(x) = max_i f_i(x); initial_fun: F(x0); nit:
    accepted steps; nfev, njev: calls of fun and jac; gradient_evaluations:
    single-function gradients the solver used; status and message: the
    termination (kuhn_tucker, small_improvement, step_too_small,
    max_iterations, infeasible_start); success: not max_iterations nor
    infeasible_start.
    """

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError as e:
            raise AttributeError(name) from e

    def __repr__(self):
        return "OptimizeResult(" + ", ".join(f"{k}={v!r}" for k, v in self.items()) + ")"


def minimize_max(fun, jac, x0, method="first-order", **options):
    """Minimizes max_i fun(x)[i] from x0 (an (n,) array).

    Options (minimax/options.h): active_tolerance, max_iterations, min_step,
    improvement_tolerance, kkt_tolerance, acceptance_ratio, unbounded_step,
    hull_tolerance, slopes ("analytic" or "forward_difference").
    A non-finite value of fun marks a point unusable (the step is halved).
    """
    if method not in METHODS:
        raise ValueError(f"unknown method '{method}' (one of {', '.join(METHODS)})")
    x0 = _np.asarray(x0, dtype=_np.float64)
    if x0.ndim != 1:
        raise ValueError(f"x0 must be a 1-D array, got shape {x0.shape}")
    options = dict(options, method=method.replace("-", "_"))
    return OptimizeResult(_tetopt._minimize_max(fun, jac, x0.tolist(), options))
