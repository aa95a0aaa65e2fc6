"""SOS under-approximation of eroded sets, with exact certificates.

    certificate.py  the certificate as data (exact Gram matrices, monomial bases) and JSON
    verify.py       the exact checker: rational polynomial identity + exact PSD (trusted, small)
    identity.py     exact identity certificates for balls and halfspaces in any dimension
    basis.py        monomial bases: degree pruning, Newton polytope, sign-flip parity blocks
    symmetry.py     which sign flips the set has (detected, never assumed)
    problem.py      one eroded constraint as an SOS program in scaled variables
    ball.py         the ball-containment program of the distance brackets, with the same blocks
    blocks.py       the block SDP handed to Clarabel, and its memory estimate before it is built
    sdp.py          the SDP in cvxpy (CLARABEL, SCS as fallback): the numeric candidate
    rounding.py     rationals, exact projection onto the identity, exact PSD, back-off
    inner.py        the driver: a certified inner set {x in X : q(x) >= 0} or the reason none
    volume.py       Monte Carlo volume ratio against the exact eroded set (casadi oracle)
    plot.py         2-D pictures (matplotlib, lazily)

Nothing here imports cvxpy or casadi at module import: `sdp.py` and `volume.py` import them
inside their functions, so `check` on a spec without SOS pieces never loads them (start-up time).
"""
