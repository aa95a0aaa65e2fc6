# expect: refuted
# expect-obligation: claims.robust_region=refuted
# A = |x| <= 5 (euclidean), r = 1, so A (-) r = |x| <= 4. The claimed box [-2, 2]^2 x [-2.9, 2.9]
# has the corner (2, 2, 2.9) at 4 + 4 + 8.41 = 16.41 > 16: a sample near it and a drift of 1
# outward leave A. A polytope claim is decided by its vertices, the witness checked exactly.
cips: 1
name: corpus-sos-box-claim-3d-refuted
space:
  coordinates: [x, y, z]
admissible: [x**2 + y**2 + z**2 <= 25]
drift: {lipschitz: 2}
timing: {sample_period: 0.25, latency: 0.25}
regeneration:
  reset: {x: 0, y: 0, z: 0}
window: 10
claims: {robust_region: [x >= -2, x <= 2, y >= -2, y <= 2, z >= -2.9, z <= 2.9]}
