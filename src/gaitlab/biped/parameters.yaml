# The compass-gait biped's parameters (Anstensrud 2013, Table 1), declared once:
# this list builds the model's Parameter list, the FMU's ranges and the config
# schema's entries.  Units are pint strings; ranges with open ends where marked.
parameters:
  - {name: m, description: "mass of each leg, m1 = m2 (Table 1)", unit: kg, default: 5.0,
     min: 0.0, min_open: true, max: 10000.0, source: "Table 1 (m1 = m2 = 5.0)"}
  - {name: mH, description: hip mass (Table 1), unit: kg, default: 10.0, min: 0.0, min_open: true, max: 10000.0,
     source: "Table 1"}
  - {name: a, description: "hip to the leg's centre of mass (Table 1)", unit: m, default: 0.5,
     min: 0.0, min_open: true, max: 100.0, source: "Table 1 (hip to leg centre of mass)"}
  - {name: b, description: "leg's centre of mass to its foot (Table 1)", unit: m, default: 0.5,
     min: 0.0, min_open: true, max: 100.0, source: "Table 1 (leg centre of mass to foot)"}
  - {name: psi, description: "slope angle (Sec. 7.2: 3 deg)", unit: rad, default: 0.05235987755982988,
     min: 0.0, min_open: true, max: 1.5707963267948966, max_open: true, source: "Sec. 7.2: 3.00 deg"}
  - {name: g, description: gravitational acceleration (Table 1), unit: "m/s^2", default: 9.81,
     min: 0.0, min_open: true, max: 1000.0, source: "Table 1"}
data:
  # the stable gait at psi = 3 deg: computed once by our default search (Newton on
  # Problem 1's residuals from (7.2), selector 2, residual 2.8e-14);
  # tests/test_biped_gaits.py::test_config_gait_is_fixed_point re-checks it.
  stable_gait:
    provenance: "gaitlab.biped.search.newton(Problem1(Table 1, psi = 3 deg, selector 2), [0.20, -1.0], tol=1e-13, broyden=False)"
    psi: 0.05235987755982988
    x_plus: [0.21866880293900814, -0.32338855805866795, -1.092383589883602, -0.37737394890716597]
    step_period: 0.7343463911586997
  perturbation: [0.01, 0.01, 0.01, 0.01]  # (7.7), added to q(0) and dq(0)
