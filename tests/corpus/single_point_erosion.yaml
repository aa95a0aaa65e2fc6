# expect: refuted
# expect-obligation: erosion.interior=refuted
# correction E6: A = [0, 1] eroded by r = 0.5 is the single point {0.5}, which has no interior.
cips: 1
name: corpus-point-erosion
space:
  coordinates: [x]
admissible: [x >= 0, x <= 1]
drift: {lipschitz: 1.25}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: {x: 0.5}
window: 10
