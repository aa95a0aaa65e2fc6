# The semantics of time and domains: inside the domain x >= 0 the worst case from (0, 0) reaches the line
# y - x = 1 first at (0, 1), after 1 s; (-1/2, 1/2), at sqrt(2)/2, is outside the space.
cips: 1
name: domain-half-plane
space:
  coordinates: [x, y]
  domain: [x >= 0]
admissible:
  - y - x <= 1
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0, y: 0}
window: 100
