# The bouncing rod's parameters (Miyamoto et al.), declared once: this list builds
# the model's Parameter list, the FMU's ranges and the config schema's entries.
# Units are pint strings; ranges are [min, max] with open ends where marked.
# Defaults: the running (treadmill) bar of Sec. III-A on the 18.5 deg slope.
parameters:
  - {name: M, description: mass of the bar, unit: kg, default: 0.46, min: 0.0, min_open: true, max: 1000.0,
     source: "Sec. III-A (running bar)"}
  - {name: I, description: moment of inertia about the centre of mass, unit: "kg*m^2", default: 0.0125,
     min: 0.0, min_open: true, max: 1000.0, source: "Sec. III-A (running bar)"}
  - {name: L, description: length of the bar (centre of mass at its middle), unit: m, default: 0.57,
     min: 0.0, min_open: true, max: 100.0, source: "Sec. III-A (running bar)"}
  - {name: e, description: coefficient of restitution along the axis, unit: "1", default: 0.001,
     min: 0.0, min_open: true, max: 1.0, max_open: true,
     source: "Sec. IV-C (assumed for Fig. 7; rebound 'very small', Sec. III-A)"}
  - {name: gamma, description: "slope angle (0: level ground)", unit: rad, default: 0.3228859116189522,
     min: 0.0, max: 1.5707963267948966, max_open: true, source: "Sec. III-B: 18.5 deg, the best slope of the experiment"}
  - {name: g, description: gravitational acceleration, unit: "m/s^2", default: 9.81, min: 0.0, min_open: true,
     max: 100.0, source: "choice g: not stated in the paper"}
