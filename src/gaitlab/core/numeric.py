"""Numeric (numpy) functions of a :class:`~gaitlab.core.hybrid.HybridModel`.

Everything here is generated from the symbolic model by ``sympy.lambdify``
with common-subexpression elimination; nothing is written by hand.  The
signature of every function is ``f(t, x, d, p)`` with 1-D float arrays.

Lambdifying a model takes 0.2-0.3 s; for a model that carries a cache key
(one built by a ``build_model`` wrapped in :func:`gaitlab.core.cache.derived_once`)
the compiled functions are stored with it and loaded in milliseconds.
"""
from __future__ import annotations

import builtins
import marshal
import types
from dataclasses import dataclass
from functools import cached_property
from typing import Any
from collections.abc import Callable

import numpy as np
import sympy as sp

from . import cache
from .hybrid import HybridModel, t


def _lambdify(model: HybridModel, expr) -> Callable:
    return sp.lambdify((t, model.x, model.d, model.p), expr, modules="numpy", cse=True)


def lambdify_all(model: HybridModel) -> dict[str, Any]:
    """Every numeric function of ``model``: rhs and mass per mode, and per event
    its indicator, guard and reset, and the outputs."""
    def reset(ev):
        return _lambdify(model, [[ev.reset.get(s, s) for s in model.x], [ev.reset.get(s, s) for s in model.d]])

    return {
        "rhs": {m: _lambdify(model, list(f.rhs)) for m, f in model.flows.items()},
        "mass": {m: None if f.mass is None else _lambdify(model, f.mass.tolist()) for m, f in model.flows.items()},
        "indicators": [_lambdify(model, ev.indicator) for ev in model.events],
        "guards": [None if ev.guard is None else _lambdify(model, ev.guard) for ev in model.events],
        "resets": [reset(ev) for ev in model.events],
        "outputs": _lambdify(model, [o.expr for o in model.outputs]) if model.outputs else None,
    }


# -- storing lambdified functions: their code (marshal) and the globals they use --------
def _names(code: types.CodeType) -> set[str]:
    out = set(code.co_names)
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            out |= _names(const)
    return out


def _freeze(f: Callable | None):
    if f is None:
        return None
    used = {n: f.__globals__[n] for n in sorted(_names(f.__code__)) if n in f.__globals__}
    modules = {n: v.__name__ for n, v in used.items() if isinstance(v, types.ModuleType)}
    values = {n: v for n, v in used.items() if n not in modules}
    return marshal.dumps(f.__code__), modules, values


def _thaw(frozen) -> Callable | None:
    if frozen is None:
        return None
    code, modules, values = frozen
    namespace = {"__builtins__": builtins, **values, **{n: __import__(m) for n, m in modules.items()}}
    return types.FunctionType(marshal.loads(code), namespace)


def _map(table, fn):
    if isinstance(table, dict):
        return {k: _map(v, fn) for k, v in table.items()}
    if isinstance(table, list):
        return [_map(v, fn) for v in table]
    return fn(table)


def compiled(model: HybridModel) -> dict[str, Any]:
    """:func:`lambdify_all`, from the disk cache when the model carries a key."""
    if model.cache_key is None or not cache.enabled():
        return lambdify_all(model)
    frozen = cache.cached("numeric", model.cache_key, lambda: _map(lambdify_all(model), _freeze))
    return _map(frozen, _thaw)


@dataclass
class NumericModel:
    """Lambdified right-hand sides, indicators, guards, resets and outputs."""

    model: HybridModel

    @cached_property
    def _fn(self) -> dict[str, Any]:
        return compiled(self.model)

    def rhs(self, mode: int, tt: float, x, d, p) -> np.ndarray:
        f = np.asarray(self._fn["rhs"][mode](tt, x, d, p), dtype=float).reshape(-1)
        mass = self._fn["mass"][mode]
        if mass is None:
            return f
        return np.linalg.solve(np.asarray(mass(tt, x, d, p), dtype=float), f)

    def indicator(self, index: int, tt: float, x, d, p) -> float:
        return float(self._fn["indicators"][index](tt, x, d, p))

    def guard(self, index: int, tt: float, x, d, p) -> bool:
        g = self._fn["guards"][index]
        return True if g is None else float(g(tt, x, d, p)) > 0.0

    def reset(self, index: int, tt: float, x, d, p) -> tuple[np.ndarray, np.ndarray]:
        new_x, new_d = self._fn["resets"][index](tt, x, d, p)
        return np.asarray(new_x, dtype=float).reshape(-1), np.asarray(new_d, dtype=float).reshape(-1)

    def outputs(self, tt: float, x, d, p) -> np.ndarray:
        if self._fn["outputs"] is None:
            return np.zeros(0)
        return np.asarray(self._fn["outputs"](tt, x, d, p), dtype=float).reshape(-1)
