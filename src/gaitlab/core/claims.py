"""Join a paper's claims (claims/<model>.yaml) with our values into verdicts.

A claim is compared here and nowhere else: computations never read the claims
files (the one exception is a comparison overlay marked as such in a figure).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import sympy as sp
import yaml

REPRODUCED, DIFFERS, NOT_REPRODUCIBLE = "reproduced", "differs", "not reproducible"


def load(path: str | Path) -> dict:
    data = yaml.safe_load(Path(path).read_text())
    ids = [c["id"] for c in data.get("claims", [])]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        raise ValueError(f"{path}: duplicate claim ids {sorted(dup)}")
    return data


def claim(data: dict, claim_id: str) -> dict:
    for c in data["claims"]:
        if c["id"] == claim_id:
            return c
    raise KeyError(f"no claim {claim_id!r}")


def printed_formula(text: str, symbols: dict[str, sp.Basic]) -> sp.Expr:
    """Parse a printed formula of a claims file with the model's symbols."""
    return sp.sympify(text, locals=dict(symbols))


def formulas_equal(a: sp.Expr, b: sp.Expr, samples: dict[sp.Symbol, tuple[float, float]], n: int = 8,
                   rtol: float = 1e-12) -> bool:
    """Is a == b identically?  sympy's simplify first; if it cannot decide, compare
    at ``n`` points drawn (fixed seed) from the given intervals of each symbol."""
    if sp.simplify(a - b) == 0:
        return True
    import random

    rng = random.Random(20261213)
    for _ in range(n):
        point = {s: rng.uniform(lo, hi) for s, (lo, hi) in samples.items()}
        va, vb = complex(sp.N(a.subs(point), 20)), complex(sp.N(b.subs(point), 20))
        if abs(va - vb) > rtol * max(abs(va), abs(vb), 1e-300):
            return False
    return True


@dataclass
class Verdict:
    id: str
    statement: str
    source: str
    paper: Any
    ours: Any
    difference: Any
    tolerance: str
    verdict: str
    how: str


def _tolerance_text(tol: dict | None) -> str:
    if not tol:
        return "exact"
    parts = []
    if "abs" in tol:
        parts.append(f"abs {tol['abs']:g}")
    if "rel" in tol:
        parts.append(f"rel {tol['rel']:g}")
    if "rounding" in tol:
        parts.append(f"to {tol['rounding']} decimals")
    return " + ".join(parts)


def within(ours: float, paper: float, tol: dict | None) -> bool:
    tol = tol or {}
    if "rounding" in tol:
        return round(ours, int(tol["rounding"])) == round(paper, int(tol["rounding"]))
    bound = tol.get("abs", 0.0) + tol.get("rel", 0.0) * abs(paper)
    return abs(ours - paper) <= bound


def judge(c: dict, measured: dict | None) -> Verdict:
    """The verdict on one claim given our measured entry (or None)."""
    kind = c["kind"]
    paper = measured.get("paper_value", c.get("value")) if measured else c.get("value")
    tol = c.get("tol")
    base = dict(id=c["id"], statement=c["statement"], source=c["source"], paper=paper,
                tolerance=_tolerance_text(tol) if kind in ("number", "formula") else "equal")
    if measured is None:
        return Verdict(**base, ours=None, difference=None, verdict=NOT_REPRODUCIBLE, how="no value was computed")
    ours = measured.get("value")
    how = measured.get("how", "")
    if "not_reproducible" in measured:
        return Verdict(**base, ours=ours, difference=None, verdict=NOT_REPRODUCIBLE,
                       how=measured["not_reproducible"] + (f" ({how})" if how else ""))
    if kind in ("number", "formula"):
        diff = float(ours) - float(paper)
        ok = within(float(ours), float(paper), tol) and math.isfinite(diff)
        if kind == "formula" and measured.get("symbolic_match") is False:
            how = "printed formula differs from the derivation; " + how
        return Verdict(**base, ours=ours, difference=diff, verdict=REPRODUCED if ok else DIFFERS, how=how)
    if kind == "bool":
        return Verdict(**base, ours=bool(ours), difference=None,
                       verdict=REPRODUCED if bool(ours) == bool(paper) else DIFFERS, how=how)
    raise ValueError(f"claim {c['id']}: unknown kind {kind!r}")


def judge_all(data: dict, values: dict, require_all: bool = False) -> list[Verdict]:
    """Verdicts for every comparable claim of a paper (overlays are not claims to judge).

    With ``require_all``, a claim without a computed entry is an error (the
    report demands one per claim: a value, or why none can be computed).
    """
    unknown = set(values) - {c["id"] for c in data["claims"]}
    if unknown:
        raise KeyError(f"values for unknown claims {sorted(unknown)}")
    missing = [c["id"] for c in data["claims"] if c["kind"] != "overlay" and c["id"] not in values]
    if require_all and missing:
        raise KeyError(f"{data['paper']['key']}: no computed entry for claims {missing}")
    return [judge(c, values.get(c["id"])) for c in data["claims"] if c["kind"] != "overlay"]
