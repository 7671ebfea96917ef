# The ball's parameters, declared once (see CONTRIBUTING.md).
parameters:
  - {name: e, description: coefficient of restitution, unit: "1", default: 0.8,
     min: 0.0, min_open: true, max: 1.0, max_open: true, source: "the test's choice"}
  - {name: g, description: gravitational acceleration, unit: "m/s^2", default: 9.81,
     min: 0.0, min_open: true, max: 100.0, source: "choice g"}
data:
  start: [1.0, 0.0]   # height (m) and vertical velocity (m/s) it is dropped from
