cips: 1
name: sqrt-modulus
space:
  coordinates: [gap]
admissible: [gap >= 3]
drift: {modulus: 'sqrt(h - 1)'}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: {gap: 20}
window: 100
