$schema: "https://json-schema.org/draft/2020-12/schema"
title: rod configuration (Miyamoto et al.)
description: Physical parameters of the bouncing rod and the inputs of its figures.
type: object
$defs:
  positive:
    type: object
    required: [value, unit, source]
    properties:
      value: {type: number, exclusiveMinimum: 0}
      unit: {type: string}
      source: {type: string}
  restitution:
    type: object
    required: [value, unit, source]
    properties:
      value: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      unit: {type: string}
      source: {type: string}
  slope_deg:
    type: object
    required: [value, unit, source]
    properties:
      value: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
      unit: {const: deg}
      source: {type: string}
  gamma_range:
    type: object
    required: [start, stop, num]
    properties:
      start: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
      stop: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
      num: {type: integer, minimum: 2, maximum: 500}
  bar:
    type: object
    required: [M, I, L, e]
    additionalProperties: false
    properties:
      M: {$ref: "#/$defs/positive", description: "mass (kg) > 0"}
      I: {$ref: "#/$defs/positive", description: "moment of inertia about the centre of mass (kg m^2) > 0"}
      L: {$ref: "#/$defs/positive", description: "bar length (m) > 0"}
      e: {$ref: "#/$defs/restitution", description: "coefficient of restitution in (0, 1)"}
required: [experimental_bar, running_bar, slope, g, fig2, fig4, fig6, fig7, fig8, fig9, choices]
properties:
  experimental_bar: {$ref: "#/$defs/bar"}
  running_bar: {$ref: "#/$defs/bar"}
  slope: {$ref: "#/$defs/slope_deg"}
  g: {$ref: "#/$defs/positive"}
  fig2:
    type: object
    required: [theta_minus_deg, vertical_speed, spin, collision_time, duration]
    properties:
      theta_minus_deg: {type: number, exclusiveMinimum: -90, exclusiveMaximum: 90}
      vertical_speed: {type: number, exclusiveMaximum: 0}
      spin: {type: number}
      collision_time: {type: number, exclusiveMinimum: 0}
      duration: {type: number, exclusiveMinimum: 0}
  fig4:
    type: object
    required: [horizontal_speed, vertical_speed, spin, theta_minus_deg]
    properties:
      horizontal_speed: {$ref: "#/$defs/positive"}
      vertical_speed: {type: number, exclusiveMaximum: 0}
      spin: {type: number}
      theta_minus_deg:
        type: object
        required: [start, stop, num]
        properties:
          start: {type: number, exclusiveMinimum: -90, exclusiveMaximum: 90}
          stop: {type: number, exclusiveMinimum: -90, exclusiveMaximum: 90}
          num: {type: integer, minimum: 3, maximum: 2001}
      sensitivity_vertical_speed: {type: array, items: {type: number, exclusiveMaximum: 0}}
      sensitivity_spin: {type: array, items: {type: number}}
  fig6:
    type: object
    required: [perturbation_theta, max_steps]
    properties:
      perturbation_theta: {type: number}
      max_steps: {type: integer, minimum: 1, maximum: 1000}
      upright_limit_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
  fig7:
    type: object
    required: [gamma_deg]
    properties:
      gamma_deg: {$ref: "#/$defs/gamma_range"}
  fig8:
    type: object
    required: [gamma_deg]
    properties:
      gamma_deg: {$ref: "#/$defs/gamma_range"}
  fig9:
    type: object
    required: [slope_deg]
    properties:
      slope_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
  choices:
    type: array
    items:
      type: object
      required: [id, text]
      properties:
        id: {type: string}
        text: {type: string}
