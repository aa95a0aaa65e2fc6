# expect: proved
# expect-obligation: erosion.soundness=proved
# A Euclidean disk under the max norm: every corner of the max-norm ball must stay inside.
cips: 1
name: corpus-disk-max
space:
  coordinates: [x, y]
  norm: max
admissible: [x**2 + y**2 <= 9]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0, y: 0}
window: 20
