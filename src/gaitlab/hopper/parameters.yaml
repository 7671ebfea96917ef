# The SLIP hopper's parameters (Lee & Oh 2015), declared once: this list builds
# the model's Parameter list, the FMU's ranges and the config schema's entries.
# Units are pint strings.  The per-hop feedback of Sec. 4 is
#   Delta theta_2f = K_f (xbar_f + c_f),  xbar_f = [th1, th1d, th2, xd]  (after lift-off),
#   Delta theta_2s = K_s (x_s + c_s),     x_s    = [th1, th1d, th2, dd]  (after touch-down),
# so each entry of c has the unit of its state and each entry of K is rad per that unit.
parameters:
  - {name: m1, description: "leg mass", unit: "kg", default: 4.09, min: 0.0, min_open: true,
     source: "Table 1 (leg mass)"}
  - {name: m2, description: "torso mass", unit: "kg", default: 12.3, min: 0.0, min_open: true,
     source: "Table 1 (torso mass)"}
  - {name: J1, description: "leg inertia about its COM", unit: "kg*m^2", default: 0.103, min: 0.0, min_open: true,
     source: "Table 1 (leg inertia)"}
  - {name: J2, description: "torso inertia about its COM (the hip)", unit: "kg*m^2", default: 0.101, min: 0.0, min_open: true,
     source: "Table 1 (torso inertia)"}
  - {name: l0, description: "spring rest length = leg length limit", unit: "m", default: 0.291, min: 0.0, min_open: true,
     source: "Table 1 (spring length; OCR '0.29 lm')"}
  - {name: l1, description: "leg body length", unit: "m", default: 0.424, min: 0.0, min_open: true,
     source: "Table 1 (leg length)"}
  - {name: K, description: "spring constant", unit: "N/m", default: 8000.0, min: 0.0, min_open: true,
     source: "Table 1 (spring constant)"}
  - {name: g, description: "gravity", unit: "m/s^2", default: 9.8, min: 0.0, min_open: true,
     source: "Table 1"}
  - {name: dd0, description: "design radial touch-down speed of a vertical hop (sets E_ref, Eq. (8))", unit: "m/s", default: 1.5, min: 0.0, min_open: true,
     source: "Table 1 (radial velocity at touch-down)"}
  - {name: Kf1, description: "flight feedback gain K_f (Sec. 4) on [th1, th1d, th2, xd], entry 1", unit: "1", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 4, (14); values per gait in config"}
  - {name: Kf2, description: "flight feedback gain K_f (Sec. 4) on [th1, th1d, th2, xd], entry 2", unit: "s", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 4, (14); values per gait in config"}
  - {name: Kf3, description: "flight feedback gain K_f (Sec. 4) on [th1, th1d, th2, xd], entry 3", unit: "1", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 4, (14); values per gait in config"}
  - {name: Kf4, description: "flight feedback gain K_f (Sec. 4) on [th1, th1d, th2, xd], entry 4", unit: "rad*s/m", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 4, (14); values per gait in config"}
  - {name: cf1, description: "flight reference c_f (14), entry 1", unit: "rad", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 5.1; config published_inputs.c_f"}
  - {name: cf2, description: "flight reference c_f (14), entry 2", unit: "rad/s", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 5.1; config published_inputs.c_f"}
  - {name: cf3, description: "flight reference c_f (14), entry 3", unit: "rad", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 5.1; config published_inputs.c_f"}
  - {name: cf4, description: "flight reference c_f (14), entry 4", unit: "m/s", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 5.1; config published_inputs.c_f"}
  - {name: Ks1, description: "stance feedback gain K_s (Sec. 4) on [th1, th1d, th2, dd], entry 1", unit: "1", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 4, (14); values per gait in config"}
  - {name: Ks2, description: "stance feedback gain K_s (Sec. 4) on [th1, th1d, th2, dd], entry 2", unit: "s", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 4, (14); values per gait in config"}
  - {name: Ks3, description: "stance feedback gain K_s (Sec. 4) on [th1, th1d, th2, dd], entry 3", unit: "1", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 4, (14); values per gait in config"}
  - {name: Ks4, description: "stance feedback gain K_s (Sec. 4) on [th1, th1d, th2, dd], entry 4", unit: "rad*s/m", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 4, (14); values per gait in config"}
  - {name: cs1, description: "stance reference c_s (14), entry 1", unit: "rad", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 5.1; config published_inputs.c_s"}
  - {name: cs2, description: "stance reference c_s (14), entry 2", unit: "rad/s", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 5.1; config published_inputs.c_s"}
  - {name: cs3, description: "stance reference c_s (14), entry 3", unit: "rad", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 5.1; config published_inputs.c_s"}
  - {name: cs4, description: "stance reference c_s (14), entry 4", unit: "m/s", default: 0.0,
     min: -100.0, max: 100.0, source: "Sec. 5.1; config published_inputs.c_s"}
  - {name: kp, description: "joint tracking stiffness of the computed-torque law", unit: "1/s^2", default: 400.0, min: 0.0, min_open: true, max: 1000000.0,
     source: "choice joint_tracking"}
  - {name: kd, description: "joint tracking damping of the computed-torque law", unit: "1/s", default: 40.0, min: 0.0, min_open: true, max: 10000.0,
     source: "choice joint_tracking"}
  - {name: sigma_f, description: "flight swing duration as a fraction of 2 ydot_lo / g", unit: "1", default: 0.9, min: 0.0, min_open: true, max: 1.0,
     source: "choice swing_duration"}
  - {name: sigma_s, description: "stance swing duration as a fraction of t_s of (9)", unit: "1", default: 0.95, min: 0.0, min_open: true, max: 1.0,
     source: "choice swing_duration"}
