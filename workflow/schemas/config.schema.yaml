$schema: "https://json-schema.org/draft/2020-12/schema"
title: mastercurve pipeline config
description: >
  Cases of the single-sphere drop (Lim 2008). SI units: kappa N/m, rho kg/m^3,
  diameter m, eta N s/m, h0 m, gravity m/s^2, dt_s s.
type: object
additionalProperties: false
required: [groups]
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  nonnegative: {type: number, minimum: 0}
  range:
    type: object
    additionalProperties: false
    required: [start, stop, num]
    properties:
      start: {type: number}
      stop: {type: number}
      num: {type: integer, minimum: 1}
      spacing: {enum: [linear, log]}
  positive_values:
    description: a number, a list of numbers, or a range {start, stop, num, spacing}
    oneOf:
      - $ref: "#/$defs/positive"
      - {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}}
      - allOf:
          - $ref: "#/$defs/range"
          - properties: {start: {$ref: "#/$defs/positive"}, stop: {$ref: "#/$defs/positive"}}
  nonnegative_values:
    oneOf:
      - $ref: "#/$defs/nonnegative"
      - {type: array, minItems: 1, items: {$ref: "#/$defs/nonnegative"}}
      - allOf:
          - $ref: "#/$defs/range"
          - properties: {start: {$ref: "#/$defs/nonnegative"}, stop: {$ref: "#/$defs/nonnegative"}}
  timestep:
    description: >
      dt = t_c / steps_per_contact (t_c = pi sqrt(m / kappa); Hertz: the undamped Hertz contact
      time at the impact speed), or a fixed dt_s in s
    type: object
    additionalProperties: false
    minProperties: 1
    maxProperties: 1
    properties:
      steps_per_contact: {type: number, minimum: 8, description: "t_c / dt, at least 8 (the rebound is not resolved below)"}
      dt_s: {$ref: "#/$defs/positive"}
properties:
  h0: {$ref: "#/$defs/positive", description: "drop height in m (impact speed sqrt(2 g h0))"}
  gravity: {$ref: "#/$defs/positive", description: "gravity along -z in m/s^2"}
  timestep: {$ref: "#/$defs/timestep"}
  limit_force: {type: boolean, description: "limitForce on: no attractive normal force"}
  batch_size: {type: integer, minimum: 1, description: "cases per LIGGGHTS process (Snakemake job), at most"}
  dt_bin_ratio:
    type: number
    minimum: 1
    description: >
      cases whose own dt differ by less than this factor share a LIGGGHTS segment and
      run at the smaller dt (1: every case at exactly t_c / steps_per_contact)
  min_batches: {type: integer, minimum: 1, description: "at least this many batches (keep the cores busy)"}
  # "$(?!\n)": Python's "$" also matches before a final newline, ECMA-262's does not
  liggghts: {type: string, pattern: "^[A-Za-z0-9_./+-]+$(?!\\n)", description: "LIGGGHTS executable (name on PATH or path)"}
  sweep_groups:
    type: array
    items: {type: string, pattern: "^[A-Za-z0-9_]+$(?!\\n)"}
    description: groups drawn in results/sweeps.png (paper Fig. 1)
  groups:
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [name, rho, diameter]
      properties:
        name: {type: string, pattern: "^[A-Za-z0-9_]+$(?!\\n)", description: "letters, digits and _"}
        model:
          enum: [hooke_stiffness, hertz, hertz_stiffness]
          description: >
            LIGGGHTS contact model (default hooke_stiffness): hooke/stiffness with absolute damping
            (kappa, eta or Pi), hertz (youngs_modulus, poisson_ratio, the wall's, e) or
            hertz/stiffness (kn, gamman); docs/hertz.md
        kappa: {$ref: "#/$defs/positive_values"}
        rho: {$ref: "#/$defs/positive_values"}
        diameter: {$ref: "#/$defs/positive_values"}
        eta: {$ref: "#/$defs/nonnegative_values"}
        Pi: {$ref: "#/$defs/nonnegative_values"}
        youngs_modulus: {$ref: "#/$defs/positive_values", description: "sphere's Young's modulus in Pa (model hertz)"}
        poisson_ratio: {$ref: "#/$defs/nonnegative_values", description: "sphere's Poisson's ratio, < 0.5"}
        youngs_modulus_wall: {$ref: "#/$defs/positive", description: "wall's Young's modulus in Pa"}
        poisson_ratio_wall: {$ref: "#/$defs/nonnegative", description: "wall's Poisson's ratio, < 0.5"}
        e: {$ref: "#/$defs/positive_values", description: "requested coefficientRestitution, 0.05 < e <= 1"}
        kn: {$ref: "#/$defs/positive_values", description: "hertz/stiffness kn in Pa: kn(delta) = kn sqrt(R delta)"}
        gamman:
          $ref: "#/$defs/nonnegative_values"
          description: "hertz/stiffness gamman in 1/(m s): gamman(delta) = gamman m sqrt(R delta)"
        h0:
          $ref: "#/$defs/positive_values"
          description: "drop height(s) in m; a list gives several impact speeds"
        timestep: {$ref: "#/$defs/timestep"}
        limit_force: {type: boolean}
        full_drop: {type: boolean, description: "also simulate the whole fall from h0 and the rise to the apex"}
      oneOf:
        - required: [kappa, eta]
          properties: {model: {const: hooke_stiffness}}
        - required: [kappa, Pi]
          properties: {model: {const: hooke_stiffness}}
        - required: [model, youngs_modulus, poisson_ratio, youngs_modulus_wall, poisson_ratio_wall, e]
          properties: {model: {const: hertz}}
        - required: [model, kn, gamman]
          properties: {model: {const: hertz_stiffness}}
