# expect: proved
# expect-obligation: regeneration.axiom=proved
# expect-obligation: horizon.continuous=proved
# expect-obligation: horizon.sampled=proved
# expect-obligation: horizon.trigger=proved
# expect-obligation: regeneration.latency=proved
# A reset set: every horizon is the one of the worst reset, gap = 10. By hand:
# d = 10 - 3 = 7, tau* = 7/8.5 = 14/17 s; r = 8.5*(0.3 + 0.1) = 3.4, robust region gap >= 6.4,
# left after (10 - 6.4)/8.5 = 36/85 s ~ 0.4235 s, so the first sample outside is tau_dt = 0.6 s;
# trigger = tau* - L_reg = 14/17 - 0.1 = 123/170 s, latest sample 0.6 s (lands at 0.7 <= 14/17).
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
