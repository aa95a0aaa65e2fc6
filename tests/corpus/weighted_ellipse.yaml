# expect: proved
# The weighted norm's own ball 2x^2 + y^2 <= 16 erodes to |x|_W <= 4 - r exactly.
cips: 1
name: corpus-weighted
space:
  coordinates: [x, y]
  norm: {weighted: [[2, 0], [0, 1]]}
admissible: [2*x**2 + y**2 <= 16]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0, y: 0}
window: 20
