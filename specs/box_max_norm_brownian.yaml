# yaml-language-server: $schema=../schemas/spec.schema.json
# A 2-D box under the max norm with Brownian noise: the state must stay in |x| <= 5, |y| <= 5;
# the deterministic part moves at most 1 per second in the max norm (each coordinate at most
# 1), the noise is W with independent standard coordinates. Each face sees Brownian motion with
# drift 1 toward it from 5 away; the four faces are joined by the union bound, so
# 4 P(sup (s + W_s) >= 5) <= 0.01 gives tau* (docs/how-to/stochastic.md).
cips: 1
name: box-max-norm-brownian
summary: 2-D box under the max norm with Brownian noise, chance-constrained by the union bound.

space:
  coordinates: [x, y]
  norm: max

admissible:
  - x <= 5
  - x >= -5
  - y <= 5
  - y >= -5

drift:
  combine: sum
  sources: [{lipschitz: 1}, {brownian: 1}]

risk: 0.01

timing:
  sample_period: 0.1
  latency: 0.1

regeneration:
  reset: {x: 0, y: 0}

window: 100
