"""The shared numerics of gaitlab.core: fd, solve, status, section -- each against a hand-checked case."""
from __future__ import annotations

import itertools
import json
import math

import numpy as np
import pytest

from gaitlab.core import fd, solve
from gaitlab.core.status import C_CODES, DESCRIPTION, Status, status


def f(x):
    return np.array([math.sin(x[0]) * x[1], math.exp(x[1]) + x[0] ** 2, x[0] * x[1] ** 3])


def df(x):
    return np.array([[math.cos(x[0]) * x[1], math.sin(x[0])], [2 * x[0], math.exp(x[1])],
                     [x[1] ** 3, 3 * x[0] * x[1] ** 2]])


X = np.array([0.7, -0.4])


@pytest.mark.parametrize("method, h, tol", [(fd.forward, 1e-7, 1e-6), (fd.central, 1e-5, 1e-9),
                                            (fd.richardson, 1e-3, 1e-11)])
def test_jacobians_against_the_analytic_one(method, h, tol):
    # errors: forward O(h), central O(h^2), Richardson O(h^4) (+ rounding eps/h)
    assert np.max(np.abs(method(f, X, h) - df(X))) < tol


def test_per_coordinate_steps_and_bad_steps():
    assert np.allclose(fd.central(f, X, [1e-5, 2e-5]), df(X), atol=1e-8)
    for bad in (0.0, -1e-6, [1e-6, math.nan]):
        with pytest.raises(ValueError, match="finite-difference steps .* must all be finite and > 0"):
            fd.central(f, X, bad)


def test_newton_converges_quadratically_to_sqrt2():
    res = solve.newton(lambda x: x ** 2 - 2.0, [1.0], tol=1e-14)
    assert res.success and abs(res.x[0] - math.sqrt(2)) < 1e-14
    e = [abs(h) for h in res.history if h > 1e-15]
    # quadratic: e_{k+1} ~ C e_k^2 with C = 1/(2 sqrt 2) ~ 0.35 for the residual
    assert all(b < 2 * a * a for a, b in itertools.pairwise(e[1:]))


def test_backtracking_after_a_fresh_jacobian_does_not_stall():
    """atan(x) from 3: the full Newton step and its half both overshoot (|atan| grows); the
    quarter step is accepted.  The old search dropped the fresh Jacobian after the half step,
    recomputed the same one and looped until max_iter."""
    x0 = 3.0
    step = -math.atan(x0) * (1 + x0 ** 2)
    assert abs(math.atan(x0 + step)) > math.atan(x0) and abs(math.atan(x0 + step / 2)) > math.atan(x0)
    assert abs(math.atan(x0 + step / 4)) < math.atan(x0)
    for broyden in (True, False):
        res = solve.newton(lambda x: np.arctan(x), [x0], tol=1e-12, broyden=broyden)
        assert res.success and abs(res.x[0]) < 1e-12 and res.iterations < 15


def test_a_failure_is_reported_never_silent():
    """x^3 - 2x + 2 from 0: no descent path reaches the root -1.769..; every method ends at the
    local minimum of |F| at x = sqrt(2/3), |F| = 2 - (4/3) sqrt(2/3) = 0.9114 (hand-checked)."""
    F = lambda x: x ** 3 - 2 * x + 2
    res = solve.solve(F, [0.0], tol=1e-10)
    assert not res.success and [a.method for a in res.attempts] == list(solve.DEFAULT_CHAIN[:2]) + ["nelder-mead"]
    assert res.residual == pytest.approx(2 - 4 / 3 * math.sqrt(2 / 3), abs=1e-4)
    with pytest.raises(solve.NotConverged, match=r"did not converge: .* residual 9\.11"):
        solve.solve(F, [0.0], tol=1e-10, raise_on_failure=True)
    with pytest.raises(solve.NotConverged, match="not_converged after 3 iterations"):
        solve.newton(lambda x: np.array([math.exp(x[0])]), [0.0], max_iter=3, raise_on_failure=True)


def test_levenberg_marquardt_on_rosenbrock_residuals():
    res = solve.levenberg_marquardt(lambda x: np.array([10 * (x[1] - x[0] ** 2), 1 - x[0]]), [-1.2, 1.0], tol=1e-12)
    assert res.success and np.allclose(res.x, [1.0, 1.0], atol=1e-12)


def test_the_chain_reports_its_path_when_newton_stalls():
    """F = atan(1e5 x): from x = 1 the Newton step is -atan(1e5) (1 + 1e10) / 1e5 = -1.6e5 (atan is
    flat there); only lam < 2 / 1.6e5 = 1.3e-5 < lam_min = 1e-4 would reduce |F|, so Newton stalls
    (and stays at its start); LM's damping grows until its step is short enough: the path names LM."""
    F = lambda x: np.arctan(1e5 * x)
    newt = solve.newton(F, [1.0], broyden=True)
    assert newt.status == Status.STALLED and np.array_equal(newt.x, [1.0])
    res = solve.solve(F, [1.0])
    assert res.success and res.method == "levenberg-marquardt" and abs(res.x[0]) < 1e-15
    assert [(a.method, a.status) for a in res.attempts] == [("newton-broyden", Status.STALLED)]


def test_fixed_point_of_an_unstable_affine_map():
    A, b = np.array([[1.5, 0.2], [0.1, -2.0]]), np.array([0.3, -0.7])
    exact = np.linalg.solve(np.eye(2) - A, b)
    res = solve.fixed_point(lambda x: A @ x + b, [5.0, 5.0], tol=1e-13, jacobian=lambda x: A, line_search=False)
    assert res.success and res.iterations == 1 and np.allclose(res.x, exact, atol=1e-13)
    with pytest.raises(ValueError, match="tolerance -1.0 must be finite and >= 0"):
        solve.newton(lambda x: x, [1.0], tol=-1.0)
    with pytest.raises(ValueError, match="solver chain"):
        solve.solve(lambda x: x, [1.0], chain=("bisection",))


def test_status_is_its_string():
    assert Status.OK == "ok" and json.dumps({"s": Status.DIVERGING}) == '{"s": "diverging"}'
    assert f"{Status.MAX_EVENTS}" == "max_events" and set(DESCRIPTION) == set(Status)
    assert status("terminal") is Status.TERMINAL and status(1) is Status.MAX_EVENTS
    assert sorted(C_CODES) == [0, 1, 2]
    with pytest.raises(ValueError, match="status 'diverged' is not one of"):
        status("diverged")
    with pytest.raises(ValueError, match="C status code 7 is not one of"):
        status(7)
