# yaml-language-server: $schema=../schemas/spec.schema.json
# A 2-D corridor cut by a diagonal wall: three halfspaces under the Euclidean norm. Each face
# moves inward by r*|a| (the dual norm of its normal), constraint by constraint.
cips: 1
name: polytope-corridor
summary: Position in a corridor with a diagonal wall (Euclidean norm).

space:
  coordinates: [x, y]
  units: {x: m, y: m}
  norm: euclidean

admissible:
  - y >= 0
  - y <= 4
  - 3*x + 4*y <= 24

drift:
  lipschitz: 1.5

timing:
  sample_period: 0.1
  latency: 0.1

regeneration:
  reset: {x: 0, y: 2}

trajectory:
  x: 1.2*s
  y: 2 + 0.9*s

window: 30

claims:
  trigger_time: 1
