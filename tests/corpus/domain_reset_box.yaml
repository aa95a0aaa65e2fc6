# expect: proved
# expect-obligation: horizon.continuous=proved
# expect-obligation: horizon.sampled=proved
# expect-obligation: horizon.trigger=proved
# A polyhedral reset set inside a domain, under the max norm: the box [0, 1] x [0, 0.5] in
# x >= 0, A = y - x <= 1, L = 1, dt = L_reg = 0.1. The points of the domain outside A are
# x >= 0, y >= x + 1; from (x, y) in the box to (t, t + 1), max(|t - x|, |t + 1 - y|) >= t + 1 - y
# >= 0.5, equal at the corner (0, 0.5) and (0, 1): tau* = 0.5, trigger 0.4. The robust region
# is the R^n erosion y - x <= 1 - 0.2 |(1, -1)|_1 = 0.6 (the face's nearest direction (-1, 1)
# leaves the domain, so no relative rule), left from (0, 0.5) at (0, 0.6): 0.1 s, tau_dt = 0.2.
cips: 1
name: corpus-domain-reset-box
space:
  coordinates: [x, y]
  norm: max
  domain: [x >= 0]
admissible: [y - x <= 1]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: ['x >= 0', 'x <= 1', 'y >= 0', 'y <= 0.5']
window: 10
