# yaml-language-server: $schema=../schemas/spec.schema.json
# The V2V platoon of the paper's case study 1, with the drift bound derived from the kinematics
# instead of typed in. The gap closes at d(gap)/dt = v_l - v_f. Both vehicles keep their speed in
# a band by their own speed controllers (the accelerations a_l in [-8, 2] and a_f in [-6, 2] m/s^2
# move the speeds, but only inside the band): the leader between 20 and 28 m/s, the follower
# between 19.5 and 28.5 m/s. So |v_l - v_f| <= 28 - 19.5 = 28.5 - 20 = 8.5 m/s: the paper's
# closing bound, now derived and proved (drift.dynamics, witness v_l = 28, v_f = 19.5), and used as
# the drift. Everything else is specs/v2v_platoon.yaml: robust region gap >= 6.4, tau* = 2 s.
cips: 1
name: v2v-kinematics
summary: V2V follower whose closing speed is derived from bounded speeds and accelerations.

space:
  coordinates: [gap]
  units: {gap: m}
  norm: euclidean

admissible:
  - gap >= 3

dynamics:
  state: [gap, v_l, v_f]            # the certificate is the state's gap coordinate itself
  inputs: {a_l: [-8, 2], a_f: [-6, 2]}
  flow:
    gap: v_l - v_f
    v_l: a_l
    v_f: a_f
  operating:                        # A intersected with the speed band
    box: {v_l: [20, 28], v_f: [19.5, 28.5]}

timing:
  sample_period: 0.3      # s
  latency: 0.1            # s

regeneration:
  reset: {gap: 20}

window: 100

claims:
  robust_region: [gap >= 6.4]
  trigger_time: 1.9
