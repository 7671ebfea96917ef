# Published values of Lee & Oh (2015) -- comparison targets only (see claims/README.md).
paper:
  key: hopper
  title: "Hopping system control with an approximated dynamics model and upper-body motion"
  authors: "Hyangjun Lee, Junho Oh (KAIST), J. Mech. Sci. Technol. 29(11) 4891-4900, 2015"
claims:
  - id: hopper.table2.hold.Kf1
    statement: "Table 2, hold: matching flight feedback gain K_f entry 1 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 4.69
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: &printed_2dp "Table 2 prints two decimals: half a unit of the last digit"
    qualifier: "guessed rule"
    cause: &kf_guessed_rule "Table 2's K_f are the paper's inputs, the result of a design rule it does not state; these rows compare them with our guess of that rule (dead-beat pole placement on the paper's maps), not a computation the paper describes"
  - id: hopper.table2.hold.Kf2
    statement: "Table 2, hold: matching flight feedback gain K_f entry 2 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 1.0
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.hold.Kf3
    statement: "Table 2, hold: matching flight feedback gain K_f entry 3 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 0.38
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.hold.Kf4
    statement: "Table 2, hold: matching flight feedback gain K_f entry 4 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 1.36
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.hold.th1_lo
    statement: "Table 2, hold: fixed point x_f^- entry th1_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.0
    unit: rad
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: &inputs_inconsistent "Table 2's printed inputs (c_f = [0 0 -0.1], dd0 = 1.5 m/s of Table 1) do not give its printed fixed points through (14)-(18); an offset and a lift-off speed fitted per gait do (hopper.table2_inputs_consistent), so the published inputs and outputs are inconsistent"
  - id: hopper.table2.hold.dth1_lo
    statement: "Table 2, hold: fixed point x_f^- entry dth1_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.0
    unit: rad/s
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.hold.th2_lo
    statement: "Table 2, hold: fixed point x_f^- entry th2_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.36
    unit: rad
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.hold.dx_lo
    statement: "Table 2, hold: fixed point x_f^- entry dx_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.0
    unit: m/s
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.hold.dy_lo
    statement: "Table 2, hold: fixed point x_f^- entry dy_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 1.0
    unit: m/s
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.mirror.Kf1
    statement: "Table 2, mirror: matching flight feedback gain K_f entry 1 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 2.74
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.mirror.Kf2
    statement: "Table 2, mirror: matching flight feedback gain K_f entry 2 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 0.55
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.mirror.Kf3
    statement: "Table 2, mirror: matching flight feedback gain K_f entry 3 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: -0.19
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.mirror.Kf4
    statement: "Table 2, mirror: matching flight feedback gain K_f entry 4 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 1.55
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.mirror.th1_lo
    statement: "Table 2, mirror: fixed point x_f^- entry th1_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.02
    unit: rad
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.mirror.dth1_lo
    statement: "Table 2, mirror: fixed point x_f^- entry dth1_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.2
    unit: rad/s
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.mirror.th2_lo
    statement: "Table 2, mirror: fixed point x_f^- entry th2_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: -0.14
    unit: rad
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.mirror.dx_lo
    statement: "Table 2, mirror: fixed point x_f^- entry dx_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.15
    unit: m/s
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.mirror.dy_lo
    statement: "Table 2, mirror: fixed point x_f^- entry dy_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.91
    unit: m/s
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.double.Kf1
    statement: "Table 2, double: matching flight feedback gain K_f entry 1 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 2.18
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.double.Kf2
    statement: "Table 2, double: matching flight feedback gain K_f entry 2 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 0.95
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.double.Kf3
    statement: "Table 2, double: matching flight feedback gain K_f entry 3 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: -0.24
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.double.Kf4
    statement: "Table 2, double: matching flight feedback gain K_f entry 4 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 0.74
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.double.th1_lo
    statement: "Table 2, double: fixed point x_f^- entry th1_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.01
    unit: rad
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.double.dth1_lo
    statement: "Table 2, double: fixed point x_f^- entry dth1_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.13
    unit: rad/s
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.double.th2_lo
    statement: "Table 2, double: fixed point x_f^- entry th2_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: -0.12
    unit: rad
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.double.dx_lo
    statement: "Table 2, double: fixed point x_f^- entry dx_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.1
    unit: m/s
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.double.dy_lo
    statement: "Table 2, double: fixed point x_f^- entry dy_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.94
    unit: m/s
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.upright.Kf1
    statement: "Table 2, upright: matching flight feedback gain K_f entry 1 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 2.85
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.upright.Kf2
    statement: "Table 2, upright: matching flight feedback gain K_f entry 2 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 0.6
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.upright.Kf3
    statement: "Table 2, upright: matching flight feedback gain K_f entry 3 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 0.0
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.upright.Kf4
    statement: "Table 2, upright: matching flight feedback gain K_f entry 4 (ours: dead-beat pole placement at the fixed point)"
    source: "Table 2"
    kind: number
    value: 1.02
    unit: "rad per unit"
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    qualifier: "guessed rule"
    cause: *kf_guessed_rule
  - id: hopper.table2.upright.th1_lo
    statement: "Table 2, upright: fixed point x_f^- entry th1_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.03
    unit: rad
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.upright.dth1_lo
    statement: "Table 2, upright: fixed point x_f^- entry dth1_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.3
    unit: rad/s
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.upright.th2_lo
    statement: "Table 2, upright: fixed point x_f^- entry th2_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.0
    unit: rad
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.upright.dx_lo
    statement: "Table 2, upright: fixed point x_f^- entry dx_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.22
    unit: m/s
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.table2.upright.dy_lo
    statement: "Table 2, upright: fixed point x_f^- entry dy_lo, from (18) with the published inputs (K_s, K_f, c_f, Table 1)"
    source: "Table 2"
    kind: number
    value: 0.87
    unit: m/s
    tol: {abs: 0.005}
    tol_reason: *printed_2dp
    cause: *inputs_inconsistent
  - id: hopper.hold_in_place
    statement: "hold position: converges to a fixed point, hopping in one place with an inclined upper body"
    source: "Sec. 5.1.1, Fig. 4"
    kind: bool
    value: true
  - id: hopper.mirror_forward_symmetric
    statement: "mirror image: hops forward in a symmetric gait and converges to the fixed point"
    source: "Sec. 5.1.2, Fig. 5"
    kind: bool
    value: true
  - id: hopper.mirror_slow
    statement: "mirror image converges slowly (read: slowest of the four gaits)"
    source: "Sec. 5.1.2"
    kind: bool
    value: true
  - id: hopper.double_forward_nonsymmetric
    statement: "double angle: hops forward in a non-symmetric gait"
    source: "Sec. 5.1.3, Fig. 6"
    kind: bool
    value: true
  - id: hopper.upright_forward_nonsymmetric
    statement: "upright: hops forward with a non-symmetric gait"
    source: "Sec. 5.1.4, Fig. 7"
    kind: bool
    value: true
  - id: hopper.upright_fast
    statement: "upright converges fast, as the controller cancels out the initial condition (read: faster than the other forward gaits, mirror and double)"
    source: "Sec. 5.1.4"
    kind: bool
    value: true
  - id: hopper.all_stable
    statement: "all four designed gaits are Poincare stable (eigenvalues of the linear map inside the unit circle with the published gains)"
    source: "Sec. 5, 5.2"
    kind: bool
    value: true
  - id: hopper.linear_narrow_convergence
    statement: "the linear Poincare map by approximation has a narrow range of convergence"
    source: "Sec. 6"
    kind: bool
    value: true
  - id: hopper.table1_consistent
    statement: "Table 1's inputs (dd0 = 1.5 m/s) are consistent with Table 2's outputs (lift-off vertical speeds)"
    source: "Table 1, Table 2"
    kind: bool
    value: true
    qualifier: "inverse problem"
  - id: hopper.table2_inputs_consistent
    statement: "Table 2's fixed points follow from (18) with the published inputs (K_s, K_f, c_f = [0 0 -0.1])"
    source: "Table 2, Sec. 5.1"
    kind: bool
    value: true
    qualifier: "inverse problem"
  - id: hopper.fig4_converges
    statement: "Fig. 4 (hold position): the simulated hopping converges to a fixed point"
    source: "Fig. 4, Sec. 5.1.1"
    kind: bool
    value: true
  - id: hopper.fig5_converges
    statement: "Fig. 5 (mirror image): the simulated hopping converges to the fixed point"
    source: "Fig. 5, Sec. 5.1.2"
    kind: bool
    value: true
  - id: hopper.fig6_converges
    statement: "Fig. 6 (double angle): the simulated hopping is stable"
    source: "Fig. 6, Sec. 5.1.3"
    kind: bool
    value: true
  - id: hopper.fig7_converges
    statement: "Fig. 7 (upright): the simulated hopping converges"
    source: "Fig. 7, Sec. 5.1.4"
    kind: bool
    value: true
errata:
  - id: hopper.eqA2_squares
    equation: "(2) appendix"
    printed: "[...] thdd_1^2 + J2 thdd_2 + 2(m1+m2) d ddot thd_1^2 + (m1+2m2) ddot l1 thd_1^2; J2 thdd_1^2 + J2 thdd_2^2 = tau2; (m1+m2) ddd^2 ..."
    correct: "I(d) thdd_1 + J2 thdd_2 + [2(m1+m2) d + (m1+2m2) l1] ddot thd_1 = g sin(th1) [m1(d+l1/2) + m2(d+l1)]; J2 (thdd_1 + thdd_2) = tau2; (m1+m2) ddd + K(d-l0) - [(m1+m2) d + (m1/2+m2) l1] thd_1^2 = -(m1+m2) g cos(th1) + f"
    effect: "typesetting only (accelerations and Coriolis velocities printed squared); the structure agrees term by term"
    checked_by: "tests/test_hopper_symbolic.py::test_appendix_stance_equations"
  - id: hopper.eqA2_d0
    equation: "(2) appendix"
    printed: "K (d - d0)"
    correct: "K (d - l0)"
    effect: "d0 is the touch-down radial speed in Table 1; the spring rest length is l0"
    checked_by: "tests/test_hopper_symbolic.py::test_appendix_stance_equations"
  - id: hopper.eqA4_bracket
    equation: "(4) appendix"
    printed: "J1 + J2 + m1 m2/(m1+m2) (l1/2)^2 thdd_1 + J2 thdd_2 = 0"
    correct: "[J1 + J2 + m1 m2/(m1+m2) (l1/2)^2] thdd_1 + J2 thdd_2 = 0"
    effect: "missing bracket"
    checked_by: "tests/test_hopper_symbolic.py::test_appendix_flight_equations"
  - id: hopper.eqA3_th2
    equation: "(3) appendix"
    printed: "theta_2lo^+ = thetadot_2lo^-"
    correct: "theta_2lo^+ = theta_2lo^-"
    effect: "an angle set to a rate"
    checked_by: "tests/test_hopper_symbolic.py::test_liftoff_map"
  - id: hopper.eq9_swap
    equation: "(9)"
    printed: "theta_1lo^- = thetadot_1m(t_s) + thetadot_1grav(t_s); thetadot_1lo^- = theta_1m(t_s) + theta_1grav(t_s)"
    correct: "theta_1lo^- = theta_1m(t_s) + theta_1grav(t_s); thetadot_1lo^- = thetadot_1m(t_s) + thetadot_1grav(t_s)"
    effect: "angle and rate swapped"
    checked_by: "tests/test_hopper_maps.py::test_stance_map_against_full_linearization"
  - id: hopper.eq12_Ig
    equation: "(12), (5) appendix"
    printed: "I_f / I_g"
    correct: "I_f / I_s"
    effect: "I_g undefined; I_s (inertia about the toe) is what angular momentum conservation gives"
    checked_by: "tests/test_hopper_maps.py::test_gamma_fs_against_touchdown_map"
  - id: hopper.eq12_T24
    equation: "(12) second and later T24, T25"
    printed: "T24 = (m1/(m1+m2)(l0+l1/2) cos + m2/(m1+m2)(l0+l1) cos) (and garbled repeats)"
    correct: "T24 = (m1(l0+l1/2) + m2(l0+l1)) cos(th1)/I_s, T25 = (m1(l0+l1/2) + m2(l0+l1)) sin(th1)/I_s"
    effect: "the normalized forms are the COM distance, not a momentum ratio; only the first printed pair (divided by I_s) is right"
    checked_by: "tests/test_hopper_maps.py::test_gamma_fs_against_touchdown_map"
  - id: hopper.eq8_potential
    equation: "(8)"
    printed: "E = (m1+m2) g sin(theta_1) + (m1+m2)(xd^2+yd^2)/2 + (J1+J2) thd_1^2/2"
    correct: "E = (m1+m2) g y + (m1+m2)(xd^2+yd^2)/2 + [J1+J2+m1 m2/(m1+m2)(l1/2)^2] thd_1^2/2 (+ torso terms if th2' != 0)"
    effect: "potential must be the COM height; the rotational inertia about the COM includes the two-mass term"
    checked_by: "tests/test_hopper_model.py::test_touchdown_loses_energy_and_liftoff_keeps_it"
  - id: hopper.eq11_R
    equation: "(11)"
    printed: "R_l/u = -(J2)/(J1+J2+m1 m2/(m1+m2)(l1/2)^2)"
    correct: "(as printed)"
    effect: "none: verified"
    checked_by: "tests/test_hopper_maps.py::test_flight_map_against_simulation"
  - id: hopper.table2_header
    equation: "Table 2 header"
    printed: "Feedback gain K_f, Delta theta_2f = K_s xbar_f^-"
    correct: "Delta theta_2f = K_f (xbar_f^- + c_f)"
    effect: "K_s printed for K_f"
    checked_by: "-"
  - id: hopper.eq14_Kg
    equation: "(14)-(16) text"
    printed: "K_f and K_g"
    correct: "K_f and K_s"
    effect: "K_g undefined"
    checked_by: "-"
  - id: hopper.eq9_th1m_rate
    equation: "(9)"
    printed: "thetadot_1m = H_1d/I_con - 2(m1+m2) (H_1d/I_con) I_com (d - l0) - (J2/I_con) thetadot_2, beside theta_1m(t) = theta_10 + (H_1d/I_con) t - 2 H_c (m1+m2) (I_com/I_con^2) int_0^t (d - l0) dt - (J2/I_con)(theta_2s(t) - theta_2s(0))"
    correct: "thetadot_1m = H_c/I_s - 2(m1+m2) r_c H_c/I_s^2 (d - l0) - (J2/I_s) thetadot_2 (I_con = I_s, I_com = r_c = l_com): the first-order expansion of (H_c - J2 thetadot_2)/I(d), and the derivative of the printed theta_1m"
    effect: "a factor 1/I_con missing in the rate's second term (with the I_com the angle needs); the printed angle, which the map uses, is right"
    checked_by: "tests/test_hopper_derivation.py::test_leg_rotation_first_order_and_printed_forms"
