# %% [markdown]
# # Compass-gait biped — 2. Virtual holonomic constraints and the gait search
#
# Worksheets B.3 and B.4 and Chapters 4–5 of the thesis, redone in sympy one step per
# cell with `gaitlab.biped.derivation` (the steps the library uses), each result numbered
# as in the thesis.  With $q_1 = \theta$, $q_2 = \phi(\theta)$ (4.2), the two rows of
# (3.7) become $\alpha_i\ddot\theta + \beta_i\dot\theta^2 + \gamma_i = 0$ (4.4)–(4.5).
# The gait parameters (5.1)–(5.2) are written $\mathsf a \dots \mathsf h$ (sans-serif), so
# that they are not confused with the leg lengths $a, b$.

# %%
# %matplotlib inline
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from IPython.display import display

from gaitlab.biped import reduced
from gaitlab.biped import derivation as biped_derivation
from gaitlab.biped import dynamics as biped_dynamics
from gaitlab.core.equations import labelled
from gaitlab.biped.fast import PARAM_NAMES, Biped
from gaitlab.biped.gaitrel import Relations
from gaitlab.biped.search import Problem1, Problem2, nelder_mead, newton
from gaitlab.models import spec

sp.init_printing()
theta, dtheta, ddtheta = reduced.theta, reduced.dtheta, reduced.ddtheta
phi, dphi, ddphi = reduced.phi, reduced.dphi, reduced.ddphi

# %% [markdown]
# ## B.3 — the constraint (4.2)–(4.3) substituted into (3.7)
# $\dot q_2 = \phi'\dot\theta$, $\ddot q_2 = \phi''\dot\theta^2 + \phi'\ddot\theta$:

# %%
for sub in (reduced.CONSTRAINT_ANGLES, reduced.CONSTRAINT_RATES, reduced.CONSTRAINT_ACCELERATIONS):
    for lhs, rhs in sub.items():
        display(labelled("4.2\\text{–}4.3", lhs, rhs))
M, C, G = biped_dynamics.mass_matrix(), biped_dynamics.coriolis_matrix(), biped_dynamics.gravity_vector()
eom = M * biped_dynamics.ddq + C * biped_dynamics.dq + G
rows = [biped_derivation.on_constraint(eom[k], reduced.CONSTRAINT_ACCELERATIONS, reduced.CONSTRAINT_RATES, reduced.CONSTRAINT_ANGLES)
        for k in range(2)]
display(labelled("4.4", "0", sp.collect(sp.expand(rows[0]), [ddtheta, dtheta])))

# %% [markdown]
# The coefficients of $\ddot\theta$, $\dot\theta^2$ and $1$ in each row, against the printed (4.6):

# %%
abg = [tuple(sp.simplify(c) for c in biped_derivation.reduced_coefficients(r, ddtheta, dtheta)) for r in rows]
printed = reduced.printed_alpha_beta_gamma()
for i, (row, row_printed) in enumerate(zip(abg, printed), start=1):
    for name, got, want in zip((r"\alpha", r"\beta", r"\gamma"), row, row_printed):
        display(labelled("4.6", f"{name}_{i}", got))
        assert sp.simplify(got - want) == 0
assert tuple(abg) == reduced.alpha_beta_gamma()
(a1, b1, g1), (a2, b2, g2) = abg

# %% [markdown]
# ## Energy-restoring weights (4.16)–(4.28)
# $\mu = (2\mathcal K/\dot\theta^2 - \alpha_1)/\alpha_2$ (4.23) reduces to $\phi'$ (4.24); with $\mu = \phi'$ both
# equations (4.16) hold, and the family (4.28) solves the linear ODE (4.19).

# %%
K_c = reduced.kinetic_on_constraint()
display(labelled("4.22", r"\mathcal K", sp.factor(K_c)))
K_c_printed = reduced.printed_kinetic_on_constraint()
display(labelled("4.22", r"\mathcal K - \mathcal K_{\mathrm{printed}}", sp.simplify(K_c - K_c_printed)))
assert sp.simplify(K_c - K_c_printed) == 0
mu = sp.simplify((2 * K_c / dtheta**2 - a1) / a2)
display(labelled("4.24", r"\mu", mu))
assert sp.simplify(mu - dphi) == 0 and sp.simplify(mu - reduced.mu_from_kinetic_energy()) == 0
assert reduced.weights_residual() == (0, 0)
assert reduced.mu_family_residual() == 0

# %% [markdown]
# ## B.4 — the ODE $\phi'' = f_0$ (5.19)
# Along the orbit $\dot\theta^2$ follows from (5.17) and from the energy $E_0$ (5.18); equating the two
# and cross-multiplying gives an equation linear in $\phi''$, solved for it:

# %%
p3 = spec("biped").parameter_values(PARAM_NAMES)  # Table 1, psi = 3 deg (biped/parameters.yaml)
num = {getattr(biped_dynamics, name): v for name, v in zip(PARAM_NAMES, p3)}
E_c = reduced.energy_on_constraint()
P_c = sp.expand(E_c - K_c)
display(labelled("5.10", r"E(\theta, \dot\theta)", sp.factor(K_c) + sp.simplify(P_c)))
display(labelled("5.10", r"E - E_{\mathrm{printed}}", sp.simplify(E_c - reduced.printed_energy_on_constraint())))
assert sp.simplify(E_c - reduced.printed_energy_on_constraint()) == 0
M_theta = sp.expand(2 * K_c / dtheta**2)
display(labelled("5.17", r"\dot\theta_*^2", r"\frac{\alpha_2\gamma_1 - \alpha_1\gamma_2}{\alpha_1\beta_2 - \alpha_2\beta_1}"))
display(labelled("5.18", r"\dot\theta_*^2", r"\frac{E_0 - \mathcal P}{M_\theta / 2}, \quad M_\theta = 2\mathcal K/\dot\theta^2"))
eq_519 = (a2 * g1 - a1 * g2) * M_theta / 2 - (reduced.E0 - P_c) * (a1 * b2 - a2 * b1)
f0 = biped_derivation.linear_root(eq_519, ddphi)
# the symbolic f0 runs to ~30 000 characters of LaTeX; shown here at Table 1's parameters, 4 digits
display(labelled("5.19", r"\phi'' = f_0(\theta, \phi, \phi', E_0)", sp.N(f0.subs(num), 4)))
print("operations in the symbolic f0:", sp.count_ops(f0))

# %% [markdown]
# The derived $f_0$ against both printed forms — the text of Sec. 5.2 and `f0.m` (C.3) — at random points
# (simplify of the difference is too slow; the numbers are compared to $10^{-9}$ relative):

# %%
args = (theta, phi, dphi, reduced.E0)
f0_num = sp.lambdify(args, f0.subs(num))
f0_lib = sp.lambdify(args, reduced.f0_expression().subs(num))
printed_m = sp.lambdify(args, reduced.printed_f0().subs(num))
printed_text = sp.lambdify(args, reduced.printed_f0_text().subs(num))
rng = np.random.default_rng(1)
for _ in range(4):
    pt = (rng.uniform(-.3, .3), rng.uniform(-.3, .3), rng.uniform(-1, 1), rng.uniform(1, 8))
    v = f0_num(*pt)
    for other in (f0_lib, printed_m, printed_text):
        assert abs(other(*pt) - v) < 1e-9 * abs(v)
    print(np.round(pt, 3), "f0 =", v)

# %% [markdown]
# ## B.3 — the gait relations (5.5), (5.6), (5.9) and the quadratic (5.13)–(5.14)
# Heel strike at $\mathsf c = -\mathsf a - 2\psi$ (5.5), symmetry $\mathsf g = \mathsf a$, $\mathsf e = \mathsf c$ (5.6);
# the first row of the velocity map (5.7) $[\mathsf b, \mathsf f]^T = P_q(\mathsf c, \mathsf g)[\mathsf d, \mathsf h]^T$ is
# solved for $\mathsf h$, then $\mathsf f$ (5.9):

# %%
rel = reduced.gait_relations()
for k in (reduced.gc, reduced.ge, reduced.gg):
    display(labelled("5.5\\text{–}5.6", k, rel[k]))
pt = {reduced.ga: 0.21, reduced.gb: -1.1, reduced.gd: -1.4, reduced.gh: -1.7, **num}
for u, v in zip(reduced.velocity_map_at_impact(), reduced.printed_velocity_map()):  # (5.7) vs the printed (5.8)
    assert abs(float(u.subs(pt)) - float(v.subs(pt))) < 1e-12
printed_rel = reduced.printed_gait_relations()
for k in (reduced.gf, reduced.gh):
    diff_k = float((rel[k] - printed_rel[k]).subs(pt))
    display(labelled("5.9", sp.Symbol(rf"{sp.latex(k)} - {sp.latex(k)}_{{\mathrm{{printed}}}}"), sp.Float(diff_k, 3)))
    assert abs(diff_k) < 1e-12

# %% [markdown]
# Energy is conserved along the step, so $E(\mathsf c, \mathsf d) - E(\mathsf a, \mathsf b) = 0$ (5.12); with the
# relations substituted it is a quadratic in $\mathsf d$ (5.13).  Here at $\mathsf a = 0.21$, $\mathsf b = -1.1$ and
# Table 1's parameters (the fully symbolic expansion takes half a minute), its coefficients compared with
# `solving_E0_for_d.m` (C.3) and with the library's numeric `Relations.quadratic`:

# %%
pt_q = {reduced.ga: 0.21, reduced.gb: -1.1, **num}
rel_q = {k: v.subs(pt_q) for k, v in rel.items()}
E_ab = reduced.energy_at(reduced.ga, reduced.gb, rel_q[reduced.ge], rel_q[reduced.gf]).subs(pt_q)
E_cd = reduced.energy_at(rel_q[reduced.gc], reduced.gd, rel_q[reduced.gg], rel_q[reduced.gh]).subs(pt_q)
display(labelled("5.12", r"E(\mathsf c, \mathsf d) - E(\mathsf a, \mathsf b)", sp.N(sp.expand(E_cd - E_ab), 8)))
A, B, C = biped_derivation.polynomial_coefficients(E_cd - E_ab, reduced.gd, 2)
A_p, B_p, C_p = reduced.printed_quadratic()
An, Bn, Cn = Relations(p3).quadratic(0.21, -1.1)
for name, got, printed_, lib in (("A", A, A_p, An), ("B", B, B_p, Bn), ("C", C, C_p, Cn)):
    gv, pv = float(got), float(printed_.subs(pt_q))
    display(labelled("5.13", f"{name}(0.21, -1.1)", sp.Float(gv, 10)))
    assert abs(gv - pv) < 1e-10 * max(1, abs(gv)) and abs(gv - lib) < 1e-10 * max(1, abs(gv))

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
step = Biped(*p3).step(gait.x_plus, dense=True, max_step=0.01)  # dense: for the plots below
assert np.max(np.abs(step.x_plus - np.array(gait.x_plus))) < 1e-9
p2 = newton(Problem2(p3), [0.20, -1.0, -1.4, 0.73], tol=1e-10)
assert np.allclose(p2.x[:3], [gait.a, gait.b, gait.d], atol=1e-8)
print("T =", step.T, " Problem 2 T =", p2.x[3], " RHS:", p2.n_rhs)

# %% [markdown]
# ## The gait: one step in time, the constraint $\phi(\theta)$ it realises, and the limit cycle
# The full simulation's $q_2$ against $q_1$ lies on the curve $\phi(\theta)$ obtained by integrating
# $\phi'' = f_0$ (5.19) from $(\mathsf a, \mathsf e, \mathsf f/\mathsf b)$ — the two computations are independent.

# %%
from scipy.integrate import solve_ivp

rel_num = Relations(p3)
phi_sol = solve_ivp(lambda th, z: [z[1], rel_num.f0(th, z[0], z[1], gait.E0)], (gait.a, gait.c),
                    [gait.e, gait.f / gait.b], rtol=1e-11, atol=1e-12, dense_output=True)
q_step = step.x
assert np.max(np.abs(phi_sol.sol(q_step[:, 0])[0] - q_step[:, 1])) < 1e-7

fig, axes = plt.subplots(1, 3, figsize=(11, 3.2))
axes[0].plot(step.t, q_step[:, 0], label=r"$q_1$")
axes[0].plot(step.t, q_step[:, 1], label=r"$q_2$")
axes[0].set(xlabel=r"$t$ (s)", ylabel="angle (rad)", title="one step")
axes[0].legend(fontsize=8, loc="best")
th_grid = np.linspace(gait.c, gait.a, 200)
axes[1].plot(th_grid, phi_sol.sol(th_grid)[0], color="0.3", label=r"$\phi(\theta)$ from (5.19)")
axes[1].plot(q_step[::3, 0], q_step[::3, 1], "o", ms=3, mfc="none", label="simulation (3.7)")
axes[1].set(xlabel=r"$\theta = q_1$ (rad)", ylabel=r"$q_2$ (rad)", title="the constraint")
axes[1].legend(fontsize=8, loc="lower left")
axes[2].plot(q_step[:, 0], q_step[:, 2], label="stance")
axes[2].plot(q_step[:, 1], q_step[:, 3], label="swing")
axes[2].set(xlabel=r"$q$ (rad)", ylabel=r"$\dot q$ (rad/s)", title="one step, phase plane")
axes[2].legend(fontsize=8, loc="best")
fig.tight_layout()
