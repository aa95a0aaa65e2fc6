# expect: invalid
cips: 1
name: corpus-equality
space:
  coordinates: [x]
admissible: [x == 0]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0}
window: 10
