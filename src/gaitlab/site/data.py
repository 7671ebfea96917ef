"""What the site shows about one paper, gathered from the files the pipeline wrote.

Nothing here computes a result: the verdicts come from ``gaitlab.core.claims``
(the one place a claim is judged), the values from ``results/<model>/claims_values.json``,
the errata from ``claims/<model>.yaml``, the choices from ``config/<model>.yaml``.
What this module adds is the *grouping* a reader needs: verdicts by root cause
and a few headline findings, each sentence assembled from those numbers.
"""
from __future__ import annotations

import math
import re
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

from gaitlab.core.claims import (
    DIFFERS,
    NOT_REPRODUCIBLE,
    REPRODUCED,
    VERDICTS,
    Verdict,
    judge_all,
    load,
)
from gaitlab.core.config import load as load_config
from gaitlab.core.io import read_json

# the verdicts and qualifiers are defined once, in gaitlab.core.claims; the site adds only their colours
VERDICT_CLASS = {v: "verdict-" + v.replace(" ", "-") for v in VERDICTS}


@dataclass
class Claim:
    verdict: Verdict
    unit: str
    tol_reason: str  # "" when the claims file gives none
    cause: str       # the root cause a non-reproduced claim shares with others ("" if reproduced)
    cause_derived: bool  # True when no `cause:` field gave it (derived from the shared reason text)


@dataclass
class Paper:
    key: str
    title: str
    authors: str
    claims: list[Claim]
    errata: list[dict]
    choices: list[dict]
    config: dict
    formula_checks: tuple[int, int] = (0, 0)  # (printed closed forms that match the derivation, formulas)
    counts: Counter = field(default_factory=Counter)

    def causes(self, verdict: str) -> list[tuple[str, list[Claim]]]:
        """Claims of one verdict grouped by root cause, the largest group first (ties by name)."""
        groups: dict[str, list[Claim]] = {}
        for c in self.claims:
            if c.verdict.verdict == verdict:
                groups.setdefault(c.cause, []).append(c)
        return sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0]))


_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")


def reason_key(text: str) -> str:
    """The shape of a reason with its numbers blanked out: claims whose reasons
    differ only in the numbers they quote share a cause."""
    text = re.sub(r"\s*\([^()]*\)", "", text)  # parenthesised detail is per-claim
    return re.sub(r"\s+", " ", _NUMBER.sub("#", text)).strip(" ;,.").lower()


def derive_causes(verdicts: list[Verdict], explicit: dict[str, str]) -> dict[str, tuple[str, bool]]:
    """The root cause of each non-reproduced claim: its `cause:` field when the
    claims file has one; otherwise its reason text (numbers and parenthesised
    detail blanked), which claims of one verdict share when the same reason explains
    them.  A group is named by the first sentence of its first member's reason; the
    claims page keeps every reason in full."""
    first: dict[tuple[str, str], str] = {}
    out = {}
    for v in verdicts:
        if v.verdict == REPRODUCED:
            out[v.id] = ("", False)
        elif v.id in explicit:
            out[v.id] = (explicit[v.id], False)
        else:
            out[v.id] = (first.setdefault((v.verdict, reason_key(v.how)), label(v.how)), True)
    return out


def label(reason: str, limit: int = 160) -> str:
    """A reason's first sentence, cut at a word boundary to ``limit`` characters."""
    text = first_sentence(reason) or "no reason given"
    return text if len(text) <= limit else text[:limit].rsplit(" ", 1)[0] + " …"


def load_paper(claims_path: str | Path, values_path: str | Path, config_path: str | Path,
               schema_path: str | Path) -> Paper:
    """One paper's data; its config validated and completed as the pipeline's jobs see it
    (parameters the config leaves out take the model's declared defaults, with their source)."""
    data = load(claims_path)
    values = read_json(values_path)
    verdicts = judge_all(data, values, require_all=True)
    raw = {c["id"]: c for c in data["claims"]}
    key = data["paper"]["key"]
    causes = derive_causes(verdicts, {v.id: v.cause for v in verdicts if v.cause})
    claims = [Claim(v, str(raw[v.id].get("unit", "")), v.tol_reason, *causes[v.id]) for v in verdicts]
    cfg = load_config(config_path, schema_path, key)
    formulas = [v for v in values.values() if isinstance(v, dict) and "symbolic_match" in v]
    return Paper(key=key, title=data["paper"]["title"], authors=data["paper"]["authors"], claims=claims,
                 errata=list(data.get("errata", [])), choices=list(cfg.get("choices", [])), config=cfg,
                 formula_checks=(sum(bool(v["symbolic_match"]) for v in formulas), len(formulas)),
                 counts=Counter(c.verdict.verdict for c in claims))


def relative_difference(v: Verdict) -> float | None:
    if not isinstance(v.difference, (int, float)) or not isinstance(v.paper, (int, float)) or v.paper == 0:
        return None
    r = abs(v.difference / v.paper)
    return r if math.isfinite(r) else None


def headlines(p: Paper) -> list[str]:
    """Three to five findings in prose, every number in them counted or read from the results."""
    n = len(p.claims)
    out = [(f"{p.counts[REPRODUCED]} of {n} published claims are reproduced within their tolerance, "
           f"{p.counts[DIFFERS]} differ and {p.counts[NOT_REPRODUCIBLE]} cannot be reproduced from what is published.")]
    for verdict, what in ((DIFFERS, "differences"), (NOT_REPRODUCIBLE, "claims we cannot reproduce")):
        groups = p.causes(verdict)
        if groups:
            cause, members = groups[0]
            share = "share one cause" if len(members) > 1 else "has its own cause"
            out.append(f"The largest group of {what}, {len(members)} of {p.counts[verdict]}, {share}: {cause.rstrip('.')}.")
    matched, total = p.formula_checks
    if total:
        out.append(f"{matched} of {total} printed closed forms agree with our symbolic derivation.")
    if p.errata:
        e = p.errata[0]
        out.append(f"{len(p.errata)} errata found in the printed equations; the first, in {e['equation']}: "
                   f"{first_sentence(e['effect'])}.")
    return out[:5]


_ABBREVIATIONS = {"fig", "figs", "eq", "eqs", "sec", "secs", "tab", "ref", "vs", "e.g", "i.e", "cf", "al", "approx"}


def first_sentence(text: str) -> str:
    """Up to the first semicolon, or the first full stop that ends a sentence: followed by a
    space and not closing an abbreviation ("Fig. 4") or a decimal number ("0.5")."""
    text = text.strip()
    for m in re.finditer(r";|\.(?=\s|$)", text):
        word = re.findall(r"[\w.]+$", text[:m.start()])
        if m.group() == "." and word and word[0].lower() in _ABBREVIATIONS:
            continue
        return text[:m.start()].strip()
    return text


def config_value(cfg: dict, dotted: str):
    """The config entry at a dotted path; a path that names nothing is an error (a caption file out of date)."""
    node = cfg
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            raise KeyError(f"captions: config has no entry {dotted!r} (valid top-level keys: {sorted(cfg)})")
        node = node[part]
    return node
