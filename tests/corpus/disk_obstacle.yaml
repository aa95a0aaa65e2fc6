# expect: proved
# expect-obligation: erosion.soundness=proved
# A round arena with a round obstacle: the ball shrinks by r, the obstacle grows by r.
cips: 1
name: corpus-disk
space:
  coordinates: [x, y]
admissible:
  - x**2 + y**2 <= 100
  - (x - 4)**2 + y**2 >= 4
drift: {lipschitz: 2}
timing: {sample_period: 0.1, latency: 0.15}
regeneration:
  reset: {x: -3, y: 0}
window: 20
