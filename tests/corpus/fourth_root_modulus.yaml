# expect: proved
# expect-obligation: drift.modulus=proved
# expect-obligation: horizon.trigger=proved
# h^(1/4) is a valid modulus: the solver's translation writes the fourth root as k >= 0 with
# k^4 = h; from x = 5 above x >= 0, tau* = 5^4 = 625 s, beyond the 10 s window.
cips: 1
name: corpus-fourth-root
space:
  coordinates: [x]
admissible: [x >= 0]
drift: {modulus: sqrt(sqrt(h))}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 5}
window: 10
