"""Our value for every claim of claims/rod.yaml, from the pipeline's results."""
from __future__ import annotations

import numpy as np
import sympy as sp

from ..core.claims import formulas_equal, printed_formula
from . import fixed_point
from . import model as rod_model
from .printed import NAMES
from .simplified import partials_at_fixed_point



#: where the printed formulas are compared with the derivation (physical ranges)
SAMPLE_RANGES = {rod_model.M: (0.1, 5.0), rod_model.I: (0.001, 1.0), rod_model.L: (0.1, 3.0), rod_model.e: (0.01, 0.99),
                 rod_model.gamma: (0.05, 1.4), rod_model.g: (1.0, 20.0)}


def _derived(claim_id: str) -> sp.Expr:
    cf = fixed_point.derive()
    a_f = partials_at_fixed_point()["a_f"]  # d(38)/d(theta_{k+1}) at the fixed point
    return {"rod.eq19_theta_f": cf.theta, "rod.eq20_dtheta_f": cf.dtheta, "rod.eq21_Ldot_f": cf.Ldot,
            "rod.eq22_mean_speed": cf.mean_speed, "rod.a_f": a_f}[claim_id]


def _formula(c, params, ours, how):
    printed = printed_formula(c["printed"], NAMES)
    match = formulas_equal(printed, _derived(c["id"]), SAMPLE_RANGES)
    paper_value = fixed_point.evaluate(printed, params)
    return {"value": float(ours), "paper_value": paper_value, "symbolic_match": bool(match),
            "how": f"{how}; printed formula {'equals' if match else 'DIFFERS FROM'} the sympy derivation"}


def claims_values(claims: dict, params: dict, fixed: dict, fig4: dict, fig6: dict, fig7: dict, fig8: dict,
                  fig9: dict) -> dict:
    by_id = {c["id"]: c for c in claims["claims"]}
    newton = fixed["newton"]
    J = np.array(fixed["J_fd"])
    a_f = fixed["a_f"]
    out = {
        "rod.eq19_theta_f": _formula(by_id["rod.eq19_theta_f"], params, newton[0], "Newton on the simulated return map"),
        "rod.eq20_dtheta_f": _formula(by_id["rod.eq20_dtheta_f"], params, newton[1], "Newton on the simulated return map"),
        "rod.eq21_Ldot_f": _formula(by_id["rod.eq21_Ldot_f"], params, newton[2], "Newton on the simulated return map"),
        "rod.eq22_mean_speed": _formula(by_id["rod.eq22_mean_speed"], params, fixed["mean_speed_simulated"],
                                        "contact-to-contact distance over flight time, simulated"),
        "rod.a_f": _formula(by_id["rod.a_f"], params, J[1, 0] / J[0, 0],
                            "ratio J21/J11 of the finite-difference Jacobian of the full map, cf. (27)"),
    }
    dev27 = abs(J[1, 0] - a_f * J[0, 0]) / abs(J[1, 0])
    dev28 = abs(J[1, 1] - (a_f * J[0, 1] + 1)) / abs(J[1, 1])
    out["rod.eq27"] = {"value": bool(dev27 < 0.01), "how": f"relative deviation {dev27:.2e} (full map, e = {params['e']})"}
    out["rod.eq28"] = {"value": bool(dev28 < 0.01), "how": f"relative deviation {dev28:.2e} (full map, e = {params['e']})"}
    v_kmh = fixed["mean_speed"] * 3.6
    out["rod.experiment_speed"] = {"value": v_kmh, "how": "mean speed (22) of the model at 18.5 deg, running bar, e = 0.001"}
    out["rod.gamma_min_treadmill"] = {
        "value": None,
        "not_reproducible": (f"the treadmill's limit speed is not published; the 16 deg bound implies a limit of "
                             f"{fig7['speed_at_16_kmh']:.2f} km/h with our model, above the 14.5 km/h belt speed used at 18.5 deg "
                             "(consistent)"),
    }
    sens = fig4["sensitivity"]
    peaks = [row[2] for row in sens]
    close = [f"({vy:g} m/s, {w:g} rad/s)" for vy, w, pk in sens if abs(pk + 35.0) <= 2.5]
    out["rod.hmax_peak"] = {
        "value": fig4["hmax_peak_deg"],
        "how": (f"chosen inputs (vertical speed {fig4['vertical_speed']} m/s, spin {fig4['spin']} rad/s, not given); over the "
                f"sensitivity grid the peak moves between {min(peaks):.1f} and {max(peaks):.1f} deg; "
                f"within 2.5 deg of -35 for (vertical speed, spin) = {', '.join(close) if close else 'none of the grid'}"),
    }
    out["rod.jump_peak_near_zero"] = {"value": fig4["s_opposite_peak_deg"],
                                      "how": "theta- maximising S for the opposite edge (the running case)"}
    out["rod.posture_vertical"] = {"value": bool(abs(newton[0] + params["gamma"]) < 1e-6),
                                   "how": f"theta+ + gamma = {newton[0] + params['gamma']:.2e} rad at the Newton fixed point"}
    eig = np.array(fig8["max_abs_eig"])
    gam = np.array(fig8["gamma_deg"])
    out["rod.unstable"] = {"value": bool(np.all(eig > 1)),
                           "how": f"max|lambda| from {eig.min():.3g} to {eig.max():.3g} over {gam[0]:g}-{gam[-1]:g} deg"}
    decreasing = bool(np.all(np.diff(eig) < 0))
    i_min = int(np.argmin(eig))
    out["rod.instability_decreases"] = {
        "value": decreasing,
        "how": (f"decreasing from {gam[0]:g} deg up to {gam[i_min]:g} deg (max|lambda| = {eig[i_min]:.3g}), "
                f"{'then increasing' if i_min < len(gam) - 1 else ''} up to {gam[-1]:g} deg; the paper's range of gamma is not legible"),
    }
    lam = np.abs([complex(z["re"], z["im"]) if isinstance(z, dict) else z for z in fixed["eigenvalues"]])
    out["rod.eigenvalue_near_zero"] = {"value": bool(lam.min() < 1e-3 * lam.max()),
                                       "how": f"|lambda| = {', '.join(f'{v:.3g}' for v in sorted(lam))}"}
    cond = fig9["stability_conditions"]
    out["rod.outside_region"] = {"value": not all(cond.values()), "how": f"conditions at the fixed point: {cond}"}
    out["rod.region_exists"] = {"value": check_region_point(fig9["a_f"]),
                                "how": f"e.g. (A, B) = (0, -1/a_f) = (0, {-1 / fig9['a_f']:.4f}) satisfies (30)-(32)"}
    out["rod.nine_steps"] = {
        "value": fig6["survived"],
        "not_reproducible": ("an experimental count that depends on the unknown launch errors; our simulated run from the "
                             f"fixed point + {fig6['perturbation']} rad keeps the posture upright for {fig6['survived']} steps"),
    }
    return out


def check_region_point(a_f: float) -> bool:
    """(0, -1/a_f) is inside the region (30)-(32) for every a_f > 0."""
    from .analysis import stability_conditions

    return all(stability_conditions(0.0, -1.0 / a_f, a_f).values())

