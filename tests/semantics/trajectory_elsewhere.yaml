# The semantics of time and domains: the trajectory starts at 10, not at the reset 20. Read as a life from
# the reset it would leave A at 7/8.5 s, long before the claimed trigger 1.9 s lands; it is
# refused (exit 3) instead of being proved beside the claim.
cips: 1
name: trajectory-elsewhere
space:
  coordinates: [gap]
admissible: [gap >= 3]
drift: {lipschitz: 8.5}
timing: {sample_period: 0.3, latency: 0.1}
regeneration:
  reset: {gap: 20}
trajectory:
  gap: 10 - 8.5*s
window: 100
claims:
  trigger_time: 1.9
