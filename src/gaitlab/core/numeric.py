"""Numeric (numpy) functions of a :class:`~gaitlab.core.hybrid.HybridModel`.

Everything here is generated from the symbolic model by ``sympy.lambdify``
with common-subexpression elimination; nothing is written by hand.  The
signature of every function is ``f(t, x, d, p)`` with 1-D float arrays.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Callable

import numpy as np
import sympy as sp

from .hybrid import HybridModel, t


def _lambdify(model: HybridModel, expr) -> Callable:
    return sp.lambdify((t, model.x, model.d, model.p), expr, modules="numpy", cse=True)


@dataclass
class NumericModel:
    """Lambdified right-hand sides, indicators, guards, resets and outputs."""

    model: HybridModel

    @cached_property
    def _rhs(self) -> dict[int, Callable]:
        return {m: _lambdify(self.model, list(f.rhs)) for m, f in self.model.flows.items()}

    @cached_property
    def _mass(self) -> dict[int, Callable | None]:
        return {m: (None if f.mass is None else _lambdify(self.model, f.mass.tolist())) for m, f in self.model.flows.items()}

    @cached_property
    def _indicators(self) -> list[Callable]:
        return [_lambdify(self.model, ev.indicator) for ev in self.model.events]

    @cached_property
    def _guards(self) -> list[Callable | None]:
        return [None if ev.guard is None else _lambdify(self.model, ev.guard) for ev in self.model.events]

    @cached_property
    def _resets(self) -> list[Callable]:
        out = []
        for ev in self.model.events:
            new_x = [ev.reset.get(s, s) for s in self.model.x]
            new_d = [ev.reset.get(s, s) for s in self.model.d]
            out.append(_lambdify(self.model, [new_x, new_d]))
        return out

    @cached_property
    def _outputs(self) -> Callable:
        return _lambdify(self.model, [o.expr for o in self.model.outputs])

    def rhs(self, mode: int, tt: float, x, d, p) -> np.ndarray:
        f = np.asarray(self._rhs[mode](tt, x, d, p), dtype=float).reshape(-1)
        mass = self._mass[mode]
        if mass is None:
            return f
        return np.linalg.solve(np.asarray(mass(tt, x, d, p), dtype=float), f)

    def indicator(self, index: int, tt: float, x, d, p) -> float:
        return float(self._indicators[index](tt, x, d, p))

    def guard(self, index: int, tt: float, x, d, p) -> bool:
        g = self._guards[index]
        return True if g is None else float(g(tt, x, d, p)) > 0.0

    def reset(self, index: int, tt: float, x, d, p) -> tuple[np.ndarray, np.ndarray]:
        new_x, new_d = self._resets[index](tt, x, d, p)
        return np.asarray(new_x, dtype=float).reshape(-1), np.asarray(new_d, dtype=float).reshape(-1)

    def outputs(self, tt: float, x, d, p) -> np.ndarray:
        if not self.model.outputs:
            return np.zeros(0)
        return np.asarray(self._outputs(tt, x, d, p), dtype=float).reshape(-1)
