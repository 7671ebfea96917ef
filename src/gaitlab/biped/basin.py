"""Basin of attraction of the stable gait on a 2-D slice of the Poincare section.

The section is the post-impact one of :mod:`.returnmap`, y = (q1, dq1, dq2).  The
slice goes through the fixed point y* along two of its coordinates (config:
``plane``); the third stays at y*.  Each start walks at most ``max_steps`` heel
strikes on the compiled engine and is classified:

* ``converges``: walking, and within ``tol`` of y* (max-norm) at the last step;
* ``other``: walking all the steps but elsewhere (another attractor, or a slow transient);
* ``falls``: the hip reaches the slope;  ``stalls``: no heel strike within 5 s.
"""
from __future__ import annotations

import math

import numpy as np

from ..core.basin import grid  # the slice, its classes (CLASSES) and its summary: shared with the hopper
from . import engine as biped_engine
from .model import stable_gait_start
from .returnmap import read

COORDS = ("q1", "dq1", "dq2")


#: slope (deg) of the config's gait, and the largest continuation step from it to another slope
GAIT_PSI_DEG, MAX_STEP_DEG = 3.0, 0.25


def fixed_point(psi_deg: float) -> np.ndarray:
    """The stable family's period-1 orbit at psi: Newton from the config's 3 deg gait, continued in
    steps of at most 0.25 deg (Newton straight from the 3 deg gait can land on the unstable family)."""
    n = max(1, math.ceil(abs(psi_deg - GAIT_PSI_DEG) / MAX_STEP_DEG - 1e-12))
    y = read(stable_gait_start())
    for psi in np.linspace(GAIT_PSI_DEG, psi_deg, n + 1)[1:] if psi_deg != GAIT_PSI_DEG else [psi_deg]:
        y, res = biped_engine.ReturnMap(biped_engine.parameters(math.radians(psi))).orbit(y)
        if res > 1e-9:
            raise RuntimeError(f"no period-1 gait at psi = {psi} deg (residual {res:.2e})")
    return y


def classify(p, y_star, y0, max_steps: int, tol: float) -> str:
    psi = float(p[biped_engine.parameter_names().index("psi")])
    w = biped_engine.walk(p, biped_engine.embed(y0, psi), max_steps)
    if w.outcome == "fall":
        return "falls"
    if w.outcome == "stall":
        return "stalls"
    return "converges" if np.max(np.abs(read(w.x_plus[-1]) - y_star)) < tol else "other"


def point(spec: dict, i: int, j: int, y_star) -> dict:
    """Start (i, j) of the slice: the fixed point plus offsets u[i], v[j] along the plane's coordinates."""
    u, v = grid(spec)
    ia, ib = (COORDS.index(c) for c in spec["plane"])
    y0 = np.array(y_star, float)
    y0[ia] += u[i]
    y0[ib] += v[j]
    p = biped_engine.parameters(math.radians(float(spec["psi_deg"])))
    return {"i": i, "j": j, "cls": classify(p, y_star, y0, int(spec["max_steps"]), float(spec["tol"]))}
