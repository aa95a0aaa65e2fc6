# expect: proved
# expect-obligation: horizon.continuous=proved
# expect-obligation: horizon.sampled=proved
# expect-obligation: horizon.trigger=proved
# The unit disk inside the domain x >= 0, reset at the origin (on the domain's face), L = 1,
# dt = L_reg = 0.1. Every point of the circle is at 1 from the origin and the domain holds some
# ((1, 0), (0, +-1)), so tau* = 1 and the trigger 1 - 0.1 = 0.9. The robust region is the R^n
# erosion, the disk of radius 1 - 0.2 = 0.8, left at 0.8: tau_dt = 0.9 (the first sample after).
cips: 1
name: corpus-domain-disk-on-face
space:
  coordinates: [x, y]
  domain: [x >= 0]
admissible: [x**2 + y**2 <= 1]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0, y: 0}
window: 10
