# expect: refuted
# expect-obligation: erosion.soundness=proved
# expect-obligation: sampling.latency_safety=proved
# expect-obligation: horizon.continuous=proved
# expect-obligation: horizon.sampled=proved
# expect-obligation: regeneration.latency=refuted
# The paper's UAV composite w(h) = 0.55 h + 0.95 sqrt(h) (correction E5: bias and noise add) on a
# disk under the sum norm. r = w(0.45) = 0.2475 + 57 sqrt(5)/200 is irrational; the robust
# region keeps the four vertices x +- r e_j in the disk (the vertex rule, exact), so soundness
# and latency safety are proved by that rule. tau* = 1 (w(1) = 1.5); from the centre the robust
# region is left when w(s) = 1.5 - r, s ~ 0.2518, so tau_dt = 0.3 < L_reg = 0.35: refuted.
cips: 1
name: corpus-uav-disk-sum
space:
  coordinates: [x, y]
  norm: sum
admissible: [x**2 + y**2 <= 2.25]
drift:
  combine: sum
  sources: [{lipschitz: 0.55}, {modulus: 0.95*sqrt(h)}]
timing: {sample_period: 0.1, latency: 0.35}
regeneration:
  reset: {x: 0, y: 0}
window: 100
