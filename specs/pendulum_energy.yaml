# yaml-language-server: $schema=../schemas/spec.schema.json
# A damped pendulum driven by a bounded torque, written in polynomial form with cs = cos(theta),
# sn = sin(theta) (so cs' = -w sn, sn' = w cs and cs^2 + sn^2 = 1 is an invariant) and the rate w:
# w' = -9.81 sn - 0.5 w + u, u in [-1, 1] (per unit inertia, g/l = 9.81). The certificate is the
# energy E = w^2/2 + 9.81 (1 - cs), nonlinear in the state; by the chain rule
# E' = w w' + 9.81 sn w = -0.5 w^2 + u w: the gravity terms cancel. Over the operating set
# (E <= 3, |w| <= 2, the invariant) sup |E'| = 0.5 * 4 + 2 = 4 at w = 2, u = -1 (the swing
# is braked hardest at full speed; the largest gain, 0.5 at w = 1, u = 1, is smaller).
cips: 1
name: pendulum-energy
summary: Energy of a damped pendulum under a bounded torque, drift derived from the dynamics.

space:
  coordinates: [E]
  units: {E: J/kg}

admissible:
  - E <= 3

dynamics:
  state: [cs, sn, w]
  inputs: {u: [-1, 1]}
  flow:
    cs: -w*sn
    sn: w*cs
    w: -9.81*sn - 0.5*w + u
  certificate:
    E: w**2/2 + 9.81*(1 - cs)
  operating:
    box: {cs: [-1, 1], sn: [-1, 1], w: [-2, 2]}
    invariant: [cs**2 + sn**2 == 1]

timing:
  sample_period: 0.05
  latency: 0.05

regeneration:
  reset: {E: 0}

window: 100
