$schema: "https://json-schema.org/draft/2020-12/schema"
title: biped configuration (Anstensrud 2013)
description: Physical parameters of the compass-gait biped (Table 1), the searches and the simulations of Chapter 7.
type: object
$defs:
  positive:
    type: object
    required: [value, unit, source]
    properties:
      value: {type: number, exclusiveMinimum: 0}
      unit: {type: string}
      source: {type: string}
required: [parameters, slopes_deg, search, perturbation, simulation, family, stable_gait, choices]
properties:
  parameters:
    type: object
    required: [m, mH, a, b, g, psi]
    additionalProperties: false
    properties:
      m: {$ref: "#/$defs/positive", description: "mass of each leg m1 = m2 (kg) > 0"}
      mH: {$ref: "#/$defs/positive", description: "hip mass (kg) > 0"}
      a: {$ref: "#/$defs/positive", description: "hip to leg centre of mass (m) > 0"}
      b: {$ref: "#/$defs/positive", description: "leg centre of mass to foot (m) > 0"}
      g: {$ref: "#/$defs/positive", description: "gravitational acceleration (m/s2) > 0"}
      psi:
        type: object
        required: [value, unit, source]
        description: "slope angle (rad) in (0, pi/2)"
        properties:
          value: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1.5707963267948966}
          unit: {const: rad}
          source: {type: string}
  slopes_deg:
    type: object
    required: [stable, bifurcation]
    properties:
      stable: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90, description: "slope of Secs. 7.2-7.3 (deg)"}
      bifurcation: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90, description: "slope of Sec. 7.4 (deg)"}
  search:
    type: object
    required: [start, start_infeasible, stable_selector, unstable_selector, tolerance, fminsearch]
    properties:
      start:
        type: object
        required: [a0, b0]
        properties:
          a0: {type: number, exclusiveMinimum: -1.5707963267948966, exclusiveMaximum: 1.5707963267948966, description: "initial q1(0) (rad)"}
          b0: {type: number, minimum: -20, maximum: 20, description: "initial dq1(0) (rad/s)"}
      start_infeasible:
        type: object
        required: [a0, b0]
        properties:
          a0: {type: number, exclusiveMinimum: -1.5707963267948966, exclusiveMaximum: 1.5707963267948966}
          b0: {type: number, minimum: -20, maximum: 20}
      stable_selector: {type: integer, minimum: 1, maximum: 2, description: "root of (5.13): 1 = +sqrt, 2 = -sqrt"}
      unstable_selector: {type: integer, minimum: 1, maximum: 2}
      tolerance: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4, description: "residual target of the default search"}
      fminsearch:
        type: object
        required: [TolFun, TolX]
        properties:
          TolFun: {type: number, exclusiveMinimum: 0, maximum: 1}
          TolX: {type: number, exclusiveMinimum: 0, maximum: 1}
  perturbation:
    type: array
    minItems: 4
    maxItems: 4
    items: {type: number, minimum: -0.5, maximum: 0.5}
    description: "perturbation (7.7) of [q1, q2, dq1, dq2]"
  simulation:
    type: object
    required: [steps, steps_bifurcation, rtol, atol]
    properties:
      steps: {type: integer, minimum: 5, maximum: 1000}
      steps_bifurcation: {type: integer, minimum: 8, maximum: 2000}
      rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-6}
      atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-6}
  family:
    type: object
    required: [psi_deg_min, psi_deg_max, n]
    properties:
      psi_deg_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
      psi_deg_max: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
      n: {type: integer, minimum: 2, maximum: 500}
  stable_gait:
    type: object
    required: [provenance, psi, x_plus, step_period]
    properties:
      provenance: {type: string}
      psi: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1.5707963267948966}
      x_plus: {type: array, minItems: 4, maxItems: 4, items: {type: number}}
      step_period: {type: number, exclusiveMinimum: 0}
  choices:
    type: array
    items:
      type: object
      required: [id, text]
      properties:
        id: {type: string}
        text: {type: string}
