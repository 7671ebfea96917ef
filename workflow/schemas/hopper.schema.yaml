$schema: "https://json-schema.org/draft/2020-12/schema"
title: hopper configuration (Lee & Oh 2015)
description: Physical parameters of the SLIP hopper with an upper body, the published gains and the simulation inputs.
type: object
$defs:
  positive:
    type: object
    required: [value, unit, source]
    properties:
      value: {type: number, exclusiveMinimum: 0}
      unit: {type: string}
      source: {type: string}
  fraction:
    type: object
    required: [value, unit, source]
    properties:
      value: {type: number, exclusiveMinimum: 0, maximum: 1}
      unit: {type: string}
      source: {type: string}
  vec4:
    type: array
    items: {type: number, minimum: -100, maximum: 100}
    minItems: 4
    maxItems: 4
  gait:
    type: object
    required: [K_s, K_f]
    additionalProperties: false
    properties:
      K_s: {$ref: "#/$defs/vec4", description: "stance gain on [th1, th1d, th2, dd]"}
      K_f: {$ref: "#/$defs/vec4", description: "flight gain on [th1, th1d, th2, xd]"}
required: [plant, published_inputs, controller, simulation, basin, choices]
additionalProperties: false
properties:
  plant:
    type: object
    required: [m1, m2, J1, J2, l0, l1, K, g, dd0]
    additionalProperties: false
    properties:
      m1: {$ref: "#/$defs/positive", description: "leg mass (kg) > 0"}
      m2: {$ref: "#/$defs/positive", description: "torso mass (kg) > 0"}
      J1: {$ref: "#/$defs/positive", description: "leg inertia (kg m^2) > 0"}
      J2: {$ref: "#/$defs/positive", description: "torso inertia (kg m^2) > 0"}
      l0: {$ref: "#/$defs/positive", description: "spring rest length (m) > 0"}
      l1: {$ref: "#/$defs/positive", description: "leg length (m) > 0"}
      K: {$ref: "#/$defs/positive", description: "spring constant (N/m) > 0"}
      g: {$ref: "#/$defs/positive", description: "gravity (m/s^2) > 0"}
      dd0: {$ref: "#/$defs/positive", description: "design radial touch-down speed (m/s) > 0"}
  published_inputs:
    type: object
    required: [c_f, c_s, gaits]
    additionalProperties: false
    properties:
      c_f:
        type: object
        required: [value, source]
        properties: {value: {$ref: "#/$defs/vec4"}, source: {type: string}}
      c_s:
        type: object
        required: [value, source]
        properties: {value: {$ref: "#/$defs/vec4"}, source: {type: string}}
      gaits:
        type: object
        required: [hold, mirror, double, upright]
        additionalProperties: false
        properties:
          hold: {$ref: "#/$defs/gait"}
          mirror: {$ref: "#/$defs/gait"}
          double: {$ref: "#/$defs/gait"}
          upright: {$ref: "#/$defs/gait"}
  controller:
    type: object
    required: [kp, kd, sigma_f, sigma_s]
    additionalProperties: false
    properties:
      kp: {$ref: "#/$defs/positive", description: "joint tracking stiffness (1/s^2) > 0"}
      kd: {$ref: "#/$defs/positive", description: "joint tracking damping (1/s) > 0"}
      sigma_f: {$ref: "#/$defs/fraction", description: "flight swing fraction in (0, 1]"}
      sigma_s: {$ref: "#/$defs/fraction", description: "stance swing fraction in (0, 1]"}
  simulation:
    type: object
    required: [hops, perturbation, fd_step, dt_out, sensitivity_sigma_s]
    additionalProperties: false
    properties:
      hops: {type: integer, minimum: 3, maximum: 500, description: "hops simulated per gait"}
      perturbation: {$ref: "#/$defs/vec4", description: "offset of the start from the fixed point"}
      fd_step: {type: number, exclusiveMinimum: 0, maximum: 0.01, description: "finite-difference step"}
      dt_out: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "plot sampling (s)"}
      sensitivity_sigma_s:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1}
        maxItems: 5
        description: "stance swing fractions in (0, 1] for the sensitivity of the contraction"
  basin:
    type: object
    required: [r_min, r_max, steps, q, horizon_factor, max_hops, growth, narrow, rtol, atol]
    additionalProperties: false
    properties:
      r_min: {type: number, exclusiveMinimum: 0, maximum: 1, description: "smallest scaled perturbation amplitude in (0, 1]"}
      r_max: {type: number, exclusiveMinimum: 0, maximum: 10, description: "largest scaled perturbation amplitude in (0, 10]"}
      steps: {type: integer, minimum: 1, maximum: 12, description: "bisection trials per ray, 1-12"}
      q: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "Lyapunov contraction level of a converged start, in (0, 1)"}
      horizon_factor: {type: number, minimum: 1, maximum: 20, description: "horizon in multiples of the linearized hops, 1-20"}
      max_hops: {type: integer, minimum: 1, maximum: 200, description: "cap of the horizon (hops), 1-200"}
      growth: {type: number, exclusiveMinimum: 1, maximum: 1000, description: "Lyapunov growth that stops a run as diverging, in (1, 1000]"}
      narrow: {type: number, exclusiveMinimum: 0, maximum: 1, description: "basin radius (fraction of the state's scale) below which it is narrow, in (0, 1]"}
      rtol: {type: number, exclusiveMinimum: 0, maximum: 0.001, description: "integrator relative tolerance, in (0, 1e-3]"}
      atol: {type: number, exclusiveMinimum: 0, maximum: 0.001, description: "integrator absolute tolerance, in (0, 1e-3]"}
  choices:
    type: array
    items:
      type: object
      required: [id, text]
      properties: {id: {type: string}, text: {type: string}}
