# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # The bouncing rod: derivation of the fixed point and its stability
#
# Miyamoto, Sano, Ikemata, Maruyama and Fujimoto, *A Study of Bouncing Rod Dynamics
# Aiming at Passive Running*.  This notebook re-derives every equation of the paper
# with sympy from the one model declaration in `gaitlab.rod.model`, and checks each
# step numerically against the full hybrid simulation.  Every `assert` is a real
# check: a failing identity fails the pipeline.
#
# **Conventions.** The slope descends in $+x$ at angle $\gamma$.  $\theta$ is the
# rod's angle from the slope normal, clockwise, so $\varphi=\theta+\gamma$ is its
# angle from the vertical; $u=(\sin\varphi,\cos\varphi)$ points from the contact end
# to the centre of mass, $l=L/2$.

# %%

import numpy as np
import sympy as sp

from gaitlab.core.notebook import at_repository_root
from gaitlab.rod import analysis as rod_analysis, fixed_point, model as rod_model, simplified

at_repository_root()  # the files read below are relative to the checkout's root, wherever the kernel started
sp.init_printing()
model = rod_model.build_model()
[(s.name, s.unit, s.description) for s in model.states]

# %% [markdown]
# ## 1. Flight (1) and collision (2)–(3)
#
# Flight is ballistic.  The collision is solved from three conditions: the axial
# rebound $\dot L^+=-e\dot L^-$ (2), the contact end sticking across the axis (the
# hinge), and the angular momentum about the contact point (3).  sympy solves them:

# %%
imp = rod_model.impact_map(-1)
imp[rod_model.dtheta]

# %% [markdown]
# This is Eq. (3): $(Ml^2+I)\dot\theta^+ = Ml(\dot x^-\cos\varphi-\dot y^-\sin\varphi)+I\dot\theta^-$.

# %%
phi = rod_model.theta + rod_model.gamma
eq3 = (rod_model.M * rod_model.l * (rod_model.dx * sp.cos(phi) - rod_model.dy * sp.sin(phi)) + rod_model.I * rod_model.dtheta) / (rod_model.M * rod_model.l**2 + rod_model.I)
assert sp.simplify(imp[rod_model.dtheta] - eq3) == 0

# %% [markdown]
# The post-collision velocity of the centre is $v^+=\dot L^+u+l\dot\theta^+u_\perp$.
# The appendix's (34)–(35) drop the axial term $\dot L^+u$; the difference is
# $-e\dot L^-u$, of order $e$ (erratum `rod.eq34_35`):

# %%
err = simplified.printed_velocity_error()
err

# %%
u = rod_model.axis(rod_model.theta)
assert sp.simplify(err - (-rod_model.e * rod_model.axial_velocity(rod_model.theta, rod_model.dx, rod_model.dy)) * u) == sp.zeros(2, 1)

# %% [markdown]
# ## 2. The fixed point (13)–(22)
#
# `gaitlab.rod.fixed_point.derive` solves the conditions of Sec. IV step by step:

# %%
cf = fixed_point.derive()
for name, value in cf.steps.items():
    print(f"{name:35s} {value}")

# %% [markdown]
# The intermediate results equal the printed (8), (9), (11) and (17), with
# $\dot x^+_k=l\dot\theta$ (`w`) and $\dot y^+_k$ (`v_y`):

# %%
w, vy = sp.symbols("w v_y", positive=True)
xd = rod_model.l * w
printed_steps = {
    "(8) x_f": 2 * xd * (vy + xd * sp.tan(rod_model.gamma)) / rod_model.g,
    "(9) t_f": 2 * (vy + xd * sp.tan(rod_model.gamma)) / rod_model.g,
    "(11) dy-_{k+1}": -vy - 2 * xd * sp.tan(rod_model.gamma),
    "(17) dy+": 2 * rod_model.e * sp.tan(rod_model.gamma) / (1 - rod_model.e) * xd,
}
for key, printed_form in printed_steps.items():
    assert sp.simplify(cf.steps[key] - printed_form) == 0, key
    print(key, "agrees with the print")

# %% [markdown]
# (13) forces $\sin\varphi=0$: the posture at collision is vertical, (14) (the text
# says "Equation (13) means…"; it is (14), erratum `rod.text_eq13`).  The results:

# %%
cf.dtheta, cf.Ldot, cf.mean_speed

# %% [markdown]
# They equal the printed (20)–(22):

# %%
e, g, gam, l = rod_model.e, rod_model.g, rod_model.gamma, rod_model.l
printed = {
    "(20)": (cf.dtheta, sp.sqrt((1 - e) * sp.pi * g / (2 * (1 + e) * l * sp.tan(gam)))),
    "(21)": (cf.Ldot, sp.sqrt(2 * e**2 * sp.pi * l * g * sp.tan(gam) / ((1 + e) * (1 - e)))),
    "(22)": (cf.mean_speed, sp.sqrt((1 - e) * sp.pi * l * g / ((1 + e) * sp.sin(2 * gam)))),
}
from gaitlab.core.claims import formulas_equal
from gaitlab.rod.claims import SAMPLE_RANGES

for eq, (ours, theirs) in printed.items():
    assert formulas_equal(ours, theirs, SAMPLE_RANGES), eq
    print(eq, "agrees with the derivation")

# %% [markdown]
# ## 3. The closed form against the simulated return map
#
# The running bar of Sec. III ($M=0.46$ kg, $I=0.0125$ kg m², $L=0.57$ m) with
# $e=0.001$ on the 18.5° slope.  Newton's method on the *simulated* map
# (either end may strike, scipy's DOP853 with event location) converges to the
# closed form; the difference is the $10^{-10}$ m contact clearance of the resets.

# %%
from gaitlab.core.config import load

cfg = load("results/rod/config.yaml", "workflow/schemas/rod.schema.yaml", "rod")  # validated, as the pipeline ran it
params = rod_analysis.bar_params(cfg, "running_bar")
res = rod_analysis.fixed_point_analysis(params)
print("closed form", res["closed_form"])
print("Newton     ", res["newton"])
assert np.allclose(res["closed_form"], res["newton"], rtol=1e-8, atol=1e-9)
assert abs(res["flight_time"] - res["flight_time_closed_form"]) < 1e-8

# %% [markdown]
# ## 4. The Jacobian $J_f$ (26) two ways
#
# Finite differences of the simulated map, and the symbolic derivative of the map
# in closed form (ballistic flight, collision time by the implicit-function theorem):

# %%
print(np.array2string(res["J_fd"], precision=6))
print(np.array2string(res["J_sym"], precision=6))
assert np.allclose(res["J_fd"], res["J_sym"], rtol=1e-6, atol=1e-7)
print("|lambda| =", np.abs(res["eigenvalues"]))

# %% [markdown]
# One eigenvalue is almost zero (Sec. V-B): the third row of $J_f$ is
# $O(e)$ because $\dot L^+=-e\dot L^-$.  The largest exceeds one: unstable.

# %%
lam = np.sort(np.abs(res["eigenvalues"]))
assert lam[0] < 1e-6 and lam[-1] > 1

# %% [markdown]
# ## 5. The appendix: (38), (27), (28) and $a_f$
#
# (38) follows from (3) with (33)–(37).  Its partial derivatives at the fixed point
# give (27)–(28): $\partial F/\partial\theta_k=0$, $\partial F/\partial\dot\theta_k=1$,
# and $a_f=\partial F/\partial\theta_{k+1}$.

# %%
parts = simplified.partials_at_fixed_point()
assert parts["F_theta_k"] == 0 and parts["F_omega"] == 1
a_f_printed = rod_model.M * l * sp.pi * g / (rod_model.M * l**2 + rod_model.I) * sp.sqrt(2 * (1 + e) * l * sp.tan(gam) / ((1 - e) * sp.pi * g))
assert formulas_equal(parts["a_f"], a_f_printed, SAMPLE_RANGES)
parts["a_f"]

# %% [markdown]
# Because (34)–(35) drop $\dot L^+$, (27)–(28) hold for the exact map only to
# $O(e)$; at $e=0.001$:

# %%
J = res["J_fd"]
print("(27) relative deviation", abs(J[1, 0] - res["a_f"] * J[0, 0]) / abs(J[1, 0]))
print("(28) relative deviation", abs(J[1, 1] - res["a_f"] * J[0, 1] - 1) / abs(J[1, 1]))
print("eigenvalues of (29):", np.abs(res["eigenvalues_2x2"]), " of the 3x3:", np.abs(res["eigenvalues"]))

# %% [markdown]
# ## 6. The stability region (30)–(32)
#
# Jury's conditions for the 2×2 matrix (29):

# %%
(A, B, a), conds, (tr, det) = simplified.stability_region_conditions()
conds

# %% [markdown]
# These are (31) and (32) and $|A|<1$; the paper's (30) keeps only $A<1$, but the
# lower bound $A>-1$ follows from (31)+(32) (erratum `rod.eq30`, harmless).  The
# fixed point violates (31) and (32):

# %%
res["stability_conditions"]

# %%
assert not all(res["stability_conditions"].values())
