"""`cips-verify synthesize`: the parameters an engineer must choose, from the obligations.

    search.py  the extreme dt, latency, Lipschitz constant or threshold that still proves
    cli.py     the subcommand: text or JSON, the spec written with the value, --sweep and --plot
"""

from .search import PARAMETERS, Extreme, synthesize

__all__ = ["PARAMETERS", "Extreme", "synthesize"]
