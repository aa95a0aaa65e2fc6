# expect: proved
# expect-obligation: horizon.continuous=proved
# expect-obligation: horizon.sampled=proved
# expect-obligation: regeneration.latency=proved
# expect-obligation: horizon.trigger=proved
# The disk of radius 5 inside x >= 0, reset (0.5, 0), L = 2, dt = L_reg = 1/4 (r = 1). The
# circle's nearest point to the reset is (5, 0), at 4.5, inside the domain: tau* = 4.5/2 = 2.25,
# trigger 2.25 - 0.25 = 2. The robust disk of radius 4 is left at (4, 0), 3.5 away: 1.75 s,
# so tau_dt = 2 (the first multiple of 1/4 after it).
cips: 1
name: corpus-domain-disk-radius-five
space:
  coordinates: [x, y]
  domain: [x >= 0]
admissible: [x**2 + y**2 <= 25]
drift: {lipschitz: 2}
timing: {sample_period: 0.25, latency: 0.25}
regeneration:
  reset: {x: 0.5, y: 0}
window: 10
