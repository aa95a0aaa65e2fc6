# expect: proved
# expect-obligation: sampling.latency_safety=proved
# expect-obligation: horizon.continuous=proved
# The annulus 1 <= |x| <= 4 under its own (euclidean) norm: both constraints erode by the
# triangle inequality, r = 0.2 (robust 1.2 <= |x| <= 3.8). From (2.5, 0): tau* = 1.5 (the
# hole), tau_dt = 1.4 (the first sample beyond 1.3), trigger 1.4.
cips: 1
name: corpus-annulus
space:
  coordinates: [x, y]
admissible: [x**2 + y**2 >= 1, x**2 + y**2 <= 16]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 2.5, y: 0}
window: 20
