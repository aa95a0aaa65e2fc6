"""The quantities stage: from the model to the exact numbers the obligations then prove.

    derive.py      every quantity of a spec: radii, robust region, tau*, tau_dt, trigger times
    horizon.py     exact first-crossing times, the arithmetic behind every horizon
    reset_sets.py  horizons from a reset set (the worst reset decides)
    sos.py         horizons of constraints without an exact rule, bracketed from SOS evidence

Nothing here is reported as verified on its own: `obligations` proves each number.
"""
