"""The ball's computations: its impact times, simulated by the Python reference."""
from __future__ import annotations

from ..core.config import value
from ..core.simulate import Simulator
from .model import build_model


def parameters(cfg: dict) -> dict[str, float]:
    return {"e": value(cfg["e"]), "g": value(cfg["g"])}


def bounces(cfg: dict) -> dict:
    """The first ``cfg["bounces"]`` impacts: times and the speeds just before them."""
    p = parameters(cfg)
    traj = Simulator(build_model()).simulate(cfg["start"], p, t_end=100.0, max_events=cfg["bounces"])
    return {"parameters": p, "start": list(cfg["start"]),
            "times": [ev.t for ev in traj.events],
            "speeds": [abs(float(ev.x_minus[1])) for ev in traj.events]}
