# expect: proved
# expect-obligation: erosion.sos=proved
# expect-obligation: horizon.continuous=proved
# expect-obligation: horizon.trigger=proved
# A = [-2, -1] u [1, 2] from one quartic: no exact erosion rule; SOS is chosen without a key.
# By hand: the reset 1.5 is 0.5 from both ends, so tau* = 0.5 / 0.1 = 5 s, exactly on the 0.1 s
# grid. Trigger = tau* - L_reg = 4.9 s, itself a sample: a request at 4.9 s takes effect at 5 s
# with the worst case at 1 or 2 (still in the closed A); one at 5 s lands at 5.1 s, at 0.99.
# The certified SOS bracket alone (lower end 4.999999) cannot tell 4.9 s from 4.8 s; the exact
# 1-D distance (the one root of g at a distance in the bracket) can.
cips: 1
name: corpus-quartic
space:
  coordinates: [x]
admissible: [x**4 - 5*x**2 + 4 <= 0]
drift: {lipschitz: 0.1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 1.5}
window: 10
