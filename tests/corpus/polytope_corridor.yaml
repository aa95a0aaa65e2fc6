# expect: proved
# expect-obligation: drift.trajectory=proved
# expect-obligation: horizon.trajectory=proved
# expect-obligation: claims.trigger_time=proved
cips: 1
name: corpus-polytope
space:
  coordinates: [x, y]
  units: {x: m, y: m}
  norm: euclidean
admissible: [y >= 0, y <= 4, 3*x + 4*y <= 24]
drift: {lipschitz: 1.5}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0, y: 2}
trajectory: {x: 1.2*s, y: 2 + 0.9*s}
window: 30
claims: {trigger_time: 1}
