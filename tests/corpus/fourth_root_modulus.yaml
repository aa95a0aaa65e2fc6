# expect: unknown
# expect-obligation: drift.modulus=error
# h^(1/4) is a valid modulus with no exact z3 encoding here: an error, never a pass, exit 2.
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
