# expect: refuted
# expect-obligation: drift.trajectory=refuted
# sqrt(s - 1) is not real on [0, 1).
cips: 1
name: corpus-sqrt-shift
space:
  coordinates: [x]
admissible: [x >= 0]
drift: {lipschitz: 2}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 5}
trajectory: {x: sqrt(s - 1)}
window: 10
