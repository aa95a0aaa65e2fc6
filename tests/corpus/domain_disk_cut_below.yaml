# expect: proved
# expect-obligation: horizon.continuous=proved
# expect-obligation: horizon.trigger=proved
# expect-obligation: claims.trigger_time=proved
# A = x^2 + (y - 1)^2 <= 4 inside the domain y >= 0, reset (0, 0), L = 1, dt = L_reg = 0.1.
# The nearest exit in R^2, (0, -1) at 1, is outside the domain. Inside it the circle's point
# (x, y) has x^2 = 3 + 2y - y^2, so its squared distance to the reset is x^2 + y^2 = 3 + 2y,
# least at y = 0: (+-sqrt(3), 0), tau* = sqrt(3) ~ 1.732. The claimed trigger 1.6 s lands at
# 1.7 s <= sqrt(3): proved. The robust disk (radius 1.8) is left at sqrt(3.24 - 1) ~ 1.497,
# so tau_dt = 1.5.
cips: 1
name: corpus-domain-disk-cut-below
space:
  coordinates: [x, y]
  domain: [y >= 0]
admissible: [x**2 + (y-1)**2 <= 4]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0, y: 0}
window: 10
claims: {trigger_time: 1.6}
