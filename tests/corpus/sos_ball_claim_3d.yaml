# expect: proved
# expect-obligation: claims.robust_region=proved
# A 3-D ball A = |x| <= 5 (euclidean), L = 2, dt = L_reg = 1/4: r = w(1/2) = 1 and A (-) r is the
# ball of radius 4. The claimed region is that ball itself: its centre is 0 and |0| + 4 <= 4
# (the triangle inequality), so it is proved; the escape query it replaced timed out at 10 s.
cips: 1
name: corpus-sos-ball-claim-3d
space:
  coordinates: [x, y, z]
admissible: [x**2 + y**2 + z**2 <= 25]
drift: {lipschitz: 2}
timing: {sample_period: 0.25, latency: 0.25}
regeneration:
  reset: {x: 0, y: 0, z: 0}
window: 10
claims: {robust_region: [x**2 + y**2 + z**2 <= 16]}
