# yaml-language-server: $schema=../schemas/spec.schema.json
# An underwater glider holds station between two acoustic transponders 2 m apart on the x axis.
# Its fused position fix is valid while the product of its squared ranges to them stays below
# 1.5 m^4: a three-dimensional Cassini peanut, not convex, with a waist between the two lobes.
# Currents drift the position estimate by at most 0.25 m/s; fixes arrive every 0.2 s and take
# 0.2 s to land. The peanut has no exact erosion rule: a certified SOS inner set of degree 4
# replaces its erosion, and the exact checker, not the SDP solver, decides it.
cips: 1
name: peanut-3d
summary: Underwater glider between two transponders (3-D Cassini peanut, Euclidean norm).

space:
  coordinates: [x, y, z]
  units: {x: m, y: m, z: m}

admissible:
  - ((x - 1)**2 + y**2 + z**2)*((x + 1)**2 + y**2 + z**2) <= 1.5

drift:
  lipschitz: 0.25

timing:
  sample_period: 0.2
  latency: 0.2

regeneration:
  reset: {x: -1, y: 0, z: 0}

window: 60

sos:
  degree: 4
  box: {x: [-1.5, 1.5], y: [-0.65, 0.65], z: [-0.65, 0.65]}
