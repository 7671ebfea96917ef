"""The rod: which starts near its (unstable) fixed point survive N collisions.

A start is the closed-form fixed point (19)-(21) of the running bar plus offsets
(d theta+, d dtheta+) on a grid; it runs on the compiled model (gaitlab.fmi.capi,
no per-step Python) for up to ``n_collisions`` collisions.  A collision counts while
the posture at it stays within ``upright_limit_deg`` of vertical (the convention of
the simulated Fig. 6, config/rod.yaml ``fig6``); a fall or a rest ends the run.
"""
from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import numpy as np

from ..core.config import load
from . import fixed_point
from .model import build_model


@cache
def _engine():
    from ..fmi.capi import CModel
    m = build_model()
    return CModel(m), m


def running_bar(rod_config: str | Path) -> dict[str, float]:
    """The running bar's parameters from a rod config (validated: the model's defaults filled in)."""
    from .analysis import bar_params
    return bar_params(load(rod_config, None, "rod"), "running_bar")


def survived(params: dict, offset, n_collisions: int, upright_limit_deg: float) -> int:
    """Collisions survived from the fixed point plus ``offset`` = (d theta+, d dtheta+)."""
    cm, m = _engine()
    xf = np.array(fixed_point.fixed_point(params), float)
    xf[0] += offset[0]
    xf[1] += offset[1]
    p = m.parameter_vector(params)
    r = cm.simulate(fixed_point.full_state(*xf, params), p, t_end=5.0 * n_collisions, max_events=n_collisions + 1,
                    rtol=1e-10, atol=1e-10)
    names = [e.name for e in r.events]
    ce = m.discretes[[d.name for d in m.discretes].index("contact_end")]
    k_ce = m.discretes.index(ce)
    count = 0
    for name, xp, dp in zip(names, r.event_states("x_plus"), r.event_states("d_plus")):
        if not name.startswith("impact") or count >= n_collisions:
            break
        flip = math.pi * (1 - dp[k_ce]) / 2
        posture = math.atan2(math.sin(xp[2] + flip), math.cos(xp[2] + flip)) + params["gamma"]
        if abs(math.degrees(posture)) > upright_limit_deg:
            break
        count += 1
    return count


def summary(spec: dict, rows: list[dict]) -> dict:
    """Fraction of the grid that survives all N collisions, and the largest box radius that does."""
    n = int(spec["n_collisions"])
    u = np.linspace(-spec["half_width"][0], spec["half_width"][0], int(spec["n"]))
    v = np.linspace(-spec["half_width"][1], spec["half_width"][1], int(spec["n"]))
    S = np.zeros((len(u), len(v)), dtype=int)
    for r in rows:
        S[r["i"], r["j"]] = r["survived"]
    U, V = np.meshgrid(u / spec["half_width"][0], v / spec["half_width"][1], indexing="ij")
    rad = np.maximum(np.abs(U), np.abs(V))
    fails = rad[S < n]
    return {"n_collisions": n, "fraction_all": float(np.mean(S == n)), "mean_survived": float(S.mean()),
                "max_survived": int(S.max()),
                "scaled_box_radius_all": float(fails.min()) if fails.size else None}
