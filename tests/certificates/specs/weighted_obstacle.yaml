# A ball complement of the weighted norm |(x, y)|_W = sqrt(4x^2 + y^2): the obstacle
# |(x - 3, y)|_W >= 2 grows to 2 + r; a wall x >= -2 moves by r / 2 (the dual norm of (1, 0)).
cips: 1
name: weighted-obstacle
space:
  coordinates: [x, y]
  norm: {weighted: [[4, 0], [0, 1]]}
admissible:
  - 4*(x - 3)**2 + y**2 >= 4
  - x >= -2
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1, takes_effect: next_sample}
regeneration:
  reset: {x: 0, y: 0}
window: 30
