# expect: proved
# expect-obligation: horizon.continuous=proved
# A box cut by a diagonal wall under the sum norm (the wall's normal (1, 1) has dual norm 1).
cips: 1
name: corpus-box-sum
space:
  coordinates: [x, y]
  norm: sum
admissible: [x >= 0, y >= 0, x <= 4, y <= 4, x + y <= 6]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.05}
regeneration:
  reset: {x: 2, y: 2}
window: 20
