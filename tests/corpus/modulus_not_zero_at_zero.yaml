# expect: refuted
# expect-obligation: drift.modulus=refuted
# w(0) = 0.1: a modulus of continuity must vanish at 0.
cips: 1
name: corpus-modulus-offset
space:
  coordinates: [x]
admissible: [x >= 0]
drift: {modulus: 0.1 + h}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 5}
window: 10
