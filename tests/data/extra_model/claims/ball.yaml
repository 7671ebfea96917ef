# Published values of the (textbook) bouncing ball -- comparison targets only.
paper:
  key: ball
  title: "The bouncing ball"
  authors: "textbook"
claims:
  - id: ball.first_impact
    statement: "a ball dropped from 1 m lands after sqrt(2/g) s"
    source: "free fall"
    kind: number
    value: 0.4515236409857309
    unit: s
    tol: {rel: 1.0e-6}
    tol_reason: &closed_form "closed form against the simulation: the width covers the event location's and the integrator's error, far below 1e-6"
  - id: ball.interval_ratio
    statement: "each flight between impacts is e times the one before"
    source: "restitution"
    kind: number
    value: 0.8
    unit: "1"
    tol: {rel: 1.0e-6}
    tol_reason: *closed_form
