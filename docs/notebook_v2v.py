# %% [markdown]
# # The V2V platoon, from a notebook
#
# The paper's first case study through the Python API alone (docs/reference/api.md): the sound
# trigger threshold, the horizons, and the published 5.55 m threshold refuted with correction E1's
# trace. Each `# %%` cell runs in Jupyter (jupytext's percent format) or as a plain script:
# `python docs/notebook_v2v.py`.

# %%
from pathlib import Path

import cips_verify

SPECS = Path(__file__).resolve().parent.parent / "specs"

# %% [markdown]
# ## The sound spec: every obligation proved
# In Jupyter, `sound` on its own line shows the HTML report (obligations, quantities, figure).

# %%
sound = cips_verify.check(SPECS / "v2v_platoon.yaml")
print("verdict:", sound.verdict)
print("robust region:", ", ".join(sound.robust_region))
for key in ("erosion_radius", "tau_star", "tau_dt", "trigger_time"):
    q = sound.quantities[key]
    print(f"{key}: {q} (exact {q.exact}, nearest double {q.value!r})")

# %% [markdown]
# ## The published threshold: refuted, with a counterexample a person can check by hand

# %%
published = cips_verify.check(SPECS / "v2v_platoon_published.yaml")
print("published verdict:", published.verdict)
for obligation, counterexample in published.counterexamples.items():
    print(f"{obligation}: {counterexample}")

# %% [markdown]
# ## The runtime engine on the adversary: the canonical region holds, the published one is left

# %%
run = cips_verify.simulate(SPECS / "v2v_platoon_published.yaml", policies=["canonical", "published"])
print(run.text())
