"""`cips-verify simulate`: the runtime engine of Alg 2 (with correction E2), the paper's scheduling
policies and scenarios, and Table-1-shaped results.

    harness  spec -> model, exact quantities, policies, one clock, runs
    engine   the engine core `requests(...)` and the closed loop `run(...)`
    policies periodic, heuristic, self-triggered, canonical, as published
    scenarios worst case, adversary, trajectory (the UAV envelope), random, V2V braking
    safety   clearance, violations and float ties of a run
    table    results as text, Markdown and JSON;  plots  figures (matplotlib, optional)
    clock, arith, rationals, geometry   exact ticks, the two number kinds, bulk rationals, where a state is
    replay, trace   a refutation's trace through the engine; a recorded certificate trace
    progress a progress bar for long sweeps

Under Brownian noise (`simulate --monte-carlo`), the chance quantities against the paths:

    chance       the runs (open loop, closed loop, the exact law) and their verdict
    chance_case  the worst case the chance proof assumes, in doubles
    monte_carlo  seeded, vectorised paths of that worst case;  bridge  crossings between grid points
    binomial     Clopper-Pearson bounds;  chance_plot  the figure

A simulation is evidence, not a proof: `cips-verify check` proves. The default exact mode is
exact so that what it shows at a boundary is what the mathematics says there.
"""
