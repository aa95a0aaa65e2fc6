# Found by tests/oracle (domain_specs), minimised by hand: a constraint the space cannot leave.
cips: 1
name: oracle-domain-unreachable-constraint
space:
  coordinates: [x]
  norm: euclidean
  domain: ["x >= 1"]
admissible: ["x <= 3/2", "x >= 3/4"]
drift: {lipschitz: 1}
timing: {sample_period: 1/5, latency: 1/5}
regeneration:
  reset: {x: 1}
window: 100
