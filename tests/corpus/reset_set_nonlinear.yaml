# expect: unknown
# expect-obligation: regeneration.axiom=proved
# expect-obligation: horizon.continuous=unknown
# A reset set with a cubic constraint ([19, 20] as gap >= 19 and gap^3 <= 8000): the axiom is
# proved for every point of it, but the worst reset of a set is computed exactly for polyhedra
# and balls of the norm only, so the horizons are unknown, never guessed.
cips: 1
name: corpus-reset-set-nonlinear
space:
  coordinates: [gap]
admissible: [gap >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: ['gap >= 19', 'gap**3 <= 8000']
window: 100
