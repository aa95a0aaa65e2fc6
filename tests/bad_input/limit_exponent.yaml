cips: 1
name: exponent
space:
  coordinates: [gap]
admissible: ['gap**65 >= 3']
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: {gap: 20}
window: 100
