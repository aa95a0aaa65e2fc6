# yaml-language-server: $schema=../schemas/spec.schema.json
# Case study 2 of the paper: a quadrotor's cross-track error e (the radius in the
# cross-track plane) grows by a bias of 0.55 m/s and a noise tube 0.95*sqrt(t); SLAM resets it
# to 0. sigma*sqrt(t) is not Lipschitz (correction E3, docs/corrections/e3.md), so the drift is the modulus
# max(0.55 h, 0.95 sqrt(h)): tau* = (1.5/0.95)^2 = 900/361 s, trigger 900/361 - 0.35 s.
cips: 1
name: uav-slam
summary: UAV intermittent SLAM (paper, case study 2) with the sqrt drift as a modulus.

space:
  coordinates: [e]
  units: {e: m}
  domain: [e >= 0]          # a radius: the space itself is [0, inf)

admissible:
  - e <= 1.5                # the safety cylinder

drift:
  modulus: max(0.55*h, 0.95*sqrt(h))

timing:
  sample_period: 0.1        # 10 Hz
  latency: 0.35             # CPU wake-up and SLAM re-keying

regeneration:
  reset: {e: 0}

trajectory:
  e: max(0.55*s, 0.95*sqrt(s))   # the worst-case envelope after a reset

window: 100

claims:
  trigger_time: 2.1
