"""The C engine's batched calls and its variational Jacobian, against independent references.

The shared test set is the engines' one (tests/test_engines.py: each model's section
points near its fixed point), embedded into full starts.  Checked:

* one ``gl_simulate_batch`` call of N starts, and of N parameter vectors, against the
  Python reference run by run: event times <= 1e-9 s, states <= 1e-8 (the engines'
  tolerances, issue 12 item 5), and bit for bit against ``CModel.simulate`` (the batch
  is the same C loop);
* the Poincare map ``gl_poincare_batch`` (k-th crossing) against the Python reference's
  :func:`~gaitlab.core.section.crossings`, to the same tolerances;
* the variational Jacobian against Richardson central differences of the Python
  reference's crossing map (step 1e-4: truncation O(h^4) ~ 1e-16; the reference's
  states carry ~1e-11 of integration error, divided by the step ~1e-7: tolerance 1e-6
  times the Jacobian's scale), for the rod and the biped; the hopper's flows switch
  inside their modes (the swing reference ends at T_phase), so its Jacobian is refused;
* a hand-checked time-based event (a timer and a time-dependent reset: the saltation's
  dg/dt and dR/dt terms), in closed form;
* two invariants: the map to the next event does not see a start moved along the
  flow (J f(x0) = 0, dt/dx0 . f(x0) = -1: autonomous flows), and Liouville's formula
  det(fixed-time monodromy) = exp(int tr df/dx dt) * det(saltation), with the trace
  and the saltation matrix from an independent derivation (the biped's fast NumPy
  model of the thesis; the rod's flow is ballistic, trace 0, saltation from sympy).
"""
from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from gaitlab.biped import engine as biped_engine
from gaitlab.biped.fast import _compiled
from gaitlab.core import fd
from gaitlab.core.engine import engine
from gaitlab.core.hybrid import Discrete, Event, Flow, HybridModel, Parameter, State
from gaitlab.core.hybrid import t as t_sym
from gaitlab.core.section import ReturnMap, crossings
from gaitlab.core.simulate import start_discretes
from gaitlab.core.status import Status
from gaitlab.fmi.capi import CModel
from test_engines import MAPS, T_TOL, X_TOL

#: Richardson step and tolerance (relative to the Jacobian's largest entry) of the Jacobian check
H_FD, J_TOL = 1e-4, 1e-6
#: events per Poincare call in the checks: two crossings, so that a saltation is propagated through
K_CROSS = 2


def _set(name):
    """(model, p, section, full starts (x0, d0, mode0) of the shared set)."""
    (py_map, _), ys = MAPS[name]()
    sec, p = py_map.section, py_map.p
    starts = [sec.embed(np.asarray(y, float), p) for y in ys]
    return py_map.model, p, sec, [(np.asarray(x), start_discretes(py_map.model, d, 0.0), m) for x, d, m in starts]


def _horizon(sec):
    return dict(max_interval=sec.max_interval or 10.0)


@pytest.fixture(scope="module", params=["rod", "biped", "hopper"])
def shared(request):
    return request.param, _set(request.param)


def test_batch_of_starts_and_of_parameters_matches_the_reference(shared):
    name, (model, p, sec, starts) = shared
    c, py = engine(model, "c"), engine(model, "python")
    mode0 = starts[0][2]
    K = 3 * sec.events_per_return
    x0s, d0s = np.array([s[0] for s in starts]), np.array([s[1] for s in starts])
    g = [q.name for q in model.parameters].index("g")
    ps = np.tile(p, (3, 1))
    ps[:, g] *= [1.0, 0.99, 1.01]
    runs = [(x0s, p, d0s, list(zip(x0s, [p] * len(x0s), d0s))),  # N starts
            (x0s[0], ps, d0s[0], [(x0s[0], q, d0s[0]) for q in ps])]  # N parameter vectors
    for xb, pb, db, each in runs:
        b = c.simulate_batch(xb, pb, d0=db, mode0=mode0, t_end=30.0, max_events=K)
        assert len(b.status) == len(each)
        for i, (x0, q, d0) in enumerate(each):
            ref = py.simulate(x0, q, d0=d0, mode0=mode0, t_end=30.0, max_events=K)
            one = c.simulate(x0, q, d0=d0, mode0=mode0, t_end=30.0, max_events=K)
            n = int(b.n_events[i])
            assert n == len(ref.events) and b.status[i] == ref.status, (name, i)
            assert list(b.index[i, :n]) == list(ref.event_indices())
            assert np.max(np.abs(b.t[i, :n] - ref.event_times()), initial=0) <= T_TOL
            assert np.max(np.abs(b.x_plus[i, :n] - ref.event_states("x_plus")), initial=0) <= X_TOL
            assert np.max(np.abs(b.x_minus[i, :n] - ref.event_states("x_minus")), initial=0) <= X_TOL
            # the batch is gl_simulate in a C loop: the same bits as one call per run
            np.testing.assert_array_equal(b.t[i, :n], one.event_times())
            np.testing.assert_array_equal(b.x_final[i], one.x_final)


def test_poincare_batch_matches_the_reference(shared):
    name, (model, p, sec, starts) = shared
    c, py = engine(model, "c"), engine(model, "python")
    x0s, d0s, mode0 = np.array([s[0] for s in starts]), np.array([s[1] for s in starts]), starts[0][2]
    kw = dict(k=K_CROSS, d0=d0s, mode0=mode0, **_horizon(sec))
    rc, rp = crossings(c, x0s, p, sec.events, **kw), crossings(py, x0s, p, sec.events, **kw)
    assert rc.status == rp.status and set(rc.status) == {Status.MAX_EVENTS}, name
    assert np.max(np.abs(rc.t - rp.t)) <= T_TOL
    for field in ("x_plus", "x_minus", "d_plus"):
        assert np.max(np.abs(getattr(rc, field) - getattr(rp, field))) <= X_TOL, field
    np.testing.assert_array_equal(rc.mode, rp.mode)


def _fd_crossing(py, x0, p, d0, mode0, sec, k):
    """Richardson central differences of the reference's crossing map in x0: (dx+/dx0, dt/dx0)."""
    def out(x):
        r = crossings(py, x, p, sec.events, k=k, d0=d0, mode0=mode0, **_horizon(sec))
        assert r.status == [Status.MAX_EVENTS]
        return np.concatenate([r.x_plus[0], r.t])
    J = fd.richardson(out, x0, H_FD)
    return J[:-1], J[-1]


@pytest.mark.parametrize("name", ["rod", "biped"])
def test_variational_jacobian_matches_finite_differences(name):
    model, p, sec, starts = _set(name)
    c, py = engine(model, "c"), engine(model, "python")
    nx = len(model.states)
    for x0, d0, mode0 in starts[:2]:
        r = c.poincare(x0, p, sec.events, k=K_CROSS, d0=d0, mode0=mode0, jacobian=True, **_horizon(sec))
        J_fd, dt_fd = _fd_crossing(py, x0, p, d0, mode0, sec, K_CROSS)
        J, dt = r.jacobian[0][:nx, :nx], r.dt_dz[0][:nx]
        scale = max(1.0, np.max(np.abs(J_fd)))
        assert np.max(np.abs(J - J_fd)) <= J_TOL * scale, (name, np.max(np.abs(J - J_fd)))
        assert np.max(np.abs(dt - dt_fd)) <= J_TOL * max(1.0, np.max(np.abs(dt_fd)))


def test_section_jacobians_of_the_one_return_map():
    """The biped's sweep map and the rod's core map: variational D(P^n) against central differences."""
    y = MAPS["biped"]()[1][1]
    P = biped_engine.ReturnMap(biped_engine.parameters(math.radians(3.0)), rtol=1e-12)
    for n in (1, 2):
        np.testing.assert_allclose(P.jacobian(y, n), P.jacobian(y, n, h=3e-4 / n), rtol=0, atol=1e-7)
    (rod_py, rod_c), ys = MAPS["rod"]()
    Jv = rod_c.jacobian_variational(ys[0])
    Jf = fd.richardson(rod_py, ys[0], 1e-5)
    assert np.max(np.abs(Jv - Jf)) <= J_TOL * max(1.0, np.max(np.abs(Jf)))
    with pytest.raises(ValueError, match="needs engine 'c'"):
        rod_py.jacobian_variational(ys[0])


@pytest.mark.parametrize("name", ["rod", "biped"])
def test_a_start_moved_along_the_flow_maps_to_the_same_event(name):
    """Autonomous flow: J f(x0) = 0 and dt/dx0 . f(x0) = -1 (the event comes earlier by the shift)."""
    model, p, sec, starts = _set(name)
    c, py = engine(model, "c"), engine(model, "python")
    nx = len(model.states)
    for x0, d0, mode0 in starts:
        f0 = py.num.rhs(mode0 if mode0 is not None else model.start_mode, 0.0, x0, d0, p)
        r = c.poincare(x0, p, sec.events, k=K_CROSS, d0=d0, mode0=mode0, jacobian=True, **_horizon(sec))
        J, dt = r.jacobian[0][:nx, :nx], r.dt_dz[0][:nx]
        assert np.max(np.abs(J @ f0)) <= 1e-8 * np.max(np.abs(J)) * np.max(np.abs(f0)), name
        assert abs(dt @ f0 + 1.0) <= 1e-9


def _monodromy(c, model, p, x0, d0, mode0, sec, py):
    """The fixed-time monodromy just after the first crossing (x block): J - f+ dt/dx0, and the crossing."""
    nx = len(model.states)
    r = c.poincare(x0, p, sec.events, k=1, d0=d0, mode0=mode0, jacobian=True, **_horizon(sec))
    fp = py.num.rhs(int(r.mode[0]), r.t[0], r.x_plus[0], r.d_plus[0], p)
    return r.jacobian[0][:nx, :nx] - np.outer(fp, r.dt_dz[0][:nx]), r


def test_liouville_biped():
    """det(monodromy) = exp(int_0^T tr df/dx) det(S), f, df/dx and S from the thesis' own NumPy model."""
    model, p, sec, starts = _set("biped")
    c, py = engine(model, "c"), engine(model, "python")
    fast = _compiled()
    names = [q.name for q in model.parameters]
    pf = [p[names.index(k)] for k in ("m", "mH", "a", "b", "g", "psi")]  # the fast model's order
    for x0, d0, mode0 in starts:
        M, r = _monodromy(c, model, p, x0, d0, mode0, sec, py)
        T = r.t[0]

        def rhs(_t, z):
            return np.append(fast["f"](*z[:4], *pf), np.trace(np.array(fast["J"](*z[:4], *pf))))
        sol = solve_ivp(rhs, (0.0, T), np.append(x0, 0.0), method="DOP853", rtol=1e-12, atol=1e-12)
        xm = r.x_minus[0]
        np.testing.assert_allclose(sol.y[:4, -1], xm, rtol=0, atol=1e-8)  # the same flow
        fm, fp = np.array(fast["f"](*xm, *pf)), np.array(fast["f"](*r.x_plus[0], *pf))
        grad, D = np.array(fast["grad_s"](*xm, *pf)), np.array(fast["dreset"](*xm, *pf))
        S = D + np.outer(fp - D @ fm, grad) / (grad @ fm)
        expected = math.exp(sol.y[4, -1]) * np.linalg.det(S)
        assert abs(np.linalg.det(M) - expected) <= 1e-7 * abs(expected)


def test_liouville_rod():
    """Ballistic flight: tr df/dx = 0, so det(monodromy) = det(S) of the striking end's impact (sympy)."""
    model, p, sec, starts = _set("rod")
    c, py = engine(model, "c"), engine(model, "python")
    X = sp.Matrix(model.x)
    sub = dict(zip(model.p, p))
    f = model.flows[0].rhs
    assert sp.simplify(f.jacobian(X).trace()) == 0
    for x0, d0, mode0 in starts:
        M, r = _monodromy(c, model, p, x0, d0, mode0, sec, py)
        ev = next(e for e in model.events if e.name in sec.events and
                  abs(py.num.indicator(model.event_index(e.name), r.t[0], r.x_minus[0], d0, p)) < 1e-9
                  and py.num.guard(model.event_index(e.name), r.t[0], r.x_minus[0], d0, p))
        R = sp.Matrix([ev.reset.get(s, s) for s in model.x])
        at = {**sub, **dict(zip(model.x, r.x_minus[0])), t_sym: r.t[0]}
        Rx = np.array(R.jacobian(X).subs(at).evalf(), dtype=float)
        g = np.array(sp.Matrix([ev.indicator]).jacobian(X).subs(at).evalf(), dtype=float)[0]
        fm = np.array(f.subs(at).evalf(), dtype=float)[:, 0]
        fp = np.array(f.subs({**at, **dict(zip(model.x, r.x_plus[0]))}).evalf(), dtype=float)[:, 0]
        S = Rx + np.outer(fp - Rx @ fm, g) / (g @ fm)
        assert abs(np.linalg.det(M) - np.linalg.det(S)) <= 1e-8 * max(1.0, abs(np.linalg.det(S)))


def test_hopper_jacobian_is_refused_with_its_reason():
    model, p, sec, starts = _set("hopper")
    c = engine(model, "c")
    x0, d0, mode0 = starts[0]
    with pytest.raises(ValueError, match="not smooth"):
        c.poincare(x0, p, sec.events, d0=d0, mode0=mode0, jacobian=True, max_interval=2.0)
    with pytest.raises(ValueError, match="not smooth"):
        ReturnMap(model, sec, p, "c").jacobian_variational([0.0, 0.0, 0.3, 1.2])


def test_bad_input_is_refused_before_any_work():
    model, p, sec, starts = _set("rod")
    c = engine(model, "c")
    x0 = starts[0][0]
    bad = np.array(p)
    bad[[q.name for q in model.parameters].index("e")] = 2.0
    for call in (lambda q: c.simulate_batch(x0, q, t_end=1.0, max_events=2),
                 lambda q: c.poincare(x0, q, sec.events, max_interval=1.0)):
        with pytest.raises(ValueError, match=r"run 0: parameter e = 2 is outside its valid range \(0"):
            call(np.vstack([p, bad])[::-1])
    with pytest.raises(ValueError, match="x0 has shape"):
        c.simulate_batch(x0[:3], p, t_end=1.0)
    with pytest.raises(ValueError, match="different numbers of runs"):
        c.simulate_batch(np.tile(x0, (2, 1)), np.tile(p, (3, 1)), t_end=1.0)
    with pytest.raises(ValueError, match="max_events = 0"):
        c.simulate_batch(x0, p, t_end=1.0, max_events=0)
    with pytest.raises(KeyError, match="no event 'nope'"):
        c.poincare(x0, p, ("nope",), max_interval=1.0)
    with pytest.raises(ValueError, match="k = 0"):
        c.poincare(x0, p, sec.events, k=0, max_interval=1.0)
    with pytest.raises(ValueError, match="finite t_end or max_interval"):
        c.poincare(x0, p, sec.events)


def test_saltation_of_a_time_based_event_with_a_timer_and_a_time_dependent_reset():
    """Hand-checked: x' = a x; an event T after the last (timer d: indicator d + T - t) resets
    x -> c x + b t, d -> t.  From (x0, d0) at t0 = 0 the crossings are at tau_j = d0 + j T, and
    x_1 = c e^(a tau_1) x0 + b tau_1, x_j = q x_(j-1) + b tau_j with q = c e^(a T): so
    dx_k/dx0 = q^(k-1) c e^(a tau_1), dx_k/dd0 = q dx_(k-1)/dd0 + b from a c e^(a tau_1) x0 + b, and
    dtau_k/d(x0, d0) = (0, 1): here dg/dx = 0, so the saltation lives on dg/dt and dR/dt alone."""
    x, a, cc, b, T, d = sp.symbols("x a c b T t_tick", real=True)
    model = HybridModel(
        name="ticker", description="x' = a x, reset every T after the last reset", states=[State("x", x, start=1.0)],
        parameters=[Parameter("a", a, default=0.3), Parameter("c", cc, default=0.8), Parameter("b", b, default=0.5),
                    Parameter("T", T, default=0.7, min=0.1)],
        discretes=[Discrete("t_tick", d)], flows={0: Flow(sp.Matrix([a * x]))},
        events=[Event("tick", indicator=d + T - t_sym, reset={x: cc * x + b * t_sym, d: t_sym})])
    pa, pc, pb, pT = p = [0.3, 0.8, 0.5, 0.7]
    x0, d0, k = 1.2, 0.1, 3
    r = CModel(model).poincare([x0], p, ("tick",), k=k, d0=[d0], max_interval=2.0, jacobian=True)
    tau1, q = d0 + pT, pc * math.exp(pa * pT)
    xk, dxk_dd0 = pc * math.exp(pa * tau1) * x0 + pb * tau1, pa * pc * math.exp(pa * tau1) * x0 + pb
    for j in range(2, k + 1):
        xk, dxk_dd0 = q * xk + pb * (tau1 + (j - 1) * pT), q * dxk_dd0 + pb
    assert r.status == [Status.MAX_EVENTS] and abs(r.t[0] - (tau1 + (k - 1) * pT)) <= 1e-12
    assert abs(r.x_plus[0, 0] - xk) <= 1e-9 * abs(xk)
    expected = np.array([[q ** (k - 1) * pc * math.exp(pa * tau1), dxk_dd0], [0.0, 1.0]])
    np.testing.assert_allclose(r.jacobian[0], expected, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(r.dt_dz[0], [0.0, 1.0], rtol=0, atol=1e-12)
