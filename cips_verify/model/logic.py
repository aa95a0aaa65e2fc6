"""Conjunctions and disjunctions built as written, without sympy's evaluation (for speed).

sympy.And and sympy.Or put every relational argument in canonical form (to find a comparison
beside its negation) and sort their arguments. At a 1024-facet polygon that was most of a
`check`: every query conjoins a point's domain, a region and a ball. The formulas here denote
the same sets; they only skip that simplification, and a query's text follows the order its
obligation wrote the parts in.
"""

from __future__ import annotations

import sympy


def conjunction(*parts: sympy.Basic | bool) -> sympy.Boolean:
    """The conjunction of `parts`, in the order given, without sympy.And's evaluation.

    The same set as sympy.And: nested conjunctions are flattened, `true` parts dropped,
    repeats kept once, a `false` part makes the whole false, none is true and one is itself.
    """
    return _connective(sympy.And, parts)


def disjunction(*parts: sympy.Basic | bool) -> sympy.Boolean:
    """The disjunction of `parts`, in order, as `conjunction` builds a conjunction."""
    return _connective(sympy.Or, parts)


def _connective(kind: type[sympy.Basic], parts) -> sympy.Boolean:
    absorbing, neutral = (sympy.false, sympy.true) if kind is sympy.And else (sympy.true, sympy.false)
    flat: dict[sympy.Basic, None] = {}
    for part in parts:
        if isinstance(part, bool):  # a Python truth value from a comparison of plain numbers
            part = sympy.true if part else sympy.false
        if part == absorbing:
            return absorbing
        if part == neutral:
            continue
        for arg in part.args if part.func is kind else (part,):
            flat[arg] = None
    if not flat:
        return neutral
    if len(flat) == 1:
        return next(iter(flat))
    made = sympy.Basic.__new__(kind, *flat)
    made._argset = frozenset(flat)  # what sympy's own lattice operations keep beside their arguments
    return made
