"""The closed forms the paper prints, read from claims/rod.yaml: comparison targets only.

Nothing in the library computes with these; the notebook and tests/test_rod_derivation.py
compare each with the step of :mod:`.derivation` that derives it.  They live in the claims
file, with every other published value: its ``printed_forms:`` section, and the ``printed:``
fields of the fixed-point claims (19)-(22) and a_f.
"""
from __future__ import annotations

from pathlib import Path

import sympy as sp

from ..core.claims import load, printed_formula
from . import model as rod_model
from .derivation import dtheta_k, theta_k, theta_k1, x_t, xdot_k, ydot_k

#: the names a printed form may use (the claims file's comment says what each one is)
NAMES = {"M": rod_model.M, "I": rod_model.I, "l": rod_model.l, "L": rod_model.L, "e": rod_model.e,
         "gamma": rod_model.gamma, "g": rod_model.g, "pi": sp.pi,
         "xdot": rod_model.dx, "ydot": rod_model.dy, "theta": rod_model.theta, "thetadot": rod_model.dtheta,
         "xdot_k": xdot_k, "ydot_k": ydot_k, "theta_k": theta_k, "thetadot_k": dtheta_k, "theta_k1": theta_k1,
         "x": x_t}
#: the symbols of the printed stability conditions (30)-(32), substituted by :func:`stability_conditions`
A, B, A_F_SYMBOL = sp.symbols("A B a_f", real=True)


def forms(claims_file: str | Path) -> dict[str, sp.Basic]:
    """Every printed form of the claims file, by id: ``eq3`` ... of ``printed_forms:`` and the claim
    ids (``rod.eq20_dtheta_f`` ...) of the claims that carry a ``printed:`` formula."""
    data = load(Path(claims_file))
    names = {**NAMES, "A": A, "B": B, "a_f": A_F_SYMBOL}
    out = {f["id"]: printed_formula(f["form"], names) for f in data.get("printed_forms", [])}
    out.update({c["id"]: printed_formula(c["printed"], NAMES) for c in data["claims"] if "printed" in c})
    return out


def stability_conditions(printed: dict[str, sp.Basic], A_value, B_value, a_f) -> list[sp.Basic]:
    """The printed (30)-(32) on A = d theta_{k+1}/d theta_k, B = d theta_{k+1}/d thetadot_k and a_f."""
    values = {A: A_value, B: B_value, A_F_SYMBOL: a_f}
    return [printed[k].subs(values, simultaneous=True) for k in ("eq30", "eq31", "eq32")]
