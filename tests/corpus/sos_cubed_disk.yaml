# expect: proved
# expect-obligation: horizon.continuous=proved
# expect-obligation: horizon.trigger=proved
# The disk of radius 2 written with a repeated factor, (x^2 + y^2 - 4)^3 <= 0: the same set, but
# its boundary is a triple zero, where a float search for the nearest outside point lands about
# 4e-6 inside (no witness past it: "no point outside it was found" before). The search runs on
# the square-free form 4 - x^2 - y^2; the certificate and the witness are about the constraint as
# written. By hand: from (0, 0) the boundary is 2 away, L = 0.45: tau* = 2 / 0.45 = 40/9 ~ 4.444 s;
# the latest sample 4.3 s takes effect at 4.4 s < tau*, the next, 4.4 s, at 4.5 s > tau*.
cips: 1
name: corpus-sos-cubed-disk
space:
  coordinates: [x, y]
admissible: [(x**2 + y**2 - 4)**3 <= 0]
drift: {lipschitz: 0.45}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0, y: 0}
window: 20
sos: {degree: 6, box: {x: [-2.1, 2.1], y: [-2.1, 2.1]}}
