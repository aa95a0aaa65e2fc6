# expect: refuted
# expect-obligation: regeneration.axiom=refuted
# The robust boundary is 3 + 8.5 * 0.4 = 6.4; Axiom 1 needs the reset strictly inside it.
cips: 1
name: corpus-reset-boundary
space:
  coordinates: [gap]
admissible: [gap >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: {gap: 6.4}
window: 100
