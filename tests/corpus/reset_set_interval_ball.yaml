# expect: proved
# expect-obligation: regeneration.axiom=proved
# expect-obligation: horizon.continuous=proved
# expect-obligation: horizon.trigger=proved
# A reset set given by a quadratic constraint: (gap - 19.5)^2 <= 0.25 is the ball [19, 20] of the
# line, so its worst reset is 19, 16 m from gap = 3 at 8.5 m/s: tau* = 32/17 s (test_check holds
# the number), the trigger 32/17 - 0.1 = 303/170 s.
cips: 1
name: corpus-reset-set-interval-ball
space:
  coordinates: [gap]
admissible: [gap >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: ['(gap - 19.5)**2 <= 0.25']
window: 100
