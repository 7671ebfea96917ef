$schema: "https://json-schema.org/draft/2020-12/schema"
title: biped configuration (Anstensrud 2013)
description: >-
  The searches and the simulations of Chapter 7, and overrides of the model's parameters (declared with
  their ranges in biped/parameters.yaml); see gaitlab.core.config for the x- keywords.
type: object
$defs:
  choices:
    type: array
    items:
      type: object
      required: [id, text]
      properties: {id: {type: string}, text: {type: string}}
  slope_deg: {x-parameter: psi, x-unit: deg, x-bare: true}
required: [slopes_deg, search, simulation, family, choices]
properties:
  parameters:  # optional: the model's declared defaults (biped/parameters.yaml) unless overridden
    type: object
    properties:
      m: {x-parameter: m}
      mH: {x-parameter: mH}
      a: {x-parameter: a}
      b: {x-parameter: b}
      g: {x-parameter: g}
      psi: {x-parameter: psi}
  slopes_deg:
    type: object
    required: [stable, bifurcation]
    properties:
      stable: {$ref: "#/$defs/slope_deg", description: "slope of Secs. 7.2-7.3 (deg)"}
      bifurcation: {$ref: "#/$defs/slope_deg", description: "slope of Sec. 7.4 (deg)"}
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
    description: "perturbation (7.7) of [q1, q2, dq1, dq2]; default: the package data's"
    x-data: perturbation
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
    x-less-than: [[psi_deg_min, psi_deg_max]]
    properties:
      psi_deg_min: {$ref: "#/$defs/slope_deg"}
      psi_deg_max: {$ref: "#/$defs/slope_deg"}
      n: {type: integer, minimum: 2, maximum: 500}
  choices: {$ref: "#/$defs/choices"}
