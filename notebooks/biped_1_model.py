# %% [markdown]
# # Compass-gait biped (Anstensrud 2013) — 1. Equations of motion and impact maps
#
# This notebook redoes the Maple worksheets B.1 and B.2 of the thesis in sympy, one
# operation per cell: each step is one function of `gaitlab.biped.derivation` (the same
# steps the library's model is built from), and each result is shown as an equation
# numbered as in the thesis.  Every printed formula is compared with the derivation;
# the `assert`s are real checks.
#
# **Angles.** The stance foot is the origin; both leg angles are absolute and
# counter-clockwise: the hip is at $l(-\sin q_1, \cos q_1)$ and the swing foot at
# hip $+\, l(\sin q_2, -\cos q_2)$.  Point masses $m_1 = m_2 = m$ at $b$ from the
# feet, $m_H$ at the hip, $l = a + b$.

# %%
# %matplotlib inline
import numpy as np
import sympy as sp
from IPython.display import display

from gaitlab.biped import impact
from gaitlab.biped import derivation as biped_derivation
from gaitlab.biped import dynamics as biped_dynamics
from gaitlab.core.equations import labelled
from gaitlab.biped.fast import PARAM_NAMES
from gaitlab.models import spec

sp.init_printing()
q, dq, ddq = biped_dynamics.q, biped_dynamics.dq, biped_dynamics.ddq
masses = biped_dynamics.MASSES
pts = biped_dynamics.points()
for name, r in pts.items():
    display(labelled("3.3", rf"r_{{\text{{{name.replace('_', ' ')}}}}}", r))
# the same points by B.1's homogeneous transformations (H01, H1h, H02, H2e)
for name, r in biped_dynamics.printed_frame_origins().items():
    assert sp.simplify(r - pts[name]) == sp.zeros(2, 1), name

# %% [markdown]
# ## B.1 — Euler–Lagrange: $M(q)\ddot q + C(q,\dot q)\dot q + G(q) = 0$ (3.7)
#
# **Velocities** of the point masses by the chain rule (B.1's `Do1x := diff(o1x, q1)·Dq1`):

# %%
vel = {k: biped_derivation.velocity(pts[k], q, dq) for k in masses}
for k, v in vel.items():
    display(labelled("3.15", rf"v_{{\mathrm{{{k}}}}}", sp.simplify(v)))

# %% [markdown]
# **Kinetic energy** $\mathcal K = \tfrac12 \sum_i m_i |v_i|^2$ and **potential energy**
# $\mathcal P = g\sum_i m_i y_i$, its constant fixed so that $\mathcal P = 0$ with both legs vertical
# (B.1's `P0`):

# %%
K = sp.simplify(biped_derivation.kinetic_energy(vel, masses))
display(labelled("3.5", r"\mathcal{K}", K))
P_raw = biped_derivation.potential_energy({k: pts[k][1] for k in masses}, masses, biped_dynamics.g)
P = biped_derivation.shift_to_zero(P_raw, {q[0]: 0, q[1]: 0})
display(labelled("3.4", r"\mathcal{P}", sp.simplify(P)))
assert sp.simplify(K - biped_dynamics.kinetic_energy()) == 0 and sp.simplify(P - biped_dynamics.potential_energy()) == 0

# %% [markdown]
# **Inertia matrix** as the Hessian of $\mathcal K$ in $\dot q$ (B.1's `m11 := diff(K0, Dq1, Dq1)`):

# %%
M = sp.simplify(biped_derivation.mass_matrix_from_hessian(K, dq))
display(labelled("3.8", "M(q)", M))

# %% [markdown]
# **Christoffel symbols** of the first kind,
# $c_{ijk} = \tfrac12\left(\partial_{q_i} M_{kj} + \partial_{q_j} M_{ki} - \partial_{q_k} M_{ij}\right)$,
# and $C_{kj} = \sum_i c_{ijk}\,\dot q_i$:

# %%
for i in range(2):
    for j in range(2):
        for k in range(2):
            c = sp.simplify(biped_derivation.christoffel_symbol(M, q, i, j, k))
            if c != 0:
                display(labelled("3.9", f"c_{{{i + 1}{j + 1}{k + 1}}}", c))
C = biped_derivation.coriolis_from_christoffel(M, q, dq).applyfunc(sp.simplify)
display(labelled("3.9", r"C(q, \dot q)", C))

# %% [markdown]
# **Gravity vector** $G = \partial \mathcal P / \partial q$:

# %%
G = sp.simplify(biped_derivation.gravity_vector(P, q))
display(labelled("3.10", "G(q)", G))

# %% [markdown]
# ### Against the printed (3.8)–(3.10) with $p_1 \dots p_5$
# and against the raw Lagrange equations (3.6) $\frac{d}{dt}\partial_{\dot q}\mathcal L - \partial_q \mathcal L$,
# computed without the Christoffel symbols; and $\dot M - 2C$ is skew-symmetric.

# %%
Mp, Cp, Gp = biped_dynamics.printed_eom()
for name, got, printed in (("M", M, Mp), ("C", C, Cp), ("G", G, Gp)):
    difference = sp.simplify(got - printed)
    display(labelled("3.8\\text{–}3.10", rf"{name} - {name}_{{\mathrm{{printed}}}}", difference))
    assert difference == sp.zeros(*got.shape)
lagrange = biped_derivation.lagrange_equations(K - P, q, dq, ddq)
assert sp.simplify(lagrange - (M * ddq + C * dq + G)) == sp.zeros(2, 1)
N = sp.simplify(biped_derivation.time_derivative(M, q, dq) - 2 * C)
display(labelled("", r"\dot M - 2C", N))
assert sp.simplify(N + N.T) == sp.zeros(2, 2)
for name, value in biped_dynamics.P_EOM.items():
    display(labelled("3.10", f"p_{{{name[1:]}}}", value))

# %% [markdown]
# ## The switching surface (3.29)–(3.31)
# The swing foot's distance above the slope is exactly $l\,H(q)$ with
# $H = \cos(q_1+\psi) - \cos(q_2+\psi) = 2\sin\frac{q_1+q_2+2\psi}{2}\sin\frac{q_2-q_1}{2}$:
# the non-trivial root $q_1 + q_2 + 2\psi = 0$ is the heel strike (5.5), the trivial root
# $q_1 = q_2$ is the legs passing each other.

# %%
H = biped_dynamics.switching_function()
display(labelled("3.31", "H(q)", H))
assert sp.simplify(biped_dynamics.swing_foot_clearance() - biped_dynamics.l * H) == 0
s, d = q[0] + q[1] + 2 * biped_dynamics.psi, q[1] - q[0]
assert sp.simplify(sp.expand_trig(H - 2 * sp.sin(s / 2) * sp.sin(d / 2))) == 0

# %% [markdown]
# ## B.2 — Impact map by conservation of angular momentum (3.12)–(3.18)
# Before the impact the stance foot is pinned and the velocities are those of the flow;
# after it the old swing foot is the pivot: the old swing leg rotates about it at $\dot q_2^+$,
# the old stance leg about the hip at $\dot q_1^+$ (both in the old labels), $\omega \times r$:

# %%
v_minus = impact.velocities_before()
v_plus = impact.velocities_after()
for k in masses:
    display(labelled("3.15", rf"v_{{\mathrm{{{k}}}}}^+", sp.simplify(v_plus[k])))
v_minus_printed, v_plus_printed = impact.printed_impact_velocities()
for k in masses:  # against the printed (3.15)
    assert sp.simplify(v_minus[k] - v_minus_printed[k]) == sp.zeros(2, 1)
    assert sp.simplify(v_plus[k] - v_plus_printed[k]) == sp.zeros(2, 1)

# %% [markdown]
# Conserved: the angular momentum of the whole walker about the impacting foot (3.13), and
# that of the leg that lifts off (the old stance leg, $m_1$) about the hip (3.16)
# (the text above (3.16) says "swing leg"; (3.16) itself uses $m_1$: **erratum**, wording only):

# %%
L_minus = sp.Matrix([biped_derivation.angular_momentum(pts, v_minus, masses, about=pts["swing_foot"]),
                     biped_derivation.angular_momentum(pts, v_minus, {"m1": masses["m1"]}, about=pts["hip"])])
L_plus = impact.conserved_momenta(v_plus)
display(labelled("3.13", r"L_{\mathrm{Biped}}^{(0)+}", sp.simplify(L_plus[0])))
display(labelled("3.16", r"L_{\mathrm{Swing}}^{(H)+}", sp.simplify(L_plus[1])))
assert sp.simplify(L_minus - impact.conserved_momenta(v_minus)) == sp.zeros(2, 1)

# %% [markdown]
# Both sides are linear in the rates: $\mathcal Q_+\dot q^+ = \mathcal Q_-\dot q^-$, the matrices being the
# Jacobians in the rates:

# %%
tidy = lambda e: sp.factor(sp.trigsimp(sp.expand(e)))  # as impact.momentum_matrices does
Qp = biped_derivation.coefficient_matrix(L_plus, [impact.dq1p, impact.dq2p]).applyfunc(tidy)
Qm = biped_derivation.coefficient_matrix(L_minus, dq).applyfunc(tidy)
display(labelled("3.17", r"\mathcal{Q}_+", Qp))
display(labelled("3.17", r"\mathcal{Q}_-", Qm))
assert (Qp, Qm) == impact.momentum_matrices()

# %% [markdown]
# $\mathcal Q_+$ is as printed in (3.17).  $\mathcal Q_-$ is not: its (1,1) entry is
# $p_{10}c_{12} - p_9$, as in the MATLAB `impact_map` of Sec. 3.6, while (3.17) and (3.34)
# print $p_{10}c_{12}$ (**erratum** `biped.eq3_17`).

# %%
Pp, Pm_text = impact.printed_momentum_matrices("text")
_, Pm_matlab = impact.printed_momentum_matrices("matlab")
assert sp.simplify(Qp - Pp) == sp.zeros(2, 2)
assert sp.simplify(Qm - Pm_matlab) == sp.zeros(2, 2)
display(labelled("3.17", r"\mathcal{Q}_- - \mathcal{Q}_-^{\mathrm{printed}}", sp.simplify(Qm - Pm_text)))

# %% [markdown]
# The impact map (3.18) and the relabelling $P$ of (3.32): $\dot q^+ = P\,\mathcal Q_+^{-1}\mathcal Q_-\,\dot q^-$ (3.33).

# %%
Pq = biped_derivation.impact_matrix(Qp, Qm, impact.P)
assert sp.simplify(Pq - impact.impact_matrix_momentum()) == sp.zeros(2, 2)
display(labelled("3.33", "P_q(q)_{11}", sp.simplify(Pq[0, 0])))

# %% [markdown]
# ## B.2 — Impact map by integrating the dynamics in excess coordinates (3.19)–(3.28)
# $x = [q_1, q_2, z_1, z_2]$ with $(z_1, z_2)$ the stance foot; the kinetic energy's Hessian in all
# four rates is $M_x$, and the swing foot $\Upsilon$ (3.23) gives $E = \partial\Upsilon/\partial x$:

# %%
pts_x = biped_dynamics.points(q[0], q[1], origin=(impact.z1, impact.z2))
vel_x = {k: biped_derivation.velocity(pts_x[k], impact.X_EXCESS, impact.DX_EXCESS) for k in masses}
Mx = sp.simplify(biped_derivation.mass_matrix_from_hessian(biped_derivation.kinetic_energy(vel_x, masses), impact.DX_EXCESS))
display(labelled("3.22", "M_x", Mx))
E = sp.simplify(biped_derivation.contact_jacobian(pts_x["swing_foot"], impact.X_EXCESS))
display(labelled("3.25", r"E = \partial\Upsilon / \partial x", E))
assert (Mx, E) == impact.excess_coordinates()
Mx_printed, E_printed = impact.printed_excess_coordinates()
display(labelled("3.22", r"M_x - M_x^{\mathrm{printed}}", sp.simplify(Mx - Mx_printed)))
display(labelled("3.25", r"E - E^{\mathrm{printed}}", sp.simplify(E - E_printed)))
assert sp.simplify(Mx - Mx_printed) == sp.zeros(4, 4) and sp.simplify(E - E_printed) == sp.zeros(2, 4)

# %% [markdown]
# The linear system (3.27) in $[\dot x^+; F]$, with the stance foot at rest before the impact ($\dot z^- = 0$):

# %%
A_imp, rhs_imp = biped_derivation.impact_system(Mx, E, sp.Matrix([*dq, 0, 0]))
display(labelled("3.27", r"\begin{bmatrix} M_x & -E^T \\ E & 0 \end{bmatrix}", A_imp))

# %% [markdown]
# Both maps (with the relabelling) agree at random pre-impact states, the impulse pushes out
# of the slope, and kinetic energy is lost.

# %%
p_num = spec("biped").parameter_values(PARAM_NAMES)  # Table 1, psi = 3 deg (biped/parameters.yaml)
rng = np.random.default_rng(0)
normal = np.array([np.sin(p_num[-1]), np.cos(p_num[-1])])
for _ in range(5):
    q1_minus = -rng.uniform(0.1, 0.4)
    x_minus = np.array([q1_minus, -q1_minus - 2 * p_num[-1], -rng.uniform(0.5, 2), rng.uniform(-2, 2)])
    xa = impact.impact_map_momentum(x_minus, p_num)
    xb, F = impact.impact_map_excess(x_minus, p_num)
    assert np.max(np.abs(xa - xb)) < 1e-12
    assert F @ normal > 0
    print(x_minus.round(3), "->", xa.round(4), " impulse F =", F.round(3))

# %% [markdown]
# ## The hybrid model
# One `HybridModel` carries the flow (mass-matrix form, built from the same steps as above),
# the heel strike (indicator $\max(q_1+q_2+2\psi,\ q_1-q_2)$, guard $(q_2-q_1) - |q_1+q_2+2\psi|$,
# reset = impact map and relabelling), a fall and a stall event, and the discrete step count /
# period / fall flag.  Five steps of the stable gait:

# %%
import matplotlib.pyplot as plt

from gaitlab.biped.model import build_model
from gaitlab.core.simulate import Simulator

model = build_model()
traj = Simulator(model).simulate([s_.start for s_ in model.states], max_events=5, max_interval=6.0)
periods = np.diff([0.0] + [e.t for e in traj.events])
print(traj.status, periods)
assert traj.status == "max_events" and np.ptp(periods) < 1e-8
assert sp.simplify(model.flows[0].mass[2:, 2:] - M) == sp.zeros(2, 2)

# %%
fig, ax = plt.subplots(figsize=(7, 3))
ax.plot(traj.t, traj.x[:, 0], label=r"$q_1$ (stance)")
ax.plot(traj.t, traj.x[:, 1], label=r"$q_2$ (swing)")
for e in traj.events:
    ax.axvline(e.t, color="0.8", lw=0.8, zorder=0)
ax.set_xlabel(r"$t$ (s)")
ax.set_ylabel("angle (rad)")
ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8)  # outside: over no data
fig.tight_layout()
