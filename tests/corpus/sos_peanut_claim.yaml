# expect: proved
# expect-obligation: erosion.sos=proved
# expect-obligation: claims.robust_region=proved
# The Cassini peanut d1*d2 <= 1.1 (beacons at (-1, 0) and (1, 0)), r = w(0.25) = 0.1. Every point
# of the claimed box [0.9, 1.1] x [-0.05, 0.05] is within 0.112 of (1, 0); after a drift of 0.1
# it is within 0.212 of (1, 0) and 2.212 of (-1, 0), a range product of at most 0.469 <= 1.1:
# sound. The box lies inside the certified SOS inner set, which proves it.
cips: 1
name: corpus-sos-peanut-claim
space:
  coordinates: [x, y]
admissible: [((x - 1)**2 + y**2)*((x + 1)**2 + y**2) <= 1.21]
drift: {lipschitz: 0.4}
timing: {sample_period: 0.1, latency: 0.15}
regeneration:
  reset: {x: 1, y: 0}
window: 60
sos: {degree: 4, box: {x: [-1.5, 1.5], y: [-0.6, 0.6]}}
claims: {robust_region: [x >= 0.9, x <= 1.1, y >= -0.05, y <= 0.05]}
