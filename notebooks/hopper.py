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
import numpy as np
import sympy as sp
import yaml
from IPython.display import display

from gaitlab.core.config import load
from gaitlab.core.io import read_json
from gaitlab.core.notebook import at_repository_root
from gaitlab.hopper import controller
from gaitlab.hopper import dynamics as hopper_dynamics
from gaitlab.hopper import gaits as hopper_gaits
from gaitlab.hopper.figures import FIG_OF_GAIT
from gaitlab.hopper import model as hopper_model
from gaitlab.hopper.maps import Plant

at_repository_root()  # the files read below are relative to the checkout's root, wherever the kernel started
np.set_printoptions(precision=4, suppress=True)
cfg = load("results/hopper/config.yaml", "workflow/schemas/hopper.schema.yaml", "hopper")  # as the pipeline ran
for c in cfg["choices"]:
    print(f"- {c['id']}: {c['text']}\n")

# %% [markdown]
# ## 1. Stance dynamics by Lagrange (Eq. (2) and the appendix)
#
# Toe at the origin, angles clockwise from the vertical, $e_r = (\sin\theta_1, \cos\theta_1)$.
# Leg COM at $(d + l_1/2) e_r$, torso COM on the hip at $(d + l_1) e_r$, torso orientation
# $\theta_1 + \theta_2$.  Inputs: the joint torque $\tau_2$ on the relative angle and the thrust $f$ along $d$.

# %%
st = hopper_dynamics.stance()
print("T =", st.kinetic)
print("V =", st.potential)
display(sp.simplify(st.mass))
display(st.rhs.applyfunc(sp.factor))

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
print("I_f =", sp.simplify(hopper_dynamics.I_f), "   I_s - M r_c^2 - I_f =", sp.simplify(hopper_dynamics.I_s - hopper_dynamics.M * hopper_dynamics.r_c0**2 - hopper_dynamics.I_f))

# %% [markdown]
# Touch-down is plastic at the toe; the spring transmits no impulse, so the radial velocity is kept,
# and the joint is rigid during the impact (as (5) prints $\dot\theta_{2}^+ = \dot\theta_2^-$).  Angular
# momentum about the toe gives $\dot\theta_1^+ = (I_f/I_s)\dot\theta_1^- + T_{24}\dot x - T_{25}\dot y$ with
# $T_{24}, T_{25} = M r_c\cos\theta_1/I_s, M r_c\sin\theta_1/I_s$: the first printed pair in (12) (the
# printed "$I_f/I_g$" is $I_f/I_s$; the repeated normalized forms are garbled: errata `hopper.eq12_*`).

# %%
display(sp.simplify(hopper_dynamics.touchdown_dth1()))
display(hopper_dynamics.touchdown_dd())
print("lift-off COM velocity (3):", list(hopper_dynamics.liftoff_com_velocity()))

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
    print(f"{ev.name:10s} modes {ev.modes} -> {ev.next_mode}: indicator {ev.indicator}")
print("upper-body reference (7):", controller.th2_reference(sp.Symbol("t"))[0])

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
print("thrust of (8): f =", controller.thrust(), "with f_thrust = (E_ref - E)/(l0 - d) at the bottom and dc/dt = P/(l0 - d)")

# %% [markdown]
# ## 4. Mapping matrices (9)-(13)
#
# The stance map (9) is rebuilt from the paper's description (radial harmonic motion, $1/I(d)$ to
# first order, one Picard step for gravity; in (9) the printed $\theta_{1lo}$ and $\dot\theta_{1lo}$ are
# swapped, erratum `hopper.eq9_swap`).  Below: the approximation against finite differences of the
# full nonlinear stance (the model's own flow, energy regulation on), at the vertical operating point.

# %%
M_ = read_json("results/hopper/matrices.json")
for k in ("A_s", "A_s_full_fd", "B_s", "B_s_full_fd"):
    print(k, "\n", np.array(M_[k]))
As, Js = np.array(M_["A_s"]), np.array(M_["A_s_full_fd"])
rel = np.abs(As[:2, :2] - Js[:2, :2]) / np.abs(Js[:2, :2])
print("relative difference of the th1 block:", rel.max())
assert rel.max() < 0.04
assert abs(Js[3, 3]) < 1e-3  # energy regulation: dd_lo does not depend on dd_td (the paper's -1 is the passive spring)

# %% [markdown]
# The flight map (11) is exact at the vertical operating point (finite differences of the full flight):

# %%
for k in ("A_f", "A_f_full_fd", "B_f", "B_f_full_fd"):
    print(k, "\n", np.array(M_[k]))
assert np.allclose(M_["A_f"], M_["A_f_full_fd"], atol=1e-5) and np.allclose(M_["B_f"], M_["B_f_full_fd"], atol=1e-5)

# %% [markdown]
# $\Gamma_{s\to f}$ (10) and $\Gamma_{f\to s}$ (12) are exact *factorizations* of the lift-off and
# touch-down maps, $x_f^- = \Gamma_{s\to f}(\theta_1)x_s^+$ (tested against the model's resets), but not their
# Jacobians: the $\theta_1$-dependence of the entries is dropped.  The composed map (13):

# %%
print("Gamma_sf =\n", np.array(M_["Gamma_sf"]), "\nGamma_fs =\n", np.array(M_["Gamma_fs"]))
print("A-bar =\n", np.array(M_["Abar"]))
print("B-bar_1 =", np.array(M_["B1"]), " B-bar_2 =", np.array(M_["B2"]))
print(f"I_s = {M_['I_s']:.4f} kg m^2, I_f = {M_['I_f']:.4f} kg m^2, r_c = {M_['r_c']:.4f} m, R_l/u = {M_['R']:.4f}")
print("eig(A-bar) =", np.array([complex(v["re"], v["im"]) if isinstance(v, dict) else v for v in M_["eig_Abar"]]))

# %% [markdown]
# **The section state is degenerate.**  At lift-off $\dot x = r_c\cos\theta_1\dot\theta_1 + \sin\theta_1\dot d$, so at
# $\theta_1 = 0$ the 4th entry of $\bar x_f = [\theta_1, \dot\theta_1, \theta_2, \dot x]$ is $r_c\dot\theta_1$: rows 2 and 4
# of $\bar A$ are proportional, $\bar A$ has a structural zero eigenvalue and, with one input, the pair
# $(\bar A, \bar B_2)$ has an uncontrollable mode.  The 4th entry of $K_f$ is therefore weakly determined
# by any pole-placement rule (it trades off against the 2nd).

# %%
A_ = np.array(M_["Abar"])
pl = Plant.from_mapping({k: v["value"] for k, v in cfg["plant"].items()})
assert np.allclose(A_[3, :4], pl.r_c * A_[1, :4], atol=1e-12)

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
T2 = read_json("results/hopper/table2.json")
print(open("results/hopper/table2.md").read())
published = {c["id"]: c["value"] for c in yaml.safe_load(open("claims/hopper.yaml"))["claims"]}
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
for gait in hopper_gaits.GAITS:
    r = read_json(f"results/hopper/{FIG_OF_GAIT[gait]}_{gait}.json")
    s = r["summary"]
    print(f"{gait:8s} z* = {np.round(r['z_star'], 4)}  rho(J full) = {r['rho']:.3f}  rho(J linear hop map) = "
          f"{r['rho_linear_jac']:.3f}  rho(A_fix) = {r['rho_linear_Abar']:.3f}  measured rate = {r['empirical_rate']:.3f}"
          f"  xd = {s['mean_dx']:.3f} m/s  th2 lo/td = {s['th2_lo']:.3f}/{s['th2_td']:.3f}  (dead-beat K_f: rho = {r['deadbeat']['rho']:.3f})")
    assert abs(r["empirical_rate"] - r["rho"]) < 0.1  # the perturbed run contracts at the Jacobian's rate
    print("          sensitivity of rho to sigma_s (choice swing_duration):",
          {k: round(v["rho"], 3) for k, v in r["sensitivity_sigma_s"].items()})

# %% [markdown]
# The energy regulation reaches its target in every gait: the energy just before each lift-off of a
# perturbed run, against $E_{ref}$, and the largest joint power during extension, whose work the thrust
# compensated as it was done (tests/test_hopper_energy.py checks the same with the energy computed by hand):

# %%
from gaitlab.hopper.poincare import FullHopper

for gait in hopper_gaits.GAITS:
    r = read_json(f"results/hopper/{FIG_OF_GAIT[gait]}_{gait}.json")
    fh = FullHopper(r["params"])
    pv = dict(zip(fh.model.p, fh.p))
    E_ref = float(controller.design_energy().subs(pv))
    tr = fh.simulate_hops(np.array(r["z_star"]) + np.array(cfg["simulation"]["perturbation"]), 6, dt_out=1e-4)
    onames = [o.name for o in fh.model.outputs]
    out = lambda t_, x_, d_, name, fh=fh, onames=onames: fh.sim.num.outputs(t_, x_, d_, fh.p)[onames.index(name)]
    miss = [out(e.t, e.x_minus, e.d_minus, "energy") - E_ref for e in tr.events if e.name == "liftoff"]
    ext = np.nonzero(tr.mode == hopper_model.EXTENSION)[0]
    power = [out(tr.t[i], tr.x[i], tr.d[i], "tau2") * tr.x[i, fh.names.index("dth2")] for i in ext]
    print(f"{gait:8s} max |E_lo - E_ref| = {max(map(abs, miss)):.1e} J over {len(miss)} lift-offs; "
          f"largest joint power during extension {max(map(abs, power)):.2f} W")
    assert max(map(abs, miss)) < 1e-8  # J (choice energy_regulation)

# %%
rho = {g: read_json(f"results/hopper/{FIG_OF_GAIT[g]}_{g}.json")["rho"] for g in hopper_gaits.GAITS}
print("rho(J):", {g: round(v, 3) for g, v in rho.items()}, " slowest:", max(rho, key=rho.get),
      " every gait converges:", all(v < 1 for v in rho.values()))
assert max(rho, key=rho.get) == "mirror" and all(v < 1 for v in rho.values())  # the verdicts below

# %% [markdown]
# ![Fig. 4](../figures/hopper/fig4_hold.png)
# ![Fig. 5](../figures/hopper/fig5_mirror.png)
# ![Fig. 6](../figures/hopper/fig6_double.png)
# ![Fig. 7](../figures/hopper/fig7_upright.png)
#
# **Verdicts.**  Hold hops in place with the torso inclined at the fixed $\theta_2$ and converges fast;
# double and upright hop forward, non-symmetrically (torso), and converge; upright converges faster
# than mirror and double (the paper's "fast").  Mirror hops forward symmetrically ($\theta_2^{lo} = -\theta_2^{td}$)
# and converges with the published gain, the slowest of the four as the paper says ($\rho(J)$ close to 1);
# this holds for every stance swing duration we tried (sigma_s 0.85-1, printed above; the flight swing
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
# The measured basins (pipeline rule `hopper_basin`; radii in fractions of the scale, the smallest over the
# 8 rays; "narrow" below `basin.narrow` of config, choice `basin_narrow`):

# %%
BA = read_json("results/hopper/basin.json")["summary"]
for gait, v in BA["gaits"].items():
    print(f"{gait:8s} full model {v['full_radius']:.3f} along {v['full_narrowest']} (rho(J) = {v['full_rho']:.3f}; "
          f"next amplitude: {hopper_basin.describe(v['full_bound_status'])})  paper's recursive map {v['linear_radius']:.3f}  "
          f"narrow: {v['narrow']}")
    assert v["full_radius"] <= v["linear_radius"]  # the full model never converges from farther than the map
    assert (v["full_rho"] >= 1) == (v["full_radius"] == 0.0)
print("narrow for every gait:", BA["narrow_all"])

# %% [markdown]
# ![basin](../figures/hopper/basin.png)
#
# How much the paper's recursive map overstates the full model's range of convergence, gait by gait
# (computed from the measurement above; a radius of 0 means the gait's fixed point is unstable in the
# full model):

# %%
for gait, v in BA["gaits"].items():
    ratio = v["linear_radius"] / v["full_radius"] if v["full_radius"] > 0 else float("inf")
    print(f"{gait:8s} map / full-model radius = {ratio:.1f}; narrow (< {cfg['basin']['narrow']:.0%} of the scale): {v['narrow']}")
