# Robustness of the compass-gait biped beyond the thesis (issue 12): bifurcations over the
# slope, the existence/stability chart, the basin slice, pushes and slope steps.
# Physical parameters: config/biped.yaml (Table 1); only the swept ones are set here.
robustness:
  shards: 4                    # every sweep is split into this many independent jobs
  bifurcation:
    psi_start_deg: 3.0         # the period-1 family starts at the thesis' gait (Sec. 7.2)
    psi_min_deg: 0.5           # the period-1 orbit is also continued down to this slope
    psi_max_deg: 6.0
    dpsi_deg: 0.1              # continuation step of the period-1 orbit
    steps_per_interval: 20     # period 2n: step = (previous flip interval) / this
    levels: 4                  # periods 1, 2, 4, 8
    flip_tol_deg: 1.0e-6       # bracket width of every flip
  attractor:
    psi_deg_min: 0.5
    psi_deg_max: 5.5
    n: 1000
    n_transient: 300
    n_keep: 100
    tol: 1.0e-6                # step periods closer than this are one value (s)
  chart:
    psi_deg: 3.0
    m: 5.0                     # leg mass (Table 1); mH = mass_ratio * m
    leg: 1.0                   # a + b (Table 1)
    mass_ratio: {min: 0.25, max: 10.0, n: 30, log: true}
    length_ratio: {min: 0.25, max: 4.0, n: 30, log: true}
    n_steps: 200
    tol: 1.0e-6
  basin:
    psi_deg: 3.0
    plane: [dq1, dq2]
    half_width: [0.5, 2.5]     # rad/s either side of the fixed point
    n: 200
    max_steps: 50
    tol: 1.0e-4
  push:
    psi_deg: [1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.25]   # where the period-1 gait is stable
    max_steps: 50
    impulse_max: 10.0          # N s
    impulse_scan: 0.05         # N s: every push up to the reported one survives on this grid
    step_max_deg: 3.0
    step_scan_deg: 0.02
    bisections: 8
  rod_survival:                # starts near the rod's unstable fixed point (running bar, Sec. III-A)
    rod_config: config/rod.yaml
    n: 101
    half_width: [0.01, 0.1]    # d theta+ (rad), d dtheta+ (rad/s) either side of the fixed point
    n_collisions: 20
    upright_limit_deg: 45.0    # the convention of the simulated Fig. 6 (config/rod.yaml fig6)
  hopper_basin:                # the hopper's four gaits (Lee & Oh 2015): slices of the full model's lift-off section
    plane: [th1, dth1]         # leg angle (rad) and its rate (rad/s) just before lift-off
    half_width:                # either side of each gait's fixed point, in the plane's units
      hold: [0.7, 5.0]
      mirror: [0.6, 3.0]
      double: [0.3, 1.0]
      upright: [0.7, 5.0]
    n: 200
    max_hops: 50
    q: 0.1                     # converged: Lyapunov level <= q x its start value
    narrow: 0.1                # scaled smallest radius below which a basin is narrow (config/hopper.yaml basin.narrow)
    rtol: 1.0e-8
    atol: 1.0e-10
  choices:
    - id: robustness.engine
      text: "Every sweep runs the generated C of the FMUs (gaitlab.fmi.capi.CModel, rtol = atol = 1e-10; the continuation and the flips 1e-12); the Python reference simulator cross-checks it on a shared set (tests/test_robust_engine.py)."
    - id: robustness.multipliers
      text: "Multipliers of the period-n orbits are eigenvalues of the Jacobian of the compiled n-step return map by central differences at h = 3e-4/n and h/2, Richardson-extrapolated; the error estimate is the difference to the same extrapolation at 2h.  A flip is verified when lambda_min + 1 changes sign across a bracket narrower than 1e-6 deg and exceeds that estimate at both ends."
    - id: robustness.attractor_start
      text: "Each slope of the attractor diagram is an independent run from the period-1 orbit of that slope (Newton from the 3 deg gait) plus 1e-4 in each section coordinate (the 3 deg gait itself where Newton fails); 300 transient steps, the next 100 kept."
    - id: robustness.fall_slope
      text: "The slope beyond which no periodic attractor is found is the grid slope after the last slope whose run still walks after 400 steps."
    - id: robustness.chart
      text: "The existence/stability chart varies mH/m (m = 5 kg fixed) and b/a (a + b = 1 m fixed) at 3 deg; the walker starts from the 3 deg gait of Table 1, and the period-1 gait is sought by Newton from the run's last state, then from the start."
    - id: robustness.basin_slice
      text: "The basin slice varies the post-impact velocities (dq1, dq2) with q1 at the fixed point's value (the configuration just after a heel strike, as after a push).  Converges: within 1e-4 (max-norm) of the fixed point after at most 50 steps.  Area: converging cells times the cell area; smallest radius: the smallest distance from the fixed point to a non-converging grid start (so it is resolved to the grid spacing)."
    - id: robustness.rod_survival
      text: "Rod: starts are the closed-form fixed point of the running bar plus a grid of (d theta+, d dtheta+); a collision counts while the posture stays within 45 deg of vertical (as for the simulated Fig. 6); the run ends at a fall, a rest, or N = 20 collisions.  Reported: the fraction of the grid that survives all N, and the largest box (in units of the half widths) that does."
    - id: robustness.push
      text: "A push is a horizontal impulse on the hip just after a heel strike (positive in the walking direction); a slope step changes the slope from one heel strike on.  Survives: 50 further steps without a fall or a stall.  Surviving magnitudes do not form an interval, so the value reported is the largest M with every magnitude in [0, M] surviving: a scan in steps of 0.05 N s (0.02 deg) to the first failure, then 8 bisections."
    - id: robustness.hopper_basin
      text: "Hopper (Lee & Oh 2015): for each of the four gaits, a slice of the full closed-loop model's lift-off section z = [th1, dth1, th2, dd] through the gait's fixed point (from the hopper pipeline's gait run), varying the leg angle th1 and its rate dth1 at lift-off (th2 and dd at the fixed point's values), with a half width per gait that frames its basin.  Each start hops on the compiled engine (rtol = 1e-8, atol = 1e-10) for at most 50 hops.  Converges: the Lyapunov level e^T P e of the error (P from J^T P J - P = -I, J the return map's Jacobian at the fixed point, in scaled coordinates) falls to 0.1 of its start value -- relative, because the gaits contract at rates from 0.2 to 0.95 per hop and an absolute tolerance after 50 hops would class the slow gaits' nearby starts as other; other: still hopping after 50 hops without it; falls: |th1| past 60 deg; stalls: the hopping stops (no lift-off or touch-down within 2 s, a lift-off without upward speed, an irregular hop, an integrator failure, an invalid start).  Area and smallest radius as for the biped's slice, also in fractions of the section's scales (60 deg, dd0 / r_c); narrow: a smallest radius below 0.1 of the scale, the threshold of config/hopper.yaml's basin_narrow."
