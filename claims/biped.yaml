# Published values of Anstensrud (2013) -- comparison targets only (see claims/README.md).
paper:
  key: biped
  title: "2-D Passive Compass Biped Walker: Analysis and Robustness of Stable Gait"
  authors: "Torleif Anstensrud (NTNU, MSc thesis 2013)"
# Gait values are printed to 6 decimals, but they come from fminsearch with TolFun = 1e-10
# (Sec. 5.4), which leaves residuals of order 1e-5: the tolerance on gait values is 5e-5.
claims:
  - {id: biped.eq7_1_q1, statement: "Freidovich et al.'s stable gait at psi = 2.87 deg: q1*(0)", source: "Eq. (7.1)", kind: number, value: 0.21689, unit: rad, tol: {abs: 5.0e-5}, tol_reason: &printed_5dp "(7.1) prints 5 decimals: half a unit of the last digit"}
  - {id: biped.eq7_1_q2, statement: "same gait: q2*(0)", source: "Eq. (7.1)", kind: number, value: -0.31708, unit: rad, tol: {abs: 5.0e-5}, tol_reason: *printed_5dp}
  - {id: biped.eq7_1_dq1, statement: "same gait: dq1*(0)", source: "Eq. (7.1)", kind: number, value: -1.08428, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *printed_5dp}
  - {id: biped.eq7_1_dq2, statement: "same gait: dq2*(0)", source: "Eq. (7.1)", kind: number, value: -0.39728, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *printed_5dp}
  - {id: biped.eq7_2_converges, statement: "fminsearch on Problem 1 from a0 = 0.20, b0 = -1.0 with the minus root (7.3) converges to a gait", source: "Eqs. (7.2)-(7.3), Sec. 7.2", kind: bool, value: true}
  - {id: biped.eq7_2_iterations, statement: "fminsearch needs 48 iterations for the stable gait", source: "Sec. 7.2", kind: number, value: 48, unit: "1", tol: {abs: 10}, tol_reason: &optimiser_count "an optimiser's iteration count depends on its implementation (MATLAB fminsearch here replaced by scipy's Nelder-Mead with its settings) and on round-off: within 10 (our choice) says the search is of the same length, not the same run"}
  - {id: biped.eq7_4_a, statement: "stable gait at 3 deg: a = q1(0+) (= g)", source: "Eqs. (7.4)-(7.5)", kind: number, value: 0.218669, unit: rad, tol: {abs: 5.0e-5}, tol_reason: &fminsearch_gait "printed to 6 decimals, but found by fminsearch with TolFun = 1e-10 (Sec. 5.4), which leaves errors of order 1e-5 in the gait: half a unit of the 5th decimal"}
  - {id: biped.eq7_4_b, statement: "stable gait: b = dq1(0+)", source: "Eqs. (7.4)-(7.5)", kind: number, value: -1.092386, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_4_c, statement: "stable gait: c = q1(T-) (= e)", source: "Eqs. (7.4)-(7.5)", kind: number, value: -0.323389, unit: rad, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_4_d, statement: "stable gait: d = dq1(T-)", source: "Eq. (7.4)", kind: number, value: -1.494206, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_4_f, statement: "stable gait: f = dq2(0+)", source: "Eqs. (7.4)-(7.5)", kind: number, value: -0.377377, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_4_h, statement: "stable gait: h = dq2(T-)", source: "Eq. (7.4)", kind: number, value: -1.805654, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_6_lambda1, statement: "stable gait: real eigenvalue of Xi", source: "Eq. (7.6)", kind: number, value: 0.123, unit: "1", tol: {abs: 5.0e-4}, tol_reason: &printed_3dp "printed to 3 decimals: half a unit of the last digit", cause: &xi_eigenvalues "the eigenvalues of Xi (6.42) from our derivation, confirmed by the return-map Jacobian (variational and finite differences), are not the printed ones for any of the three gaits, and no variant tried reproduces them; the remaining suspect is the thesis' own spline-interpolated MATLAB (C.4), which cannot be run here"}
  - {id: biped.eq7_6_lambda2_re, statement: "stable gait: real part of the complex pair of Xi", source: "Eq. (7.6)", kind: number, value: 0.127, unit: "1", tol: {abs: 5.0e-4}, tol_reason: *printed_3dp, cause: *xi_eigenvalues}
  - {id: biped.eq7_6_lambda2_im, statement: "stable gait: |imaginary part| of the complex pair of Xi", source: "Eq. (7.6)", kind: number, value: 0.586, unit: "1", tol: {abs: 5.0e-4}, tol_reason: *printed_3dp, cause: *xi_eigenvalues}
  - {id: biped.eq7_6_stable, statement: "the gait (7.4) is asymptotically orbitally stable (all eigenvalues inside the unit circle)", source: "Eq. (7.6), Fig. 7.1", kind: bool, value: true}
  - {id: biped.step_time, statement: "step period of the stable gait T ~ 0.735 s (read from Fig. 7.4)", source: "Sec. 7.2, Fig. 7.4", kind: number, value: 0.735, unit: s, tol: {abs: 1.0e-3}, tol_reason: "read off Fig. 7.4's time axis: 1 ms is the reading precision"}
  - {id: biped.eq7_7_steps, statement: "from the perturbed start (7.7) the step period converges after about 10 steps", source: "Eq. (7.7), Fig. 7.7", kind: number, value: 10, unit: steps, tol: {abs: 3}, tol_reason: "'about 10 steps', and the count depends on the convergence threshold the thesis does not state: within 3 steps (our choice)"}
  - {id: biped.eq7_7_time, statement: "the perturbed gait has converged after about 7 s", source: "Sec. 7.2, Fig. 7.6", kind: number, value: 7.0, unit: s, tol: {abs: 1.5}, tol_reason: "'about 7 s' read off Fig. 7.6: within 1.5 s, about two steps (our choice)"}
  - {id: biped.eq7_8_iterations, statement: "with the plus root (7.8) fminsearch converges after 55 iterations", source: "Eq. (7.8), Sec. 7.3", kind: number, value: 55, unit: "1", tol: {abs: 10}, tol_reason: *optimiser_count}
  - {id: biped.eq7_9_a, statement: "unstable gait at 3 deg: a", source: "Eqs. (7.9)-(7.10)", kind: number, value: 0.204676, unit: rad, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_9_b, statement: "unstable gait: b", source: "Eqs. (7.9)-(7.10)", kind: number, value: -1.210571, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_9_c, statement: "unstable gait: c", source: "Eq. (7.9)", kind: number, value: -0.309396, unit: rad, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_9_d, statement: "unstable gait: d", source: "Eq. (7.9)", kind: number, value: -1.395725, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_9_f, statement: "unstable gait: f", source: "Eqs. (7.9)-(7.10)", kind: number, value: -0.712484, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_9_h, statement: "unstable gait: h", source: "Eq. (7.9)", kind: number, value: -0.087282, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_11_lambda1, statement: "unstable gait: smallest eigenvalue of Xi", source: "Eq. (7.11)", kind: number, value: 0.066, unit: "1", tol: {abs: 5.0e-4}, tol_reason: *printed_3dp, cause: *xi_eigenvalues}
  - {id: biped.eq7_11_lambda2, statement: "unstable gait: middle eigenvalue of Xi", source: "Eq. (7.11)", kind: number, value: 0.408, unit: "1", tol: {abs: 5.0e-4}, tol_reason: *printed_3dp, cause: *xi_eigenvalues}
  - {id: biped.eq7_11_lambda3, statement: "unstable gait: largest eigenvalue of Xi", source: "Eq. (7.11)", kind: number, value: 4.857, unit: "1", tol: {abs: 5.0e-4}, tol_reason: *printed_3dp, cause: *xi_eigenvalues}
  - {id: biped.eq7_11_unstable, statement: "the gait (7.9) is an unstable limit cycle", source: "Eq. (7.11), Fig. 7.8", kind: bool, value: true}
  - {id: biped.unstable_run_converges, statement: "a simulation started on the unstable gait departs from it without explicit perturbation and converges to the stable gait", source: "Sec. 7.3, Figs. 7.9-7.11", kind: bool, value: true}
  - {id: biped.unstable_run_time, statement: "the run from the unstable gait has converged to the stable gait after about 8 s", source: "Sec. 7.3, Fig. 7.11", kind: number, value: 8.0, unit: s, tol: {abs: 2.0}, tol_reason: "'about 8 s' read off Fig. 7.11; the departure from an unstable gait is started by integration error, so the time depends on the integrator: within 2 s (our choice)"}
  - {id: biped.eq7_12_symmetric, statement: "the gaits (7.4) and (7.9) are symmetric: consecutive step periods are equal, T_i = T_{i+1}", source: "Eq. (7.12)", kind: bool, value: true}
  - {id: biped.eq7_13_a, statement: "gait found at 5 deg: a", source: "Eqs. (7.13)-(7.14)", kind: number, value: 0.235356, unit: rad, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_13_b, statement: "gait at 5 deg: b", source: "Eqs. (7.13)-(7.14)", kind: number, value: -1.168938, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_13_d, statement: "gait at 5 deg: d", source: "Eq. (7.13)", kind: number, value: -1.819906, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_13_f, statement: "gait at 5 deg: f", source: "Eqs. (7.13)-(7.14)", kind: number, value: -0.047946, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_13_h, statement: "gait at 5 deg: h", source: "Eq. (7.13)", kind: number, value: -2.328662, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_15_period4, statement: "at 5 deg the steady gait is 4-periodic (four distinct step periods)", source: "Eq. (7.15), Fig. 7.12", kind: bool, value: true}
  - {id: biped.eq7_15_steps, statement: "the 4-periodic steady gait is reached after about 17 steps", source: "Sec. 7.4, Fig. 7.12", kind: number, value: 17, unit: steps, tol: {abs: 5}, tol_reason: "'about 17 steps' from a start perturbation the thesis does not state: within 5 steps (our choice)"}
  - {id: biped.eq7_16_lambda1, statement: "5 deg: real eigenvalue of Xi", source: "Eq. (7.16)", kind: number, value: 0.092, unit: "1", tol: {abs: 5.0e-4}, tol_reason: *printed_3dp, cause: *xi_eigenvalues}
  - {id: biped.eq7_16_lambda2_re, statement: "5 deg: real part of the complex pair of Xi", source: "Eq. (7.16)", kind: number, value: -0.346, unit: "1", tol: {abs: 5.0e-4}, tol_reason: *printed_3dp, cause: *xi_eigenvalues}
  - {id: biped.eq7_16_lambda2_im, statement: "5 deg: |imaginary part| of the complex pair of Xi", source: "Eq. (7.16)", kind: number, value: 0.429, unit: "1", tol: {abs: 5.0e-4}, tol_reason: *printed_3dp, cause: *xi_eigenvalues}
  - {id: biped.eq7_16_inside, statement: "the eigenvalues of Xi computed at 5 deg are inside the unit circle", source: "Eq. (7.16), Fig. 7.15", kind: bool, value: true}
  - {id: biped.asymmetric_stable, statement: "the asymmetric (4-periodic) gait at 5 deg is asymptotically orbitally stable", source: "Sec. 7.4", kind: bool, value: true}
  - {id: biped.symmetric_5deg_unstable, statement: "the symmetric gait at 5 deg is unstable (it diverges towards the asymmetric gait)", source: "Sec. 7.4", kind: bool, value: true}
  - {id: biped.eq7_18_q1, statement: "non-feasible gait from (7.17): q1*(0)", source: "Eqs. (7.17)-(7.18)", kind: number, value: 0.204676, unit: rad, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_18_q2, statement: "non-feasible gait: q2*(0)", source: "Eq. (7.18)", kind: number, value: -0.309396, unit: rad, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_18_dq1, statement: "non-feasible gait: dq1*(0) (positive: uphill)", source: "Eq. (7.18)", kind: number, value: 1.210571, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_18_dq2, statement: "non-feasible gait: dq2*(0)", source: "Eq. (7.18)", kind: number, value: 0.712484, unit: rad/s, tol: {abs: 5.0e-5}, tol_reason: *fminsearch_gait}
  - {id: biped.eq7_18_iterations, statement: "the non-feasible gait follows after 55 fminsearch iterations", source: "Sec. 7.5", kind: number, value: 55, unit: "1", tol: {abs: 10}, tol_reason: *optimiser_count}
  - {id: biped.eq7_18_objective, statement: "at the non-feasible gait F ~ 9.4e-12", source: "Sec. 7.5", kind: number, value: 9.4e-12, unit: "1", tol: {abs: 1.0e-11}, tol_reason: "F ~ 9.4e-12 is an optimiser's residual at its stopping tolerance: any value below 2e-11 states the same (converged to round-off), so the width is the value itself"}
  - {id: biped.eq7_18_not_a_gait, statement: "the Problem-1 solution (7.18) is not a walking gait of the passive biped (not periodic in forward time)", source: "Sec. 7.5", kind: bool, value: true}
  - {id: biped.vhc_halves_burden, statement: "Problem 1 halves the computational burden of Problem 2 (ratio of right-hand-side evaluations, same optimiser and start)", source: "Sec. 7.5", kind: number, value: 0.5, unit: "1", tol: {abs: 0.1}, tol_reason: "'halves' is a round statement: a ratio between 0.4 and 0.6 (our choice) reads as halving"}
  - {id: biped.proposition1, statement: "every solution of Problem 2 is a solution of Problem 1", source: "Proposition 1, Sec. 7.5", kind: bool, value: true}
  - {id: biped.unstable_not_found_conventional, statement: "the unstable cycle can not be found using the conventional search (Problem 2)", source: "Sec. 7.5", kind: bool, value: true}
  - {id: biped.unstable_family, statement: "the unstable cycle belongs to a family of unstable periodic orbits for psi in (0, 6] deg", source: "Sec. 7.5", kind: bool, value: true}
  - {id: biped.symmetric_up_to_4_4, statement: "(stable) symmetric gaits exist for psi in [0, ~4.4] deg: the upper end", source: "Sec. 7.2, 7.4 (after Goswami et al.)", kind: number, value: 4.4, unit: deg, tol: {abs: 0.1}, tol_reason: "'~4.4 deg' is printed to one decimal and marked approximate: one unit of the last digit"}
  - {id: biped.impact_maps_identical, statement: "the two impact maps (angular momentum; integration of the dynamics) give identical velocity updates", source: "Sec. 3.4, Ch. 8", kind: bool, value: true}
errata:
  - id: biped.eq3_17
    equation: "(3.17), (3.34)"
    printed: "Q-[1,1] = p10 cos(q1 - q2)"
    correct: "Q-[1,1] = p10 cos(q1 - q2) - p9 (as in the MATLAB impact_map of Sec. 3.6)"
    effect: "With the printed entry the post-impact velocities are wrong; the thesis' gait values (7.4), (7.9) and relation (5.9) are consistent with the correct entry, so only the printed equations are affected."
    checked_by: "tests/test_biped_model.py::test_momentum_matrices_Q_plus_printed_and_Q_minus_erratum"
  - id: biped.eq6_11
    equation: "(6.11)"
    printed: "alpha0 = p1 p3 - p2 cos^2(theta - phi)"
    correct: "alpha0 = p1 p3 - p2^2 cos^2(theta - phi) (as in aby_weighted.m, Appendix C.4)"
    effect: "Dimensionally wrong as printed; the MATLAB code uses the correct form, so the stability results are not affected by it."
    checked_by: "tests/test_biped_gaits.py::test_weighted_abg_6_11_erratum"
  - id: biped.b6_projection
    equation: "Appendix B.6 (worksheet of (6.35))"
    printed: "Pn := (I4 - mn.Transpose(mn)/(Transpose(mn).nn)) ..."
    correct: "Pn := (I4 - mn.Transpose(nn)/(Transpose(mn).nn)) ..., i.e. (6.35)"
    effect: "With the worksheet's form Xi of the stable gait has eigenvalues 2.52 +- 1.50i (unstable); (6.35) and the printed closed form (6.37) give the return map's multipliers. It does not explain (7.6) either."
    checked_by: "tests/test_biped_gaits.py::test_printed_projections_6_37_give_the_same_xi"
  - id: biped.sec3_4_text
    equation: "text above (3.16)"
    printed: "the only forces that the pre-impact swing leg experiences ... is the constraint force from the hip"
    correct: "the pre-impact stance leg (mass m1, which lifts off): (3.16) itself uses m1 and r1"
    effect: "Wording only; (3.16) is right."
    checked_by: "tests/test_biped_model.py::test_angular_momentum_about_impacting_foot_conserved"
