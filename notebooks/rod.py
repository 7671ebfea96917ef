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
# Aiming at Passive Running*.  This notebook re-derives the paper's equations with sympy, one
# step per cell, from the one model declaration in `gaitlab.rod.model`: each step is a function of
# `gaitlab.rod.derivation` (the library's fixed point, appendix map and FMU are built from the same
# functions), and each result is shown as an equation with the paper's number.  The closed forms
# the paper prints (typed in, in `claims/rod.yaml` with every published value; `gaitlab.rod.printed` parses them) are only compared with these results.  Every
# `assert` is a real check: a failing identity fails the pipeline.
#
# **Conventions.** The slope descends in $+x$ at angle $\gamma$.  $\theta$ is the
# rod's angle from the slope normal, clockwise, so $\varphi=\theta+\gamma$ is its
# angle from the vertical; $u=(\sin\varphi,\cos\varphi)$ points from the contact end
# to the centre of mass, $u_\perp=(\cos\varphi,-\sin\varphi)$ across it, $l=L/2$.

# %%
import numpy as np
import sympy as sp
from IPython.display import display

from gaitlab.core.claims import formulas_equal
from gaitlab.core.equations import labelled
from gaitlab.core.notebook import repository_root
from gaitlab.core.params import defaults as declared_defaults
from gaitlab.models import spec
from gaitlab.rod import analysis as rod_analysis
from gaitlab.rod import derivation as rod_derivation
from gaitlab.rod import fixed_point, printed, simplified
from gaitlab.rod import model as rod_model
from gaitlab.rod.claims import SAMPLE_RANGES
from gaitlab.rod.derivation import (dtheta_k, dtheta_minus, phi, theta_k, theta_k1, x_t, xdot_k, xdot_minus, ydot_k,
                                    ydot_minus)
from gaitlab.rod.model import e, gamma, l

sp.init_printing()


#: the paper's printed closed forms (claims/rod.yaml, the one place published values live), by id
PRINTED = printed.forms(spec("rod").claims_file(repository_root()))
#: the left-hand side of a closed form as the paper prints it
as_printed = sp.Symbol(r"\text{printed}")
#: the paper writes the half-length l; the model declares the length L (l = L/2); shown in l
half_length = sp.Symbol("l", positive=True)


def in_l(expr):
    """``expr`` for display, in the paper's l instead of L/2 (only where L occurs)."""
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(in_l)
    if not isinstance(expr, sp.Basic) or not expr.has(rod_model.L):
        return expr
    return sp.factor_terms(sp.cancel(expr.xreplace({rod_model.L: 2 * half_length})))


def show(tag, lhs, rhs=None):
    """Display ``lhs = rhs`` (or the relation ``lhs``) as math, numbered as the paper numbers it."""
    relation, (lhs, rhs) = (sp.Eq, (lhs, rhs)) if rhs is not None else (lhs.func, lhs.args)
    display(labelled(tag, relation(in_l(lhs), in_l(rhs), evaluate=False)))


def same(derived, paper) -> bool:
    """derived == paper identically: simplify, or at random points where simplify cannot decide."""
    return formulas_equal(derived, paper, SAMPLE_RANGES)


model = rod_model.build_model()
[(s.name, s.unit, s.description) for s in model.states]

# %% [markdown]
# ## 1. Flight (1) and collision (2)–(3)
#
# Flight is ballistic; the model's flow is the right-hand side of $\ddot x, \ddot y, \ddot\theta$:

# %%
acceleration = sp.Matrix(sp.symbols(r"\ddot{x} \ddot{y} \ddot{\theta}"))
show(1, acceleration, model.flows[0].rhs[3:, :])

# %% [markdown]
# The collision is instantaneous.  The post-impact velocity is written in the rod's frame,
# $v^+=a^+u+b^+u_\perp$, with the spin $\dot\theta^+$.  Three conditions fix it: the axial
# rebound (2) $\dot L^+=-e\dot L^-$, the contact end sticking across the axis (the hinge of the
# "hinged movement": $b^+ = l\dot\theta^+$), and the angular momentum about the contact point,
# conserved through the collision.

# %%
unknowns = rod_derivation.impact_unknowns()
conditions = rod_derivation.impact_conditions(-1, unknowns)
for tag, condition in zip((2, "hinge", "momentum"), conditions):
    show(tag, condition)

# %% [markdown]
# The three are linear in $a^+, b^+, \dot\theta^+$: `sympy.solve` gives the impact map, and its
# spin is Eq. (3).

# %%
solution = rod_derivation.solve_impact(conditions, unknowns)
imp = rod_derivation.impact_velocities(solution, unknowns, -1)
assert imp == rod_model.impact_map(-1)  # the model's (and the FMU's) impact map is this one
show(3, unknowns[2], sp.simplify(imp[rod_model.dtheta]))

# %%
assert sp.simplify(imp[rod_model.dtheta] - PRINTED["eq3"]) == 0
show(3, unknowns[2], PRINTED["eq3"])  # as printed: the same

# %% [markdown]
# ## 2. The flight between collisions (4)–(12)
#
# At a period-one fixed point the rod lands in the posture it left, with the other end:
# $\theta^-_{k+1}=\theta^+_k+\pi$ (4).  From collision $k$ (the contact at the origin) the centre
# flies on the parabola (5):

# %%
show(4, sp.Symbol(r"\theta^{-}_{k+1}"), theta_k + sp.pi)
position = rod_derivation.flight_position(xdot_k, ydot_k)
show(5, sp.Matrix(sp.symbols("x_t y_t")), sp.Matrix(position))

# %% [markdown]
# Eliminating $t$ (`solve` $x_t(t)$ for $t$, `subs` into $y_t$) gives the trajectory (6):

# %%
path = rod_derivation.trajectory(position)
y_t = sp.Symbol("y_t")
show(6, y_t, path)
assert sp.simplify(path - PRINTED["eq6"]) == 0

# %% [markdown]
# The next collision is in the same posture, so the centre is back on the slope's line (7);
# `solve` (6) = (7) for the landing point besides $x_t=0$, then (5) for the time to reach it:

# %%
show(7, y_t, -x_t * sp.tan(gamma))
x_f = rod_derivation.landing_position(path)
t_f = rod_derivation.flight_time(position, x_f)
show(8, sp.Symbol("x_f"), x_f)
show(9, sp.Symbol("t_f"), t_f)
assert sp.simplify(x_f - PRINTED["eq8"]) == 0 and sp.simplify(t_f - PRINTED["eq9"]) == 0

# %% [markdown]
# Only $\dot y$ changes in flight (1):

# %%
before_next = rod_derivation.velocities_before_next(xdot_k, ydot_k, dtheta_k, t_f)
for tag, lhs, rhs in zip((10, 11, 12), (xdot_minus, ydot_minus, dtheta_minus), before_next):
    show(tag, lhs, rhs)
assert sp.simplify(before_next[1] - PRINTED["eq11"]) == 0

# %% [markdown]
# ## 3. The necessary condition (13) and the vertical posture (14)
#
# A fixed point needs the collision to leave $\dot x$ and $\dot\theta$ unchanged (13).  In the
# pre-impact variables ($\varphi=\theta+\gamma$ at the collision), the impact map's $\dot x^+$ and
# $\dot\theta^+$ must equal $\dot x^-$ and $\dot\theta^-$:

# %%
speed_condition, spin_condition = rod_derivation.invariance_conditions(imp)
show(13, speed_condition)
show(13, spin_condition)

# %% [markdown]
# `solve` the spin condition for $\dot x^-$, `subs` it into the speed condition, `factor`:

# %%
vx_for_spin = rod_derivation.speed_for_unchanged_spin(spin_condition)
show("", xdot_minus, vx_for_spin)
posture = rod_derivation.posture_condition(speed_condition, vx_for_spin)
show("", posture, 0)

# %% [markdown]
# The factor $\sin\varphi$ must vanish: the other factor vanishes only when
# $\dot y^-=-l\dot\theta^-\sin\varphi$, and with the $\dot x^-$ above the contact end then arrives at
# rest — no collision at all.  With the contact end below the centre ($|\varphi|<\pi/2$) the posture
# is vertical, and the spin condition becomes $\dot x^- = l\dot\theta^-$: Eq. (14).  (The text after
# (14) says "Equation (13) means that the posture at collision is vertical"; it is (14) that says so,
# erratum `rod.text_eq13`.)

# %%
display([in_l(root) for root in sp.solve(posture, phi)])
(phi_f,) = rod_derivation.vertical_postures(posture)
show(14, theta_k, phi_f - gamma)
show(14, xdot_minus, vx_for_spin.subs(phi, phi_f))
assert vx_for_spin.subs(phi, phi_f) == l * dtheta_minus
# by (10) and (12) the same holds just after collision k
hinge = {xdot_k: vx_for_spin.subs(phi, phi_f).subs(dtheta_minus, dtheta_k)}

# %% [markdown]
# ## 4. The vertical collision (15)–(17)
#
# At $\varphi=0$ the axis is vertical: the impact map's $\dot y^+$ is $-e\dot y^-$, and `solve`
# gives (15); the axial speed $\dot L^+$ is then $\dot y^+$ (16).

# %%
restitution = rod_derivation.restitution_at_vertical(imp)
show("", restitution)
(ydot_before,) = sp.solve(restitution, ydot_minus)
show(15, ydot_minus, ydot_before)
axial_speed = rod_derivation.axial_speed_at_vertical()
show(16, sp.Symbol(r"\dot{L}^{+}_{k}"), axial_speed)
assert sp.simplify(ydot_before - PRINTED["eq15"]) == 0 and sp.simplify(axial_speed - PRINTED["eq16"]) == 0

# %% [markdown]
# At the fixed point $\dot y^-_{k+1}=\dot y^-_k$: (15) equals (11); `solve` for $\dot y^+_k$:

# %%
ydot_f = rod_derivation.vertical_speed(restitution, before_next[1])
show(17, ydot_k, ydot_f)
assert sp.simplify(ydot_f - PRINTED["eq17"]) == 0

# %% [markdown]
# ## 5. The half-turn condition (18) and the fixed point (19)–(22)
#
# The bar must turn by 180° in the flight, so that the other end strikes in the same posture:

# %%
half_turn = rod_derivation.half_turn_condition(dtheta_k, t_f)
show(18, half_turn)
assert sp.simplify(half_turn.rhs - PRINTED["eq18"]) == 0

# %% [markdown]
# `subs` (17) and (14) into (18), and `solve` for the spin (the root positive for $0<e<1$):

# %%
half_turn_at_f = half_turn.subs(ydot_k, ydot_f).subs(hinge)
show(18, sp.simplify(half_turn_at_f))
dtheta_f = rod_derivation.solve_spin(half_turn_at_f)
show(19, sp.Symbol(r"\theta^{+}_{f}"), phi_f - gamma)
show(20, sp.Symbol(r"\dot{\theta}^{+}_{f}"), dtheta_f)


# %% [markdown]
# The axial speed (16) with (17) and (20) is (21); the mean speed is the along-slope distance
# $x_f/\cos\gamma$ over $t_f$ (22):

# %%
def at_fixed_point(expr):
    return sp.simplify(expr.subs(ydot_k, ydot_f).subs(hinge).subs(dtheta_k, dtheta_f))


Ldot_f = at_fixed_point(axial_speed)
show(21, sp.Symbol(r"\dot{L}^{+}_{f}"), Ldot_f)
speed = rod_derivation.mean_speed(x_f, t_f)
show(22, sp.Symbol(r"\bar{v}_f"), speed)
speed_f = at_fixed_point(speed)
show(22, sp.Symbol(r"\bar{v}_f"), speed_f)

# %% [markdown]
# They equal the printed (19)–(22) (`simplify`, or at random points where it cannot decide), and the
# library's `fixed_point.derive()` composes exactly these steps:

# %%
for tag, ours, theirs in ((19, phi_f - gamma, PRINTED["rod.eq19_theta_f"]), (20, dtheta_f, PRINTED["rod.eq20_dtheta_f"]), (21, Ldot_f, PRINTED["rod.eq21_Ldot_f"]),
                          (22, speed_f, PRINTED["rod.eq22_mean_speed"])):
    assert same(ours, theirs), tag
    show(tag, as_printed, theirs)
cf = fixed_point.derive()
assert (cf.theta, cf.dtheta, cf.Ldot, cf.mean_speed) == (phi_f - gamma, dtheta_f, Ldot_f, speed_f)
assert same(dtheta_f * at_fixed_point(t_f), sp.pi)  # the half turn, in the closed form

# %% [markdown]
# ## 6. The closed form against the simulated return map
#
# The running bar of Sec. III ($M=0.46$ kg, $I=0.0125$ kg m², $L=0.57$ m) with
# $e=0.001$ on the 18.5° slope: the model's declared defaults (`gaitlab params rod`).
# Newton's method on the *simulated* map (either end may strike, scipy's DOP853 with event
# location) converges to the closed form; the difference is the $10^{-10}$ m contact clearance of
# the resets.

# %%
params = declared_defaults("gaitlab.rod")
res = rod_analysis.fixed_point_analysis(params)
print("closed form", res["closed_form"])
print("Newton     ", res["newton"])
assert np.allclose(res["closed_form"], res["newton"], rtol=1e-8, atol=1e-9)
assert abs(res["flight_time"] - res["flight_time_closed_form"]) < 1e-8

# %% [markdown]
# ## 7. The Jacobian $J_f$ (26) two ways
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
# ## 8. The appendix: the approximate map (33)–(38)
#
# With a constant spin the rod turns from $\theta^+_k$ to $\theta^-_{k+1}=\theta^+_{k+1}+\pi$ (33).
# The appendix then writes the post-collision velocity as the hinge velocity alone (34)–(35):

# %%
t_next = rod_derivation.next_collision_time()
show(33, sp.Symbol("t_{k+1}"), t_next)
vx_printed, vy_printed = rod_derivation.printed_post_velocity()
show(34, xdot_k, vx_printed)
show(35, ydot_k, vy_printed)

# %% [markdown]
# The exact impact map has in addition the axial rebound $\dot L^+u=-e\dot L^-u$, of order $e$
# (erratum `rod.eq34_35`): the exact velocity minus (34)–(35) is

# %%
err = simplified.printed_velocity_error()
err

# %%
u = rod_model.axis(rod_model.theta)
assert sp.simplify(err - (-e * rod_model.axial_velocity(rod_model.theta, rod_model.dx, rod_model.dy)) * u) == sp.zeros(2, 1)

# %% [markdown]
# The flight (10)–(12) with $t_{k+1}$ gives (36)–(37); `subs` them into (3) at collision $k+1$, in the
# frame of the end that strikes then (posture $\theta^+_{k+1}$), and the spin after it is (38):

# %%
vx_next, vy_next, _ = rod_derivation.velocities_before_next(vx_printed, vy_printed, dtheta_k, t_next)
show(36, xdot_minus, vx_next)
show(37, ydot_minus, vy_next)
spin_map = rod_derivation.next_spin(imp, vx_next, vy_next)
dtheta_next = sp.Symbol(r"\dot{\theta}^{+}_{k+1}")
show(38, dtheta_next, sp.simplify(spin_map))
assert sp.simplify(spin_map - PRINTED["eq38"]) == 0 and spin_map == simplified.approximate_next_dtheta()

# %% [markdown]
# ## 9. (27), (28) and $a_f$
#
# `diff` (38) with respect to $\theta^+_k$, $\theta^+_{k+1}$ and $\dot\theta^+_k$ and `subs` the fixed
# point $\theta^+_k=\theta^+_{k+1}=-\gamma$, $\dot\theta^+_k=\dot\theta^+_f$:

# %%
parts = rod_derivation.partials(spin_map, rod_derivation.fixed_point_of_map(dtheta_f))
for var, value in parts.items():
    show("", sp.Symbol(rf"\left.\frac{{\partial\dot{{\theta}}^{{+}}_{{k+1}}}}{{\partial {sp.latex(var)}}}\right|_{{f}}"), value)
assert parts[theta_k] == 0 and parts[dtheta_k] == 1

# %% [markdown]
# By the chain rule through $\theta^+_{k+1}$, with $a_f=\partial(38)/\partial\theta^+_{k+1}$ at the
# fixed point, the first derivative vanishing gives (27) and the third being one gives (28):

# %%
A, B, a_f = sp.symbols(r"\left.\frac{\partial\theta^{+}_{k+1}}{\partial\theta^{+}_{k}}\right|_{f} "
                       r"\left.\frac{\partial\theta^{+}_{k+1}}{\partial\dot{\theta}^{+}_{k}}\right|_{f} a_f", real=True)
show(27, sp.Symbol(r"\left.\frac{\partial\dot{\theta}^{+}_{k+1}}{\partial\theta^{+}_{k}}\right|_{f}"),
     parts[theta_k] + a_f * A)
show(28, sp.Symbol(r"\left.\frac{\partial\dot{\theta}^{+}_{k+1}}{\partial\dot{\theta}^{+}_{k}}\right|_{f}"),
     parts[dtheta_k] + a_f * B)
show("below 28", a_f, parts[theta_k1])
assert same(parts[theta_k1], PRINTED["rod.a_f"])
show("below 28", as_printed, PRINTED["rod.a_f"])

# %% [markdown]
# Because (34)–(35) drop $\dot L^+$, (27)–(28) hold for the exact map only to
# $O(e)$; at $e=0.001$:

# %%
J = res["J_fd"]
print("(27) relative deviation", abs(J[1, 0] - res["a_f"] * J[0, 0]) / abs(J[1, 0]))
print("(28) relative deviation", abs(J[1, 1] - res["a_f"] * J[0, 1] - 1) / abs(J[1, 1]))
print("eigenvalues of (29):", np.abs(res["eigenvalues_2x2"]), " of the 3x3:", np.abs(res["eigenvalues"]))

# %% [markdown]
# ## 10. The stability region (29)–(32)
#
# With (27)–(28) the Jacobian on $[\theta^+,\dot\theta^+]$ is (29).  Both eigenvalues of a real 2×2
# matrix lie inside the unit circle iff $|\det J|<1$, $1-\operatorname{tr}J+\det J>0$ and
# $1+\operatorname{tr}J+\det J>0$ (Jury); `simplify` each:

# %%
J29 = rod_derivation.reduced_jacobian(A, B, a_f)
show(29, sp.Symbol("J_f"), J29)
show("", sp.Symbol(r"\det J_f"), sp.simplify(J29.det()))
jury = rod_derivation.jury_conditions(J29)
for condition in jury:
    show("", condition)

# %% [markdown]
# The second and third are the printed (31) and (32); the first is $|A|<1$, of which (30) prints
# only $A<1$ — the lower bound $A>-1$ follows from (31)+(32) (erratum `rod.eq30`, harmless):

# %%
paper_conditions = printed.stability_conditions(PRINTED, A, B, a_f)
for tag, condition in zip((30, 31, 32), paper_conditions):
    show(tag, condition)
for ours, theirs in zip(jury[1:], paper_conditions[1:]):  # the same half-plane
    assert sp.simplify((ours.lhs - ours.rhs) - (theirs.rhs - theirs.lhs)) == 0

# %% [markdown]
# The fixed point violates (31) and (32): it is unstable, as the eigenvalues say.

# %%
res["stability_conditions"]

# %%
assert not all(res["stability_conditions"].values())
