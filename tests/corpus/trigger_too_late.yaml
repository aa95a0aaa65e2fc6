# expect: refuted
# expect-obligation: claims.trigger_time=refuted
# expect-obligation: horizon.trigger=proved
# The latest sound request is tau* - L_reg = 2 - 0.1 = 1.9 s; 1.95 s lands at 2.05 s > tau*.
cips: 1
name: corpus-trigger-late
space:
  coordinates: [gap]
admissible: [gap >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: {gap: 20}
window: 100
claims: {trigger_time: 1.95}
