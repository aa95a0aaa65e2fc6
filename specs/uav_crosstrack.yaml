# yaml-language-server: $schema=../schemas/spec.schema.json
# A UAV following a straight track: the cross-track error e moves at
# de/dt = V sin(psi_e) + w, with the airspeed V in [15, 25] m/s, the heading error |psi_e| kept by
# the autopilot so that sin(psi_e) = sh lies in [-0.1, 0.1] (about 5.7 degrees), and a crosswind
# w in [-2, 2] m/s. sh is an input (a bounded signal), so the flow is polynomial. The drift bound is
# sup |V sh + w| = 25 * 0.1 + 2 = 4.5 m/s (at V = 25, sh = 0.1, w = 2; exact), so with
# dt = 0.1 s and L_reg = 0.2 s the robust region is |e| <= 5 - 4.5 * 0.3 = 3.65 m and
# tau* = 5 / 4.5 = 10/9 s from a reset on the track.
cips: 1
name: uav-crosstrack
summary: UAV cross-track error from bounded airspeed, heading error and crosswind.

space:
  coordinates: [e]
  units: {e: m}

admissible:
  - e <= 5
  - e >= -5

dynamics:
  state: [e]
  inputs: {V: [15, 25], sh: [-0.1, 0.1]}
  disturbances: {w: [-2, 2]}
  flow:
    e: V*sh + w

timing:
  sample_period: 0.1
  latency: 0.2

regeneration:
  reset: {e: 0}

window: 100
