# yaml-language-server: $schema=../schemas/spec.schema.json
# Case study 1 of the paper: a follower behind a leader that may brake hard.
# The gap must stay at or above 3 m; it can close at 8.5 m/s; the follower samples every
# 0.3 s and a V2V packet takes 0.1 s to land. The sound trigger threshold is
# 3 + 8.5 * (0.3 + 0.1) = 6.4 m (correction E1, docs/corrections/e1.md), not the paper's 5.55 m.
cips: 1
name: v2v-platoon
summary: Follower behind a leader that may brake hard (paper, case study 1), sound threshold.

space:
  coordinates: [gap]
  units: {gap: m}
  norm: euclidean

admissible:
  - gap >= 3

drift:
  lipschitz: 8.5          # m/s, worst-case closing speed

timing:
  sample_period: 0.3      # s
  latency: 0.1            # s, from request to the packet taking effect

regeneration:
  reset: {gap: 20}        # a received packet restores a 20 m gap

window: 100

claims:
  robust_region: [gap >= 6.4]
  trigger_time: 1.9
