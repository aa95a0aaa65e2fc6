# expect: proved
# expect-obligation: erosion.sos=proved
# expect-obligation: horizon.continuous=proved
# An ellipse under the euclidean norm has no exact erosion rule; with no `sos:` key it takes the
# SOS path by itself (degree 4, the box [-2, 2] x [-1, 1] of its support function). From the
# centre the nearest boundary points are (0, +-1): tau* = 1, trigger 0.9.
cips: 1
name: corpus-ellipse-auto-sos
space:
  coordinates: [x, y]
admissible: [x**2 + 4*y**2 <= 4]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0, y: 0}
window: 20
