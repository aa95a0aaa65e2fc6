# Found by tests/oracle (domain_specs), minimised by hand: the robust region in a domain.
cips: 1
name: oracle-domain-relative-erosion
space:
  coordinates: [x, y]
  norm: euclidean
  domain: ["x >= 0"]
admissible: ["y - x <= 1"]
drift: {lipschitz: 1}
timing: {sample_period: 1/10, latency: 2/5}
regeneration:
  reset: {x: 0, y: 0}
window: 100
