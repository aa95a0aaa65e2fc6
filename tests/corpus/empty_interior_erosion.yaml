# expect: refuted
# expect-obligation: erosion.interior=refuted
# correction E6: A = [0, 1] eroded by r = 1.5 * (0.3 + 0.1) = 0.6 is empty.
cips: 1
name: corpus-empty-erosion
space:
  coordinates: [x]
admissible: [x >= 0, x <= 1]
drift: {lipschitz: 1.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: {x: 0.5}
window: 10
