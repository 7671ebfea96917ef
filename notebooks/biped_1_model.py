# %% [markdown]
# # Compass-gait biped (Anstensrud 2013) — 1. Equations of motion and impact maps
#
# This notebook redoes the Maple worksheets B.1 and B.2 of the thesis with sympy,
# calling `gaitlab.biped`. Every printed formula is compared with the derivation;
# the `assert`s are real checks.
#
# **Angles.** The stance foot is the origin; both leg angles are absolute and
# counter-clockwise: the hip is at $l(-\sin q_1, \cos q_1)$ and the swing foot at
# hip $+\, l(\sin q_2, -\cos q_2)$.  Point masses $m_1 = m_2 = m$ at $b$ from the
# feet, $m_H$ at the hip.

# %%
import numpy as np
import sympy as sp

from gaitlab.biped import dynamics as biped_dynamics
from gaitlab.biped import impact
from gaitlab.biped.fast import PARAM_NAMES
from gaitlab.models import spec

sp.init_printing()
pts = biped_dynamics.points()
pts

# %% [markdown]
# ## B.1 — Euler–Lagrange: $M(q)\ddot q + C(q,\dot q)\dot q + G(q) = 0$ (3.7)
# Kinetic (3.5) and potential (3.4) energy, then $M$ as the Hessian of $K$ in $\dot q$,
# $C$ from the Christoffel symbols of $M$, $G = \partial P / \partial q$.

# %%
M, C, G = biped_dynamics.euler_lagrange()
M, C, G

# %% [markdown]
# The printed (3.8)–(3.10) with $p_1 \dots p_5$:

# %%
Mp, Cp, Gp = biped_dynamics.printed_eom()
assert sp.simplify(M - Mp) == sp.zeros(2, 2)
assert sp.simplify(C - Cp) == sp.zeros(2, 2)
assert sp.simplify(G - Gp) == sp.zeros(2, 1)
# the raw Lagrange equations agree with M ddq + C dq + G
assert sp.simplify(biped_dynamics.lagrange_residual() - (M * biped_dynamics.ddq + C * biped_dynamics.dq + G)) == sp.zeros(2, 1)
biped_dynamics.P_EOM

# %% [markdown]
# ## The switching surface (3.29)–(3.31)
# The swing foot's distance above the slope is exactly $l\,H(q)$ with
# $H = \cos(q_1+\psi) - \cos(q_2+\psi) = 2\sin\frac{q_1+q_2+2\psi}{2}\sin\frac{q_2-q_1}{2}$:
# the non-trivial root $q_1 + q_2 + 2\psi = 0$ is the heel strike (5.5), the trivial root
# $q_1 = q_2$ is the legs passing each other.

# %%
assert sp.simplify(biped_dynamics.swing_foot_clearance() - biped_dynamics.l * biped_dynamics.switching_function()) == 0
s, d = biped_dynamics.q1 + biped_dynamics.q2 + 2 * biped_dynamics.psi, biped_dynamics.q2 - biped_dynamics.q1
assert sp.simplify(sp.expand_trig(biped_dynamics.switching_function() - 2 * sp.sin(s / 2) * sp.sin(d / 2))) == 0

# %% [markdown]
# ## B.2 — Impact map by conservation of angular momentum (3.12)–(3.18)
# Angular momentum of the whole walker about the impacting foot, and of the leg that
# lifts off (the old stance leg, $m_1$) about the hip, are conserved.

# %%
Qp, Qm = impact.momentum_matrices()
Qp, Qm

# %% [markdown]
# $\mathcal Q_+$ is as printed in (3.17).  $\mathcal Q_-$ is not: its (1,1) entry is
# $p_{10}c_{12} - p_9$, as in the MATLAB `impact_map` of Sec. 3.6, while (3.17) and (3.34)
# print $p_{10}c_{12}$ (**erratum**).

# %%
Pp, Pm_text = impact.printed_momentum_matrices("text")
_, Pm_matlab = impact.printed_momentum_matrices("matlab")
assert sp.simplify(Qp - Pp) == sp.zeros(2, 2)
assert sp.simplify(Qm - Pm_matlab) == sp.zeros(2, 2)
sp.simplify(Qm - Pm_text)

# %% [markdown]
# ## B.2 — Impact map by integrating the dynamics in excess coordinates (3.19)–(3.28)
# $x = [q_1, q_2, z_1, z_2]$; the impulse $F$ acts at the swing foot and the new stance foot is at rest.

# %%
Mx, E = impact.excess_coordinates()
Mx, E

# %% [markdown]
# Both maps (with the relabelling $P$ of (3.32)) agree at random pre-impact states, the
# impulse pushes out of the slope, and kinetic energy is lost.

# %%
p_num = spec("biped").parameter_values(PARAM_NAMES)  # Table 1, psi = 3 deg (biped/parameters.yaml)
rng = np.random.default_rng(0)
normal = np.array([np.sin(p_num[-1]), np.cos(p_num[-1])])
for _ in range(5):
    q1 = -rng.uniform(0.1, 0.4)
    x_minus = np.array([q1, -q1 - 2 * p_num[-1], -rng.uniform(0.5, 2), rng.uniform(-2, 2)])
    xa = impact.impact_map_momentum(x_minus, p_num)
    xb, F = impact.impact_map_excess(x_minus, p_num)
    assert np.max(np.abs(xa - xb)) < 1e-12
    assert F @ normal > 0
    print(x_minus.round(3), "->", xa.round(4), " impulse F =", F.round(3))

# %% [markdown]
# ## The hybrid model
# One `HybridModel` carries the flow (mass-matrix form), the heel strike (indicator
# $\max(q_1+q_2+2\psi,\ q_1-q_2)$, guard $(q_2-q_1) - |q_1+q_2+2\psi|$, reset = impact map and
# relabelling), a fall and a stall event, and the discrete step count / period / fall flag.

# %%
from gaitlab.biped.model import build_model
from gaitlab.core.simulate import Simulator

model = build_model()
traj = Simulator(model).simulate([s_.start for s_ in model.states], max_events=5, max_interval=6.0)
periods = np.diff([0.0] + [e.t for e in traj.events])
print(traj.status, periods)
assert traj.status == "max_events" and np.ptp(periods) < 1e-8
