"""The closed-loop controller of the hopper, as symbolic expressions.

* upper-body trajectory (7): th2_ref(tau) = D + Delta/2 (1 - cos(pi tau / T)),
  held at D + Delta after tau = T; tracked by a computed-torque law
  th2dd = th2dd_ref + kd (th2d_ref - th2d) + kp (th2_ref - th2)  (the joint torque
  that realizes it is an output);
* energy regulation (8): from the bottom of stance to lift-off the thrust is
  re-solved at every instant as the constant force that would bring the energy
  E to E_ref at d = l0 over the remaining stroke, f = (E_ref - E)/(l0 - d), so
  the joint's work during extension is compensated as it is done and the
  lift-off energy is E_ref (see :func:`regulated_thrust`);
* per-hop discrete feedback (Sec. 4): at lift-off Delta_f = K_f (xbar_f + c_f),
  at touch-down Delta_s = K_s (x_s^- + c_s).
"""
from __future__ import annotations

import sympy as sp

from . import dynamics as D

# discrete variables of the controller
t_ph, th2_D, th2_amp, T_ph = sp.symbols("t_phase th2_start th2_delta T_phase", real=True)
extending = sp.Symbol("extending", real=True)  # 1 from the bottom of stance to lift-off
kp, kd = sp.symbols("kp kd", positive=True)
sigma_f, sigma_s = sp.symbols("sigma_f sigma_s", positive=True)
dd0 = sp.Symbol("dd0", positive=True)
K_f = sp.symbols("Kf1:5", real=True)
c_f = sp.symbols("cf1:5", real=True)
K_s = sp.symbols("Ks1:5", real=True)
c_s = sp.symbols("cs1:5", real=True)


def th2_reference(t):
    """(th2_ref, th2d_ref, th2dd_ref) of Eq. (7) at time t of the current phase."""
    tau = t - t_ph
    w = sp.pi / T_ph
    s = sp.Min(tau / T_ph, 1)
    ref = th2_D + th2_amp / 2 * (1 - sp.cos(sp.pi * s))
    dref = sp.Piecewise((th2_amp / 2 * w * sp.sin(w * tau), tau < T_ph), (0, True))
    ddref = sp.Piecewise((th2_amp / 2 * w**2 * sp.cos(w * tau), tau < T_ph), (0, True))
    return ref, dref, ddref


def joint_acceleration(t):
    """Commanded th2dd: feed-forward of (7) plus PD on the tracking error."""
    ref, dref, ddref = th2_reference(t)
    return ddref + kd * (dref - D.dth2) + kp * (ref - D.th2)


def stance_duration(dd_td):
    """t_s of the approximate radial motion (9): d = -A sin(w t - phi) + B with
    B = l0 - M g / K, d(0) = l0, d'(0) = dd_td; t_s = (pi + 2 phi) / w."""
    w = sp.sqrt(D.K / D.M)
    phi = sp.atan2(D.M * D.g / D.K, -dd_td / w)
    return (sp.pi + 2 * phi) / w


def design_energy():
    """E_ref: the energy (8) of a vertical hop touching down with radial speed dd0."""
    return D.M * D.g * D.r_c0 + D.M * dd0**2 / 2


def stance_energy():
    return D.stance().energy


def flight_energy():
    return D.flight().energy


#: m: the remaining stroke l0 - d is floored here in the thrust law (a guard, not physics).  Over the
#: last STROKE_FLOOR of stroke the thrust falls linearly to zero, so the lift-off energy misses E_ref by
#: at most f STROKE_FLOOR / 2 (< 1e-7 J at f < 2 kN); it keeps the law finite if the integrator
#: evaluates it at, or just past, d = l0.
STROKE_FLOOR = 1e-10


def regulated_thrust():
    """Thrust of the energy regulation (8) in extension, re-solved continuously.

    f = (E_ref - E)/(l0 - d) is the constant thrust that, with no further joint
    work, restores E_ref exactly at lift-off (E includes the spring, so the
    spring's remaining work is in it).  Applied at every instant it is exact
    with joint work too: with e = E_ref - E and u = l0 - d, dE/dt = f d' + P
    (P = tau2 th2', the joint power) gives d(e/u)/dt = -P/u, so f stays
    constant while the joint is at rest, changes only by the joint's work, and
    e = f u -> 0 as u -> 0.  (Set once at the bottom and held, it misses E_ref by
    the joint's work over the extension.)"""
    u = D.l0 - D.d
    # u itself, or STROKE_FLOOR within STROKE_FLOOR of lift-off; written as u + correction so that the
    # branches hold no division (numpy evaluates every branch of a Piecewise)
    stroke = u + sp.Piecewise((0, sp.Abs(u) >= STROKE_FLOOR), (STROKE_FLOOR - u, True))
    return (design_energy() - stance_energy()) / stroke


def flight_feedback(xbar):
    """Delta theta_2f = K_f (xbar_f + c_f), xbar_f = [th1, th1d, th2, xd] after lift-off."""
    return sum(k * (v + c) for k, v, c in zip(K_f, xbar, c_f))


def stance_feedback(xs):
    """Delta theta_2s = K_s (x_s^- + c_s), x_s^- = [th1, th1d, th2, dd] after touch-down."""
    return sum(k * (v + c) for k, v, c in zip(K_s, xs, c_s))
