# yaml-language-server: $schema=../schemas/spec.schema.json
# A robot arm's calibrated kinematic model holds while its end-effector pose error -- three
# position components (cm) and three attitude components (scaled to cm at the tool tip) --
# stays in a Euclidean ball of radius 2 cm. Thermal drift and joint backlash move the error by
# at most 1 cm/s; the vision system re-measures every 0.1 s and a correction takes 0.1 s to
# apply. A 6-D ball inside a ball is beyond z3's nlsat (it times out from 3-D on), so the
# erosion and the latency safety are proved by an exact triangle-inequality certificate.
cips: 1
name: ball-6d
summary: End-effector pose error in a 6-D Euclidean ball (exact identity certificate).

space:
  coordinates: [px, py, pz, ax, ay, az]
  units: {px: cm, py: cm, pz: cm, ax: cm, ay: cm, az: cm}

admissible:
  - px**2 + py**2 + pz**2 + ax**2 + ay**2 + az**2 <= 4

drift:
  lipschitz: 1

timing:
  sample_period: 0.1
  latency: 0.1

regeneration:
  reset: {px: 0, py: 0, pz: 0, ax: 0, ay: 0, az: 0}

window: 60
