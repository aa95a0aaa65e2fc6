# yaml-language-server: $schema=../schemas/spec.schema.json
# A robot in a round arena of radius 10 m around an obstacle of radius 2 m at (4, 0): a ball
# and a ball complement of the Euclidean norm erode exactly (radius -r and +r).
cips: 1
name: disk-obstacle
summary: Round arena with a round obstacle (Euclidean norm).

space:
  coordinates: [x, y]
  units: {x: m, y: m}

admissible:
  - x**2 + y**2 <= 100
  - (x - 4)**2 + y**2 >= 4

drift:
  lipschitz: 2

timing:
  sample_period: 0.1
  latency: 0.15

regeneration:
  reset: {x: -3, y: 0}

window: 20
