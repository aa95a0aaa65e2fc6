# yaml-language-server: $schema=../schemas/spec.schema.json
# Case study 2 of the paper with its noise read as what it models: the cross-track error (y, z)
# drifts by a bias of at most 0.55 m/s (adversarial) plus Brownian noise 0.95*W (m/sqrt(s)),
# and must stay in the cylinder of radius 1.5 m. The paper's 0.95*sqrt(t) is a pointwise tube,
# not a bound on the path (correction E4, docs/corrections/e4.md). Pathwise, at 1% per life, the
# horizon from the centre is about 0.15 s (Doob's chi-type tail for the disk): shorter than the
# 0.35 s SLAM latency, so no request lands in time and chance.trigger refutes the spec.
cips: 1
name: uav-slam-brownian
summary: UAV cross-track error with Brownian noise, a pathwise chance constraint; refuted, the latency is too long.

space:
  coordinates: [y, z]
  units: {y: m, z: m}
  norm: euclidean

admissible:
  - y**2 + z**2 <= 2.25     # the safety cylinder, radius 1.5 m

drift:
  combine: sum
  sources:
    - {lipschitz: 0.55}     # m/s, the bias
    - {brownian: 0.95}      # m/sqrt(s), the noise

risk: 0.01                  # per life

timing:
  sample_period: 0.1        # 10 Hz
  latency: 0.35             # CPU wake-up and SLAM re-keying

regeneration:
  reset: {y: 0, z: 0}

window: 100
