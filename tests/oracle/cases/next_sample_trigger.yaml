# The semantics of time and domains: a claimed trigger time when regenerations take effect on the next sample.
cips: 1
name: oracle-next-sample-trigger
space:
  coordinates: [gap]
  norm: euclidean
admissible: ["gap >= 3"]
drift: {lipschitz: 17/2}
timing: {sample_period: 3/10, latency: 3/10, takes_effect: next_sample}
regeneration:
  reset: {gap: 20}
window: 100
claims:
  trigger_time: 17/10
