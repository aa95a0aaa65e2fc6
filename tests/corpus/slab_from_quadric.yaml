# expect: proved
# expect-obligation: erosion.soundness=proved
# expect-obligation: horizon.continuous=proved
# (x - 1)*(x + 2) <= 0 in 2-D factors into the slab -2 <= x <= 1 (y free): each face erodes by
# r = 0.2 exactly, robust -1.8 <= x <= 0.8. From (-0.5, 3): tau* = 1.5, tau_dt = 1.4.
cips: 1
name: corpus-slab
space:
  coordinates: [x, y]
admissible: [(x - 1)*(x + 2) <= 0]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: -0.5, y: 3}
window: 20
