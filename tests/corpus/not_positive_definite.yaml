# expect: invalid
# [[1, 2], [2, 1]] has a negative eigenvalue: not a norm.
cips: 1
name: corpus-indefinite
space:
  coordinates: [x, y]
  norm: {weighted: [[1, 2], [2, 1]]}
admissible: [x <= 1]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0, y: 0}
window: 10
