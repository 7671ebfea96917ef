# The biped's walk figures of Chapter 7, as data: each draws one walk (time series or phase
# portrait) or the step periods of one saved run.  Read by gaitlab.biped.figures.make.
# walks: drawing (time | phase), slope (stable: 3 deg, bifurcation: 5 deg), start (the
# _start_states key: xs stable gait, xp stable + (7.7), xu unstable gait, x5 5 deg symmetric
# gait + (7.7)), steps (a number, or "steps": the config's simulation.steps), title.
walks:
  fig7_2: {drawing: time, slope: stable, start: xs, steps: 8, title: "Stable gait at 3 deg, unperturbed"}
  fig7_3: {drawing: phase, slope: stable, start: xs, steps: 4, title: "Phase portrait, stable gait at 3 deg"}
  fig7_5: {drawing: phase, slope: stable, start: xp, steps: 16, title: "Phase portrait, stable gait with perturbation (7.7)"}
  fig7_6: {drawing: time, slope: stable, start: xp, steps: 14, title: "Stable gait with perturbation (7.7)"}
  fig7_9: {drawing: phase, slope: stable, start: xu, steps: steps, title: "Phase portrait, from the unstable gait at 3 deg"}
  fig7_11: {drawing: time, slope: stable, start: xu, steps: steps, title: "From the unstable gait at 3 deg"}
  fig7_14: {drawing: time, slope: bifurcation, start: x5, steps: 40, title: "Gait at 5 deg from the symmetric gait + (7.7)"}
# periods: the saved run (results/biped/runs.json), whether the fixed point's period is drawn, title
periods:
  fig7_4: {run: stable, fixed_point: true, title: "Step periods, stable gait at 3 deg"}
  fig7_7: {run: perturbed, fixed_point: true, title: "Step periods with perturbation (7.7)"}
  fig7_10: {run: unstable, fixed_point: true, title: "Step periods from the unstable gait"}
  fig7_12: {run: psi5, fixed_point: false, title: "Step periods at 5 deg (symmetric gait + (7.7))"}
