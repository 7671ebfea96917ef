"""The one finite-difference Jacobian of the library.

Every return map, fixed-point search and basin of the three models differentiates
a black-box map ``f: R^n -> R^m`` (a simulation) numerically.  The column formula is
written once here, so that every caller gets the same arithmetic (and the same
bytes): central ``(f(x + h e_j) - f(x - h e_j)) / (2 h_j)``, forward
``(f(x + h e_j) - f(x)) / h_j``, and Richardson's extrapolation of two central
differences, ``(4 J(h/2) - J(h)) / 3`` (error O(h^4)).
"""
from __future__ import annotations

from collections.abc import Callable

import numpy as np

Map = Callable[[np.ndarray], np.ndarray]


def _steps(x: np.ndarray, h) -> np.ndarray:
    """One step per coordinate: ``h`` a scalar or a vector of len(x), every entry > 0."""
    steps = np.broadcast_to(np.asarray(h, dtype=float), x.shape)
    if not np.all(steps > 0) or not np.all(np.isfinite(steps)):
        raise ValueError(f"finite-difference steps {steps.tolist()} must all be finite and > 0")
    return steps


def central(f: Map, x, h) -> np.ndarray:
    """Central differences of ``f`` at ``x``: an (m, n) matrix, error O(h^2)."""
    x = np.asarray(x, dtype=float)
    steps = _steps(x, h)
    cols = []
    for j, hj in enumerate(steps):
        e = np.zeros(len(x))
        e[j] = hj
        cols.append((np.asarray(f(x + e), dtype=float) - np.asarray(f(x - e), dtype=float)) / (2 * hj))
    return np.column_stack(cols)


def forward(f: Map, x, h, fx=None) -> np.ndarray:
    """Forward differences of ``f`` at ``x`` (``fx = f(x)`` if already known), error O(h)."""
    x = np.asarray(x, dtype=float)
    steps = _steps(x, h)
    fx = np.asarray(f(x) if fx is None else fx, dtype=float)
    cols = []
    for j, hj in enumerate(steps):
        xj = x.copy()
        xj[j] += hj
        cols.append((np.asarray(f(xj), dtype=float) - fx) / hj)
    return np.column_stack(cols)


def richardson(f: Map, x, h) -> np.ndarray:
    """Central differences at h and h/2, Richardson-extrapolated (error O(h^4))."""
    x = np.asarray(x, dtype=float)
    steps = _steps(x, h)
    return (4 * central(f, x, steps / 2) - central(f, x, steps)) / 3
