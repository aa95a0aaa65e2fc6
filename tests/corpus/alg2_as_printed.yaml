# expect: refuted
# expect-obligation: claims.robust_region=refuted
# With takes_effect: next_sample the latency is a whole tick: 6.4 m is no longer enough (8.1 m is).
cips: 1
name: corpus-alg2-printed
space:
  coordinates: [gap]
admissible: [gap >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1, takes_effect: next_sample}
regeneration:
  reset: {gap: 20}
window: 100
claims:
  robust_region: [gap >= 6.4]
