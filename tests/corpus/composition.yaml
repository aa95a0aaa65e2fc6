# expect: proved
# expect-obligation: composition.binding=proved
# Two constraints with their own drift bounds (correction E5): tau = min(10/0.5, 5/3), binding c2 <= 5.
cips: 1
name: corpus-composition
space:
  coordinates: [c1, c2]
  norm: max
admissible:
  - {constraint: c1 >= 0, drift: {lipschitz: 0.5}}
  - {constraint: c2 <= 5, drift: {lipschitz: 3}}
timing: {sample_period: 0.1, latency: 0.05}
regeneration:
  reset: {c1: 10, c2: 0}
window: 100
