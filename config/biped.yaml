# Compass-gait biped (Anstensrud, "2-D Passive Compass Biped Walker", NTNU 2013).
# Slopes, searches and simulations: Secs. 7.2-7.5.  The physical parameters (Table 1), the
# stable-gait start and the perturbation (7.7) are the model's, declared once with units,
# ranges and sources in src/gaitlab/biped/parameters.yaml; a run that changes one writes it
# here, e.g. `parameters: {m: {value: 5.5, unit: kg}}` or `perturbation: [...]`.
biped:
  slopes_deg:
    stable: 3.0        # Sec. 7.2
    bifurcation: 5.0   # Sec. 7.4
  search:
    start: {a0: 0.20, b0: -1.0}          # (7.2)
    start_infeasible: {a0: 0.20, b0: 1.0} # (7.17)
    stable_selector: 2                    # (7.3): d = (-B - sqrt(B^2 - 4AC)) / 2A
    unstable_selector: 1                  # (7.8)
    tolerance: 1.0e-10                    # target residual of our default search
    fminsearch: {TolFun: 1.0e-10, TolX: 1.0e-4}  # Sec. 5.4 (TolX: MATLAB's default)
  simulation:
    steps: 40            # heel strikes simulated for Figs. 7.2-7.7, 7.10-7.11
    steps_bifurcation: 120  # Figs. 7.12-7.14, from the symmetric gait plus the perturbation (7.7)
    rtol: 1.0e-12
    atol: 1.0e-12
  family:
    psi_deg_min: 0.25
    psi_deg_max: 6.0
    n: 24
  choices:
    - id: biped.heel_strike_indicator
      text: "The heel-strike event's indicator is max(q1 + q2 + 2 psi, q1 - q2) instead of H of (3.31): the same downward crossings on the non-trivial root with the swing foot in front, but strictly positive (2(a + psi)) right after the relabelling, so FMI importers see the next strike; the guard (q2 - q1) - |q1 + q2 + 2 psi| > 0 rejects the legs passing."
    - id: biped.swing_foot_scuffing
      text: "As in the thesis (Sec. 3.2, 4th assumption) the swing foot may pass below the slope around the moment the legs pass each other; this is not an impact. The minimum clearance along each gait is reported."
    - id: biped.integrator
      text: "DOP853 with rtol = atol = 1e-12 everywhere (the thesis used ode45 with rtol 1e-9, atol 1e-6 in the search and 1e-9/1e-9 in the stability check)."
    - id: biped.fminsearch
      text: "Nelder-Mead is scipy's with fatol = TolFun = 1e-10 and xatol = 1e-4 (MATLAB's default TolX) and the same 5% initial simplex as fminsearch; the thesis did not state TolX."
    - id: biped.return_map_section
      text: "The return map for method (b) is taken on the post-impact section s = q1 + q2 + 2 psi = 0 with coordinates (q1, dq1, dq2)."
    - id: biped.psi5_start
      text: "At psi = 5 deg the run starts from the computed symmetric gait plus the perturbation (7.7) (the thesis started from its rounded gait values, which are an unstated perturbation of the same size order)."
    - id: biped.convergence
      text: "A run has converged when every later step period is within 1e-3 s of the fixed point's (period-4 runs: of the period four steps earlier, within 1e-4 s)."
    - id: biped.stall_time
      text: "A walker with no heel strike for 5 s after the last one is reported as stopped (fall flag 2); a hip on the slope is a fall (flag 1)."
    - id: biped.problem2_start
      text: "Problem 2's start for T is 0.73 s and for d is -1.4 rad/s (the thesis gives no start for Problem 2). To test 'the unstable cycle can not be found using the conventional search', Problem 2 is also started 1% off the unstable gait in a, b, d and T."
    - id: biped.stability_tolerance
      text: "The two stability methods are required to agree to 1e-7 in every multiplier (the issue asks for 6 digits); finite differences use central differences at h = 2e-4 and 1e-4 with Richardson extrapolation."
    - id: biped.search_chain
      text: "The default gait search is Newton with Broyden updates and backtracking (down to a step of 1e-4 along a fresh Jacobian), then Levenberg-Marquardt, then Nelder-Mead polished by Newton; the method that found the gait is reported, and 'no_gait_found' with the best residual otherwise. It is tested on 22 parameter sets around Table 1 (gaitlab.biped.search.GRID), each gait checked periodic in the full simulation."
    - id: biped.search_start_domain
      text: "The thesis' start (7.2) lies outside Problem 1's domain (no real root d) for hip masses mH <= 3 kg and slopes <= 1.5 deg; the search grid therefore stays at mH >= 5 kg and slopes >= 2 deg."
    - id: biped.engine_defaults
      text: "Both engines (the Python reference and the compiled C of the FMUs) share their defaults: no end time unless one is given (a return map stops on its event or a fall), rtol = 1e-11, atol = 1e-12, so that switching engine never loosens the accuracy; they agree to 1e-9 s in event times and 1e-8 in states (tests/test_engines.py)."
