# A euclidean disk under the sum norm (the vertex rule, vertices +-d e_i): from the reset (0, 3)
# the largest sum-norm ball inside |x|^2 <= 25 has radius 2, at its vertex (0, 5)
# (d^2 + 2 d s e_i - 16 = 0, e = (0, 3), s = 1); the wall 2x - y <= 9 is 12 away in
# max|a_i| = 2 units, 6. L 1: tau* = 2, r = 0.2, tau_dt = 1.9, trigger 1.9.
cips: 1
name: sum-disk
space:
  coordinates: [x, y]
  norm: sum
admissible:
  - x**2 + y**2 <= 25
  - 2*x - y <= 9
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0, y: 3}
window: 30
