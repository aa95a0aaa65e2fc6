# expect: unknown
# expect-obligation: regeneration.axiom=proved
# expect-obligation: horizon.continuous=unknown
# A reset set: the axiom is proved for every point of [10, 20]; horizons need a point.
cips: 1
name: corpus-reset-set
space:
  coordinates: [gap]
admissible: [gap >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: [gap >= 10, gap <= 20]
window: 100
