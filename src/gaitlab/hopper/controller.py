"""The closed-loop controller of the hopper, as symbolic expressions.

* upper-body trajectory (7): th2_ref(tau) = D + Delta/2 (1 - cos(pi tau / T)),
  held at D + Delta after tau = T; tracked by a computed-torque law
  th2dd = th2dd_ref + kd (th2d_ref - th2d) + kp (th2_ref - th2)  (the joint torque
  that realizes it is an output);
* energy regulation (8): from the bottom of stance to lift-off the thrust is the
  constant force that would bring the energy E to E_ref at d = l0 over the
  remaining stroke, f = (E_ref - E)/(l0 - d), re-solved continuously: set so
  at the bottom (f_b), then corrected by the state c = int P/(l0 - d) dt (P the
  joint power), f = f_b - c, so the joint's work during extension is
  compensated as it is done and the lift-off energy is E_ref (see
  :func:`correction_rate`);
* per-hop discrete feedback (Sec. 4): at lift-off Delta_f = K_f (xbar_f + c_f),
  at touch-down Delta_s = K_s (x_s^- + c_s).
"""
from __future__ import annotations

import sympy as sp

from . import derivation as hopper_derivation
from . import dynamics as hopper_dynamics

# discrete variables of the controller
t_ph, th2_D, th2_amp, T_ph = sp.symbols("t_phase th2_start th2_delta T_phase", real=True)
f_thr = sp.Symbol("f_thrust", real=True)  # f_b: the thrust set at the bottom
# state: the thrust's correction for the joint's work since the bottom
f_corr = sp.Symbol("thrust_correction", real=True)
kp, kd = sp.symbols("k_p k_d", positive=True)
sigma_f, sigma_s = sp.symbols(r"\sigma_f \sigma_s", positive=True)
dd0 = sp.Symbol(r"\dot{d}_0", positive=True)
# the gains and offsets of Sec. 4, rendered K_{f1} ...; their parameter names (parameters.yaml) are Kf1 ...
K_f, c_f, K_s, c_s = (tuple(sp.Symbol(f"{v}_{{{ph}{k}}}", real=True) for k in range(1, 5))
                      for v, ph in (("K", "f"), ("c", "f"), ("K", "s"), ("c", "s")))


def gain_name(sym: sp.Symbol) -> str:
    """The parameter name of a gain or offset symbol: K_{f1} -> Kf1."""
    return sym.name.replace("_{", "").replace("}", "")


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
    return ddref + kd * (dref - hopper_dynamics.dth2) + kp * (ref - hopper_dynamics.th2)


def stance_duration(dd_td):
    """t_s of the approximate radial motion (9), d = -A sin(w t - phi) + B from d(0) = l0,
    d'(0) = dd_td: t_s = (pi + 2 phi) / w, as :mod:`derivation` derives it (one derivation)."""
    return hopper_derivation.stance_time(hopper_dynamics.stance()).subs(hopper_dynamics.dd, dd_td)


def design_energy():
    """E_ref: the energy (8) of a vertical hop touching down with radial speed dd0."""
    return hopper_dynamics.M * hopper_dynamics.g * hopper_dynamics.r_c0 + hopper_dynamics.M * dd0**2 / 2


def stance_energy():
    return hopper_dynamics.stance().energy


def flight_energy():
    return hopper_dynamics.flight().energy


def bottom_thrust():
    """The thrust at maximum compression: the constant force over the remaining stroke that restores
    E_ref at lift-off (E includes the spring, so the spring's remaining work is in it)."""
    return (design_energy() - stance_energy()) / (hopper_dynamics.l0 - hopper_dynamics.d)


#: m: the remaining stroke l0 - d is floored here in the thrust rate (a guard, not physics): it keeps
#: f' finite if the integrator evaluates it at, or just past, d = l0; the energy it can cost is the
#: joint's work over the last STROKE_FLOOR of stroke, i.e. nothing measurable (the joint is at rest
#: at lift-off, choice swing_duration).
STROKE_FLOOR = 1e-10


def thrust():
    """The thrust in extension: the bottom's f_b less the correction c (both zero outside extension)."""
    return f_thr - f_corr


def correction_rate(joint_power):
    """c' = -f' in extension, the rate that keeps f = f_b - c = (E_ref - E)/(l0 - d) at every instant.

    With e = E_ref - E and u = l0 - d: dE/dt = f d' + P (P = tau2 th2', the
    joint power; the spring and gravity are in E) and u' = -d', so
    d(e/u)/dt = (-(f d' + P) u + e d')/u^2 = -P/u when f = e/u.  Integrating
    f' = -P/u from the bottom thrust therefore keeps f = e/u, and the lift-off
    energy is E_ref exactly: integrating the thrust work by parts,
    int f d' dt = f_b u_b - int P dt, which cancels the joint's work.  The
    thrust is constant while the joint is at rest (then it is the thrust one
    would set once at the bottom) and changes only by the joint's work.  The
    correction is integrated rather than f evaluated as (E_ref - E)/(l0 - d),
    whose dependence on d' would make the flow stiff (a gain ~ d'/(l0 - d)) as
    the stroke closes; and it is a state of its own, zero at the bottom, so that
    it carries only its own integration error (f_b, like any (E_ref - E)/(l0 - d),
    magnifies the error of E by 1/(l0 - d))."""
    u = hopper_dynamics.l0 - hopper_dynamics.d
    # u itself, or STROKE_FLOOR within STROKE_FLOOR of lift-off; written as u + correction so that the
    # branches hold no division (numpy evaluates every branch of a Piecewise)
    stroke = u + sp.Piecewise((0, sp.Abs(u) >= STROKE_FLOOR), (STROKE_FLOOR - u, True))
    return joint_power / stroke


def flight_feedback(xbar):
    """Delta theta_2f = K_f (xbar_f + c_f), xbar_f = [th1, th1d, th2, xd] after lift-off."""
    return sum(k * (v + c) for k, v, c in zip(K_f, xbar, c_f))


def stance_feedback(xs):
    """Delta theta_2s = K_s (x_s^- + c_s), x_s^- = [th1, th1d, th2, dd] after touch-down."""
    return sum(k * (v + c) for k, v, c in zip(K_s, xs, c_s))
