"""The located YAML tree -> a validated `Spec`: keys, types, ranges, exact numbers.

Each check says what is wrong, where (file:line:col and the dotted key path), why, and what to
write instead, because the person reading the message is an engineer with the file open, not a
developer with a traceback. Unknown keys get a "did you mean" since a misspelt optional key
(`takes_efect`) would otherwise be silently ignored and change the meaning of the spec.

Only the shape is checked here; properties that need the model (the weighted norm is positive
definite, the reset point is admissible, a modulus is a modulus) are checked by `model`.

    build.py        `build_spec`: the top-level keys, version, name, summary; each section in order
    nodes.py        shape checks shared by every section: mapping, list, value, allowed keys
    values.py       a YAML value as an exact number, an expression or a constraint (via `expr`)
    space.py        space: coordinates, units, norm, domain
    admissible.py   admissible: the constraints of A, each with an optional drift
    drift.py        drift: lipschitz, modulus or a combination of sources
    timing.py       timing (sample period, latency, takes_effect) and window
    regeneration.py regeneration.reset (a point or a set) and the trajectory after a reset
    claims.py       claims: robust region and trigger time
    sos.py          sos: degree and box of the SOS path
    dynamics.py     dynamics: state, bounded inputs and disturbances, polynomial flow, certificate, operating set

Names with a leading underscore are shared between these modules but are not part of the
package's interface, which is `build_spec` and the limits below.
"""

from .build import NAME_PATTERN, build_spec
from .drift import COMBINES, MAX_DRIFT_SOURCES
from .sos import SOS_DEGREES
from .space import COORDINATE_PATTERN, MAX_COORDINATES, NORMS
from .timing import TAKES_EFFECT

__all__ = [
    "COMBINES",
    "COORDINATE_PATTERN",
    "MAX_COORDINATES",
    "MAX_DRIFT_SOURCES",
    "NAME_PATTERN",
    "NORMS",
    "SOS_DEGREES",
    "TAKES_EFFECT",
    "build_spec",
]
