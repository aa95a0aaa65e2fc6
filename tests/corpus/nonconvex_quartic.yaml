# expect: unknown
# expect-obligation: erosion.sos=unknown
# expect-obligation: horizon.continuous=unknown
# A = [-2, -1] u [1, 2] from one quartic: no exact erosion rule, needs SOS. Unknown, never proved.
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
