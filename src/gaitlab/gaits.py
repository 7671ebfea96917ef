"""Each model's gait (fixed point of its return map) at given parameters, for ``gaitlab gait``.

One function per model, named by its :class:`~gaitlab.models.ModelSpec`'s
``gait`` hook, each a thin adapter over the package's own analysis code with
one signature: ``(overrides: dict[str, float]) -> Gait``.  (When every model
package has the same five modules, issue 9 item 3, these belong in each
package's ``analysis.py``; the hook string is then the only thing to change.)
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from .models import spec


class GaitNotFound(RuntimeError):
    """The search did not converge from the model's default start."""


@dataclass
class Gait:
    """A fixed point of a model's return map and the map's multipliers there."""

    section: str  #: which Poincare section, in words
    coordinates: dict[str, float]  #: the fixed point on the section
    multipliers: list[complex]  #: eigenvalues of the return map's Jacobian, by modulus
    info: dict[str, float] = field(default_factory=dict)

    @property
    def stable(self) -> bool:
        return bool(np.max(np.abs(self.multipliers)) < 1.0)


def _sorted(ev) -> list[complex]:
    ev = np.asarray(ev, complex)
    return [complex(z) for z in ev[np.lexsort((ev.imag, ev.real, np.abs(ev)))]]


def rod(overrides: dict[str, float]) -> Gait:
    """Closed-form fixed point (19)-(21), refined by Newton on the simulated map; J_f by finite differences."""
    from .rod.analysis import fixed_point_analysis

    names = [d.name for d in spec("rod").declarations()]
    params = dict(zip(names, spec("rod").parameter_values(names, **overrides)))
    res = fixed_point_analysis(params)
    theta, dtheta, ldot = (float(v) for v in res["newton"])
    return Gait("just after a collision: (theta, dtheta, Ldot) of the paper",
                {"theta": theta, "dtheta": dtheta, "Ldot": ldot}, _sorted(res["eigenvalues"]),
                {"flight_time": float(res["flight_time"]), "mean_speed": float(res["mean_speed"]),
                 "newton_iterations": float(res["newton_iterations"])})


def biped(overrides: dict[str, float]) -> Gait:
    """Newton on Problem 1 from (7.2) (the stable-gait selector); multipliers by the variational equations."""
    from .biped import returnmap as biped_returnmap
    from .biped.analysis import gait_from
    from .biped.fast import PARAM_NAMES, Biped
    from .biped.search import default_search

    p = spec("biped").parameter_values(PARAM_NAMES, **overrides)
    res = default_search(p)
    if not res.success:
        raise GaitNotFound(f"biped: no gait found from (a0, b0) = (0.20, -1.0) at {dict(zip(PARAM_NAMES, p))} "
                           f"(residual {res.residual:.3g}: {res.message})")
    gait = gait_from(asdict(res), p)
    J, info = biped_returnmap.jacobian_variational(Biped(*p), biped_returnmap.read(gait.x_plus))
    names = ("q1", "q2", "dq1", "dq2")
    return Gait("just after a heel strike: the post-impact state [q1, q2, dq1, dq2]",
                dict(zip(names, map(float, gait.x_plus))), _sorted(biped_returnmap.multipliers(J)),
                {"step_period": float(info["T"]), "search_residual": float(res.residual)})


def hopper(overrides: dict[str, float]) -> Gait:
    """Newton on the simulated lift-off map from where the FMU scenario's hopping settles
    (the upright gait of Sec. 5.1.4 unless overridden); Jacobian by central differences."""
    from .hopper.model import UPRIGHT_SCENARIO
    from .hopper.poincare import FullHopper

    params = {**UPRIGHT_SCENARIO, **overrides}
    spec("hopper").parameter_values(list(params), **params)  # range-check before the work
    fh = FullHopper(params)
    sc = spec("hopper").fmu_scenario()
    start = np.array([sc["start"][s.name] for s in fh.model.states])
    tr = fh.sim.simulate(start, fh.p, max_events=4 * 8, max_interval=5.0)
    pts = fh.section_points(tr)
    if len(pts) == 0:
        raise GaitNotFound(f"hopper: no lift-off from the default start at {params} (status {tr.status})")
    try:
        z, J = fh.fixed_point(pts[-1])
    except (RuntimeError, np.linalg.LinAlgError) as exc:
        raise GaitNotFound(f"hopper: Newton on the lift-off map failed: {exc}") from None
    residual = float(np.max(np.abs(fh.return_map(z) - z)))
    if residual > 1e-8:
        raise GaitNotFound(f"hopper: Newton on the lift-off map did not converge (residual {residual:.3g})")
    return Gait("just before lift-off: z = [th1, th1d, th2, dd]", dict(zip(("th1", "dth1", "th2", "dd"), map(float, z))),
                _sorted(np.linalg.eigvals(J)), {"residual": residual})
