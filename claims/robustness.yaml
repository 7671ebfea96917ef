# Statements of Anstensrud (2013) that the robustness sweeps test -- comparison targets only
# (claims/README.md).  A report section of its own: the values come from the sweeps
# (results/robustness/claims_values.json, gaitlab.biped.robustness summary).
paper:
  key: robustness
  title: "Robustness of the compass gait beyond the thesis: bifurcations, basin, pushes (Anstensrud 2013, Sec. 7.4 and problem description)"
  authors: "Torleif Anstensrud (NTNU, MSc thesis 2013); sweeps of issue 12"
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
