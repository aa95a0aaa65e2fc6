# expect: refuted
# expect-obligation: claims.robust_region=refuted
# expect-obligation: sampling.latency_safety=proved
# correction E1: the paper's 5.55 m threshold ignores the latency.
cips: 1
name: corpus-published-threshold
space:
  coordinates: [gap]
  units: {gap: m}
admissible: [gap >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: {gap: 20}
window: 100
claims:
  robust_region: [gap >= 5.55]
