"""The closed-loop controller of the hopper, as symbolic expressions.

* upper-body trajectory (7): th2_ref(tau) = D + Delta/2 (1 - cos(pi tau / T)),
  held at D + Delta after tau = T; tracked by a computed-torque law
  th2dd = th2dd_ref + kd (th2d_ref - th2d) + kp (th2_ref - th2)  (the joint torque
  that realizes it is an output);
* energy regulation (8): at the bottom of stance a constant thrust f is chosen
  that restores the design energy E_ref over the remaining extension;
* per-hop discrete feedback (Sec. 4): at lift-off Delta_f = K_f (xbar_f + c_f),
  at touch-down Delta_s = K_s (x_s^- + c_s).
"""
from __future__ import annotations

import sympy as sp

from . import dynamics as D

# discrete variables of the controller
t_ph, th2_D, th2_amp, T_ph = sp.symbols("t_phase th2_start th2_delta T_phase", real=True)
f_thr = sp.Symbol("f_thrust", real=True)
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


def bottom_thrust():
    """Constant thrust over the extension that restores E_ref at lift-off (8)."""
    return (design_energy() - stance_energy()) / (D.l0 - D.d)


def flight_feedback(xbar):
    """Delta theta_2f = K_f (xbar_f + c_f), xbar_f = [th1, th1d, th2, xd] after lift-off."""
    return sum(k * (v + c) for k, v, c in zip(K_f, xbar, c_f))


def stance_feedback(xs):
    """Delta theta_2s = K_s (x_s^- + c_s), x_s^- = [th1, th1d, th2, dd] after touch-down."""
    return sum(k * (v + c) for k, v, c in zip(K_s, xs, c_s))
