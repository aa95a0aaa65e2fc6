# yaml-language-server: $schema=../schemas/spec.schema.json
# Two certificates with their own drift bounds (Thm 4.10(1) with correction E5): the
# composite horizon is the minimum, and the tool names the binding constraint.
cips: 1
name: composition
summary: Two constraints, each with its own drift bound.

space:
  coordinates: [c1, c2]
  norm: max

admissible:
  - constraint: c1 >= 0
    drift: {lipschitz: 0.5}
  - constraint: c2 <= 5
    drift: {lipschitz: 3}

timing:
  sample_period: 0.1
  latency: 0.05

regeneration:
  reset: {c1: 10, c2: 0}

window: 100
