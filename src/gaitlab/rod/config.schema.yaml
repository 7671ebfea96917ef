$schema: "https://json-schema.org/draft/2020-12/schema"
title: rod configuration (Miyamoto et al.)
description: >-
  The bars and the inputs of the rod's figures.  Entries marked x-parameter take the range (and,
  when optional, the default) of the model's declared parameter (rod/parameters.yaml); see
  gaitlab.core.config for the x- keywords.
type: object
$defs:
  choices:
    type: array
    items:
      type: object
      required: [id, text]
      properties: {id: {type: string}, text: {type: string}}
  slope_deg: {x-parameter: gamma, x-unit: deg, x-bare: true}
  gamma_range:
    type: object
    required: [start, stop, num]
    x-less-than: [[start, stop]]
    properties:
      start: {$ref: "#/$defs/slope_deg"}
      stop: {$ref: "#/$defs/slope_deg"}
      num: {type: integer, minimum: 2, maximum: 500}
  bar:  # every entry given: a bar is a figure input, not an override of the model's defaults
    type: object
    required: [M, I, L, e]
    properties:
      M: {x-parameter: M}
      I: {x-parameter: I}
      L: {x-parameter: L}
      e: {x-parameter: e}
  running_bar:  # the model's defaults unless overridden
    type: object
    properties:
      M: {x-parameter: M}
      I: {x-parameter: I}
      L: {x-parameter: L}
      e: {x-parameter: e}
required: [experimental_bar, slope, fig2, fig4, fig6, fig7, fig8, fig9, choices]
properties:
  experimental_bar: {$ref: "#/$defs/bar"}
  running_bar: {$ref: "#/$defs/running_bar"}
  slope: {x-parameter: gamma, x-unit: deg}
  g: {x-parameter: g}
  fig2:
    type: object
    required: [theta_minus_deg, vertical_speed, spin, collision_time, duration]
    x-less-than: [[collision_time, duration]]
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
      horizontal_speed:
        type: object
        required: [value, unit, source]
        x-unit: m/s
        properties:
          value: {type: number, exclusiveMinimum: 0}
          unit: {type: string}
          source: {type: string}
      vertical_speed: {type: number, exclusiveMaximum: 0}
      spin: {type: number}
      theta_minus_deg:
        type: object
        required: [start, stop, num]
        x-less-than: [[start, stop]]
        properties:
          start: {type: number, exclusiveMinimum: -90, exclusiveMaximum: 90}
          stop: {type: number, exclusiveMinimum: -90, exclusiveMaximum: 90}
          num: {type: integer, minimum: 3, maximum: 2001}
      sensitivity_vertical_speed: {type: array, items: {type: number, exclusiveMaximum: 0}}
      sensitivity_spin: {type: array, items: {type: number}}
  fig6:
    type: object
    required: [perturbation_theta, max_steps, upright_limit_deg]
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
      slope_deg: {$ref: "#/$defs/slope_deg"}
  choices: {$ref: "#/$defs/choices"}
