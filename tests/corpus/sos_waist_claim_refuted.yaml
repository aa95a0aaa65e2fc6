# expect: refuted
# expect-obligation: claims.robust_region=refuted
# The same peanut, a claimed box at the waist: [-0.05, 0.05] x [-0.25, 0.25]. Its point (0, 0.25)
# drifts by u = (0, 0.1), |u| = r, to (0, 0.35), where both ranges are sqrt(1.1225) and their
# product 1.1225 > 1.1: outside A. Refuted by that exact sample and drift (not by the SOS inner
# set, which under-approximates and refutes nothing).
cips: 1
name: corpus-sos-waist-claim
space:
  coordinates: [x, y]
admissible: [((x - 1)**2 + y**2)*((x + 1)**2 + y**2) <= 1.21]
drift: {lipschitz: 0.4}
timing: {sample_period: 0.1, latency: 0.15}
regeneration:
  reset: {x: 1, y: 0}
window: 60
sos: {degree: 4, box: {x: [-1.5, 1.5], y: [-0.6, 0.6]}}
claims: {robust_region: [x >= -0.05, x <= 0.05, y >= -0.25, y <= 0.25]}
