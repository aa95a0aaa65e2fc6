# expect: refuted
# expect-obligation: regeneration.axiom=refuted
# The two-lobe Cassini oval of specs/cassini_two_lobes.yaml with the reset at the waist (0, 0).
# Its nearest boundary points are (0, +-sqrt(sqrt(2) - 1)) ~ (0, +-0.6436), closer than the
# erosion radius r = 0.65: the reset is not in A (-) r, whatever inner set SOS finds, and the
# axiom is refuted by a drift of norm <= 0.65 straight up, re-checked exactly (a point with
# y > 0.6436 outside A). The SOS inner set never refutes anything: only that witness does.
cips: 1
name: cassini-waist-reset
summary: The two-lobe Cassini spec with the reset at the waist, which the robust region does not contain.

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
  reset: {x: 0, y: 0}

window: 60

sos:
  degree: 4
  box: {x: [-1.0, 1.0], y: [-0.12, 0.12]}
