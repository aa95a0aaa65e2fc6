# yaml-language-server: $schema=../schemas/spec.schema.json
# A first 2-D spec: a tracking error (ex, ey) must stay in the box [-1, 1] x [-0.5, 0.5];
# each axis drifts at most 0.2 units/s, so the max norm is the natural one.
cips: 1
name: box-max-norm
summary: Tracking error in a box under the max norm.

space:
  coordinates: [ex, ey]
  norm: max

admissible:
  - ex <= 1
  - ex >= -1
  - ey <= 0.5
  - ey >= -0.5

drift:
  lipschitz: 0.2

timing:
  sample_period: 0.05
  latency: 0.2

regeneration:
  reset: {ex: 0, ey: 0}

window: 60
