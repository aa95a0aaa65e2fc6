# A weighted norm with a cross term, W = [[2, 1], [1, 2]]: the halfspace's face moves by
# r sqrt(a' W^-1 a) = r sqrt(2/3) and the norm's own ball |x|_W <= 3 sqrt(2) shrinks to
# 3 sqrt(2) - r; tau* = 3 / sqrt(2/3) / L = 3 sqrt(6), all irrational (exact surds in the kernel).
cips: 1
name: weighted-tilted
space:
  coordinates: [x, y]
  norm: {weighted: [[2, 1], [1, 2]]}
admissible:
  - x + y <= 3
  - 2*x**2 + 2*x*y + 2*y**2 <= 18
drift: {lipschitz: 0.5}
timing: {sample_period: 0.1, latency: 0.2}
regeneration:
  reset: {x: 0, y: 0}
window: 30
