# yaml-language-server: $schema=../schemas/spec.schema.json
# A 6-D version of the peanut family: a manipulator's end-effector pose error (three position and
# three attitude components, attitude scaled to metres at the tool tip) is certified while the
# product of its squared distances to two calibrated reference poses, +-1 m along px, stays
# below 1.5 m^4. Not convex (a waist between the two references), no exact erosion rule: a
# certified SOS inner set of degree 4 stands in for the eroded set. Drift 0.25 m/s (Euclidean),
# dt 0.2 s, L_reg 0.2 s, so r = 0.1 m. By hand: from the reset (1, 0, ..., 0) the nearest
# boundary point is on the px axis, where (px^2 - 1)^2 = 1.5, px = sqrt(1 + sqrt(1.5)) ~ 1.49156,
# so tau* = (1.49156 - 1)/0.25 ~ 1.96623 s (the same as in 3-D and 4-D: the axis is the nearest
# direction in every dimension), the trigger tau* - 0.2 ~ 1.76623 s (latest sample 1.6 s).
cips: 1
name: peanut-6d
summary: End-effector pose error in a 6-D Cassini peanut (Euclidean norm, SOS degree 4).

space:
  coordinates: [px, py, pz, ax, ay, az]
  units: {px: m, py: m, pz: m, ax: m, ay: m, az: m}

admissible:
  - ((px - 1)**2 + py**2 + pz**2 + ax**2 + ay**2 + az**2)*((px + 1)**2 + py**2 + pz**2 + ax**2 + ay**2 + az**2) <= 1.5

drift:
  lipschitz: 0.25

timing:
  sample_period: 0.2
  latency: 0.2

regeneration:
  reset: {px: 1, py: 0, pz: 0, ax: 0, ay: 0, az: 0}

window: 60

sos:
  degree: 4
  box: {px: [-1.5, 1.5], py: [-0.65, 0.65], pz: [-0.65, 0.65], ax: [-0.65, 0.65], ay: [-0.65, 0.65], az: [-0.65, 0.65]}
