# Statements of Anstensrud (2013) and of Lee & Oh (2015) that the robustness sweeps test -- comparison targets only
# (claims/README.md).  A report section of its own: the values come from the sweeps
# (results/robustness/claims_values.json: gaitlab.biped.robustness summary, the hopper's entry added by
# gaitlab.hopper.robustness claims).
paper:
  key: robustness
  title: "Robustness beyond the papers: the compass gait's bifurcations, basin and pushes (Anstensrud 2013, Sec. 7.4 and problem description); the hopper's four basins (Lee & Oh 2015, Sec. 6)"
  authors: "Torleif Anstensrud (NTNU, MSc thesis 2013); Hyangjun Lee and Junho Oh (KAIST, JMST 2015); sweeps of issue 12"
claims:
  - id: robustness.flip_onset_deg
    statement: "period-doubling bifurcation of the symmetric gait starts at psi ~ 4.4 deg"
    source: "Sec. 7.4"
    kind: number
    value: 4.4
    unit: deg
    tol: {rounding: 1}
    tol_reason: "'~4.4 deg' is printed to one decimal: equal once ours is rounded to one"
  - id: robustness.period4_at_5deg
    statement: "at psi = 5.00 deg the stable gait is asymmetric with period four"
    source: "Sec. 7.4, Figs. 7.12-7.14"
    kind: number
    value: 4
    unit: steps
    tol: {abs: 0}
    tol_reason: "a period is a whole number of steps: exact"
  - id: robustness.cascade_then_chaos
    statement: "periods 2^k with k increasing with psi, then chaotic gaits beyond a threshold slope"
    source: "Sec. 7.4"
    kind: bool
    value: true
  - id: robustness.survives_small_slope_changes
    statement: "the stable gait is robust to small changes of the slope (problem description: 'sensitivity of the gait to perturbations given as small changes of the slope')"
    source: "Problem description"
    kind: bool
    value: true
  - id: robustness.survives_small_impulses
    statement: "the stable gait survives impulse-like external forces of small amplitude (problem description)"
    source: "Problem description"
    kind: bool
    value: true
  - id: robustness.region_of_attraction
    statement: "the stable gait has a region of attraction (problem description: 'its region of attraction'); the thesis computes none"
    source: "Problem description"
    kind: bool
    value: true
  - id: robustness.hopper_narrow_convergence
    statement: "the hopper's gaits, fed back through the linear Poincare map by approximation of dynamics, have a narrow range of convergence (Lee & Oh 2015: 'the linear Poincare map by approximation of dynamics has narrow range of convergence'); tested on a 2-D basin slice of each of the four gaits of the full model"
    source: "Lee & Oh 2015, Sec. 6"
    kind: bool
    value: true
