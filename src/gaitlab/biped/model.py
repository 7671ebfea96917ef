"""The compass-gait biped of Anstensrud (2013), declared once as a HybridModel.

States q = [q1 (stance), q2 (swing)] and dq (see :mod:`.dynamics` for the
angles).  Flow: M(q) ddq = -C(q, dq) dq - G(q), (3.7), in mass-matrix form.

Heel strike.  H(q) = cos(q1 + psi) - cos(q2 + psi) of (3.31) factors as

    H = 2 sin(s/2) sin(delta/2),   s = q1 + q2 + 2 psi,   delta = q2 - q1,

with the non-trivial root s = 0 (the heel strike, (5.5)) and the trivial root
delta = 0 (the legs passing each other).  The event's indicator is
``max(s, -delta)``: it is positive while the swing foot is behind the stance
foot (delta < 0), and equal to s once it is in front, so its downward zero
crossings with the swing foot in front are exactly the downward crossings of
H's non-trivial factor.  After the reset (impact map and relabelling, which
maps s = 0 onto s = 0) the swing foot is behind again and the indicator is
-delta = 2 (a + psi) > 0: strictly positive, so an importer sees the next
strike.  The guard ``delta - |s| > 0`` rejects the crossing at the legs
passing (where delta = 0 and s != 0).

Falls.  ``fall``: the hip reaches the slope (cos(q1 + psi) = 0).  ``stall``:
no heel strike within ``MAX_STEP_TIME`` of the last (a walker that stands or
rocks has stopped walking).  Both are terminal and set ``fallen``.
"""
from __future__ import annotations

import sympy as sp

from ..core.cache import derived_once
from ..core.hybrid import Discrete, Event, Flow, HybridModel, Output, State, t
from ..core.params import build as declared_parameters
from ..core.params import data as model_data
from . import dynamics as biped_dynamics
from .impact import impact_matrix_momentum

q1, q2, dq1, dq2 = biped_dynamics.q1, biped_dynamics.q2, biped_dynamics.dq1, biped_dynamics.dq2
n_steps, t_strike, step_period, fallen = sp.symbols("n_steps t_last_strike step_period fallen", real=True)

#: a walker with no heel strike for this long (s) has stopped: the ``stall`` event
MAX_STEP_TIME = 5.0

def stable_gait_start() -> list[float]:
    """Post-impact state [q1, q2, dq1, dq2] of the stable gait at the default slope.

    Computed by :mod:`gaitlab.biped.search` and stored with its provenance in
    the package data (biped/parameters.yaml, ``data.stable_gait``); tests check
    that it is a fixed point.
    """
    return [float(v) for v in model_data(__package__)["stable_gait"]["x_plus"]]


def heel_strike_indicator() -> sp.Expr:
    s = q1 + q2 + 2 * biped_dynamics.psi
    return sp.Max(s, q1 - q2)


def heel_strike_guard() -> sp.Expr:
    return (q2 - q1) - sp.Abs(q1 + q2 + 2 * biped_dynamics.psi)


@derived_once
def build_model() -> HybridModel:
    M, C, G = biped_dynamics.euler_lagrange()
    rhs = sp.Matrix([dq1, dq2, *(-C * biped_dynamics.dq - G)])
    mass = sp.diag(1, 1, M)
    Pq = impact_matrix_momentum()
    dq_plus = Pq * biped_dynamics.dq
    strike = Event(
        name="heel_strike",
        indicator=heel_strike_indicator(),
        guard=heel_strike_guard(),
        reset={q1: q2, q2: q1, dq1: dq_plus[0], dq2: dq_plus[1],  # (3.32)-(3.33)
               n_steps: n_steps + 1, step_period: t - t_strike, t_strike: t},
        description="swing foot strikes the slope on the non-trivial root of (3.31); impact map (3.18) and relabelling (3.32)",
    )
    fall = Event(name="fall", indicator=sp.cos(q1 + biped_dynamics.psi), reset={fallen: 1}, terminal=True,
                 description="the hip reaches the slope: the walker has fallen; the model freezes")
    stall = Event(name="stall", indicator=t_strike + MAX_STEP_TIME - t, reset={fallen: 2}, terminal=True,
                  description=f"no heel strike within {MAX_STEP_TIME} s of the last: the walker has stopped")
    start = stable_gait_start()
    params = declared_parameters(__package__, {name: getattr(biped_dynamics, name) for name in ("m", "mH", "a", "b", "psi", "g")})
    return HybridModel(
        name="Biped",
        description="Passive compass-gait biped on a slope (Anstensrud 2013, NTNU)",
        states=[
            State("q1", q1, "rad", "stance leg angle, CCW from the vertical (hip at l(-sin q1, cos q1))", start[0]),
            State("q2", q2, "rad", "swing leg angle, CCW from the downward vertical at the hip", start[1]),
            State("dq1", dq1, "rad/s", "stance leg angular velocity", start[2]),
            State("dq2", dq2, "rad/s", "swing leg angular velocity", start[3]),
        ],
        parameters=params,
        flows={0: Flow(rhs=rhs, mass=mass)},
        events=[strike, fall, stall],
        discretes=[
            Discrete("n_steps", n_steps, "1", "number of heel strikes", 0.0, integer=True),
            Discrete("t_last_strike", t_strike, "s", "time of the last heel strike", 0.0, at_start_time=True),
            Discrete("step_period", step_period, "s", "time between the last two heel strikes", 0.0),
            Discrete("fallen", fallen, "1", "0 walking, 1 fallen (hip on the slope), 2 stopped (no strike)", 0.0,
                     integer=True),
        ],
        outputs=[
            Output("energy", sp.Symbol("energy"), "J", "total energy (4.7)", biped_dynamics.energy()),
            Output("swing_clearance", sp.Symbol("swing_clearance"), "m", "swing foot height above the slope", biped_dynamics.swing_foot_clearance()),
            Output("hip_height", sp.Symbol("hip_height"), "m", "hip height above the slope", biped_dynamics.hip_height()),
        ],
        default_stop_time=20.0,
    )


def fmu_scenario(perturbed: bool = False) -> dict:
    """Cross-check scenario for the FMU helper: 20+ heel strikes from the stable gait.

    ``perturbed`` starts from the stable gait plus the perturbation (7.7).
    """
    model = build_model()
    start = {s.name: s.start for s in model.states}
    if perturbed:
        eps = model_data(__package__)["perturbation"]
        start = {k: v + e for (k, v), e in zip(start.items(), eps)}
    return dict(
        start=start,
        parameters={p.name: p.default for p in model.parameters},
        stop_time=16.0,
        min_events=20,
    )


def fmu_scenarios() -> dict[str, dict]:
    """Both cross-check scenarios of the issue: the stable gait and the perturbed start (7.7)."""
    return {"stable": fmu_scenario(False), "perturbed": fmu_scenario(True)}
