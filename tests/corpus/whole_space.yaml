# expect: refuted
# expect-obligation: wellformed.region=refuted
# x^2 + 1 >= 0 holds everywhere: A has no boundary.
cips: 1
name: corpus-whole-space
space:
  coordinates: [x]
admissible: [x**2 + 1 >= 0]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0}
window: 10
