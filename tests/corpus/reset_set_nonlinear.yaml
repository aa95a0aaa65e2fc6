# expect: unknown
# expect-obligation: regeneration.axiom=proved
# expect-obligation: horizon.continuous=unknown
# A reset set given by a quadratic constraint ([19, 20] as (gap - 19.5)^2 <= 0.25): the axiom is
# proved for every point of it, but the exact horizons from a set need linear constraints (an LP
# over its faces), so the horizons are unknown, never guessed.
cips: 1
name: corpus-reset-set-nonlinear
space:
  coordinates: [gap]
admissible: [gap >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: ['(gap - 19.5)**2 <= 0.25']
window: 100
