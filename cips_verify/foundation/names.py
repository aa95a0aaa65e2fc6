"""Two namespaces that never meet: a spec's coordinates and the machine's own symbols.

A coordinate is data the user wrote; a displacement `u_x`, the blind time `delta`, a radius `r`
or a root `sqrt!0` are names this tool made up. If both were plain `sympy.Symbol`s with the
same name they would be the *same* symbol to sympy and the same constant to z3, and a claim
about the coordinate `u_x` would silently be a claim about the displacement of `x` (a false
PROVED). So the two are kept apart by construction, at both levels:

- in sympy, a coordinate is a `Coordinate`, a subclass of `Symbol`; sympy compares and hashes
  symbols by class as well as by name, so `Coordinate("u_x")` is never `Symbol("u_x")`;
- in SMT-LIB2 (the text sent to z3 and cvc5 and written into certificates), a coordinate `gap`
  is the constant `c!gap` and an internal symbol keeps its name. The spec grammar refuses `!`
  in a coordinate, so `c!...` is the only way a name reaches the solver from a spec, and no
  internal name may start with `c!` (`smt_name` refuses one that does). The prefix also keeps
  SMT-LIB's own words out of reach: a coordinate named `and`, `let` or `true` becomes `c!and`,
  a plain symbol no solver reads as an operator.
"""

from __future__ import annotations

import re

import sympy

from .errors import SolverError

COORDINATE_PREFIX = "c!"
_INTERNAL = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(![0-9]+)?")
# SMT-LIB 2.6 reserved words and the Core theory's function symbols: an internal name must not
# be one of these (a coordinate cannot be, because of its prefix).
SMT_WORDS = frozenset(
    "_ ! as let exists forall match par NUMERAL DECIMAL STRING BINARY HEXADECIMAL "
    "and or not xor => = distinct ite true false "
    "assert check-sat declare-const declare-fun define-fun push pop".split()
)


class Coordinate(sympy.Symbol):
    """A coordinate of the certificate space, as the spec names it (always real)."""

    __slots__ = ()

    def __new__(cls, name: str) -> "Coordinate":
        return super().__new__(cls, name, real=True)

    def __getnewargs_ex__(self):  # pickling (forked workers, --jobs) keeps the class
        return ((self.name,), {})


def smt_name(symbol: sympy.Symbol) -> str:
    """The SMT-LIB2 constant that stands for `symbol` in every query and certificate."""
    if isinstance(symbol, Coordinate):
        return COORDINATE_PREFIX + symbol.name
    if isinstance(symbol, sympy.Dummy):  # distinct to sympy, yet two of one name would be one constant
        raise SolverError(f"the sympy Dummy {symbol.name!r} reached the solver (a bug of ours)")
    name = symbol.name
    if name.startswith(COORDINATE_PREFIX) or name in SMT_WORDS or not _INTERNAL.fullmatch(name):
        raise SolverError(f"internal symbol {name!r} is outside the internal namespace (a bug of ours)")
    return name


def display_name(smt: str) -> str:
    """The name a person reads: `c!gap` is the coordinate gap."""
    return smt[len(COORDINATE_PREFIX) :] if smt.startswith(COORDINATE_PREFIX) else smt
