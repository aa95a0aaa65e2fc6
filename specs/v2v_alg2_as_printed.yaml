# yaml-language-server: $schema=../schemas/spec.schema.json
# V2V with Alg 2 exactly as printed: a completed regeneration is applied only at the next
# tick, so the effective latency is ceil(0.1/0.3)*0.3 = 0.3 s and the sound threshold is
# 3 + 8.5*0.6 = 8.1 m (correction E1, docs/corrections/e1.md).
cips: 1
name: v2v-alg2-as-printed
summary: V2V platoon when regenerations take effect on the next sample.

space:
  coordinates: [gap]
  units: {gap: m}

admissible:
  - gap >= 3

drift:
  lipschitz: 8.5

timing:
  sample_period: 0.3
  latency: 0.1
  takes_effect: next_sample

regeneration:
  reset: {gap: 20}

window: 100

claims:
  robust_region: [gap >= 8.1]
