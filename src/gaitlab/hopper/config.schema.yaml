$schema: "https://json-schema.org/draft/2020-12/schema"
title: hopper configuration (Lee & Oh 2015)
description: >-
  The published gains and the simulation inputs of the SLIP hopper with an upper body, and overrides of the
  model's parameters (declared with their ranges in hopper/parameters.yaml); see gaitlab.core.config.
type: object
$defs:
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
      K_s:
        type: array
        minItems: 4
        maxItems: 4
        description: "stance gain on [th1, th1d, th2, dd]"
        prefixItems: [{x-parameter: Ks1, x-bare: true}, {x-parameter: Ks2, x-bare: true}, {x-parameter: Ks3, x-bare: true}, {x-parameter: Ks4, x-bare: true}]
      K_f:
        type: array
        minItems: 4
        maxItems: 4
        description: "flight gain on [th1, th1d, th2, xd]"
        prefixItems: [{x-parameter: Kf1, x-bare: true}, {x-parameter: Kf2, x-bare: true}, {x-parameter: Kf3, x-bare: true}, {x-parameter: Kf4, x-bare: true}]
required: [published_inputs, simulation, basin, choices]
additionalProperties: false
properties:
  plant:  # optional: the model's declared defaults (hopper/parameters.yaml) unless overridden
    type: object
    properties:
      m1: {x-parameter: m1}
      m2: {x-parameter: m2}
      J1: {x-parameter: J1}
      J2: {x-parameter: J2}
      l0: {x-parameter: l0}
      l1: {x-parameter: l1}
      K: {x-parameter: K}
      g: {x-parameter: g}
      dd0: {x-parameter: dd0}
  published_inputs:
    type: object
    required: [c_f, c_s, gaits]
    additionalProperties: false
    properties:
      c_f:
        type: object
        required: [value, source]
        properties:
          value:
            type: array
            minItems: 4
            maxItems: 4
            prefixItems: [{x-parameter: cf1, x-bare: true}, {x-parameter: cf2, x-bare: true}, {x-parameter: cf3, x-bare: true}, {x-parameter: cf4, x-bare: true}]
          source: {type: string}
      c_s:
        type: object
        required: [value, source]
        properties:
          value:
            type: array
            minItems: 4
            maxItems: 4
            prefixItems: [{x-parameter: cs1, x-bare: true}, {x-parameter: cs2, x-bare: true}, {x-parameter: cs3, x-bare: true}, {x-parameter: cs4, x-bare: true}]
          source: {type: string}
      gaits:
        type: object
        required: [hold, mirror, double, upright]
        additionalProperties: false
        properties:
          hold: {$ref: "#/$defs/gait"}
          mirror: {$ref: "#/$defs/gait"}
          double: {$ref: "#/$defs/gait"}
          upright: {$ref: "#/$defs/gait"}
  controller:  # optional, as plant
    type: object
    properties:
      kp: {x-parameter: kp}
      kd: {x-parameter: kd}
      sigma_f: {x-parameter: sigma_f}
      sigma_s: {x-parameter: sigma_s}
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
    x-less-than: [[r_min, r_max]]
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
