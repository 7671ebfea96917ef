# %% [markdown]
# # Compass-gait biped — 3. Stability: transverse linearization and the return map
#
# Worksheets B.5 and B.6 and Chapter 6, redone with sympy and `gaitlab.biped`, and
# checked against an independent method: the Jacobian of the full impact-to-impact
# return map (finite differences; variational equations with the saltation matrix).

# %%
import numpy as np
import sympy as sp

from gaitlab.biped import reduced
from gaitlab.biped import returnmap as biped_returnmap
from gaitlab.biped import transverse
from gaitlab.biped.fast import PARAM_NAMES, Biped
from gaitlab.biped.gaitrel import Relations
from gaitlab.biped.search import Problem1, newton
from gaitlab.models import spec

sp.init_printing()

# %% [markdown]
# ## (6.9)–(6.11): the weighted reduced dynamics
# $\beta_0, \gamma_0$ are as printed; $\alpha_0 = p_1p_3 - p_2^2\cos^2(\theta-\phi)$: the printed (6.11)
# lacks the square on $p_2$ (**erratum**; `aby_weighted.m` has it).

# %%
a0, b0, c0 = transverse.weighted_abg()
pa0, pb0, pc0 = transverse.printed_weighted_abg()
assert sp.simplify(b0 - pb0) == 0 and sp.simplify(c0 - pc0) == 0
assert sp.simplify(a0 - (reduced.p1 * reduced.p3 - reduced.p2**2 * sp.cos(reduced.theta - reduced.phi)**2)) == 0
sp.simplify(a0 - pa0)

# %% [markdown]
# ## B.5: $g$ vanishes identically on $y = \dot y = 0$
# The weights $\mu_1 = p_3$, $\mu_2 = p_2\cos(\theta-\phi)$ cancel $\ddot y$ exactly, so
# $g(\theta,\dot\theta,0,0) \equiv 0$ and $g_I = 0$ in $A(t)$ (6.21); $h_I$ is the directional derivative (6.18).

# %%
co = transverse.linearization_coefficients()
assert sp.simplify(co["g0"]) == 0
sp.count_ops(co["h_I"]), sp.count_ops(co["h_y"])

# %% [markdown]
# $A(t)$ of (6.21) against the printed MATLAB entries `a11`, `a13` (Appendix C.4) at random points:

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
# ## $\Xi$ (6.42) for the stable gait at 3°, and the return map's multipliers

# %%
p3 = p_num
res = newton(Problem1(p3, 2), [0.20, -1.0], tol=1e-11)
gait = Relations(p3).gait(res.x[0], res.x[1], res.gait["d"])
Xi, info = transverse.xi_matrix(gait, p3)
B = Biped(*p3)
y = biped_returnmap.read(gait.x_plus)
J_var, vinfo = biped_returnmap.jacobian_variational(B, y)
J_fd = biped_returnmap.jacobian_fd(B, y)
lam = {k: biped_returnmap.multipliers(M) for k, M in (("Xi", Xi), ("variational", J_var), ("finite differences", J_fd))}
for k, v in lam.items():
    print(f"{k:20s}", np.round(v, 8))
assert np.max(np.abs(lam["Xi"] - lam["variational"])) < 1e-7
assert np.max(np.abs(lam["finite differences"] - lam["variational"])) < 1e-7

# %% [markdown]
# The reduced dynamics reach $\theta = c$ at the same time as the full simulation's heel strike,
# and the 4×4 monodromy (saltation included) has the extra multiplier 1 along the flow.

# %%
print(info["T"], vinfo["T"], info["orbit_end_error"])
assert abs(info["T"] - vinfo["T"]) < 1e-9
assert np.min(np.abs(np.linalg.eigvals(vinfo["monodromy"]) - 1)) < 1e-8

# %% [markdown]
# ## B.6: the projections
# $P^+$ of (6.36) equals the printed closed form (6.37) and does not depend on $n^+$ (since
# $L(t)m(t) = 0$).  The printed $P^-$ of (6.37) is a different matrix from (6.35) but gives the same
# $\Xi$ spectrum.  The worksheet's own `Pn`, with $m m^T$ in place of $m (n^-)^T$, does not:

# %%
xm, xp = np.array(gait.x_minus), np.array(gait.x_plus)
Pm, Pp = transverse.printed_projections(xm, B.f(xm)[2:], xp, B.f(xp)[2:], p3[-1])
assert np.max(np.abs(Pp - info["P_plus"])) < 1e-10
Xi_printed = Pp @ info["dF"] @ Pm @ info["Phi"]
assert np.allclose(np.sort_complex(np.linalg.eigvals(Xi_printed)), np.sort_complex(np.linalg.eigvals(Xi)), atol=1e-9)
Xi_maple, _ = transverse.xi_matrix(gait, p3, "maple")
np.linalg.eigvals(Xi_maple)

# %% [markdown]
# So the stable gait's multipliers are $0.1316$ and $-0.1997 \pm 0.5445i$ by three computations;
# the thesis prints $0.123$ and $0.127 \pm 0.586i$ (7.6), which none of them reproduces (see the report).
