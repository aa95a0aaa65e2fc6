# expect: invalid
# tau* = (20 - 3)/8.5 = 2 s but the latency is 3 s: no request can ever land in time.
cips: 1
name: corpus-late-latency
space:
  coordinates: [gap]
admissible: [gap >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 3}
regeneration:
  reset: {gap: 20}
window: 100
