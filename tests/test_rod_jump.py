"""Fig. 4's jump distances: each end's landing point stays in its own slot when the other never lands."""
import math

import numpy as np

from gaitlab.core.config import load, value
from gaitlab.rod import analysis as rod_analysis

CFG = load("config/rod.yaml", "workflow/schemas/rod.schema.yaml", "rod")  # defaults filled
PARAMS = rod_analysis.bar_params(CFG, "experimental_bar", 0.0)
INPUTS = (math.radians(-30.0), value(CFG["fig4"]["horizontal_speed"]), -1.0, 0.0)  # theta-, vx, vy, w


class _NoEvent:
    """A simulator for one end that never sees it land (what a too-short flight gives)."""

    def __init__(self, real):
        self.real = real

    def simulate(self, *args, **kwargs):
        tr = self.real.simulate(*args, **kwargs)
        tr.events = []
        return tr


def _jump_with_silent(monkeypatch, silent_end):
    real = rod_analysis._simulator

    def fake(only=None):
        return _NoEvent(real(only)) if only == silent_end else real(only)

    monkeypatch.setattr(rod_analysis, "_simulator", fake)
    return rod_analysis.jump(PARAMS, *INPUTS)


def test_both_ends_land_in_the_reference_case():
    s_opp, s_same, h = rod_analysis.jump(PARAMS, *INPUTS)
    assert np.isfinite([s_opp, s_same, h]).all()
    # the same edge lands behind the collision point, the opposite one ahead (the bar rotates over)
    assert s_same != s_opp


def test_same_edge_without_landing_leaves_the_opposite_distance_in_place(monkeypatch):
    s_opp, _, h = rod_analysis.jump(PARAMS, *INPUTS)
    got = _jump_with_silent(monkeypatch, "impact_A")
    assert got[0] == s_opp and math.isnan(got[1]) and got[2] == h


def test_opposite_edge_without_landing_leaves_the_same_edge_distance_in_place(monkeypatch):
    _, s_same, h = rod_analysis.jump(PARAMS, *INPUTS)
    got = _jump_with_silent(monkeypatch, "impact_B")
    assert math.isnan(got[0]) and got[1] == s_same and got[2] == h
