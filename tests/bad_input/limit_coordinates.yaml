cips: 1
name: many
space:
  coordinates: [x0, x1, x2, x3, x4, x5, x6, x7, x8, x9, x10, x11, x12, x13, x14, x15, x16]
admissible: [x0 >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: {x0: 20, x1: 20, x2: 20, x3: 20, x4: 20, x5: 20, x6: 20, x7: 20, x8: 20, x9: 20, x10: 20, x11: 20, x12: 20, x13: 20, x14: 20, x15: 20, x16: 20}
window: 100
