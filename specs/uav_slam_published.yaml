# yaml-language-server: $schema=../schemas/spec.schema.json
# Case study 2 as the paper states it: the envelope max(0.55 t, 0.95 sqrt(t)) with a claimed
# Lipschitz constant L = 0.55. No constant bounds sqrt at 0 (correction E3, docs/corrections/e3.md): the drift obligation
# must fail with a witness interval.
cips: 1
name: uav-slam-published
summary: UAV intermittent SLAM with the paper's Lipschitz claim (unsound).

space:
  coordinates: [e]
  units: {e: m}
  domain: [e >= 0]

admissible:
  - e <= 1.5

drift:
  lipschitz: 0.55

timing:
  sample_period: 0.1
  latency: 0.35

regeneration:
  reset: {e: 0}

trajectory:
  e: max(0.55*s, 0.95*sqrt(s))

window: 100
