# expect: proved
# expect-obligation: regeneration.axiom=proved
# expect-obligation: horizon.continuous=proved
# expect-obligation: horizon.sampled=proved
# expect-obligation: horizon.trigger=proved
# A reset set with a cubic constraint: gap >= 19 and gap^3 <= 8000 is the interval [19, 20]
# (the cube's one real root is 20). On the line the worst reset is an end of an interval (the
# distance to gap < 3 is concave on it): the end 19, 16 from the face. L = 8.5: tau* = 16/8.5 =
# 32/17; r = 8.5 (0.3 + 0.1) = 3.4, the robust region gap >= 6.4 is left at 12.6/8.5 = 126/85
# ~ 1.482, so tau_dt = 1.5 (sample 5); trigger 32/17 - 0.1 = 303/170 ~ 1.782, latest sample 1.5.
cips: 1
name: corpus-reset-set-nonlinear
space:
  coordinates: [gap]
admissible: [gap >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: ['gap >= 19', 'gap**3 <= 8000']
window: 100
