# A small version of config/robustness.yaml: the same sweeps on tiny grids, for the tests
# (tests/test_robust_sweep.py, tests/test_slurm.py) and for a quick look (about a minute).
robustness:
  shards: 3
  bifurcation:
    psi_start_deg: 3.0
    psi_min_deg: 2.5
    psi_max_deg: 5.2
    dpsi_deg: 0.1
    steps_per_interval: 20
    levels: 2
    flip_tol_deg: 1.0e-06
  attractor:
    psi_deg_min: 3.0
    psi_deg_max: 5.4
    n: 7
    n_transient: 40
    n_keep: 24
    tol: 1.0e-06
  chart:
    psi_deg: 3.0
    m: 5.0
    leg: 1.0
    mass_ratio:
      min: 1.0
      max: 4.0
      n: 3
      log: true
    length_ratio:
      min: 0.5
      max: 2.0
      n: 3
      log: true
    n_steps: 40
    tol: 1.0e-06
  basin:
    psi_deg: 3.0
    plane:
    - dq1
    - dq2
    half_width:
    - 0.4
    - 1.2
    n: 7
    max_steps: 20
    tol: 0.0001
  push:
    psi_deg:
    - 2.0
    - 3.0
    max_steps: 20
    impulse_max: 4.0
    impulse_scan: 0.5
    step_max_deg: 2.0
    step_scan_deg: 0.25
    bisections: 4
  rod_survival:
    rod_config: config/rod.yaml
    n: 5
    half_width: [0.01, 0.1]
    n_collisions: 10
    upright_limit_deg: 45.0
  hopper_basin:                # the hopper's four gaits (Lee & Oh 2015): slices of the full model's lift-off section
    plane: [th1, dth1]         # leg angle (rad) and its rate (rad/s) just before lift-off
    half_width:                # either side of each gait's fixed point, in the plane's units
      hold: [0.7, 5.0]
      mirror: [0.6, 3.0]
      double: [0.3, 1.0]
      upright: [0.7, 5.0]
    n: 6
    max_hops: 20
    q: 0.1                     # converged: Lyapunov level <= q x its start value
    narrow: 0.1                # scaled smallest radius below which a basin is narrow (config/hopper.yaml basin.narrow)
    rtol: 1.0e-8
    atol: 1.0e-10
  choices:
  - id: robustness.engine
    text: Every sweep runs the generated C of the FMUs (gaitlab.fmi.capi.CModel, rtol = atol = 1e-10; the continuation and the flips 1e-12); the Python reference simulator cross-checks it on a shared set
      (tests/test_robust_engine.py).
  - id: robustness.multipliers
    text: Multipliers of the period-n orbits are eigenvalues of the Jacobian of the compiled n-step return map by central differences at h = 3e-4/n and h/2, Richardson-extrapolated; the error estimate is
      the difference to the same extrapolation at 2h.  A flip is verified when lambda_min + 1 changes sign across a bracket narrower than 1e-6 deg and exceeds that estimate at both ends.
  - id: robustness.attractor_start
    text: Each slope of the attractor diagram is an independent run from the period-1 orbit of that slope (Newton from the 3 deg gait) plus 1e-4 in each section coordinate (the 3 deg gait itself where Newton
      fails); 300 transient steps, the next 100 kept.
  - id: robustness.fall_slope
    text: The slope beyond which no periodic attractor is found is the grid slope after the last slope whose run still walks after 400 steps.
  - id: robustness.chart
    text: The existence/stability chart varies mH/m (m = 5 kg fixed) and b/a (a + b = 1 m fixed) at 3 deg; the walker starts from the 3 deg gait of Table 1, and the period-1 gait is sought by Newton from
      the run's last state, then from the start.
  - id: robustness.basin_slice
    text: 'The basin slice varies the post-impact velocities (dq1, dq2) with q1 at the fixed point''s value (the configuration just after a heel strike, as after a push).  Converges: within 1e-4 (max-norm)
      of the fixed point after at most 50 steps.  Area: converging cells times the cell area; smallest radius: the smallest distance from the fixed point to a non-converging grid start (so it is resolved
      to the grid spacing).'
  - id: robustness.push
    text: 'A push is a horizontal impulse on the hip just after a heel strike (positive in the walking direction); a slope step changes the slope from one heel strike on.  Survives: 50 further steps without
      a fall or a stall.  The largest magnitude is found by 12 bisections on [0, max], assuming survival is an interval from 0.'
  - id: robustness.hopper_basin
    text: "Hopper (Lee & Oh 2015): for each of the four gaits, a slice of the full closed-loop model's lift-off section z = [th1, dth1, th2, dd] through the gait's fixed point (from the hopper pipeline's gait run), varying the leg angle th1 and its rate dth1 at lift-off (th2 and dd at the fixed point's values), with a half width per gait that frames its basin.  Each start hops on the compiled engine (rtol = 1e-8, atol = 1e-10) for at most 50 hops.  Converges: the Lyapunov level e^T P e of the error (P from J^T P J - P = -I, J the return map's Jacobian at the fixed point, in scaled coordinates) falls to 0.1 of its start value -- relative, because the gaits contract at rates from 0.2 to 0.95 per hop and an absolute tolerance after 50 hops would class the slow gaits' nearby starts as other; other: still hopping after 50 hops without it; falls: |th1| past 60 deg; stalls: the hopping stops (no lift-off or touch-down within 2 s, a lift-off without upward speed, an irregular hop, an integrator failure, an invalid start).  Area and smallest radius as for the biped's slice, also in fractions of the section's scales (60 deg, dd0 / r_c); narrow: a smallest radius below 0.1 of the scale, the threshold of config/hopper.yaml's basin_narrow."
