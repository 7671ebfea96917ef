# %% [markdown]
# # Compass-gait biped — 2. Virtual holonomic constraints and the gait search
#
# Worksheets B.3 and B.4 and Chapters 4–5 of the thesis, redone with sympy and
# `gaitlab.biped`.  With $q_1 = \theta$, $q_2 = \phi(\theta)$ (4.2), the two rows of
# (3.7) become $\alpha_i\ddot\theta + \beta_i\dot\theta^2 + \gamma_i = 0$ (4.4)–(4.5).

# %%
import numpy as np
import sympy as sp

from gaitlab.biped import dynamics as biped_dynamics
from gaitlab.biped import reduced
from gaitlab.biped.fast import PARAM_NAMES, Biped
from gaitlab.biped.gaitrel import Relations
from gaitlab.biped.search import Problem1, Problem2, nelder_mead, newton
from gaitlab.models import spec

sp.init_printing()
(a1, b1, g1), (a2, b2, g2) = reduced.alpha_beta_gamma()
a1, b1, g1, a2, b2, g2

# %% [markdown]
# ## (4.4)–(4.6) against the printed coefficients

# %%
for got, printed in zip((a1, b1, g1, a2, b2, g2), (*reduced.printed_alpha_beta_gamma()[0], *reduced.printed_alpha_beta_gamma()[1])):
    assert sp.simplify(got - printed) == 0

# %% [markdown]
# ## Energy-restoring weights (4.16)–(4.28)
# $\mu = (2K/\dot\theta^2 - \alpha_1)/\alpha_2$ (4.23) reduces to $\phi'$ (4.24); with $\mu = \phi'$ both
# equations (4.16) hold, and the family (4.28) solves the linear ODE (4.19).

# %%
mu = reduced.mu_from_kinetic_energy()
assert sp.simplify(mu - reduced.dphi) == 0
assert reduced.weights_residual() == (0, 0)
assert reduced.mu_family_residual() == 0
mu

# %% [markdown]
# ## B.4 — the ODE $\phi'' = f_0$ (5.19)
# Equating $\dot\theta^2$ from (5.17) and from the energy (5.18) and solving for $\phi''$
# (linear in it).  The derived $f_0$ matches both the printed (5.19) and `f0.m` (C.3) at random points.

# %%
p3 = spec("biped").parameter_values(PARAM_NAMES)  # Table 1, psi = 3 deg (biped/parameters.yaml)
num = {getattr(biped_dynamics, name): v for name, v in zip(PARAM_NAMES, p3)}
f0 = reduced.f0_expression().subs(num)
rng = np.random.default_rng(1)
for _ in range(4):
    pt = {reduced.theta: rng.uniform(-.3, .3), reduced.phi: rng.uniform(-.3, .3), reduced.dphi: rng.uniform(-1, 1), reduced.E0: rng.uniform(1, 8)}
    v = float(f0.subs(pt))
    assert abs(float(reduced.printed_f0().subs(num).subs(pt)) - v) < 1e-9 * abs(v)
    assert abs(float(reduced.printed_f0_text().subs(num).subs(pt)) - v) < 1e-9 * abs(v)
    print(v)

# %% [markdown]
# ## B.3 — the gait relations (5.5), (5.6), (5.9) and the quadratic (5.13)–(5.14)

# %%
pt = {reduced.ga: 0.21, reduced.gb: -1.1, reduced.gd: -1.4, reduced.gh: -1.7, **num}
for u, v in zip(reduced.velocity_map_at_impact(), reduced.printed_velocity_map()):  # (5.7) vs the printed (5.8)
    assert abs(float(u.subs(pt)) - float(v.subs(pt))) < 1e-12
rel, printed = reduced.gait_relations(), reduced.printed_gait_relations()
for k in (reduced.gf, reduced.gh):
    assert abs(float(rel[k].subs(pt)) - float(printed[k].subs(pt))) < 1e-12
A, B, C = reduced.printed_quadratic()
An, Bn, Cn = Relations(p3).quadratic(0.21, -1.1)
assert np.allclose([An, Bn, Cn], [float(x.subs(pt)) for x in (A, B, C)], rtol=1e-10)
An, Bn, Cn

# %% [markdown]
# ## Problem 1: Nelder–Mead (the thesis' method) and Newton on the same residuals

# %%
nm = nelder_mead(Problem1(p3, 2), [0.20, -1.0])
nw = newton(Problem1(p3, 2), [0.20, -1.0], tol=1e-10)
for r in (nm, nw):
    print(f"{r.method:15s} residual {r.residual:.1e}  iterations {r.iterations}  calls {r.objective_calls}  RHS {r.n_rhs}")
assert nw.residual <= 1e-10 and nw.n_rhs * 5 <= nm.n_rhs
gait = Relations(p3).gait(nw.x[0], nw.x[1], nw.gait["d"])
gait

# %% [markdown]
# The gait is a fixed point of the full hybrid simulation, and Problem 2 (shooting on (3.7))
# finds the same gait.

# %%
step = Biped(*p3).step(gait.x_plus)
assert np.max(np.abs(step.x_plus - np.array(gait.x_plus))) < 1e-9
p2 = newton(Problem2(p3), [0.20, -1.0, -1.4, 0.73], tol=1e-10)
assert np.allclose(p2.x[:3], [gait.a, gait.b, gait.d], atol=1e-8)
print("T =", step.T, " Problem 2 T =", p2.x[3], " RHS:", p2.n_rhs)
