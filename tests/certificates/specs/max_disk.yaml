# A euclidean disk under the max norm (the vertex rule): from the reset (1, -2) the largest
# max-norm ball inside |x|^2 <= 25 has radius 2, at its vertex (-1, -4) on the circle
# (2 d^2 + 2 d (s.e) - 20 = 0 for the sign pattern s = (-1, 1)); the wall x + y <= 8 is 9 away
# in |a|_1 = 2 units, 4.5. L 1: tau* = 2, r = 0.2, tau_dt = 1.9, trigger 1.9.
cips: 1
name: max-disk
space:
  coordinates: [x, y]
  norm: max
admissible:
  - x**2 + y**2 <= 25
  - x + y <= 8
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 1, y: -2}
window: 30
