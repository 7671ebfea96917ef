# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # SLIP hopper with an upper body (Lee & Oh, JMST 29(11), 2015)
#
# This notebook walks through the reconstruction of the paper's model and maps.  All logic lives in
# `gaitlab.hopper`; the notebook derives, explains and checks (every `assert` is a real check).
# Published numbers are not used here except where stated: they live in `claims/hopper.yaml` and
# enter only the inverse problem of Table 2 (section 6) and the report's comparison.
#
# The paper leaves much unstated; every choice we made is in `config/hopper.yaml` (`choices:`),
# printed next.

# %%
import json

import numpy as np
import sympy as sp
import yaml
from IPython.display import display

from gaitlab.core import cache
from gaitlab.core.config import load
from gaitlab.core.equations import labelled
from gaitlab.core.notebook import repository_root
from gaitlab.hopper import analysis as hopper_analysis
from gaitlab.hopper import controller
from gaitlab.hopper import derivation as hopper_derivation
from gaitlab.hopper import dynamics as hopper_dynamics
from gaitlab.hopper import gaits as hopper_gaits
from gaitlab.hopper import model as hopper_model
from gaitlab.hopper.poincare import FullHopper
from gaitlab.models import spec

np.set_printoptions(precision=4, suppress=True)
ROOT = repository_root()  # the checkout holding this notebook: the working directory or a parent (notebooks/)
cfg = load(spec("hopper").config_file(ROOT), None, "hopper")  # validated, defaults filled from the package
for c in cfg["choices"]:
    print(f"- {c['id']}: {c['text']}\n")


def show(tag, lhs, rhs):
    """Display lhs = rhs as an equation labelled with the paper's number."""
    display(labelled(tag, lhs, rhs))


# %% [markdown]
# ## 1. Stance dynamics by Lagrange (Eq. (2) and the appendix)
#
# Toe at the origin, angles clockwise from the vertical, $e_r = (\sin\theta_1, \cos\theta_1)$.
# Leg COM at $(d + l_1/2) e_r$, torso COM on the hip at $(d + l_1) e_r$, torso orientation
# $\theta_1 + \theta_2$.  Inputs: the joint torque $\tau_2$ on the relative angle and the thrust $f$ along $d$.

# %%
st = hopper_dynamics.stance()
show("2", sp.Symbol("T"), st.kinetic)
show("2", sp.Symbol("V"), st.potential)
show("2", sp.Symbol("M(q)"), sp.simplify(st.mass))
show("2", sp.Symbol(r"M(q)\,\ddot{q}"), st.rhs.applyfunc(sp.factor))  # q = (theta_1, theta_2, d)

# %% [markdown]
# Term-by-term comparison with the appendix (2).  The OCR prints every acceleration and Coriolis
# velocity squared ($\ddot\theta_1^2$, $\dot d\dot\theta_1^2$) and writes the spring as $K(d - d_0)$;
# with those typesetting errors removed (errata `hopper.eqA2_squares`, `hopper.eqA2_d0`) the printed
# equations equal the derivation:

# %%
a1, a2, a3 = sp.symbols("a1 a2 a3")
m1, m2, J1, J2, l0, l1, K, g = hopper_dynamics.m1, hopper_dynamics.m2, hopper_dynamics.J1, hopper_dynamics.J2, hopper_dynamics.l0, hopper_dynamics.l1, hopper_dynamics.K, hopper_dynamics.g
th1, d, dth1, dd = hopper_dynamics.th1, hopper_dynamics.d, hopper_dynamics.dth1, hopper_dynamics.dd
res = st.mass * sp.Matrix([a1, a2, a3]) - st.rhs
I_d = J1 + J2 + m1 * (d + l1 / 2) ** 2 + m2 * (d + l1) ** 2
printed = [I_d * a1 + J2 * a2 + 2 * (m1 + m2) * d * dd * dth1 + (m1 + 2 * m2) * dd * l1 * dth1
           - m2 * g * sp.sin(th1) * (d + l1) - m1 * g * sp.sin(th1) * (d + l1 / 2),
           J2 * a1 + J2 * a2 - hopper_dynamics.tau2,
           (m1 + m2) * a3 + K * (d - l0) - (m1 + m2) * d * dth1**2 - (m1 / 2 + m2) * l1 * dth1**2
           + (m1 + m2) * g * sp.cos(th1) - hopper_dynamics.f]
for k in range(3):
    assert sp.simplify(res[k] - printed[k]) == 0
print("appendix (2), corrected, equals the Lagrange equations")

# %% [markdown]
# Energy balance: along the equations, $\dot E = \tau_2\dot\theta_2 + f\dot d$ (spring and gravity are
# in $E$).  Checked symbolically here; `tests/test_hopper_model.py` also integrates it numerically.

# %%
qdd = st.mass.LUsolve(st.rhs)
E = st.energy
dE = sum(sp.diff(E, q) * v for q, v in zip(st.q, st.dq)) + sum(sp.diff(E, v) * a for v, a in zip(st.dq, qdd))
assert sp.simplify(dE - (hopper_dynamics.tau2 * hopper_dynamics.dth2 + hopper_dynamics.f * hopper_dynamics.dd)) == 0

# %% [markdown]
# ## 2. Flight (Eq. (4)), lift-off (3), touch-down (5)
#
# In flight the leg is locked at $l_0$; the COM is ballistic and the angular momentum about the COM,
# $I_f\dot\theta_1 + J_2\dot\theta_2$ with $I_f = J_1 + J_2 + \frac{m_1m_2}{m_1+m_2}(l_1/2)^2$, is conserved
# (the printed (4) lacks the bracket around $I_f$: erratum `hopper.eqA4_bracket`).

# %%
fl = hopper_dynamics.flight()
qf = fl.mass.LUsolve(fl.rhs)
assert sp.simplify(hopper_dynamics.I_f * qf[0] + hopper_dynamics.J2 * qf[1]) == 0 and sp.simplify(qf[3] + hopper_dynamics.g) == 0
show("4", sp.Symbol("I_f"), sp.simplify(hopper_dynamics.I_f))
assert sp.simplify(hopper_dynamics.I_s - hopper_dynamics.M * hopper_dynamics.r_c0**2 - hopper_dynamics.I_f) == 0  # I_f = I_s - M r_c^2

# %% [markdown]
# Touch-down is plastic at the toe; the spring transmits no impulse, so the radial velocity is kept,
# and the joint is rigid during the impact (as (5) prints $\dot\theta_{2}^+ = \dot\theta_2^-$).  Angular
# momentum about the toe gives $\dot\theta_1^+ = (I_f/I_s)\dot\theta_1^- + T_{24}\dot x - T_{25}\dot y$ with
# $T_{24}, T_{25} = M r_c\cos\theta_1/I_s, M r_c\sin\theta_1/I_s$: the first printed pair in (12) (the
# printed "$I_f/I_g$" is $I_f/I_s$; the repeated normalized forms are garbled: errata `hopper.eq12_*`).

# %%
show("5", sp.Symbol(r"\dot{\theta}_1^+"), sp.simplify(hopper_dynamics.touchdown_dth1()))
show("5", sp.Symbol(r"\dot{d}^+"), hopper_dynamics.touchdown_dd())
show("3", sp.Matrix([sp.Symbol(r"\dot{x}_{lo}"), sp.Symbol(r"\dot{y}_{lo}")]), hopper_dynamics.liftoff_com_velocity())

# %% [markdown]
# ## 3. The closed loop as one HybridModel
#
# Four modes share one state vector $[x, y, \theta_1, \theta_2, d, \dot x, \dot y, \dot\theta_1, \dot\theta_2, \dot d, c]$
# (unused states have zero derivative).  Flight and stance are split at the apex and at maximum
# compression so that every armed indicator is strictly positive after each reset.  The controller's
# memory (phase start time, $D$ and $\Delta\theta_2$ of (7), the swing duration) are discrete variables
# updated in the resets, with the thrust set at the bottom; the thrust's correction $c$ (below) is an
# eleventh, first-order state.

# %%
model = hopper_model.build_model()
print(model.modes)
for ev in model.events:
    display(labelled("", rf"\text{{{ev.name}, modes {ev.modes}}} \to {ev.next_mode}:\quad \text{{indicator }} {sp.latex(ev.indicator)}"))
show("7", sp.Symbol(r"\theta_{2,ref}"), controller.th2_reference(sp.Symbol("t"))[0])

# %% [markdown]
# **The energy regulation (8).**  The paper compensates "the energy loss during stance phase", and
# "the vertical velocity is constrained by total energy control".  We regulate the full mechanical energy
# at lift-off to $E_{ref} = M g r_c + M\dot d_0^2/2$ (choice `energy_regulation`, which also says why
# lift-off and not the apex).  From maximum compression on, the thrust is re-solved at every instant as
# the constant force that would restore $E_{ref}$ over the remaining stroke $u = l_0 - d$:
# $f = (E_{ref} - E)/u$.  With $e = E_{ref} - E$, the energy balance above gives $\dot e = -f\dot d - P$
# ($P = \tau_2\dot\theta_2$, the joint power) and $\dot u = -\dot d$, so the thrust changes only by the
# joint's work, $\dot f = -P/u$: it is constant while the torso is at rest (and then equal to the thrust
# one would set once at the bottom), and $e = f u \to 0$ at lift-off whatever the torso does.  The model
# therefore sets $f_b = (E_{ref} - E)/u$ at the bottom and applies $f = f_b - c$, the correction $c$ a state
# with $c = 0$ at the bottom and $\dot c = P/u$ (evaluating $(E_{ref} - E)/u$ all along instead would make the
# flow stiff as $u \to 0$: $E$ depends on $\dot d$).  A thrust set once at the bottom and held (the correction
# left out) misses $E_{ref}$ by the joint's work during extension.

# %%
tt, P = sp.symbols("t P")
e_, u_ = sp.Function("e")(tt), sp.Function("u")(tt)
f_law = e_ / u_
df = sp.diff(f_law, tt).subs(e_.diff(tt), -f_law * (-u_.diff(tt)) - P)  # e' = -f d' - P, d' = -u'
assert sp.simplify(df + P / u_) == 0
u_test = sp.Rational(1, 100)  # the model's c' = P/(l0 - d) (away from its floor at lift-off)
assert sp.simplify(controller.correction_rate(P).subs(hopper_dynamics.d, hopper_dynamics.l0 - u_test) - P / u_test) == 0
show("8", hopper_dynamics.f, controller.thrust())
show("8", controller.f_thr, controller.bottom_thrust())
show("8", sp.Symbol(r"\dot{c}"), sp.Symbol("P") / (l0 - d))

# %% [markdown]
# ## 4. Mapping matrices (9)-(13), derived from the model
#
# Each step below is one function of `gaitlab.hopper.derivation` (a `dsolve`, `solve`, `series`, `integrate`,
# `diff` or `jacobian`), called here one at a time; `gaitlab.hopper.maps` evaluates the very same closed forms.
# After each step the paper's printed form is compared with the derivation, entry by entry.
#
# ### 4.1 The radial motion of (9)
# The $d$-row of the stance equations with the leg vertical, not rotating, thrust off, and its solution from
# touch-down ($d(0) = l_0$, $\dot d(0) = \dot d_{td}$):

# %%
eq_radial = hopper_derivation.radial_equation(st)
show("9", eq_radial.lhs, eq_radial.rhs)
d_sol = hopper_derivation.radial_solution(eq_radial)
show("9", sp.Function("d")(hopper_derivation.t), d_sol)

# %% [markdown]
# (9) prints $d = -A\sin(\omega t - \phi) + B$; matching it to the solution coefficient by coefficient gives its constants:

# %%
consts = hopper_derivation.harmonic_constants(d_sol)
for sym, val in consts.items():
    show("9", sym, val)
form = hopper_derivation.harmonic_form()
for t_num in (0.013, 0.071, 0.12):  # the printed form with these constants is the solution
    pt = {hopper_derivation.t: t_num, hopper_derivation.dd_td: -1.3, m1: 4.09, m2: 12.3, l0: 0.291, K: 8000, g: 9.8}
    assert abs(float(form.subs(consts).subs(pt) - d_sol.subs(pt))) < 1e-12

# %% [markdown]
# The stance ends when the spring is back at $l_0$ (`solve` $d(t_s) = l_0$); $\dot d$ there by `diff`:

# %%
t_s_expr = hopper_derivation.stance_duration(form)
show("9", hopper_derivation.t_s, t_s_expr)
printed_ts = sp.pi / hopper_derivation.omega + 2 * hopper_derivation.phi / hopper_derivation.omega  # (9): t_s = pi/w + 2 phi/w
assert sp.simplify(t_s_expr - printed_ts) == 0
dd_lo = hopper_derivation.liftoff_radial_speed(form, t_s_expr)
show("9", sp.Symbol(r"\dot{d}_{lo}"), dd_lo)
assert sp.simplify(dd_lo.subs(consts) + hopper_derivation.dd_td) == 0  # (9): d_lo = -d_td, as printed
print("t_s and d_lo = -d_td as printed")

# %% [markdown]
# ### 4.2 The leg rotation: angular momentum about the toe
# (9) prints $H_c = (J_1 + J_2 + m_1(d + l_1/2)^2 + m_2(d + l_1)^2)\dot\theta_{1m} + J_2\dot\theta_2$; the derivation keeps
# the inertia $I(d)$ abstract while expanding, and `solve`s for $\dot\theta_1$:

# %%
H_expr = hopper_derivation.momentum_about_toe()
show("9", hopper_derivation.H_c, H_expr)
printed_H = (J1 + J2 + m1 * (d + l1 / 2) ** 2 + m2 * (d + l1) ** 2) * dth1 + J2 * hopper_dynamics.dth2
assert sp.simplify(H_expr.subs(hopper_derivation.inertia(d), hopper_dynamics.inertia_about_toe(d)) - printed_H) == 0
assert sp.simplify(printed_H - hopper_dynamics.angular_momentum_about_toe_stance()) == 0  # the model's H
rate = hopper_derivation.leg_rate_from_momentum(H_expr)
show("9", dth1, rate)
slope = hopper_derivation.inertia_slope()
show("9", sp.Subs(sp.Derivative(hopper_derivation.inertia(d), d), d, l0), slope)
assert sp.simplify(slope - 2 * hopper_dynamics.M * hopper_dynamics.r_c0) == 0  # I'(l0) = 2 M r_c

# %% [markdown]
# To first order in the small $d - l_0$ and $\dot\theta_2$ (`series`), with $I(l_0) = I_s$ and $I'(l_0) = 2Mr_c$:

# %%
rate1 = hopper_derivation.first_order(rate)
show("9", sp.Symbol(r"\dot{\theta}_{1m}"), rate1)

# %% [markdown]
# (9) prints $\dot\theta_{1m} = \frac{H}{I_{con}} - 2(m_1 + m_2)\frac{H}{I_{con}}I_{com}(d - l_0) - \frac{J_2}{I_{con}}\dot\theta_2$ and
# $\theta_{1m}(t) = \theta_{10} + \frac{H}{I_{con}}t - 2H_c(m_1 + m_2)\frac{I_{com}}{I_{con}^2}\int_0^t(d - l_0)dt - \frac{J_2}{I_{con}}(\theta_{2s}(t) - \theta_{2s}(0))$,
# $I_{con} = I_s$.  The angle is right with $I_{com} = r_c$ (the paper's $l_{com}$); with that same $I_{com}$ the printed
# rate lacks a factor $1/I_{con}$ in its second term (it is then not the derivative of the printed angle):
# erratum `hopper.eq9_th1m_rate`.

# %%
Icom = hopper_derivation.r_c
printed_rate = hopper_derivation.H_c / hopper_derivation.I_s - 2 * hopper_derivation.M_t * hopper_derivation.H_c / hopper_derivation.I_s * Icom * (d - l0) - J2 / hopper_derivation.I_s * hopper_dynamics.dth2
show("9", sp.Symbol(r"\dot{\theta}_{1m}^{printed} - \dot{\theta}_{1m}"), sp.factor(printed_rate - rate1))  # I_com = r_c
assert sp.simplify(printed_rate.subs(Icom, hopper_derivation.r_c / hopper_derivation.I_s) - rate1) == 0  # with the missing 1/I_con restored
theta1m = hopper_derivation.leg_angle(rate1)
show("9", sp.Symbol(r"\theta_{1m}(t)"), theta1m)
tau = hopper_derivation.tau
printed_angle = (hopper_derivation.th1_0 + hopper_derivation.H_c / hopper_derivation.I_s * hopper_derivation.t
                 - 2 * hopper_derivation.H_c * hopper_derivation.M_t * Icom / hopper_derivation.I_s**2 * sp.integrate(form.subs(hopper_derivation.t, tau) - l0, (tau, 0, hopper_derivation.t))
                 - J2 / hopper_derivation.I_s * (hopper_derivation.th2_s(hopper_derivation.t) - hopper_derivation.th2_s(0)))
assert sp.simplify(printed_angle - theta1m) == 0
assert sp.simplify(sp.diff(theta1m, hopper_derivation.t) - rate1.subs({d: form, hopper_dynamics.dth2: hopper_derivation.th2_s(hopper_derivation.t).diff(hopper_derivation.t)})) == 0
print("theta_1m(t) as printed; its rate is the derived first-order rate")

# %% [markdown]
# The upper body follows (7) over $T_2 = \sigma_s t_s$ (choice `swing_duration`; (9) prints $T_2 = t_s$) and is held after:

# %%
swing = hopper_derivation.swing_profile()
show("7", hopper_derivation.th2_s(hopper_derivation.t), swing)
C_s, D_s, w2s = hopper_derivation.delta_s / 2, hopper_dynamics.th2, sp.pi / hopper_derivation.T_2  # (7): C_s = Delta/2, D_s = th2_td, w_2s = pi/T
assert sp.simplify(sp.piecewise_fold(swing).args[0][0] - (C_s * (1 - sp.cos(w2s * hopper_derivation.t)) + D_s)) == 0  # the swing
theta1m_sw = hopper_derivation.with_swing(theta1m)

# %% [markdown]
# ### 4.3 The gravity term of (9)
# Gravity changes $H_c$ at the rate of its torque about the toe, $-\partial V/\partial\theta_1$; to first order about the
# vertical, and integrated along $\theta_{1m}$ once (one Picard step) and twice:

# %%
torque = hopper_derivation.gravity_torque(st)
show("9", sp.Symbol(r"\dot{H}_{c,grav}"), torque)
torque_lin = hopper_derivation.linear_gravity(torque)
show("9", sp.Symbol(r"\dot{H}_{c,grav}"), torque_lin)
printed_grav = g * (m1 * (l0 + l1 / 2) + m2 * (l0 + l1))  # (9): th1d_grav = (g (m1 (l0 + l1/2) + m2 (l0 + l1)) / I_con) int th1
assert sp.simplify((torque_lin / th1).subs(hopper_derivation.ABBREVIATIONS) - printed_grav) == 0
dgrav = hopper_derivation.gravity_rate(torque_lin, theta1m_sw)
grav = hopper_derivation.gravity_angle(torque_lin, theta1m_sw)
show("9", sp.Symbol(r"\dot{\theta}_{1grav}(t_s)"), sp.collect(sp.expand(dgrav), [hopper_derivation.H_c, hopper_derivation.delta_s, hopper_derivation.th1_0]))
print("theta_1grav(t_s) has", sp.count_ops(grav), "operations (shown through A_s below)")

# %% [markdown]
# ### 4.4 $A_s$, $B_s$ of (9)
# At lift-off (printed with $\theta_{1lo}$ and $\dot\theta_{1lo}$ swapped: erratum `hopper.eq9_swap`),
# $\theta_{1lo} = \theta_{1m}(t_s) + \theta_{1grav}(t_s)$, $\dot\theta_{1lo} = \dot\theta_{1m}(t_s) + \dot\theta_{1grav}(t_s)$,
# $\theta_{2lo} = \theta_{2td} + \Delta\theta_{2s}$, $\dot d_{lo} = -\dot d_{td}$, with $H_c = I_s\dot\theta_{10}$; the `jacobian`s:

# %%
rate_t = hopper_derivation.with_swing(rate1.subs({d: form, hopper_dynamics.dth2: hopper_derivation.th2_s(hopper_derivation.t).diff(hopper_derivation.t)}))
A_s, B_s = hopper_derivation.stance_matrices(hopper_derivation.at_liftoff(theta1m_sw) + grav, hopper_derivation.at_liftoff(rate_t) + dgrav, -hopper_derivation.dd_td)
show("9", sp.Symbol("A_s"), A_s.applyfunc(lambda e: sp.collect(e, [hopper_derivation.t_s, hopper_derivation.I_s])))
show("9", sp.Symbol("B_s"), B_s)

# %% [markdown]
# Evaluated at the vertical operating point ($\dot d_{td} = -\dot d_0$, $\sigma_s$ of the model) and against finite
# differences of the full nonlinear stance (the model's own flow, energy regulation on):

# %%
pl = hopper_analysis.plant(cfg)
dd0_v, sigma_v = cfg["plant"]["dd0"]["value"], cfg["controller"]["sigma_s"]["value"]
plant_values = {hopper_derivation.dd_td: -dd0_v, **dict(zip(hopper_derivation.PLANT, pl.values))}
at_op = {k: sp.Float(v.subs(hopper_derivation.ABBREVIATIONS).subs(plant_values)) for k, v in {**consts, **hopper_derivation.ABBREVIATIONS}.items()}
at_op[hopper_derivation.t_s] = t_s_expr.subs(at_op)
at_op.update({hopper_derivation.T_2: sigma_v * at_op[hopper_derivation.t_s], **plant_values})  # the numbers of w, phi, A, B, t_s, I_s, r_c, M
As_num = np.array(A_s.subs(at_op), float)
Bs_num = np.array(B_s.subs(at_op), float)
M_ = hopper_analysis.matrices_report(cfg)  # the library's maps and the full model's finite differences
assert np.allclose(As_num, M_["A_s"], atol=1e-12) and np.allclose(Bs_num[:, 0], M_["B_s"], atol=1e-12)
for k in ("A_s", "A_s_full_fd", "B_s", "B_s_full_fd"):
    print(k, "\n", np.array(M_[k]))
Js = np.array(M_["A_s_full_fd"])
rel = np.abs(As_num[:2, :2] - Js[:2, :2]) / np.abs(Js[:2, :2])
print("relative difference of the th1 block:", rel.max())
assert rel.max() < 0.04
assert abs(Js[3, 3]) < 1e-3  # energy regulation: dd_lo does not depend on dd_td (the paper's -1 is the passive spring)

# %% [markdown]
# ### 4.5 Lift-off, $\Gamma_{s\to f}$ of (10)
# The COM velocity (3) at $d = l_0$, written as a matrix on $x_s^+$ (`jacobian` with the angle in the entries frozen):

# %%
G_sf = hopper_derivation.liftoff_transition()
show("10", sp.Symbol(r"\Gamma_{s \to f}"), G_sf)
M_sum = m1 + m2
Tr42 = m1 / M_sum * (d + l1 / 2) * sp.cos(th1) + m2 / M_sum * ((d + l1) * sp.cos(th1))
Tr52 = m1 / M_sum * (d + l1 / 2) * sp.sin(th1) + m2 / M_sum * ((d + l1) * sp.sin(th1))
printed_Gsf = sp.Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, Tr42, 0, sp.sin(th1)],
                         [0, -Tr52, 0, sp.cos(th1)]]).subs(d, l0)
assert (G_sf - printed_Gsf).applyfunc(sp.simplify) == sp.zeros(5, 4)
vel = hopper_dynamics.liftoff_com_velocity()
assert (G_sf * hopper_derivation.x_s - sp.Matrix([th1, dth1, hopper_dynamics.th2, *vel])).applyfunc(sp.simplify) == sp.zeros(5, 1)
print("(10) as printed, Tr42 and Tr52 at d = l0; it reproduces the lift-off map (3) exactly")

# %% [markdown]
# ### 4.6 Flight, $A_f$, $B_f$ of (11)
# $\theta_1$ is cyclic about the COM: its momentum is conserved.  The flight time from the ballistic height (`dsolve`,
# `solve`), the leg angle from the momentum (`solve`, `integrate`):

# %%
p_th1 = hopper_derivation.flight_momentum(fl)
show("11", sp.Symbol(r"p_{\theta_1}"), p_th1)
height = hopper_derivation.ballistic_height()
show("11", sp.Symbol("y(t) - y(0)"), height)
t_f_expr = hopper_derivation.flight_duration(height)
show("11", hopper_derivation.t_f, t_f_expr)
assert sp.simplify(height.diff(hopper_derivation.t).subs(hopper_derivation.t, t_f_expr) + hopper_derivation.dy_lo) == 0  # yd_td = -yd_lo: the -1 of A_f
theta1_td = hopper_derivation.flight_leg_angle(p_th1)
show("11", sp.Symbol(r"\theta_{1td}"), theta1_td)
A_f, B_f = hopper_derivation.flight_matrices(theta1_td)
show("11", sp.Symbol("A_f"), A_f)
show("11", sp.Symbol("B_f"), B_f)
R_lu = -J2 / (J1 + J2 + m1 * m2 / (m1 + m2) * (l1 / 2) ** 2)  # (11) as printed
printed_Af = sp.eye(5)
printed_Af[0, 1], printed_Af[4, 4] = hopper_derivation.t_f, -1
assert A_f == printed_Af and (B_f - sp.Matrix([R_lu, 0, 1, 0, 0])).applyfunc(sp.simplify) == sp.zeros(5, 1)
print("(11) as printed, R_l/u included")

# %% [markdown]
# ### 4.7 Touch-down, $\Gamma_{f\to s}$ of (12)
# $\dot\theta_1^+$ from the angular momentum about the toe, $\dot d^+$ the radial COM velocity (5), as a matrix on $x_f^+$:

# %%
G_fs = hopper_derivation.touchdown_transition()
show("12", sp.Symbol(r"\Gamma_{f \to s}"), G_fs)
I_s_e, I_f_e = hopper_dynamics.I_s, hopper_dynamics.I_f
T24 = (m1 * (l0 + l1 / 2) * sp.cos(th1) + m2 * ((l0 + l1) * sp.cos(th1))) / I_s_e  # first printed pair
T25 = (m1 * (l0 + l1 / 2) * sp.sin(th1) + m2 * ((l0 + l1) * sp.sin(th1))) / I_s_e
printed_Gfs = sp.Matrix([[1, 0, 0, 0, 0], [0, I_f_e / I_s_e, 0, T24, -T25], [0, 0, 1, 0, 0],
                         [0, 0, 0, sp.sin(th1), sp.cos(th1)]])  # the printed I_f / I_g read as I_f / I_s (erratum hopper.eq12_Ig)
assert (G_fs - printed_Gfs).applyfunc(sp.simplify) == sp.zeros(4, 5)
T24_normalized = m1 / M_sum * (l0 + l1 / 2) * sp.cos(th1) + m2 / M_sum * ((l0 + l1) * sp.cos(th1))  # the later print
show("12", sp.Symbol(r"T_{24}^{normalized} / T_{24}"), sp.simplify(T24_normalized / G_fs[1, 3]))  # erratum hopper.eq12_T24
assert sp.simplify(T24_normalized - G_fs[1, 3]) != 0
printed_If = I_s_e - (m1 + m2) * hopper_dynamics.r_c0**2  # I_f = I_s - (m1 + m2)(x_con^2 + y_con^2)
assert sp.simplify(printed_If - I_f_e) == 0
print("(12) as printed (first pair T24, T25), with I_g -> I_s; I_f of Sec. 3.2.4 as printed")

# %% [markdown]
# ### 4.8 The Poincaré map (13)
# The products, with $A_s$ written by its entries $a_{ij}$ (the derived ones above) to keep them readable:

# %%
a_sym = sp.Matrix(2, 2, lambda i, j: sp.Symbol(f"a_{{{i + 1}{j + 1}}}"))
b_sym = sp.Matrix([sp.Symbol("b_1"), sp.Symbol("b_2")])
A_s_g = sp.Matrix(sp.BlockDiagMatrix(a_sym, sp.diag(1, -1)))
B_s_g = sp.Matrix([b_sym, sp.Matrix([1, 0])])
Abar, B1bar, B2bar = hopper_derivation.poincare_matrices(A_s_g, B_s_g, A_f, B_f, G_sf, G_fs)
show("13", sp.Symbol(r"\bar{A}"), Abar.applyfunc(sp.factor))
show("13", sp.Symbol(r"\bar{B}_1"), B1bar)
show("13", sp.Symbol(r"\bar{B}_2"), B2bar.applyfunc(sp.factor))

# %% [markdown]
# **The section state is degenerate.**  At $\theta_1 = 0$ the 4th row of $\bar A$ is $r_c$ times its 2nd (in the first four
# columns): $\dot x = r_c\cos\theta_1\dot\theta_1 + \sin\theta_1\dot d$ at lift-off.  So $\bar A$ has a structural zero eigenvalue and,
# with one input, $(\bar A, \bar B_2)$ an uncontrollable mode; the 4th entry of $K_f$ is weakly determined by any pole-placement
# rule (it trades off against the 2nd).  Symbolically, then in numbers at the vertical operating point:

# %%
vertical = {th1: 0}
assert (Abar[3, :4] - hopper_dynamics.r_c0 * Abar[1, :4]).subs(vertical).applyfunc(sp.simplify) == sp.zeros(1, 4)
print("Gamma_sf =\n", np.array(M_["Gamma_sf"]), "\nGamma_fs =\n", np.array(M_["Gamma_fs"]))
print("A-bar =\n", np.array(M_["Abar"]))
print("B-bar_1 =", np.array(M_["B1"]), " B-bar_2 =", np.array(M_["B2"]))
print(f"I_s = {M_['I_s']:.4f} kg m^2, I_f = {M_['I_f']:.4f} kg m^2, r_c = {M_['r_c']:.4f} m, R_l/u = {M_['R']:.4f}")
print("eig(A-bar) =", np.linalg.eigvals(np.array(M_["Abar"])))
A_ = np.array(M_["Abar"])
assert np.allclose(A_[3, :4], pl.r_c * A_[1, :4], atol=1e-12)

# %% [markdown]
# The flight map (11) is exact at the vertical operating point (finite differences of the full flight):

# %%
for k in ("A_f", "A_f_full_fd", "B_f", "B_f_full_fd"):
    print(k, "\n", np.array(M_[k]))
assert np.allclose(M_["A_f"], M_["A_f_full_fd"], atol=1e-5) and np.allclose(M_["B_f"], M_["B_f_full_fd"], atol=1e-5)

# %% [markdown]
# $\Gamma_{s\to f}$ (10) and $\Gamma_{f\to s}$ (12) are exact *factorizations* of the lift-off and touch-down maps (checked above),
# but not their Jacobians: the $\theta_1$-dependence of the entries is dropped.

# %% [markdown]
# ## 5. Fixed point (14)-(18)
#
# The matrices depend on the state through the $\Gamma$'s and $t_f$; (15)-(18) evaluate them at the
# fixed point, recursively.  We solve the fixed point of the hop map with every matrix at its own
# state and check that (18), $x = (I - \bar A_{fix})^{-1}(\bar B_f c_f + \bar B_s c_s)$ (plus the column of
# the constrained $\dot y$), returns it.

# %%
Ks, Kf, cf, cs = (0, 0, -2.0, 0), (2.7, 0.55, -0.2, 1.5), (0.0, 0.0, 0.8, 0.0), (0.0,) * 4
vert = hopper_gaits.Vertical(dy=0.9)
x = hopper_gaits.fixed_point(pl, Ks, Kf, cf, cs, vert, guess=[0.02, 0.2, -0.1, 0.15])
P, hop = hopper_gaits.operating_matrices(pl, x, Ks, Kf, cf, cs, vert)
Acl, Bf_cl, Bs_cl = P.closed_loop(Ks, Kf)
rhs = Bf_cl @ np.append(cf, 0.0) + Bs_cl @ np.array(cs) + Acl[:, 4] * vert.dy
x18 = np.linalg.solve(np.eye(4) - Acl[:4, :4], rhs[:4])
print("hop-map fixed point", x, " (18):", x18)
assert np.allclose(x, x18, atol=1e-10)

# %% [markdown]
# ## 6. Table 1 in, Table 2 out
#
# **(a) Published inputs** (Table 1, $K_s$ and $K_f$ of Table 2, $c_f = [0,0,-0.1,0]$, $\dot y$ from the energy
# with $\dot d_0 = 1.5$ m/s): the fixed points are far from Table 2.  The hold gait shows why by hand:
# with $K_s = 0$ a fixed point needs $\Delta\theta_{2f} = K_f(\bar x + c_f) = 0$ with $\theta_1 = \dot\theta_1 = \dot x = 0$,
# i.e. $\theta_2 = -c_{f3} = 0.1$, whereas Table 2 prints $0.36$; and its $\dot y = 1.0$ contradicts $\dot d_0 = 1.5$.
#
# **(b) Inverse problem.** Only the scalar $u_0 = K_f c_f$ enters the controller.  With the published gains,
# $\dot y$ from Table 2 and one fitted $u_0$ per gait, the published fixed points *are* fixed points of our
# maps, to the printed rounding.
#
# **(c) $K_f$ rules.**  Dead-beat pole placement on the reduced map at the fixed point (recursive), and
# LQR ($Q = I$, $R = 1$).

# %%
claims_file = spec("hopper").claims_file(ROOT)  # the published values: comparison targets only
T2 = hopper_analysis.table2(cfg, claims_file)  # what the pipeline's rule hopper_table2 computes
print(hopper_analysis.table2_markdown(T2)[0])
published = {c["id"]: c["value"] for c in yaml.safe_load(claims_file.read_text())["claims"]}
XF = ["th1_lo", "dth1_lo", "th2_lo", "dx_lo", "dy_lo"]
for gait, r in T2.items():
    tab = np.array([published[f"hopper.table2.{gait}.{k}"] for k in XF])
    fit = np.array([*r["inverse"]["x"], r["inverse"]["dy"]])
    pub = np.array([*r["published_inputs"]["x"], r["published_inputs"]["dy"]])
    print(f"{gait:8s} |fit - Table 2| max = {np.abs(fit - tab).max():.4f}   |published inputs - Table 2| max = "
          f"{np.abs(pub - tab).max():.3f}   u0 = {r['inverse']['u0']:.4f} (printed c_f gives {-0.1 * r['K_f_published'][2]:.4f})")
    assert np.abs(fit - tab).max() < 0.01  # agreement to the printed two decimals (+ half a unit)
assert abs(T2["hold"]["published_inputs"]["x"][2] - 0.1) < 1e-9  # the hand-checked hold case

# %%
for gait, r in T2.items():
    Kp, Kd, Kl = (np.array(v) for v in (r["K_f_published"], r["inverse"]["K_f_deadbeat"], r["inverse"]["K_f_lqr"]))
    print(f"{gait:8s} published {Kp}  dead-beat {np.round(Kd, 3)}  LQR {np.round(Kl, 3)}  "
          f"max|dead-beat - published| = {np.abs(Kd - Kp).max():.3f}")
    if gait == "mirror":
        assert np.abs(Kd - Kp).max() < 0.1

# %% [markdown]
# Dead-beat reproduces all four entries of the mirror gait within 0.1 and $K_{f1}$, $K_{f3}$ of the double
# gait within 0.1; for hold and upright $K_{f1}$ is 0.3 off; no rule we tried reproduces the 4th entry
# (the weakly determined one, section 4) nor the double gait's $K_{f2}$.  The published gains are not dead-beat on our maps (their
# $\rho(\bar A_{fix})$ is 0.17-0.92), so the paper's exact rule remains unknown.

# %% [markdown]
# ## 7. The four gaits in the full nonlinear model (Figs. 4-7)
#
# Published $K_s$, $K_f$; $u_0$ and $\dot d_0$ from the inverse problem.  The fixed point $z^*$ of the simulated
# lift-off return map is found by Newton; $\rho(J)$ is the spectral radius of its finite-difference Jacobian.

# %%
import matplotlib.pyplot as plt

cfg_short = {**cfg, "simulation": {**cfg["simulation"], "hops": 8}}  # 8 of the pipeline's 30 hops: the time budget


def gait_run(gait):
    """The core of the pipeline's rule hopper_gait (its sigma_s sensitivity is left to it)."""
    Ks_g, Kf_g, _, cs_g = hopper_analysis.published_gait(cfg, gait)
    inv_g = T2[gait]["inverse"]
    params = hopper_analysis.full_params(cfg, Ks_g, Kf_g, np.array(inv_g["c_f"]), cs_g, inv_g["dd0"])
    run = hopper_analysis.full_gait(cfg_short, params, hopper_analysis.section_z(inv_g["x"], inv_g["dy"]))
    return dict(params=params, z_star=run["z_star"], rho=run["rho"], traj=run["traj"],
                empirical_rate=hopper_analysis.empirical_rate(run["err"]), summary=hopper_analysis.gait_summary(run))


# the runs take a minute or two: kept in the derived-model cache (core/cache.py), keyed on gaitlab's sources,
# this notebook's inputs and the version of gait_run above (bump it when gait_run changes)
runs_key = cache.source_key("notebooks/hopper.py:gait_run v1", "gaitlab.hopper",
                            extra=json.dumps([cfg_short, T2], sort_keys=True, default=str))
RUNS = cache.cached("hopper-notebook-gaits", runs_key, lambda: {gait: gait_run(gait) for gait in hopper_gaits.GAITS})
for gait, r in RUNS.items():
    summ, inv_g = r["summary"], T2[gait]["inverse"]
    print(f"{gait:8s} z* = {np.round(r['z_star'], 4)}  rho(J full) = {r['rho']:.3f}  rho(A_fix) = {inv_g['rho_Abar']:.3f}"
          f"  measured rate = {r['empirical_rate']:.3f}  xd = {summ['mean_dx']:.3f} m/s  th2 lo/td = "
          f"{summ['th2_lo']:.3f}/{summ['th2_td']:.3f}")
    assert abs(r["empirical_rate"] - r["rho"]) < 0.1  # the perturbed run contracts at the Jacobian's rate

# %%
fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True, constrained_layout=True)
names = [state.name for state in model.states]
for ax, gait in zip(axes.flat, hopper_gaits.GAITS):
    tr = RUNS[gait]["traj"]
    for state, label in (("th1", r"$\theta_1$"), ("th2", r"$\theta_2$")):
        ax.plot(tr.t, tr.x[:, names.index(state)], label=label)
    ax.set_title(gait)
    ax.set_ylabel("angle (rad)")
for ax in axes[1]:
    ax.set_xlabel("$t$ (s)")
axes[0, 0].legend(loc="upper right")
plt.show()

# %% [markdown]
# The energy regulation reaches its target in every gait: the energy just before each lift-off of a
# perturbed run, against $E_{ref}$, and the largest joint power during extension, whose work the thrust
# compensated as it was done (tests/test_hopper_energy.py checks the same with the energy computed by hand):

# %%

for gait in hopper_gaits.GAITS:
    r = RUNS[gait]
    fh = FullHopper(r["params"])
    pv = dict(zip(fh.model.p, fh.p))
    E_ref = float(controller.design_energy().subs(pv))
    tr = r["traj"]  # the perturbed run above
    onames = [o.name for o in fh.model.outputs]
    out = lambda t_, x_, d_, name, fh=fh, onames=onames: fh.sim.num.outputs(t_, x_, d_, fh.p)[onames.index(name)]
    miss = [out(e.t, e.x_minus, e.d_minus, "energy") - E_ref for e in tr.events if e.name == "liftoff"]
    ext = np.nonzero(tr.mode == hopper_model.EXTENSION)[0]
    power = [out(tr.t[i], tr.x[i], tr.d[i], "tau2") * tr.x[i, fh.names.index("dth2")] for i in ext]
    print(f"{gait:8s} max |E_lo - E_ref| = {max(map(abs, miss)):.1e} J over {len(miss)} lift-offs; "
          f"largest joint power during extension {max(map(abs, power)):.2f} W")
    assert max(map(abs, miss)) < 1e-8  # J (choice energy_regulation)

# %%
rho = {g: RUNS[g]["rho"] for g in hopper_gaits.GAITS}
print("rho(J):", {g: round(v, 3) for g, v in rho.items()}, " slowest:", max(rho, key=rho.get),
      " every gait converges:", all(v < 1 for v in rho.values()))
assert max(rho, key=rho.get) == "mirror" and all(v < 1 for v in rho.values())  # the verdicts below

# %% [markdown]
# The pipeline draws these runs as Figs. 4-7 (`figures/hopper/fig4_hold.png` ...).
#
# **Verdicts.**  Hold hops in place with the torso inclined at the fixed $\theta_2$ and converges fast;
# double and upright hop forward, non-symmetrically (torso), and converge; upright converges faster
# than mirror and double (the paper's "fast").  Mirror hops forward symmetrically ($\theta_2^{lo} = -\theta_2^{td}$)
# and converges with the published gain, the slowest of the four as the paper says ($\rho(J)$ close to 1);
# this holds for every stance swing duration we tried (sigma_s 0.85-1, in the pipeline's gait results; the flight swing
# duration cannot matter: angular momentum is conserved in flight).  Being so close to 1, the mirror verdict
# is the one that depends on the energy regulation reaching its target: with a thrust set once at the
# bottom (the rejected reading of choice `energy_regulation`) the lift-off energy falls short by the torso's
# work in extension and the mirror gait does not converge.  The linear $\rho(\bar A_{fix})$ (the paper's measure)
# is a poor predictor of the full model's contraction; the Jacobian of the state-dependent hop map is a better one.

# %% [markdown]
# ## 8. Range of convergence (Sec. 6: "the linear Poincaré map by approximation ... has narrow range of convergence")
#
# `gaitlab.hopper.basin` starts each gait at its fixed point plus $r\,s_i$ along $\pm e_i$ of one section
# coordinate ($s$ = 60 deg for both angles, $\dot d_0/r_c$ for the leg rate, $\dot d_0$ for the velocity: choice
# `basin_scale`) and bisects the largest converging $r$, for the paper's recursive map (14)-(18) and for the
# full closed-loop model (a start converges if, without a fall, its Lyapunov level halves within 3x the hops
# the linearization needs: choice `basin_converged`).  With *constant* matrices (13) the map is linear and,
# since $\rho(\bar A_{fix}) < 1$, its basin is unbounded; the library's sweep finds exactly that here (every ray
# converges up to the largest amplitude tried, $10^3$ times the scale):

# %%
from gaitlab.hopper import analysis as hopper_analysis
from gaitlab.hopper import basin as hopper_basin

scale = hopper_basin.section_scales(pl, cfg["plant"]["dd0"]["value"])
assert np.isclose(scale[1], cfg["plant"]["dd0"]["value"] / pl.r_c) and np.isclose(scale[0], np.pi / 3)
inv = T2["double"]["inverse"]
Ks_d, Kf_d, _, cs_d = hopper_analysis.published_gait(cfg, "double")
lin = hopper_analysis.linear_analysis(pl, Ks_d, Kf_d, np.array(inv["c_f"]), cs_d, hopper_gaits.Vertical(dy=inv["dy"]), guess=inv["x"])
A_fix = lin["Abar_fix"][:4, :4]
const = hopper_basin.sweep(hopper_basin.PointMap(lambda x: ("ok", A_fix @ x)), np.zeros(4), A_fix, scale, hopper_basin.LINEAR_COORDS,
                dict(cfg["basin"], r_max=1e3))
print(f"double: rho(A_fix) = {np.max(np.abs(np.linalg.eigvals(A_fix))):.3f}, constant-matrix basin radius >= {const['radius']:g}")
assert const["radius"] == 1e3

# %% [markdown]
# The measured basins of the full model (pipeline rule `hopper_basin`, `results/hopper/basin.json` and
# `figures/hopper/basin.png`; radii in fractions of the scale, the smallest over the 8 rays; "narrow" below
# `basin.narrow` of config, choice `basin_narrow`) take some 8 x 4 x 5 full-model runs per gait: too long for this
# notebook, which stays within its time budget; `tests/test_hopper_basin.py` checks the sweep.
