# expect: refuted
# expect-obligation: regeneration.latency=refuted
# expect-obligation: horizon.continuous=proved
# correction E5: bias and noise that add: tau* = 1 s, and the first sample outside the robust region
# is at 0.3 s < L_reg = 0.35 s.
cips: 1
name: corpus-uav-sum
space:
  coordinates: [e]
  domain: [e >= 0]
admissible: [e <= 1.5]
drift:
  combine: sum
  sources: [{lipschitz: 0.55}, {modulus: 0.95*sqrt(h)}]
timing: {sample_period: 0.1, latency: 0.35}
regeneration:
  reset: {e: 0}
window: 100
