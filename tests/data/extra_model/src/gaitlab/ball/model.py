"""A ball dropped on the ground, declared once: the extra model of tests/test_extra_model.py.

Flight is free fall; an impact reverses the velocity with restitution e.  Its
impact times have a closed form, against which the test checks the pipeline.
"""
from __future__ import annotations

import sympy as sp

from ..core.hybrid import Discrete, Event, Flow, HybridModel, Output, State
from ..core.params import build as declared_parameters

y, v = sp.symbols("y v", real=True)
e, g = sp.symbols("e g", positive=True)
bounces = sp.Symbol("bounces", real=True)

#: an impact leaves the ball this high, so that its indicator is strictly positive afterwards
CLEARANCE = sp.Rational(1, 10**12)


def build_model() -> HybridModel:
    impact = Event("impact", indicator=y, reset={y: CLEARANCE, v: -e * v, bounces: bounces + 1},
                   description="the ball hits the ground and bounces with restitution e")
    return HybridModel(
        name="ball",
        description="a ball bouncing on the ground",
        states=[State("y", y, "m", "height above the ground", 1.0),
                State("v", v, "m/s", "vertical velocity, upwards", 0.0)],
        parameters=declared_parameters(__package__, {"e": e, "g": g}),
        discretes=[Discrete("bounces", bounces, "1", "number of impacts", 0.0, integer=True)],
        outputs=[Output("energy", sp.Symbol("energy"), "J/kg", "energy per unit mass",
                        expr=v**2 / 2 + g * y)],
        flows={0: Flow(rhs=sp.Matrix([v, -g]))},
        events=[impact],
        default_stop_time=2.5,
    )


def fmu_scenario() -> dict:
    """Dropped from 1 m: four impacts (0.45, 1.17, 1.75, 2.21 s) before 2.5 s, well short of
    the accumulation point (about 4.1 s) where the impacts pile up."""
    return dict(start={"y": 1.0, "v": 0.0}, parameters={}, stop_time=2.5, min_events=4)
