# expect: unknown
# expect-obligation: erosion.interior=proved
# expect-obligation: regeneration.axiom=proved
# A disk under the max norm in the strip |y| <= 0.1 (the certificate never leaves it), r = 0.9.
# In all of R^2 the vertex rule erodes the disk to nothing: the corner (0.9, 0.9) is outside the
# unit disk from every point. Relative to the domain (the semantics of docs/theory.md) the ball around the
# reset (0, 0) is the box [-0.9, 0.9] x [-0.1, 0.1], whose corner 0.81 + 0.01 <= 1 is inside A,
# so the true robust region has interior and the reset is in it: erosion.interior must not be
# refuted from the R^n erosion (it once was). Horizons inside a domain for a disk are not exact.
cips: 1
name: corpus-disk-in-strip
space:
  coordinates: [x, y]
  norm: max
  domain: [y >= -0.1, y <= 0.1]
admissible: [x**2 + y**2 <= 1]
drift: {lipschitz: 4.5}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0, y: 0}
window: 10
