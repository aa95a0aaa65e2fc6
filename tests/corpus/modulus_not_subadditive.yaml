# expect: refuted
# expect-obligation: drift.modulus=refuted
# w(h) = h^2 is not subadditive: w(1 + 1) = 4 > w(1) + w(1) = 2.
cips: 1
name: corpus-h-squared
space:
  coordinates: [x]
admissible: [x >= 0]
drift: {modulus: h**2}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 5}
window: 10
