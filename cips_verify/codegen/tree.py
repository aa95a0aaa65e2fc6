"""The evaluation tree of a form: the exact order of float operations the C code performs.

The margin proof is for one fixed evaluation order, so the tree is built once and both the
printer and the error analysis read it: what is proved is what is printed. Coefficients are
integers (forms.py) and print as exact literals; a centre z_i that is not a float becomes the
nearest float, and the analysis charges its rounding to the result.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Literal as Kind

import sympy

from .algebraic import round_exact
from .floats import FloatFormat
from .forms import Form, Term


@dataclass(frozen=True, slots=True)
class Input:
    """The float argument x_i, taken as exact."""

    index: int


@dataclass(frozen=True, slots=True)
class Literal:
    """A constant: its exact value and the float literal the C code writes for it."""

    exact: sympy.Expr
    value: Fraction


@dataclass(frozen=True, slots=True)
class Shifted:
    """t_i = x_i - z_i, computed once into a local and reused by every term that reads it."""

    index: int
    center: Literal


@dataclass(frozen=True, slots=True)
class Op:
    op: Kind["+", "-", "*"]
    left: "Node"
    right: "Node"


Node = Input | Literal | Shifted | Op


def literal(value: sympy.Expr, fmt: FloatFormat) -> Literal:
    return Literal(value, round_exact(value, fmt, "nearest"))


def build(form: Form, fmt: FloatFormat) -> Node:
    """V(x - z) summed left to right, positive terms first (forms.py orders them)."""
    leaves: dict[int, Node] = {}
    for i in form.variables:
        z = form.centers[i]
        leaves[i] = Input(i) if z == 0 else Shifted(i, literal(z, fmt))

    def term(t: Term) -> Node:
        first, *rest = [leaves[v] for v in t.variables]
        node = first
        for factor in rest:
            node = Op("*", node, factor)
        size = abs(t.coefficient)
        return node if size == 1 else Op("*", literal(sympy.Integer(size), fmt), node)

    first, *rest = form.terms
    tree = term(first)
    for t in rest:
        tree = Op("+" if t.coefficient > 0 else "-", tree, term(t))
    return tree


def shifts(node: Node) -> tuple[Shifted, ...]:
    """The locals a tree reads, in first-use order, each once."""
    found: list[Shifted] = []

    def walk(n: Node) -> None:
        if isinstance(n, Shifted) and n not in found:
            found.append(n)
        elif isinstance(n, Op):
            walk(n.left)
            walk(n.right)

    walk(node)
    return tuple(found)
