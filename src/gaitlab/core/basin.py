"""A basin of attraction on a 2-D slice of a Poincare section, whatever the model.

The slice goes through a fixed point along two coordinates (config ``plane``, ``n`` points
each over ``[-half_width, half_width]``); each start is classified into :data:`CLASSES` by
the model's own sweep (the biped's :mod:`gaitlab.biped.basin`, the hopper's
:mod:`gaitlab.hopper.robustness`), and :func:`summary` measures the result.
"""
from __future__ import annotations

import numpy as np

CLASSES = ("converges", "other", "falls", "stalls")


def grid(spec: dict) -> tuple[np.ndarray, np.ndarray]:
    """The offsets of the slice along its two coordinates (``n`` points each on [-half, half])."""
    return tuple(np.linspace(-h, h, int(spec["n"])) for h in spec["half_width"])  # type: ignore[return-value]


def summary(spec: dict, rows: list[dict]) -> dict:
    """Counts, area of the converging set and the smallest distance from the fixed point to a non-converging start."""
    u, v = grid(spec)
    cls = np.full((len(u), len(v)), "", dtype=object)
    for r in rows:
        cls[r["i"], r["j"]] = r["cls"]
    du, dv = u[1] - u[0], v[1] - v[0]
    conv = cls == "converges"
    U, V = np.meshgrid(u, v, indexing="ij")
    dist = np.hypot(U, V)
    outside = ~conv
    radius = float(dist[outside].min()) if outside.any() else None
    return {"counts": {c: int(np.sum(cls == c)) for c in CLASSES}, "area": float(conv.sum() * du * dv),
            "area_unit": f"({spec['plane'][0]} unit) x ({spec['plane'][1]} unit)",
            "smallest_radius": radius, "grid_spacing": [float(du), float(dv)],
            "slice_area": float((u[-1] - u[0] + du) * (v[-1] - v[0] + dv))}
