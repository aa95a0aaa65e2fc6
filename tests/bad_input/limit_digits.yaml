cips: 1
name: digits
space:
  coordinates: [gap]
admissible: [gap >= 3]
drift: {lipschitz: 8.50000000000000000000000000000000000000001}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: {gap: 20}
window: 100
