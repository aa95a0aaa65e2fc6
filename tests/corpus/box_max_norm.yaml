# expect: proved
# A box [-2, 2] x [-1, 1] under the max norm: every face moves in by r = 0.5 * (0.1 + 0.1) = 0.1.
cips: 1
name: corpus-box-max
space:
  coordinates: [ex, ey]
  norm: max
admissible: [ex <= 2, ex >= -2, ey <= 1, ey >= -1]
drift: {lipschitz: 0.5}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {ex: 0, ey: 0}
window: 60
