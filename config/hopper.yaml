# SLIP hopper with an upper body: H. Lee and J. Oh, "Hopping system control with
# an approximated dynamics model and upper-body motion", JMST 29(11) 4891-4900, 2015.
# The published inputs of Table 2 / Sec. 5.1 and the simulation inputs; every input the
# paper leaves unspecified is listed under `choices`.  The plant (Table 1) and controller
# parameters are the model's, declared once with units, ranges and sources in
# src/gaitlab/hopper/parameters.yaml; a run overrides one here, e.g.
# `plant: {K: {value: 9000, unit: N/m}}` or `controller: {kp: {value: 300, unit: 1/s^2}}`.
hopper:
  published_inputs:            # the gains of Sec. 5.1 and Table 2 (inputs of the table)
    c_f: {value: [0.0, 0.0, -0.1, 0.0], source: "Sec. 5.1 'c_f = [0 0 -0.1]' (4th entry 0: choice c_f_length)"}
    c_s: {value: [0.0, 0.0, 0.0, 0.0], source: "Sec. 5.1"}
    gaits:
      hold: {K_s: [0.0, 0.0, 0.0, 0.0], K_f: [4.69, 1.00, 0.38, 1.36]}
      mirror: {K_s: [0.0, 0.0, -2.0, 0.0], K_f: [2.74, 0.55, -0.19, 1.55]}
      double: {K_s: [0.0, 0.0, -3.0, 0.0], K_f: [2.18, 0.95, -0.24, 0.74]}
      upright: {K_s: [0.0, 0.0, -1.0, 0.0], K_f: [2.85, 0.60, 0.0, 1.02]}
  simulation:
    hops: 30                   # hops simulated per gait (Figs. 4-7)
    perturbation: [0.005, 0.0, 0.02, 0.0]   # added to the fixed point z* = [th1, th1d, th2, dd] at lift-off
    fd_step: 1.0e-6            # finite-difference step of the return-map Jacobian
    dt_out: 0.002              # s, sampling of the plotted trajectories
    sensitivity_sigma_s: [0.85, 1.0]   # stance swing fractions for the sensitivity of rho (choice swing_duration)
  basin:                       # range of convergence of each gait (Sec. 6; choices basin_*)
    r_min: 0.01                # scaled perturbation amplitudes bracketed by geometric bisection
    r_max: 1.0
    steps: 4                   # bisection trials per ray (+1 at r_max if none failed)
    q: 0.5                     # converged: Lyapunov level V <= q V0 ...
    horizon_factor: 3.0        # ... within this many times the hops the linearization needs ...
    max_hops: 24               # ... capped
    growth: 4.0                # V > growth V0: diverging, the run stops early
    narrow: 0.1                # narrow: basin radius < 10 % of the state's scale (choice basin_narrow)
    rtol: 1.0e-8               # integrator tolerances of the full-model sweep
    atol: 1.0e-10
  choices:
    - id: geometry
      text: "Toe at the origin in stance; the spring d runs from the toe to the lower end of the leg body (length l1, COM at l1/2); the torso COM is on the hip at d + l1, so its orientation th1 + th2 carries only J2.  This is the geometry the appendix's mass matrix (2) and flight inertia (4) imply."
    - id: liftoff_at_l0
      text: "Lift-off when the spring returns to its limit d = l0 (the 'leg length is limited'); the leg is locked at l0 in flight.  All masses move radially with d', so lift-off is continuous (Eq. (3))."
    - id: touchdown_rigid_joint
      text: "Touch-down is plastic at the toe; the spring transmits no impulse (d'+ = radial COM velocity) and the joint is rigid during the impact (th2'+ = th2'-, as Eq. (5) prints); angular momentum about the toe is conserved."
    - id: joint_tracking
      text: "The upper-body trajectory (7) is enforced by computed torque, th2'' = th2''_ref + kd e' + kp e (kp = 400 1/s^2, kd = 40 1/s); with a zero initial error the tracking is exact and the joint torque is an output."
    - id: swing_duration
      text: "The swing of (7) lasts sigma_f * 2 yd_lo / g in flight (sigma_f = 0.9) and sigma_s * t_s in stance (sigma_s = 0.95), t_s the stance time of the approximate radial motion of (9) at the touch-down d'; the swing ends shortly before the predicted transition so that th2' = 0 there, as Sec. 2.1.2 assumes."
    - id: energy_regulation
      text: "Energy regulation (8): at maximum compression a constant thrust f = (E_ref - E)/(l0 - d) is applied until lift-off; E is the full mechanical energy and E_ref = M g r_c + M dd0^2 / 2 (a vertical hop touching down with radial speed dd0)."
    - id: feedback_timing
      text: "Delta theta_2f = K_f (xbar_f + c_f) is computed from the state just after lift-off, Delta theta_2s = K_s (x_s^- + c_s) from the state just after touch-down, as (14) writes them."
    - id: c_f_length
      text: "c_f is printed with three entries '[0 0 -0.1]'; it is read as [0, 0, -0.1, 0] on xbar_f = [th1, th1d, th2, xd].  Only the scalar u0 = K_f c_f enters the controller."
    - id: vertical_constraint
      text: "In the paper's linear maps yd_lo is not a state (Sec. 5.1: 'the vertical velocity is constrained by total energy control'); it is fixed either by the energy E_ref (published inputs) or to the value under test (inverse problem)."
    - id: stance_approximation
      text: "Stance map (9): radial motion d = -A sin(w t - phi) + B with w = sqrt(K/M), B = l0 - M g/K, t_s = (pi + 2 phi)/w; leg rotation from the angular momentum about the toe with 1/I(d) to first order in d - l0; gravity by one Picard step of th1'' = (g M r_c / I_s) th1 (the '1grav' terms); dd_lo = -dd_td."
    - id: fall
      text: "A hop is a fall (terminal event) when |th1| exceeds 60 deg."
    - id: kf_rule
      text: "K_f by pole placement on the reduced map (15) with K_s fixed: all poles at 0 (dead-beat, the reading of 'cancels out the initial condition'); also tried: discrete LQR (Q = I, R = 1) of Sec. 4.1.1.2.  Evaluated at the fixed point, recursively (Sec. 3.3.1)."
    - id: basin_scale
      text: "Range of convergence (Sec. 6): a start is the fixed point plus r s_i along +-e_i of a section coordinate; scales s = [60 deg (the fall angle), dd0/r_c (leg rate giving the toe speed dd0, 2.27 rad/s), 60 deg, dd0 = 1.5 m/s] for [th1, th1d, th2, dd (full model) or xd (paper's map)], dd0 of Table 1.  8 rays per map and gait, geometric bisection of r on [0.01, 1]; the basin radius of a gait is the smallest converging r over its rays."
    - id: basin_converged
      text: "A start converges if, without a fall or any other failure status, its Lyapunov level V = e^T P e (J^T P J - P = -I at the fixed point, scaled coordinates) falls to q = 0.5 V0 within 3x the hops the linearization needs from that direction (at most 24); V > 4 V0 stops a run as diverging.  rho(J) >= 1: no basin (radius 0)."
    - id: basin_narrow
      text: "'Narrow range of convergence' is read as: the full closed-loop model's basin radius is below 10 % of the state's scale (about 6 deg of leg angle) for every gait; the paper's recursive map (14)-(18) is swept the same way for comparison."
