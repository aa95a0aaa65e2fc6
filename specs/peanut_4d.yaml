# yaml-language-server: $schema=../schemas/spec.schema.json
# Two cooperating ground robots share one relative-position certificate: (dx, dy) is robot B's
# offset from its formation slot and (ex, ey) robot A's. The formation controller is certified
# only while the product of the squared distances of the stacked error (dx, dy, ex, ey) to the
# two nominal formations (+-1 m along dx) stays below 1.5 m^4, a four-dimensional non-convex
# peanut. Odometry drifts the stacked error by at most 0.25 m/s (Euclidean). A certified SOS
# inner set of degree 4 stands in for the eroded peanut.
cips: 1
name: peanut-4d
summary: Two-robot formation error in a 4-D Cassini peanut (Euclidean norm).

space:
  coordinates: [dx, dy, ex, ey]
  units: {dx: m, dy: m, ex: m, ey: m}

admissible:
  - ((dx - 1)**2 + dy**2 + ex**2 + ey**2)*((dx + 1)**2 + dy**2 + ex**2 + ey**2) <= 1.5

drift:
  lipschitz: 0.25

timing:
  sample_period: 0.2
  latency: 0.2

regeneration:
  reset: {dx: 1, dy: 0, ex: 0, ey: 0}

window: 60

sos:
  degree: 4
  box: {dx: [-1.5, 1.5], dy: [-0.65, 0.65], ex: [-0.65, 0.65], ey: [-0.65, 0.65]}
