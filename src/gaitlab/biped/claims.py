"""Our values for every claim of claims/biped.yaml, from the analysis (results/biped/analysis.json).

(The claims file is not read here: this module only names the claims it computes.)
"""
from __future__ import annotations

import numpy as np


def _z(v):
    return complex(v[0], v[1])


def _eig_text(ms):
    return ", ".join(f"{_z(v).real:.6f}{_z(v).imag:+.6f}i" if abs(v[1]) > 1e-12 else f"{v[0]:.6f}" for v in ms)


def values(r: dict) -> dict:
    out = {}
    g, st, se, ck, cv = r["gaits"], r["stability"], r["searches"], r["checks"], r["convergence"]

    def put(cid, value, how):
        out[cid] = {"value": value, "how": how}

    g287 = g["psi_2_87"]
    for k, key in (("q1", "a"), ("q2", "e"), ("dq1", "b"), ("dq2", "f")):
        put(f"biped.eq7_1_{k}", g287[key], "Newton on Problem 1 at psi = 2.87 deg (selector 2), residual < 1e-11")
    nm = se["nm_stable"]
    put("biped.eq7_2_converges", bool(nm["success"]) and nm["residual"] < 1e-4,
        f"scipy Nelder-Mead (fminsearch settings) from (7.2): |r| = {nm['residual']:.1e}")
    put("biped.eq7_2_iterations", nm["iterations"], f"scipy Nelder-Mead, {nm['objective_calls']} objective calls, {nm['n_rhs']} f0 evaluations")
    how_s = f"Newton on Problem 1 (residual {se['newton_stable']['residual']:.1e}); periodic in the full simulation"
    for k in "abcdfh":
        put(f"biped.eq7_4_{k}", g["stable"][k], how_s)
    xi = st["stable"]["multipliers"]["xi"]
    real = [v for v in xi if abs(v[1]) < 1e-12]
    cplx = [v for v in xi if abs(v[1]) >= 1e-12]
    how_e = (f"Xi (6.42) = {_eig_text(xi)}; the return-map Jacobian (variational + saltation, and finite differences) "
             f"agrees to {max(st['stable']['agreement_xi_variational'], st['stable']['agreement_fd_variational']):.0e}. "
             "The printed values are not reproduced by any variant tried: worksheet B.6's projection gives "
             f"{_eig_text(st['stable']['multipliers']['xi_maple'])}; dF from the printed Q- of (3.17) gives "
             f"{_eig_text(st['stable']['multipliers']['xi_printed_Qminus'])}; the printed closed forms (6.37) and the "
             "thesis' rounded gait (7.4) give ours. The thesis' own MATLAB (C.4) samples phi and theta on a grid and "
             "interpolates by splines; that is the remaining suspect, and it cannot be run here")
    put("biped.eq7_6_lambda1", real[0][0], how_e)
    put("biped.eq7_6_lambda2_re", cplx[0][0], how_e)
    put("biped.eq7_6_lambda2_im", abs(cplx[0][1]), how_e)
    put("biped.eq7_6_stable", st["stable"]["stable"], f"max |lambda| = {st['stable']['max_modulus']['variational']:.4f}")
    put("biped.step_time", cv["T_star"], "step period of the fixed point in the full simulation")
    T_p = r["runs"]["perturbed"]["T"]
    put("biped.eq7_7_steps", cv["perturbed_steps"], "first step after which every step period is within 1e-3 s of T*")
    put("biped.eq7_7_time", float(np.sum(T_p[:cv["perturbed_steps"]])), "time of that step")
    put("biped.eq7_8_iterations", se["nm_unstable"]["iterations"], "scipy Nelder-Mead with the plus root from (7.2)")
    how_u = f"Newton on Problem 1, selector 1, from the Nelder-Mead result (residual {se['newton_unstable']['residual']:.1e})"
    for k in "abcdfh":
        put(f"biped.eq7_9_{k}", g["unstable"][k], how_u)
    xu = sorted(st["unstable"]["multipliers"]["xi"], key=lambda v: abs(_z(v)))
    how_eu = (f"Xi = {_eig_text(xu)}; return-map Jacobian agrees to {st['unstable']['agreement_xi_variational']:.0e}; "
              "the two smaller eigenvalues are within 0.05 of the thesis, the unstable one 12% lower")
    for i in range(3):
        put(f"biped.eq7_11_lambda{i + 1}", xu[i][0], how_eu)
    put("biped.eq7_11_unstable", not st["unstable"]["stable"], f"max |lambda| = {st['unstable']['max_modulus']['variational']:.3f}")
    T_u = r["runs"]["unstable"]["T"]
    conv_u = cv["unstable_converges_step"] <= len(T_u) and abs(T_u[-1] - cv["T_star"]) < 1e-3
    put("biped.unstable_run_converges", bool(cv["unstable_departs_step"] > 1 and conv_u),
        f"started exactly on the unstable gait, the run departs at step {cv['unstable_departs_step']} (integration "
        f"errors ~1e-12 grow by ~4.3 per step) and is within 1e-3 s of T* from step {cv['unstable_converges_step']}")
    put("biped.unstable_run_time", float(np.sum(T_u[:cv["unstable_converges_step"]])),
        "time at which the run from the unstable gait has converged; it depends on the integration error that starts "
        "the departure (ours rtol = atol = 1e-12, the thesis' ode45 defaults), so it comes later here")
    T_s = np.array(r["runs"]["stable"]["T"])
    put("biped.eq7_12_symmetric", bool(np.max(np.abs(np.diff(T_s))) < 1e-9),
        f"max |T_(i+1) - T_i| along {len(T_s)} steps = {np.max(np.abs(np.diff(T_s))):.1e} s")
    how5 = "Nelder-Mead from (7.2) at 5 deg, polished by Newton"
    for k in "abdfh":
        put(f"biped.eq7_13_{k}", g["psi5_symmetric"][k], how5)
    asym = r.get("psi5_asymmetric")
    put("biped.eq7_15_period4", bool(asym and asym["period"] == 4),
        f"period {asym['period'] if asym else None} detected in the step periods; fixed point of P^4 by Newton "
        f"(residual {asym['residual']:.0e}), step times {', '.join(f'{t:.4f}' for t in asym['T'])} s" if asym else "no period detected")
    put("biped.eq7_15_steps", asym["converged_after_steps"] if asym else None,
        "steps until every step period is within 1e-4 s of the one four steps earlier, from the symmetric gait + (7.7); "
        "the count depends on the (unstated) start perturbation")
    x5 = st["psi5_symmetric"]["multipliers"]["xi"]
    how5e = (f"Xi of the symmetric gait (7.13) = {_eig_text(x5)} (three real eigenvalues, one below -1: the "
             "period-doubling); the return-map Jacobian agrees to "
             f"{st['psi5_symmetric']['agreement_xi_variational']:.0e}")
    pos = sorted(x5, key=lambda v: -v[0])
    put("biped.eq7_16_lambda1", pos[0][0], how5e)
    put("biped.eq7_16_lambda2_re", pos[1][0], how5e + "; reported: the middle real eigenvalue")
    put("biped.eq7_16_lambda2_im", 0.0, how5e)
    put("biped.eq7_16_inside", st["psi5_symmetric"]["stable"], how5e)
    put("biped.asymmetric_stable", bool(asym and asym["max_modulus"] < 1),
        f"multipliers of P^4 at its fixed point: {_eig_text(asym['multipliers'])}" if asym else "")
    put("biped.symmetric_5deg_unstable", not st["psi5_symmetric"]["stable"],
        f"max |lambda| = {st['psi5_symmetric']['max_modulus']['variational']:.3f}")
    gi = g["infeasible"]
    for k, key in (("q1", "a"), ("q2", "e"), ("dq1", "b"), ("dq2", "f")):
        put(f"biped.eq7_18_{k}", gi[key], "Nelder-Mead from (7.17) with the minus root, polished by Newton")
    put("biped.eq7_18_iterations", se["nm_infeasible"]["iterations"], "scipy Nelder-Mead")
    put("biped.eq7_18_objective", se["nm_infeasible"]["objective"], "F (5.20) at the Nelder-Mead result")
    inf = ck["infeasible_forward"]
    put("biped.eq7_18_not_a_gait", (not inf["strike"]) or (inf["periodic_error"] is not None and inf["periodic_error"] > 1e-3),
        f"forward simulation from (7.18): heel strike {inf['strike']} ({inf['status']}), periodicity error {inf['periodic_error']}")
    ratio = se["nm_stable"]["n_rhs"] / se["p2_nm"]["n_rhs"]
    put("biped.vhc_halves_burden", ratio,
        f"Nelder-Mead: Problem 1 {se['nm_stable']['n_rhs']} f0 calls vs Problem 2 {se['p2_nm']['n_rhs']} calls of (3.7) "
        f"({se['nm_stable']['objective_calls']} vs {se['p2_nm']['objective_calls']} objective calls); with Newton "
        f"{se['newton_stable']['n_rhs']} vs {se['p2_newton']['n_rhs']}: per solve f0 (5.19) needs more steps than (3.7)")
    put("biped.proposition1", ck["proposition1_residual"] < 1e-8,
        f"Problem 1's residual at Problem 2's (a, b) with root {ck['proposition1_selector']}: {ck['proposition1_residual']:.1e}")
    found = ck["p2_near_unstable_distance_to_unstable"] < 1e-6
    put("biped.unstable_not_found_conventional", not found,
        f"Newton shooting on Problem 2 started 1% off the unstable gait converges to it (distance "
        f"{ck['p2_near_unstable_distance_to_unstable']:.1e}); only forward simulation cannot find it" if found else
        f"Newton shooting on Problem 2 started 1% off converged elsewhere (distance {ck['p2_near_unstable_distance_to_unstable']:.1e})")
    fam = r["family"]["unstable"]
    put("biped.unstable_family", all(x["found"] and x["max_modulus"] > 1 for x in fam),
        f"continuation in psi over [{fam[0]['psi_deg']}, {fam[-1]['psi_deg']}] deg: found at {sum(x['found'] for x in fam)}/{len(fam)} "
        f"slopes, max |lambda| from {min(x.get('max_modulus', np.inf) for x in fam):.2f} to {max(x.get('max_modulus', 0) for x in fam):.2f}")
    put("biped.symmetric_up_to_4_4", r["family"]["stable_loses_stability_deg"],
        "slope at which the symmetric gait's largest multiplier crosses 1 (through -1: period doubling), "
        "interpolated on the continuation grid; symmetric gaits themselves continue to 6 deg, unstable")
    put("biped.impact_maps_identical", ck["impact_maps_max_diff"] < 1e-12,
        f"max difference on the two gaits' pre-impact states: {ck['impact_maps_max_diff']:.1e}")
    return out

