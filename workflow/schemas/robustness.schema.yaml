$schema: "https://json-schema.org/draft/2020-12/schema"
title: robustness sweeps of the biped, the hopper and the rod (issue 12)
type: object
$defs:
  slope: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 60}
  count: {type: integer, minimum: 1}
  widths:
    type: array
    items: {type: number, exclusiveMinimum: 0, maximum: 100}
    minItems: 2
    maxItems: 2
  axis:
    type: object
    required: [min, max, n]
    additionalProperties: false
    properties:
      min: {type: number, exclusiveMinimum: 0}
      max: {type: number, exclusiveMinimum: 0}
      n: {type: integer, minimum: 2, maximum: 1000}
      log: {type: boolean}
required: [shards, bifurcation, attractor, chart, basin, push, rod_survival, hopper_basin, choices]
additionalProperties: false
properties:
  shards: {type: integer, minimum: 1, maximum: 10000, description: "jobs per sweep"}
  bifurcation:
    type: object
    required: [psi_start_deg, psi_min_deg, psi_max_deg, dpsi_deg, steps_per_interval, levels, flip_tol_deg]
    additionalProperties: false
    properties:
      psi_start_deg: {$ref: "#/$defs/slope"}
      psi_min_deg: {$ref: "#/$defs/slope"}
      psi_max_deg: {$ref: "#/$defs/slope"}
      dpsi_deg: {type: number, exclusiveMinimum: 0, maximum: 1}
      steps_per_interval: {type: integer, minimum: 2, maximum: 1000}
      levels: {type: integer, minimum: 1, maximum: 4}
      flip_tol_deg: {type: number, exclusiveMinimum: 0, maximum: 0.01}
  attractor:
    type: object
    required: [psi_deg_min, psi_deg_max, n, n_transient, n_keep, tol]
    additionalProperties: false
    properties:
      psi_deg_min: {$ref: "#/$defs/slope"}
      psi_deg_max: {$ref: "#/$defs/slope"}
      n: {type: integer, minimum: 2, maximum: 100000}
      n_transient: {type: integer, minimum: 0, maximum: 100000}
      n_keep: {type: integer, minimum: 4, maximum: 100000}
      tol: {type: number, exclusiveMinimum: 0, maximum: 0.1}
  chart:
    type: object
    required: [psi_deg, m, leg, mass_ratio, length_ratio, n_steps, tol]
    additionalProperties: false
    properties:
      psi_deg: {$ref: "#/$defs/slope"}
      m: {type: number, exclusiveMinimum: 0, maximum: 10000}
      leg: {type: number, exclusiveMinimum: 0, maximum: 100}
      mass_ratio: {$ref: "#/$defs/axis"}
      length_ratio: {$ref: "#/$defs/axis"}
      n_steps: {type: integer, minimum: 33, maximum: 100000}
      tol: {type: number, exclusiveMinimum: 0, maximum: 0.1}
  basin:
    type: object
    required: [psi_deg, plane, half_width, n, max_steps, tol]
    additionalProperties: false
    properties:
      psi_deg: {$ref: "#/$defs/slope"}
      plane:
        type: array
        items: {enum: [q1, dq1, dq2]}
        minItems: 2
        maxItems: 2
        uniqueItems: true
      half_width:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 100}
        minItems: 2
        maxItems: 2
      n: {type: integer, minimum: 2, maximum: 4000}
      max_steps: {$ref: "#/$defs/count"}
      tol: {type: number, exclusiveMinimum: 0, maximum: 1}
  push:
    type: object
    required: [psi_deg, max_steps, impulse_max, impulse_scan, step_max_deg, step_scan_deg, bisections]
    additionalProperties: false
    properties:
      psi_deg: {type: array, items: {$ref: "#/$defs/slope"}, minItems: 1}
      max_steps: {$ref: "#/$defs/count"}
      impulse_max: {type: number, exclusiveMinimum: 0, maximum: 10000}
      impulse_scan: {type: number, exclusiveMinimum: 0, maximum: 10000}
      step_max_deg: {type: number, exclusiveMinimum: 0, maximum: 45}
      step_scan_deg: {type: number, exclusiveMinimum: 0, maximum: 45}
      bisections: {type: integer, minimum: 1, maximum: 60}
  rod_survival:
    type: object
    required: [rod_config, n, half_width, n_collisions, upright_limit_deg]
    additionalProperties: false
    properties:
      rod_config: {type: string}
      n: {type: integer, minimum: 2, maximum: 4000}
      half_width:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 100}
        minItems: 2
        maxItems: 2
      n_collisions: {type: integer, minimum: 1, maximum: 100000}
      upright_limit_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
  hopper_basin:
    type: object
    required: [plane, half_width, n, max_hops, q, narrow, rtol, atol]
    additionalProperties: false
    properties:
      plane:
        type: array
        items: {enum: [th1, dth1, th2, dd]}
        minItems: 2
        maxItems: 2
        uniqueItems: true
        description: "the two lift-off section coordinates the slice varies (rad, rad/s, rad, m/s)"
      half_width:
        type: object
        required: [hold, mirror, double, upright]
        additionalProperties: false
        description: "per gait, the slice's extent either side of the fixed point, in the plane's units"
        properties:
          hold: {$ref: "#/$defs/widths"}
          mirror: {$ref: "#/$defs/widths"}
          double: {$ref: "#/$defs/widths"}
          upright: {$ref: "#/$defs/widths"}
      n: {type: integer, minimum: 2, maximum: 4000, description: "starts along each axis of each slice"}
      max_hops: {type: integer, minimum: 1, maximum: 10000}
      q: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "converged: Lyapunov level <= q x its start value"}
      narrow: {type: number, exclusiveMinimum: 0, maximum: 1, description: "scaled smallest radius below which a basin is narrow"}
      rtol: {type: number, exclusiveMinimum: 0, maximum: 0.001}
      atol: {type: number, exclusiveMinimum: 0, maximum: 0.001}
  choices:
    type: array
    items:
      type: object
      required: [id, text]
      properties:
        id: {type: string}
        text: {type: string}
