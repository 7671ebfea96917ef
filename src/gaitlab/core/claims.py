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

#: The one verdict vocabulary of the report and the site, in display order, each with its definition.
VERDICTS = {
    REPRODUCED: "our value is within the claim's stated tolerance of the paper's (or the statement holds)",
    DIFFERS: "our value is outside the tolerance (or the statement does not hold); the claim's row says why",
    NOT_REPRODUCIBLE: "no value can be computed from what the paper publishes; the row gives the reason",
}

QUALITATIVE, INVERSE_PROBLEM, GUESSED_RULE = "qualitative", "inverse problem", "guessed rule"
#: What a verdict rests on, where it is not a plain comparison of two numbers: one qualifier (or none)
#: per claim, beside its verdict.  A bool claim is qualitative unless its `qualifier:` says otherwise.
QUALIFIERS = {
    QUALITATIVE: "the paper states a behaviour, not a number (converges, hops forward, is narrow); the verdict is "
                 "on a measured criterion that the claim's row states",
    INVERSE_PROBLEM: "the paper leaves inputs unstated; ours are fitted so that its published outputs hold, so the "
                     "verdict is on consistency, not on an independent prediction",
    GUESSED_RULE: "the paper prints the result of a design step it does not describe; ours follows our guess of "
                  "that rule (the row names it), so a difference may be the guess's, not the paper's",
}

KINDS = ("number", "formula", "bool", "overlay")
#: the fields of a claim: required for every claim, and for the kinds that compare numbers
_REQUIRED = ("id", "statement", "source", "kind")
_REQUIRED_NUMBER = {"number": ("value", "tol", "tol_reason"), "formula": ("printed", "tol", "tol_reason")}
_OPTIONAL = {"value", "unit", "tol", "tol_reason", "cause", "qualifier", "printed"}  # an overlay adds its own data


def _check_claim(c: dict, where: str) -> list[str]:
    """The schema of one claim: every problem, each naming the claim, the field and what is valid."""
    if not isinstance(c, dict):
        return [f"{where}: a claim must be a mapping, got {c!r}"]
    name = f"{where} {c.get('id', '(no id)')}"
    errs = [f"{name}: missing field {k!r}" for k in _REQUIRED if k not in c]
    kind = c.get("kind")
    unknown = sorted(set(c) - set(_REQUIRED) - _OPTIONAL) if kind != "overlay" else []
    if unknown:  # a misspelt field (tol_reson) would otherwise be silently ignored
        errs.append(f"{name}: unknown fields {unknown} (valid: {sorted(set(_REQUIRED) | _OPTIONAL)})")
    if kind is not None and kind not in KINDS:
        errs.append(f"{name}: kind {kind!r} is not one of {list(KINDS)}")
    if kind in ("number", "formula"):
        # every tolerance carries its reason (why this width, not another)
        errs += [f"{name}: a {kind} claim needs {k!r}" for k in _REQUIRED_NUMBER[kind] if k not in c]
        tol = c.get("tol")
        if tol is not None and (not isinstance(tol, dict) or not tol or set(tol) - {"abs", "rel", "rounding"}):
            errs.append(f"{name}: tol {tol!r} must map some of abs, rel, rounding to numbers")
    for k in ("tol_reason", "cause"):
        if k in c and not (isinstance(c[k], str) and c[k].strip()):
            errs.append(f"{name}: {k} must be a non-empty sentence, got {c[k]!r}")
    if "qualifier" in c and c["qualifier"] not in QUALIFIERS:
        errs.append(f"{name}: qualifier {c['qualifier']!r} is not one of {list(QUALIFIERS)}")
    return errs


def load(path: str | Path) -> dict:
    """A claims file, checked against the claims schema (all problems at once, before any use)."""
    data = yaml.safe_load(Path(path).read_text())
    claims = data.get("claims", []) if isinstance(data, dict) else None
    if not isinstance(claims, list):
        raise ValueError(f"{path}: no list 'claims:'")
    errs = [e for c in claims for e in _check_claim(c, str(path))]
    if errs:
        raise ValueError("invalid claims file:\n  " + "\n  ".join(errs))
    ids = [c["id"] for c in claims]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        raise ValueError(f"{path}: duplicate claim ids {sorted(dup)}")
    return data


def qualifier(c: dict) -> str:
    """A claim's qualifier: its `qualifier:` field, else qualitative for a statement (bool), else none."""
    return c.get("qualifier", QUALITATIVE if c["kind"] == "bool" else "")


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
    qualifier: str = ""  # one of QUALIFIERS, or "" for a plain comparison of numbers
    tol_reason: str = ""  # why the tolerance is what it is (number and formula claims)
    cause: str = ""  # the root cause this claim shares with others (its `cause:` field), or ""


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
                tolerance=_tolerance_text(tol) if kind in ("number", "formula") else "equal",
                qualifier=qualifier(c), tol_reason=c.get("tol_reason", ""), cause=c.get("cause", ""))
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
