# expect: refuted
# expect-obligation: drift.trajectory=refuted
# expect-obligation: drift.modulus=proved
# correction E3: 0.95 sqrt(s) has unbounded slope at 0; no Lipschitz constant bounds it.
cips: 1
name: corpus-sqrt-lipschitz
space:
  coordinates: [e]
  domain: [e >= 0]
admissible: [e <= 1.5]
drift: {lipschitz: 2}
timing: {sample_period: 0.1, latency: 0.35}
regeneration:
  reset: {e: 0}
trajectory: {e: 0.95*sqrt(s)}
window: 100
