# expect: proved
# expect-obligation: erosion.sos=proved
# expect-obligation: horizon.trigger=proved
# A cusp: A = {y^2 <= x^3, x <= 1}, reset (0.7, 0), L = 0.1, dt = L_reg = 0.1, r = 0.02. The
# cubic's SOS inner set (degree 4) exists since the multipliers' degree in the displacement is
# rounded up to even. By hand: the curve's nearest point (t, t^1.5) solves 3t^2 + 2t - 1.4 = 0,
# t ~ 0.427, at distance ~ 0.39 > 0.3 = the distance to x = 1, so tau* = 0.3 / 0.1 = 3 s through
# x <= 1, trigger 2.9 s.
cips: 1
name: corpus-sos-cusp
space:
  coordinates: [x, y]
admissible: [y**2 <= x**3, x <= 1]
drift: {lipschitz: 0.1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 0.7, y: 0}
window: 20
sos: {degree: 4, box: {x: [0, 1], y: [-1, 1]}}
