# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Compass-gait biped — 4. Robustness: bifurcations, basin, pushes
#
# The thesis is titled *Analysis and Robustness of Stable Gait*; its problem description asks
# for the gait's region of attraction and its sensitivity to small slope changes and
# impulse-like forces, and Sec. 7.4 states that period doubling starts at $\psi \approx 4.4°$ and
# ends in chaos.  This notebook computes those answers at a small scale with
# `gaitlab.biped.{engine, bifurcation, basin, push}`; the full sweeps (1000 slopes, a
# 200 x 200 basin, the mH/m x b/a chart) are the sharded rules of
# `workflow/rules/robustness.smk`, and their headline numbers enter the report
# (`claims/robustness.yaml`).  Every `assert` is a real check against a second method.
#
# Notation: $\psi$ the slope, $T$ the step period, $q = (q_1, q_2)$ the stance and swing leg
# angles and $\dot q_1, \dot q_2$ their rates just after a heel strike (the Poincaré section),
# $\lambda_{\min}$ the most negative real multiplier of the return map.

# %%
import math

import matplotlib.pyplot as plt
import numpy as np

from gaitlab.biped import basin as biped_basin
from gaitlab.core.basin import grid, summary as slice_summary
from gaitlab.biped import bifurcation
from gaitlab.biped import engine as biped_engine
from gaitlab.biped import push
from gaitlab.biped import returnmap as biped_returnmap
from gaitlab.biped.fast import Biped
from gaitlab.biped.model import stable_gait_start

X3 = np.array(stable_gait_start())

# %% [markdown]
# ## The engine: the FMUs' generated C, checked against the Python reference
# `engine.walk` runs many heel strikes in one call of the compiled model (`gaitlab.fmi.capi`).
# Against `fast.Biped` (scipy DOP853 at $10^{-12}$), ten steps from the perturbed start (7.7):

# %%
x0 = X3 + 0.01
w = biped_engine.walk(biped_engine.parameters(math.radians(3.0)), x0, 10)
ref = Biped.default().walk(x0, 10)
dT = np.max(np.abs(w.T - [s.T for s in ref]))
dx = np.max(np.abs(w.x_plus - [s.x_plus for s in ref]))
print(f"max |dT| = {dT:.1e} s, max |dx+| = {dx:.1e}")
assert dT < 1e-8 and dx < 1e-8

# %% [markdown]
# ## The period-doubling cascade
# The period-1 orbit is continued in $\psi$ by Newton on the compiled return map; a flip is
# located by bisection on $\lambda_{\min} + 1$ (by Richardson-extrapolated differences) to a
# bracket below $10^{-6}$ deg, and from each flip the period-$2n$ orbit is started on the flip's
# eigenvector and continued to its own flip.

# %%
cfg = {"bifurcation": {"psi_start_deg": 3.0, "psi_min_deg": 2.0, "psi_max_deg": 6.0, "dpsi_deg": 0.1, "steps_per_interval": 20, "levels": 4,
                           "flip_tol_deg": 1e-6}}
casc = bifurcation.cascade(cfg)
for f in casc["flips"]:
    print(f"period {f['period']} -> {2 * f['period']}: psi = {f['psi_deg']:.7f} deg, bracket {f['width_deg']:.1e} deg,"
          f" verified {f['verified']}, multiplier there {f['multiplier']:.7f}")
print("ratios of successive flip intervals:", [round(r, 3) for r in casc["feigenbaum_ratios"]], "(Feigenbaum 4.669)")
assert all(f["verified"] for f in casc["flips"])

# %% [markdown]
# A second method for the first flip: the Python variational equations with the saltation
# matrix (`returnmap.jacobian_variational`) on either side of it, $10^{-6}$ deg away.

# %%
f1 = casc["flips"][0]


def lam_min_variational(psi_deg):
    B = Biped.default(psi=math.radians(psi_deg))
    y, _ = biped_returnmap.periodic_orbit(B, np.array(f1["y"]))
    J, _ = biped_returnmap.jacobian_variational(B, y)
    return min(v.real for v in biped_returnmap.multipliers(J) if abs(v.imag) < 1e-12)


below, above = lam_min_variational(f1["psi_deg"] - 1e-6), lam_min_variational(f1["psi_deg"] + 1e-6)
print(f"variational lambda_min: {below:.9f} at -1e-6 deg, {above:.9f} at +1e-6 deg")
assert below > -1 > above

# %% [markdown]
# ## Brute force on top: the steady step periods at each slope
# Each slope is an independent run from its period-1 orbit plus $10^{-4}$ (so the sweep
# shards); 200 transient steps, the next 64 kept.  A small grid here; the pipeline's has 1000
# slopes and 400 steps.  In the plot, black dots are these steady periods; the lines are the
# continued period-$n$ orbits (coloured by $\log_2 n$, dashed beyond their flip) and the circles
# the located flips.

# %%
psis = np.linspace(4.0, 5.3, 131)
att = [bifurcation.attractor_point(p, 200, 64, 1e-6) for p in psis]
fig, ax = plt.subplots(figsize=(7, 4))
for r in att:
    ax.plot([r["psi_deg"]] * len(r["T"]), r["T"], "k.", ms=1.5)
for br in casc["branches"]:
    for k in range(br["period"]):
        ax.plot([r["psi_deg"] for r in br["rows"]], [r["T"][k] for r in br["rows"]],
                "-" if not br.get("beyond_flip") else "--", lw=1, color=f"C{int(math.log2(br['period']))}")
for f in casc["flips"]:
    ax.plot([f["psi_deg"]] * len(f["T"]), f["T"], "o", mfc="none", ms=5)
ax.set_xlim(4.0, 5.3)
ax.set_xlabel(r"slope $\psi$ (deg)")
ax.set_ylabel(r"step period $T$ (s)")
at5 = min(att, key=lambda r: abs(r["psi_deg"] - 5.0))
print(f"period at {at5['psi_deg']:.3f} deg: {at5['period']}; fall from", bifurcation.fall_slope(att)["psi_deg"], "deg on this grid")
assert at5["period"] == 4  # 5 deg lies between the period-2 and period-4 flips

# %% [markdown]
# ## Basin of attraction on a slice of the Poincare section
# Post-impact velocities $(\dot q_1, \dot q_2)$ around the fixed point at $\psi = 3°$, $q_1$ at
# its value; at most 50 steps per start.  The basin is a thin, branched set: velocity errors of a few hundredths
# of a rad/s in the wrong direction make the walker fall (blue: converges to the gait).

# %%
spec = {"psi_deg": 3.0, "plane": ["dq1", "dq2"], "half_width": [0.5, 2.5], "n": 61, "max_steps": 50, "tol": 1e-4}
ystar = biped_basin.fixed_point(3.0)
rows = [biped_basin.point(spec, i, j, ystar) for i in range(spec["n"]) for j in range(spec["n"])]
summ = slice_summary(spec, rows)
print(summ)
u, v = grid(spec)
conv = np.zeros((len(u), len(v)))
for r in rows:
    conv[r["i"], r["j"]] = r["cls"] == "converges"
fig, ax = plt.subplots(figsize=(6, 4))
ax.pcolormesh(u, v, conv.T, shading="nearest", cmap="Blues")
ax.contour(u, v, conv.T, levels=[0.5], colors="k", linewidths=0.8)
ax.set_xlabel(r"offset of $\dot q_1$ (rad/s)")
ax.set_ylabel(r"offset of $\dot q_2$ (rad/s)")
assert conv[spec["n"] // 2, spec["n"] // 2] == 1  # the fixed point itself converges

# %% [markdown]
# ## Pushes and slope steps at $\psi = 3°$
# A horizontal hip impulse just after a heel strike; the reported value is the largest with
# every smaller one (on a 0.05 N s scan, then bisection) surviving 50 steps.  Likewise for a
# single step change of the slope.

# %%
ps = {"max_steps": 50, "impulse_max": 10.0, "impulse_scan": 0.05, "step_max_deg": 3.0, "step_scan_deg": 0.02, "bisections": 8}
res = {name: fn(3.0, s, ps)["largest"] for name, fn, s in
       (("forward push (N s)", push.push_point, 1), ("backward push (N s)", push.push_point, -1),
        ("steeper slope step (deg)", push.slope_step_point, 1), ("shallower slope step (deg)", push.slope_step_point, -1))}
for k, v in res.items():
    print(f"{k:28s} {v:.4f}")
assert all(v > 0 for v in res.values())
