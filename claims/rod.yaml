# Published values of Miyamoto et al. -- comparison targets only (see claims/README.md).
paper:
  key: rod
  title: "A Study of Bouncing Rod Dynamics Aiming at Passive Running"
  authors: "H. Miyamoto, A. Sano, Y. Ikemata, S. Maruyama, H. Fujimoto (Nagoya Institute of Technology)"
claims:
  - id: rod.eq19_theta_f
    statement: "fixed-point posture theta_f+ = -gamma, at the running bar on 18.5 deg (printed formula evaluated)"
    source: "Eq. (19), Sec. IV-C"
    kind: formula
    printed: "-gamma"
    unit: rad
    tol: {abs: 1.0e-7}
    tol_reason: &simulated_vs_printed "the printed formula, evaluated at the same parameters, against Newton on the simulated return map: the width covers the integrator's and Newton's error (about 1e-9 relative), not a modelling difference"
  - id: rod.eq20_dtheta_f
    statement: "fixed-point angular velocity after collision"
    source: "Eq. (20), Sec. IV-C"
    kind: formula
    printed: "sqrt((1 - e)*pi*g/(2*(1 + e)*l*tan(gamma)))"
    unit: rad/s
    tol: {rel: 1.0e-7}
    tol_reason: *simulated_vs_printed
  - id: rod.eq21_Ldot_f
    statement: "fixed-point axial velocity after collision"
    source: "Eq. (21), Sec. IV-C"
    kind: formula
    printed: "sqrt(2*e**2*pi*l*g*tan(gamma)/((1 + e)*(1 - e)))"
    unit: m/s
    tol: {rel: 1.0e-6}
    tol_reason: "the printed formula, evaluated at the same parameters, against Newton on the simulated return map: the width covers the integrator's and Newton's error (about 1e-9 relative), not a modelling difference; 1e-6 because e = 0.001 makes Ldot small, so its relative error is larger"
  - id: rod.eq22_mean_speed
    statement: "mean speed of the fixed point along the slope"
    source: "Eq. (22), Sec. IV-C"
    kind: formula
    printed: "sqrt((1 - e)*pi*l*g/((1 + e)*sin(2*gamma)))"
    unit: m/s
    tol: {rel: 1.0e-7}
    tol_reason: "the printed formula, evaluated at the same parameters, against Newton on the simulated return map: the width covers the integrator's and Newton's error (about 1e-9 relative), not a modelling difference (ours: the simulated mean speed)"
  - id: rod.a_f
    statement: "a_f of the simplified Jacobian (27)-(29)"
    source: "Sec. V-B, below Eq. (28)"
    kind: formula
    printed: "M*l*pi*g/(M*l**2 + I)*sqrt(2*(1 + e)*l*tan(gamma)/((1 - e)*pi*g))"
    unit: "1/s"
    tol: {rel: 1.0e-2}
    tol_reason: "a_f is derived from the approximate velocities (34)-(35) (erratum rod.eq34_35), exact only to O(Ldot+/(l thetadot+)); ours is the full map's ratio J21/J11, so 1 % is the approximation's size at e = 0.001"
  - id: rod.eq27
    statement: "d(dtheta_{k+1})/d(theta_k) = a_f d(theta_{k+1})/d(theta_k) holds for the full map (relative deviation below 1%)"
    source: "Eq. (27)"
    kind: bool
    value: true
  - id: rod.eq28
    statement: "d(dtheta_{k+1})/d(dtheta_k) = a_f d(theta_{k+1})/d(dtheta_k) + 1 holds for the full map (relative deviation below 1%)"
    source: "Eq. (28)"
    kind: bool
    value: true
  - id: rod.experiment_speed
    statement: "measured belt speed 14.5 km/h at 18.5 deg 'corresponds with the theoretical value'"
    source: "Sec. III-B, Sec. IV-C, Fig. 7"
    kind: number
    value: 14.5
    unit: km/h
    tol: {rel: 0.1}
    tol_reason: "a measured belt speed against the model's, which the paper says 'corresponds'; it gives no measurement error, so 10 % is our choice of what 'corresponds' means"
  - id: rod.gamma_min_treadmill
    statement: "the slope must exceed 16 deg, or the fixed point's speed exceeds the treadmill's limit"
    source: "Sec. IV-C, Fig. 7"
    kind: number
    value: 16.0
    unit: deg
    tol: {abs: 0.5}
    tol_reason: "the paper states 16 deg as a whole number of degrees: half a degree is the rounding of the printed value"
  - id: rod.hmax_peak
    statement: "H_max is largest at theta- = -35 deg"
    source: "Sec. II-C, Fig. 4"
    kind: number
    value: -35.0
    unit: deg
    tol: {abs: 2.5}
    tol_reason: "a peak position stated in words and shown as a curve (Fig. 4), not computed in the paper; -35 deg reads as rounded to 5 deg, so half of that, 2.5 deg, is our choice"
  - id: rod.jump_peak_near_zero
    statement: "the jump distance is largest for theta- near zero"
    source: "Sec. II-C, Fig. 4"
    kind: number
    value: 0.0
    unit: deg
    tol: {abs: 10.0}
    tol_reason: "'near zero' is stated without a number; within 10 deg of zero is our reading"
  - id: rod.posture_vertical
    statement: "at the fixed point the posture at collision is vertical (theta+ + gamma = 0)"
    source: "Sec. IV-B, IV-C; Sec. III-B (experiment: almost vertical)"
    kind: bool
    value: true
  - id: rod.unstable
    statement: "max|lambda| of J_f is larger than one: the fixed point is unstable"
    source: "Sec. V-A, Fig. 8"
    kind: bool
    value: true
  - id: rod.instability_decreases
    statement: "max|lambda| decreases as the slope angle increases"
    source: "Sec. V-A, Fig. 8"
    kind: bool
    value: true
  - id: rod.eigenvalue_near_zero
    statement: "one eigenvalue of J_f is almost zero"
    source: "Sec. V-B"
    kind: bool
    value: true
  - id: rod.outside_region
    statement: "the fixed point lies outside the stability region (30)-(32)"
    source: "Sec. V-C, Fig. 9"
    kind: bool
    value: true
  - id: rod.region_exists
    statement: "the stability region (30)-(32) is not empty"
    source: "Sec. V-C, Fig. 9"
    kind: bool
    value: true
  - id: rod.nine_steps
    statement: "passive running succeeded for 9 steps (experiment)"
    source: "Sec. III-B"
    kind: number
    value: 9
    unit: steps
    tol: {abs: 0}
    tol_reason: "a count of steps: exact"
  - id: rod.experiment_point
    statement: "experimental point of Fig. 7 (for the figure's comparison overlay)"
    source: "Sec. III-B"
    kind: overlay
    gamma_deg: 18.5
    speed_kmh: 14.5
printed_forms:
  # The other closed forms the paper prints, typed in as the paper writes them: comparison targets
  # only (gaitlab.rod.printed parses them; the notebook and tests/test_rod_derivation.py compare each
  # with the step of gaitlab.rod.derivation that derives it).  The fixed point (19)-(22) and a_f are
  # the `printed:` fields of their claims above.  Where the OCR is garbled, a form was read from its
  # neighbours.  Names: xdot, ydot, theta, thetadot (the state at a collision), xdot_k, ydot_k,
  # theta_k, thetadot_k (just after collision k), theta_k1 (after k+1), x (along the flight).
  - {id: eq3, source: "Eq. (3)", form: "(M*l*(xdot*cos(theta + gamma) - ydot*sin(theta + gamma)) + I*thetadot)/(M*l**2 + I)", note: "thetadot after an end-A collision"}
  - {id: eq6, source: "Eq. (6)", form: "ydot_k/xdot_k*x - g*x**2/(2*xdot_k**2)", note: "the flight's path"}
  - {id: eq8, source: "Eq. (8)", form: "2*xdot_k*(ydot_k + xdot_k*tan(gamma))/g", note: "where the flight lands"}
  - {id: eq9, source: "Eq. (9)", form: "2*(ydot_k + xdot_k*tan(gamma))/g", note: "the flight time"}
  - {id: eq11, source: "Eq. (11)", form: "-ydot_k - 2*xdot_k*tan(gamma)", note: "ydot before collision k+1"}
  - {id: eq15, source: "Eq. (15)", form: "-ydot_k/e", note: "ydot-_{k+1} = -ydot+_k / e"}
  - {id: eq16, source: "Eq. (16)", form: "ydot_k", note: "Ldot+_k = ydot+_k"}
  - {id: eq17, source: "Eq. (17)", form: "2*e*tan(gamma)/(1 - e)*xdot_k", note: "ydot+ at the fixed point"}
  - {id: eq18, source: "Eq. (18)", form: "2*thetadot_k*(ydot_k + xdot_k*tan(gamma))/g", note: "its second line: pi = this (the half-turn condition)"}
  - {id: eq33, source: "Eq. (33)", form: "(theta_k1 - theta_k + pi)/thetadot_k", note: "the time to the next collision"}
  - {id: eq38, source: "Eq. (38)", form: "(M*l**2*thetadot_k*cos(theta_k + gamma)*cos(theta_k1 + gamma) + M*l**2*thetadot_k*sin(theta_k + gamma)*sin(theta_k1 + gamma) + M*l*g*(theta_k1 - theta_k + pi)*sin(theta_k1 + gamma)/thetadot_k + I*thetadot_k)/(M*l**2 + I)", note: "thetadot+_{k+1} of the simplified map"}
  - {id: eq30, source: "Eq. (30)", form: "A < 1", note: "A = d theta_{k+1}/d theta_k (see erratum rod.eq30)"}
  - {id: eq31, source: "Eq. (31)", form: "a_f*B < 0", note: "B = d theta_{k+1}/d thetadot_k"}
  - {id: eq32, source: "Eq. (32)", form: "-a_f*B - 2*A < 2"}
errata:
  - id: rod.eq34_35
    equation: "(34)-(35)"
    printed: "xdot_k+ = l thetadot_k+ cos(theta_k+ + gamma),  ydot_k+ = -l thetadot_k+ sin(theta_k+ + gamma)"
    correct: "xdot_k+ = Ldot_k+ sin(theta_k+ + gamma) + l thetadot_k+ cos(theta_k+ + gamma),  ydot_k+ = Ldot_k+ cos(theta_k+ + gamma) - l thetadot_k+ sin(theta_k+ + gamma)"
    effect: "The printed velocities drop the axial rebound Ldot+ = -e Ldot-; they contradict (16) (at the fixed point ydot+ = Ldot+, not 0). (38), and with it (27)-(29) and a_f, inherit the approximation: they hold to O(Ldot+/(l thetadot+)); at e = 0.001 the exact Jacobian deviates from (27) by about 0.1 % (see rod.eq27)."
    checked_by: "tests/test_rod_symbolic.py::test_post_collision_velocity_has_axial_term"
  - id: rod.text_eq13
    equation: "text after (14)"
    printed: "Equation (13) means that the posture at collision is vertical"
    correct: "Equation (14) means that the posture at collision is vertical"
    effect: "Reference only: (13) is the condition, (14) its consequence."
    checked_by: "notebooks/rod.py (derivation of (14) from (13))"
  - id: rod.eq30
    equation: "(30)"
    printed: "d theta_{k+1}/d theta_k < 1"
    correct: "-1 < d theta_{k+1}/d theta_k < 1 (|det J| < 1; the lower bound follows from (31) and (32))"
    effect: "None on the region: with (31) and (32), (30) as printed gives the same set as the full Jury conditions."
    checked_by: "tests/test_rod_symbolic.py::test_jury_conditions_equal_30_32"
  - id: rod.notation_L
    equation: "(2)"
    printed: "L is length of the bar"
    correct: "L-dot is the speed of the centre of mass along the bar, away from the contact end; the bar's length is 2l"
    effect: "Notation only."
    checked_by: "src/gaitlab/rod/model.py (axial_velocity)"
