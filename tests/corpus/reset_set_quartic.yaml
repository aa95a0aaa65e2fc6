# expect: unknown
# expect-obligation: regeneration.axiom=proved
# expect-obligation: horizon.continuous=unknown
# A 2-D reset set with a quartic constraint (x^4 + y^4 <= 1) below the line x <= 5: the axiom is
# proved for every point of it (x <= 1 there, the robust region is x <= 4.6), but the worst
# reset of a set above 1-D is computed exactly for polyhedra and balls of the norm only, so the
# horizons are unknown (by hand tau* would be 4, from (1, 0)), never guessed.
cips: 1
name: corpus-reset-set-quartic
space:
  coordinates: [x, y]
admissible: [x <= 5]
drift: {lipschitz: 1}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: ['x**4 + y**4 <= 1']
window: 100
