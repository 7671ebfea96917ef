# %% [markdown]
# # Compass-gait biped — 3. Stability: transverse linearization and the return map
#
# Worksheets B.5 and B.6 and Chapter 6, redone in sympy one step per cell with
# `gaitlab.biped.derivation` (the steps the library uses), each result numbered as in the
# thesis, and checked against an independent method: the Jacobian of the full
# impact-to-impact return map (finite differences; variational equations with the saltation matrix).

# %%
# %matplotlib inline
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from IPython.display import display

from gaitlab.biped import impact, reduced, transverse
from gaitlab.biped import derivation as biped_derivation
from gaitlab.biped import returnmap as biped_returnmap
from gaitlab.core.equations import labelled
from gaitlab.biped.fast import PARAM_NAMES, Biped
from gaitlab.biped.gaitrel import Relations
from gaitlab.biped.search import Problem1, newton
from gaitlab.core.claims import load as load_claims
from gaitlab.models import spec

sp.init_printing()
theta, dtheta, ddtheta = reduced.theta, reduced.dtheta, reduced.ddtheta
phi, dphi, ddphi = reduced.phi, reduced.dphi, reduced.ddphi
y, dy = transverse.y, transverse.dy

# %% [markdown]
# ## B.5 — (6.9)–(6.11): the weighted reduced dynamics
# The weights $\mu_1, \mu_2$ (6.9) combine the two rows (4.4) into
# $\alpha_0\ddot\theta + \beta_0\dot\theta^2 + \gamma_0 = 0$:

# %%
mu1, mu2 = transverse.weights()
display(labelled("6.9", r"(\mu_1, \mu_2)", sp.Tuple(mu1, mu2)))
rows = reduced.alpha_beta_gamma()
a0, b0, c0 = (sp.simplify(e) for e in biped_derivation.weighted_combination(rows, (mu1, mu2)))
for name, e in ((r"\alpha_0", a0), (r"\beta_0", b0), (r"\gamma_0", c0)):
    display(labelled("6.11", name, sp.factor(e)))
assert (a0, b0, c0) == transverse.weighted_abg()

# %% [markdown]
# $\beta_0, \gamma_0$ are as printed; $\alpha_0 = p_1p_3 - p_2^2\cos^2(\theta-\phi)$: the printed (6.11)
# lacks the square on $p_2$ (**erratum** `biped.eq6_11`; `aby_weighted.m` has it).

# %%
pa0, pb0, pc0 = transverse.printed_weighted_abg()
assert sp.simplify(b0 - pb0) == 0 and sp.simplify(c0 - pc0) == 0
assert sp.simplify(a0 - (reduced.p1 * reduced.p3 - reduced.p2**2 * sp.cos(theta - phi)**2)) == 0
display(labelled("6.11", r"\alpha_0 - \alpha_0^{\mathrm{printed}}", sp.factor(sp.simplify(a0 - pa0))))

# %% [markdown]
# ## B.5 — the error coordinates (6.3)–(6.8)
# $q_1 = \theta$, $q_2 = y + \phi(\theta)$; (3.7) solved for $\ddot q$ and rewritten gives
# $\ddot\theta = \hat g$ and $\ddot y = h$ (6.5), $\ddot y = \ddot q_2 - \phi''\dot\theta^2 - \phi'\ddot\theta$:

# %%
for lhs, rhs in transverse.ERROR_COORDINATES.items():
    display(labelled("6.3\\text{–}6.4", lhs, rhs))
dd1, dd2 = transverse.accelerations_in_error_coordinates()
g_hat = dd1
h = dd2 - ddphi * dtheta**2 - dphi * dd1
assert (g_hat, h) == transverse.error_dynamics()
g_613 = a0 * g_hat + b0 * dtheta**2 + c0  # (6.13)
print("operations in g-hat, h, g:", sp.count_ops(g_hat), sp.count_ops(h), sp.count_ops(g_613))

# %% [markdown]
# **$g$ vanishes identically on $y = \dot y = 0$**: the weights cancel $\ddot y$ exactly, so
# $g(\theta,\dot\theta,0,0) \equiv 0$ and $g_I = 0$ in $A(t)$ (6.21).

# %%
at0 = {y: 0, dy: 0}
g_on_orbit = sp.simplify(g_613.subs(at0))
display(labelled("6.13", r"g(\theta, \dot\theta, 0, 0)", g_on_orbit))
assert g_on_orbit == 0

# %% [markdown]
# The linear parts $\partial g/\partial y$, $\partial g/\partial\dot y$, $\partial h/\partial y$, $\partial h/\partial\dot y$ at
# $y = \dot y = 0$, and $h_I$ as the directional derivative (6.18):

# %%
co = transverse.linearization_coefficients()
for key, var, expr in (("g_y", y, g_613), ("g_dy", dy, g_613), ("h_y", y, h), ("h_dy", dy, h)):
    part = biped_derivation.linear_part(expr, var, at0)
    assert part == co[key]
    print(f"{key}: {sp.count_ops(part)} operations")
display(labelled("6.21", r"g_{\dot y}", sp.factor(sp.simplify(co["g_dy"]))))
h_0 = h.subs(at0)
h_I = biped_derivation.normal_coefficient(biped_derivation.total_derivative(h_0, theta, transverse.ALONG_ORBIT),
                                          sp.diff(h_0, dtheta), dtheta, ddtheta)
assert h_I == co["h_I"]
display(labelled("6.18", "h_I", r"\frac{-\frac{d h}{d\theta}\ddot\theta + \frac{\partial h}{\partial\dot\theta}\dot\theta}"
                                r"{2(\dot\theta^2 + \ddot\theta^2)}\Big|_{y = \dot y = 0}"))
print("operations in h_I:", sp.count_ops(h_I))

# %% [markdown]
# $A(t)$ as printed in (6.21); with $g_I = 0$ (6.14) its first entry is $-2\dot\theta\beta_0/\alpha_0$, the form
# `transverse.A_entries` evaluates:

# %%
sym = {name: sp.Symbol(name) for name in ("g_I", "g_y", r"g_{\dot y}", "h_I", "h_y", r"h_{\dot y}", r"\alpha_0", r"\beta_0")}
two_dth_over_a0 = 2 * dtheta / sym[r"\alpha_0"]
A_printed = sp.Matrix([[two_dth_over_a0 * (sym["g_I"] - sym[r"\beta_0"]), two_dth_over_a0 * sym["g_y"], two_dth_over_a0 * sym[r"g_{\dot y}"]],
                       [0, 0, 1],
                       [sym["h_I"], sym["h_y"], sym[r"h_{\dot y}"]]])
display(labelled("6.21", "A(t)", A_printed))
display(labelled("6.21", r"A(t)\big|_{g_I = 0}", A_printed.subs(sym["g_I"], 0)))

# %% [markdown]
# $A(t)$ against the printed MATLAB entries `a11`, `a13` (Appendix C.4) at random points:

# %%
rng = np.random.default_rng(2)
p_num = spec("biped").parameter_values(PARAM_NAMES)  # Table 1, psi = 3 deg (biped/parameters.yaml)
for _ in range(3):
    th, dth, ph, dph = rng.uniform(-.3, .3), rng.uniform(-1.5, -.5), rng.uniform(-.3, .3), rng.uniform(-1, 1)
    A = transverse.A_entries(th, dth, 0.3, ph, dph, 0.7, -0.2, p_num)
    a11, a13 = transverse.printed_a11_a13(th, dth, ph, dph, p_num)
    assert abs(A[0, 0] - a11) < 1e-10 and abs(A[0, 2] - a13) < 1e-10
    print(A.round(4))

# %% [markdown]
# ## B.6 — the discrete part: the Jacobian of the update law (6.22)–(6.23)
# $F(x^-) = [P q^-;\ P_q(q^-)\dot q^-]$; its Jacobian against central finite differences of the impact map:

# %%
F_update = transverse.update_law(impact.impact_matrix_momentum())
dF = biped_derivation.update_jacobian(F_update, transverse.STATE)
display(labelled("6.23", r"\partial F_{1:2} / \partial x", dF[:2, :]))
print("operations in the rows of dF for the rates:", sp.count_ops(dF[2:, :]))
num = dict(zip((getattr(transverse.biped_dynamics, n) for n in PARAM_NAMES), p_num))
dF_num = sp.lambdify(transverse.STATE, dF.subs(num))
x_test = np.array([-0.2, 0.2 - 2 * p_num[-1], -1.1, 0.3])
fd = np.column_stack([(impact.impact_map_momentum(x_test + 1e-6 * e, p_num) - impact.impact_map_momentum(x_test - 1e-6 * e, p_num)) / 2e-6
                      for e in np.eye(4)])
assert np.max(np.abs(np.array(dF_num(*x_test), float) - fd)) < 1e-7

# %% [markdown]
# ## $\Xi$ (6.42) for the stable gait at 3°, and the return map's multipliers

# %%
p3 = p_num
res = newton(Problem1(p3, 2), [0.20, -1.0], tol=1e-11)
gait = Relations(p3).gait(res.x[0], res.x[1], res.gait["d"])
Xi, info = transverse.xi_matrix(gait, p3)
B = Biped(*p3)
y0 = biped_returnmap.read(gait.x_plus)
J_var, vinfo = biped_returnmap.jacobian_variational(B, y0)
J_fd = biped_returnmap.jacobian_fd(B, y0)
lam = {k: biped_returnmap.multipliers(M) for k, M in (("Xi", Xi), ("variational", J_var), ("finite differences", J_fd))}
for k, v in lam.items():
    print(f"{k:20s}", np.round(v, 8))
assert np.max(np.abs(lam["Xi"] - lam["variational"])) < 1e-7
assert np.max(np.abs(lam["finite differences"] - lam["variational"])) < 1e-7

# %% [markdown]
# The reduced dynamics reach $\theta = \mathsf c$ at the same time as the full simulation's heel strike,
# and the 4×4 monodromy (saltation included) has the extra multiplier 1 along the flow.

# %%
print(info["T"], vinfo["T"], info["orbit_end_error"])
assert abs(info["T"] - vinfo["T"]) < 1e-9
assert np.min(np.abs(np.linalg.eigvals(vinfo["monodromy"]) - 1)) < 1e-8

# %% [markdown]
# ## B.6: the projections
# $P^+$ of (6.36) equals the printed closed form (6.37) and does not depend on $n^+$ (since
# $L(t)m(t) = 0$).  The printed $P^-$ of (6.37) is a different matrix from (6.35) but gives the same
# $\Xi$ spectrum.  The worksheet's own `Pn`, with $m m^T$ in place of $m (n^-)^T$, does not
# (**erratum** `biped.b6_projection`):

# %%
xm, xp = np.array(gait.x_minus), np.array(gait.x_plus)
Pm, Pp = transverse.printed_projections(xm, B.f(xm)[2:], xp, B.f(xp)[2:], p3[-1])
assert np.max(np.abs(Pp - info["P_plus"])) < 1e-10
Xi_printed = Pp @ info["dF"] @ Pm @ info["Phi"]
assert np.allclose(np.sort_complex(np.linalg.eigvals(Xi_printed)), np.sort_complex(np.linalg.eigvals(Xi)), atol=1e-9)
Xi_maple, _ = transverse.xi_matrix(gait, p3, "maple")
np.linalg.eigvals(Xi_maple)

# %% [markdown]
# ## $A(t)$ along the stable gait, and the multipliers on the unit circle
# Left: the entries of $A(t)$ (6.21) along one step of the full simulation (the orbit's $\phi'$,
# $\phi''$, $\phi'''$ from (5.19)).  Right: the eigenvalues of $\Xi$ and of the return map's Jacobian
# (they coincide) and the thesis' printed (7.6), $0.123$ and $0.127 \pm 0.586i$, which none of the
# three computations reproduces (see the report).

# %%
step = B.step(gait.x_plus, dense=True, max_step=0.01)
rel = Relations(p3)
entries = []
for x in step.x:
    th, ph, dth = x[0], x[1], x[2]
    dph = x[3] / dth
    ddph = rel.f0(th, ph, dph, gait.E0)
    dfth, dfph, dfdph, _ = rel.df0(th, ph, dph, gait.E0)
    entries.append(transverse.A_entries(th, dth, B.f(x)[2], ph, dph, ddph, dfth + dfph * dph + dfdph * ddph, p3))
entries = np.array(entries)
# (7.6) as printed, for comparison only: read from the claims file, the one place published values live
ROOT = next(p for p in (Path.cwd(), *Path.cwd().parents) if spec("biped").claims_file(p).is_file())
printed = {c["id"]: c.get("value") for c in load_claims(spec("biped").claims_file(ROOT))["claims"]}
pair = complex(printed["biped.eq7_6_lambda2_re"], printed["biped.eq7_6_lambda2_im"])
printed_76 = np.array([printed["biped.eq7_6_lambda1"], pair, pair.conjugate()])

fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
for (i, j), label in (((0, 0), r"$a_{11}$"), ((0, 1), r"$a_{12}$"), ((0, 2), r"$a_{13}$"), ((2, 0), r"$a_{31}$"),
                      ((2, 1), r"$a_{32}$"), ((2, 2), r"$a_{33}$")):
    axes[0].plot(step.t, entries[:, i, j], label=label)
axes[0].set(xlabel=r"$t$ (s)", ylabel=r"$A_{ij}(t)$", title=r"$A(t)$ along the gait (6.21)")
axes[0].legend(fontsize=7, ncol=2, loc="best")
circle = np.exp(1j * np.linspace(0, 2 * np.pi, 200))
axes[1].plot(circle.real, circle.imag, color="0.6", lw=0.8)
axes[1].plot(lam["Xi"].real, lam["Xi"].imag, "o", ms=8, mfc="none", label=r"$\Xi$ (6.42)")
axes[1].plot(lam["variational"].real, lam["variational"].imag, "+", ms=9, label="return map")
axes[1].plot(printed_76.real, printed_76.imag, "x", ms=7, label="thesis (7.6)")
axes[1].set(xlabel=r"$\mathrm{Re}\,\lambda$", ylabel=r"$\mathrm{Im}\,\lambda$", aspect="equal", title="multipliers")
axes[1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1))
fig.tight_layout()
assert np.max(np.abs(lam["Xi"])) < 1  # the gait is asymptotically orbitally stable
