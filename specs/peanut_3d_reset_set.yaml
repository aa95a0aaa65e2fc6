# yaml-language-server: $schema=../schemas/spec.schema.json
# The glider of peanut_3d.yaml, but a regeneration does not put the position fix exactly on the
# transponder at (-1, 0, 0): it lands somewhere within 0.1 m of it, a reset set. Every horizon is
# then the worst over the set (Def 3.4 at each reset): the set's constraint enters the SOS
# certificates as a multiplier, and the witness is a pair, a reset in the set and a drift from it.
# By hand: from (-1, 0, 0) the nearest boundary point is on the x axis at
# x = -sqrt(1 + sqrt(1.5)) ~ -1.491558 (0.491558 away); the point of the set nearest to it is
# (-1.1, 0, 0), 0.391558 away, and no other pair is closer (the boundary is at least 0.4916 from
# the transponder in every direction), so tau* = 0.391558/0.25 ~ 1.56623 s, the trigger
# tau* - 0.2 ~ 1.36623 s (latest sample 1.2 s, in effect at 1.4 s; the next, 1.4 s, at 1.6 s is
# too late). The robust region is the SOS inner set of A (-) 0.1, whose exit from the set is
# below 0.291558 m, so tau_dt <= 1.2 s; it is at least L_reg = 0.2 s.
cips: 1
name: peanut-3d-reset-set
summary: Underwater glider between two transponders, reset anywhere within 0.1 m of one (3-D Cassini peanut).

space:
  coordinates: [x, y, z]
  units: {x: m, y: m, z: m}

admissible:
  - ((x - 1)**2 + y**2 + z**2)*((x + 1)**2 + y**2 + z**2) <= 1.5

drift:
  lipschitz: 0.25

timing:
  sample_period: 0.2
  latency: 0.2

regeneration:
  reset: [(x + 1)**2 + y**2 + z**2 <= 0.01]

window: 60

sos:
  degree: 4
  box: {x: [-1.5, 1.5], y: [-0.65, 0.65], z: [-0.65, 0.65]}
