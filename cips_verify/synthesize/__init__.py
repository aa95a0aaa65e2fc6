"""`cips-verify synthesize`: the values of one parameter for which every obligation proves.

structure.py  where the verdict can change as dt, latency or a Lipschitz constant moves
proving.py    the proving set as exact intervals, each piece decided by `check`
search.py     one value checked (`trial`); the bisection fallback: a proving value only
cli.py        the subcommand: text or JSON, the spec written with the value, --sweep and --plot
"""

from .proving import Interval, ProvingSet, proving_set
from .search import PARAMETERS, ProvingValue, a_proving_value

__all__ = ["PARAMETERS", "Interval", "ProvingSet", "ProvingValue", "a_proving_value", "proving_set"]
