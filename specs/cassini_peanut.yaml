# yaml-language-server: $schema=../schemas/spec.schema.json
# A warehouse robot localises by ranging to two beacons 2 m apart, at (-1, 0) and (1, 0). The
# fused position fix is trusted while the product of the two ranges is small: d1*d2 <= 1.1 m^2,
# a Cassini oval shaped like a peanut (two lobes around the beacons, a waist between them). The
# certificate is the robot's position estimate; odometry drifts it by at most 0.4 m/s between
# fixes. A peanut is not convex and has no exact erosion rule, so cips-verify under-approximates
# the eroded peanut by a certified SOS inner set of degree 4 inside the box below.
cips: 1
name: cassini-peanut
summary: Robot position between two ranging beacons (Cassini peanut, Euclidean norm).

space:
  coordinates: [x, y]
  units: {x: m, y: m}

admissible:
  - ((x - 1)**2 + y**2)*((x + 1)**2 + y**2) <= 1.21

drift:
  lipschitz: 0.4

timing:
  sample_period: 0.1
  latency: 0.15

regeneration:
  reset: {x: 1, y: 0}

window: 60

sos:
  degree: 4
  box: {x: [-1.5, 1.5], y: [-0.6, 0.6]}
