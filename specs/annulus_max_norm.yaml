# yaml-language-server: $schema=../schemas/spec.schema.json
# An inspection drone circles a wind-turbine tower: it must keep 1 m from the tower's axis and
# stay within 4 m of it (tether and radio range), an annulus 1 <= x^2 + y^2 <= 16. Its GNSS
# position error is bounded per axis (the max norm): wind gusts move the estimate by at most
# 0.5 m/s in each axis between corrections. Under the max norm the outer disk erodes exactly
# (every corner of the error square stays inside), but the inner clearance -- a disk complement
# -- has no exact rule, so cips-verify under-approximates its erosion by a certified SOS set.
cips: 1
name: annulus-max-norm
summary: Drone circling a tower between a 1 m clearance and a 4 m tether (max norm).

space:
  coordinates: [x, y]
  units: {x: m, y: m}
  norm: max

admissible:
  - x**2 + y**2 <= 16
  - x**2 + y**2 >= 1

drift:
  lipschitz: 0.5

timing:
  sample_period: 0.2
  latency: 0.2

regeneration:
  reset: {x: 2.5, y: 0}

window: 120

sos:
  degree: 4
  box: {x: [-4, 4], y: [-4, 4]}
