"""Stochastic drift: a Brownian source beside the adversarial deterministic drift, and the
chance-constrained quantities it gives (correction E4, docs/corrections/e4.md).

Every probability here is a pathwise one (the probability that the path leaves A anywhere on
[0, t]), never the pointwise tube of the paper's Def 4.2, and every inequality between a
probability and the risk is decided with interval arithmetic at a rational point: floats only
choose where to look.

    gauss.py     enclosures of the Gaussian tail Q(z) and Mills ratio R(z) (mpmath's iv)
    passage.py   P(sup_{s<=t} (mu s + sigma W_s) >= a), the first-passage law, enclosed
    laws.py      the exit laws: a polyhedron's faces (union bound), a euclidean ball (Doob)
    linear.py    a model -> its law, or the reason it is outside the bounded class
    envelope.py  the chance quantities: tau*, the robust radius, the time to leave R, on a grid
    model.py     a model's chance quantities, cached, and as the `Quantities` reports show
"""
