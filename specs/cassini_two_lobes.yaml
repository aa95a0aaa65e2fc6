# yaml-language-server: $schema=../schemas/spec.schema.json
# A survey robot ranges to two beacons 2 m apart, at (-1, 0) and (1, 0); its fix is trusted while
# d1^2 d2^2 <= 2, i.e. (x^2 + y^2)^2 - 2(x^2 - y^2) <= 1: a peanut whose waist at x = 0 is
# 2*sqrt(sqrt(2) - 1) ~ 1.287 m wide. Odometry drifts the estimate by 2 m/s; fixes come every
# 0.2 s and take 0.125 s to land, so the robust region erodes A by r = 2 * 0.325 = 0.65 m. That
# is more than the waist's half-width (0.6436 m) but less than the deepest points of the lobes
# (about 0.7071 m from the boundary, at x ~ +-0.7): the robust region falls apart into two small
# lobes, and the reset (0.7, 0) sits in one of them. By hand: the nearest boundary point is
# almost straight above the reset (at x = 0.7 the boundary is at y^2 = (-2.98 + sqrt(15.84))/2,
# y ~ 0.70709; slightly to the left it is ~0.70707 away), so tau* ~ 0.70707/2 ~ 0.35354 s, the
# trigger tau* - 0.125 ~ 0.2285 s (latest sample 0.2 s, in effect at 0.325 s <= tau*; the next
# at 0.525 s is too late), tau_dt = 0.2 s (the reset is 0.057 m deep in its lobe, so the worst
# case leaves it within the first period) and L_reg = 0.125 <= 0.2. The same spec with the reset
# at the waist is refuted: tests/corpus/cassini_waist_reset.yaml.
cips: 1
name: cassini-two-lobes
summary: Robot between two beacons whose robust region splits into two lobes (reset in one).

space:
  coordinates: [x, y]
  units: {x: m, y: m}

admissible:
  - (x**2 + y**2)**2 - 2*(x**2 - y**2) <= 1

drift:
  lipschitz: 2

timing:
  sample_period: 0.2
  latency: 0.125

regeneration:
  reset: {x: 0.7, y: 0}

window: 60

sos:
  degree: 4
  box: {x: [0.3, 1.0], y: [-0.12, 0.12]}
