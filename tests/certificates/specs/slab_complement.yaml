# A slab complement: x**2 >= 1 in 2-D is x <= -1 or x >= 1 (y free), a quadric that factors into
# two parallel faces. Outside, it erodes exactly to -(x - 1 - r)(x + 1 + r) >= 0 with r = L (dt +
# L_reg) = 0.2 here: the robust region is |x| >= 1.2. From (3, 0) the met face x = 1 is 2 away:
# tau* = 2, the share 1.8 away: tau_dt = 1.9 (the first sample with 1.9 > 1.8), trigger 1.9.
cips: 1
name: slab-complement
space:
  coordinates: [x, y]
admissible: [x**2 >= 1]
drift: {lipschitz: 1}
timing: {sample_period: 0.1, latency: 0.1}
regeneration:
  reset: {x: 3, y: 0}
window: 20
