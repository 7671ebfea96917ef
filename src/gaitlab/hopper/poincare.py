"""Return maps of the full nonlinear closed-loop hopper (the HybridModel).

The section is lift-off.  Its coordinates are the stance state just before
lift-off, z = [th1, th1d, th2, dd] (x_s^+ of (9)); the flight state after lift-off
follows from it by (3)/(10).  (The paper's xbar_f = [th1, th1d, th2, xd] is
degenerate at th1 = 0, where xd = r_c th1d: see the notebook.)
"""
from __future__ import annotations

from functools import cached_property

import numpy as np

from ..core import solve
from ..core.engine import engine as get_engine
from ..core.section import ReturnMap, Section
from ..core.simulate import Simulator
from . import controller
from . import dynamics as hopper_dynamics
from . import model as hopper_model

SECTION_Z = ["th1", "dth1", "th2", "dd"]


class FullHopper:
    """The closed-loop model at one parameter set, with its lift-off return map."""

    def __init__(self, params: dict | None = None, engine: str = "python"):
        self.model = hopper_model.build_model()
        self.sim = _simulator()  # the Python reference: its lambdified resets embed the section
        self.params = dict(params or {})
        self.p = np.array(self.model.parameter_vector(self.params))
        self.names = [s.name for s in self.model.states]
        self.dnames = [s.name for s in self.model.discretes]
        self.engine = get_engine(self.model, engine)  # runs the hops
        self.map = ReturnMap(self.model, self.section(), self.p, engine)

    def section(self) -> Section:
        """Lift-off: z embedded by the model's own lift-off reset, read from the next lift-off's x_minus."""
        def embed(z, _p):
            x0, d0 = self.start_at_liftoff(z)
            return x0, d0, hopper_model.FLIGHT_UP

        def read(ev, _p):
            return np.array([ev.x_minus[self.names.index(k)] for k in SECTION_Z])
        return Section(events=("liftoff",), coords=tuple(SECTION_Z), embed=embed, read=read, events_per_return=4,
                       max_interval=2.0)

    @cached_property
    def _i_liftoff(self):
        return self.model.event_index("liftoff")

    def stance_state(self, z) -> np.ndarray:
        th1, dth1, th2, dd = z
        x = np.zeros(len(self.names))
        vals = dict(th1=th1, dth1=dth1, th2=th2, dd=dd, d=self.p[self.model.p.index(hopper_dynamics.l0)])
        for k, v in vals.items():
            x[self.names.index(k)] = v
        return x

    def start_at_liftoff(self, z, t0: float = 0.0):
        """Flight state and controller discretes just after a lift-off from z (the model's own reset)."""
        xs = self.stance_state(z)
        d = np.array([v.start for v in self.model.discretes])
        d[self.dnames.index("in_stance")] = 1.0
        return self.sim.num.reset(self._i_liftoff, t0, xs, d, self.p)

    def stance_map(self, xs_minus, delta_s: float) -> np.ndarray:
        """Full stance from just after touch-down, x_s^- = [th1, th1d, th2, dd], with
        the swing Delta_theta_2s imposed (K_s ignored) to x_s^+ just before lift-off."""
        xs = self.stance_state(xs_minus)
        num, p = self.sim.num, self.p
        d = np.array([v.start for v in self.model.discretes])
        # the touch-down reset's discretes at this state, then the imposed swing
        xf = xs.copy()  # a flight state whose radial velocity is dd: sets T_phase of (9)
        th1, dd = xs_minus[0], xs_minus[3]
        xf[self.names.index("dx")] = np.sin(th1) * dd
        xf[self.names.index("dy")] = np.cos(th1) * dd
        _, d = num.reset(self.model.event_index("touchdown"), 0.0, xf, d, p)
        d[self.dnames.index("th2_delta")] = delta_s
        tr = self.sim.simulate(xs, p, d0=d, mode0=hopper_model.COMPRESSION, max_events=2, max_interval=2.0)
        lo = [e for e in tr.events if e.name == "liftoff"]
        if not lo:
            raise RuntimeError(f"no lift-off from x_s^- = {list(xs_minus)}: {tr.status} {tr.message}")
        xm = lo[0].x_minus
        return np.array([xm[self.names.index(k)] for k in SECTION_Z])

    def flight_map(self, xf_minus, delta_f: float) -> np.ndarray:
        """Full flight from just after lift-off, x_f^- = [th1, th1d, th2, xd, yd] (toe on
        the ground), with the swing Delta_theta_2f imposed, to x_f^+ before touch-down."""
        th1, dth1, th2, dx, dy = xf_minus
        rc = float(hopper_dynamics.r_c0.subs(dict(zip(self.model.p, self.p))))
        x = np.zeros(len(self.names))
        for k, v in dict(y=rc * np.cos(th1), th1=th1, th2=th2, dth1=dth1, dx=dx, dy=dy,
                         d=self.p[self.model.p.index(hopper_dynamics.l0)]).items():
            x[self.names.index(k)] = v
        d = np.array([v.start for v in self.model.discretes])
        i = self.dnames.index
        d[i("th2_start")], d[i("th2_delta")] = th2, delta_f
        d[i("T_phase")] = self.p[self.model.p.index(controller.sigma_f)] * 2 * dy / self.p[self.model.p.index(hopper_dynamics.g)]
        tr = self.sim.simulate(x, self.p, d0=d, mode0=hopper_model.FLIGHT_UP, max_events=2, max_interval=2.0)
        td = [e for e in tr.events if e.name == "touchdown"]
        if not td:
            raise RuntimeError(f"no touch-down from x_f^- = {list(xf_minus)}: {tr.status} {tr.message}")
        xm = td[0].x_minus
        return np.array([xm[self.names.index(k)] for k in ("th1", "dth1", "th2", "dx", "dy")])

    def simulate_hops(self, z, hops: int, dt_out: float | None = None, **tol):
        """``hops`` hops from just before a lift-off at z; ``tol``: rtol/atol of the integrator
        (``dt_out``, a sampled trajectory, needs the Python engine)."""
        x0, d0 = self.start_at_liftoff(z)
        kw = dict(tol) if dt_out is None else dict(tol, dt_out=dt_out)
        eng = self.engine if dt_out is None else self.sim
        return eng.simulate(x0, self.p, d0=d0, mode0=hopper_model.FLIGHT_UP, max_events=4 * hops, max_interval=2.0, **kw)

    def section_points(self, traj) -> np.ndarray:
        """z at every lift-off of a trajectory."""
        pts = []
        for e in traj.events:
            if e.name == "liftoff":
                xm = e.x_minus
                pts.append([xm[self.names.index(k)] for k in SECTION_Z])
        return np.array(pts)

    def return_map(self, z) -> np.ndarray:
        return self.map(z)

    def fixed_point(self, z0, tol: float = 1e-10, max_iter: int = 20, h: float = 1e-6):
        """Newton (full steps, until a step is below ``tol``) on the simulated return map;
        returns (z*, Jacobian at z*), raises :class:`~gaitlab.core.solve.NotConverged` otherwise."""
        res = solve.fixed_point(self.return_map, z0, 0.0, max_iter, jacobian=lambda z: self.jacobian(z, h),
                                line_search=False, step_tol=tol, what="Newton on the hopper's lift-off map")
        return res.x, self.jacobian(res.x, h)

    def jacobian(self, z, h: float = 1e-6) -> np.ndarray:
        """Central finite differences of the return map."""
        return self.map.jacobian(z, h)


_SIM = None


def _simulator() -> Simulator:
    global _SIM
    if _SIM is None:
        _SIM = Simulator(hopper_model.build_model())
    return _SIM
