$schema: "https://json-schema.org/draft/2020-12/schema"
title: ball configuration (the extra model of tests/test_extra_model.py)
type: object
required: [bounces, choices]
properties:
  e: {x-parameter: e}
  g: {x-parameter: g}
  start: {x-data: start, type: array, items: {type: number}, minItems: 2, maxItems: 2}
  bounces: {type: integer, minimum: 1, maximum: 50}
  choices:
    type: array
    items:
      type: object
      required: [id, text]
      properties: {id: {type: string}, text: {type: string}}
