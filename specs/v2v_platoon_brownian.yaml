# yaml-language-server: $schema=../schemas/spec.schema.json
# Case study 1 of the paper with sensor noise: the gap closes at up to 8.5 m/s (adversarial) and
# its measurement carries Brownian noise 0.3*W (m/sqrt(s)). The allowed probability that one
# life (a packet taking effect until the next one does) sees the gap below 3 m is 1e-6. The
# horizon is pathwise (correction E4, docs/corrections/e4.md): P(the gap falls below 3 m
# anywhere on [0, tau*]) <= 1e-6, from the first-passage law of Brownian motion with drift.
cips: 1
name: v2v-platoon-brownian
summary: V2V follower gap with Brownian sensor noise, chance-constrained (risk 1e-6 per life).

space:
  coordinates: [gap]
  units: {gap: m}
  norm: euclidean

admissible:
  - gap >= 3

drift:
  combine: sum
  sources:
    - {lipschitz: 8.5}    # m/s, worst-case closing speed (adversarial)
    - {brownian: 0.3}     # m/sqrt(s), sensor noise

risk: 1e-6                # per life

timing:
  sample_period: 0.3      # s
  latency: 0.1            # s

regeneration:
  reset: {gap: 20}

window: 100

claims:
  robust_region: [gap >= 7.6]   # the chance robust region is gap >= 3 + rho, rho = 4.5080689 m
  trigger_time: 1.5             # lands at 1.6 s, before tau* = 1.775861 s (1.7 would land at 1.8 s: refuted)
