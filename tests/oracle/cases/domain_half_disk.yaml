# The semantics of time and domains: horizons in a domain (the reachable set is a half-disk).
cips: 1
name: oracle-domain-half-disk
space:
  coordinates: [x, y]
  norm: euclidean
  domain: ["x >= 0"]
admissible: ["y - x <= 1"]
drift: {lipschitz: 1}
timing: {sample_period: 1/10, latency: 1/10}
regeneration:
  reset: {x: 0, y: 0}
window: 100
