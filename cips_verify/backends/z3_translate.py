"""sympy formulas -> z3 terms, exactly.

Numbers go to z3 as exact rationals ("111/20"), never floats. `sqrt(t)` becomes a fresh
variable a with a >= 0 and a*a = t, conjoined at the top of the (existential) query; that is
exact wherever t >= 0, which the definedness checks establish for every sqrt the user writes
(moduli at h >= 0, trajectories on [0, T]) and which holds for sqrt of positive constants.
max, min and abs become if-then-else terms.
"""

from __future__ import annotations

import sympy
import z3

from ..errors import SolverError
from ..names import smt_name


class Translator:
    def __init__(self, ctx: z3.Context | None = None) -> None:
        self.ctx = ctx
        self.variables: dict[str, z3.ArithRef] = {}
        self.side: list[z3.BoolRef] = []
        self._roots: dict[sympy.Expr, z3.ArithRef] = {}

    def var(self, symbol: sympy.Symbol) -> z3.ArithRef:
        name = smt_name(symbol)  # coordinates and internal symbols never share a z3 name
        if name not in self.variables:
            self.variables[name] = z3.Real(name, self.ctx)
        return self.variables[name]

    def formula(self, f: sympy.Basic) -> z3.BoolRef:
        """The query formula together with the side conditions of every sqrt it uses."""
        main = self.boolean(f)
        return z3.And(main, *self.side) if self.side else main

    def boolean(self, f: sympy.Basic) -> z3.BoolRef:
        if f is sympy.true:
            return z3.BoolVal(True, self.ctx)
        if f is sympy.false:
            return z3.BoolVal(False, self.ctx)
        if isinstance(f, sympy.And):
            return z3.And(*[self.boolean(a) for a in f.args])
        if isinstance(f, sympy.Or):
            return z3.Or(*[self.boolean(a) for a in f.args])
        if isinstance(f, sympy.Not):
            return z3.Not(self.boolean(f.args[0]))
        if isinstance(f, sympy.Implies):
            return z3.Implies(self.boolean(f.args[0]), self.boolean(f.args[1]))
        if isinstance(f, sympy.core.relational.Relational):
            lhs, rhs = self.term(f.lhs), self.term(f.rhs)
            ops = {
                sympy.GreaterThan: lambda a, b: a >= b,
                sympy.LessThan: lambda a, b: a <= b,
                sympy.StrictGreaterThan: lambda a, b: a > b,
                sympy.StrictLessThan: lambda a, b: a < b,
                sympy.Equality: lambda a, b: a == b,
                sympy.Unequality: lambda a, b: a != b,
            }
            return ops[type(f)](lhs, rhs)
        raise SolverError(f"cannot translate the formula {f!s} for z3")

    def term(self, e: sympy.Basic) -> z3.ArithRef:
        if isinstance(e, sympy.Symbol):
            return self.var(e)
        if isinstance(e, sympy.Rational):  # Integer is a Rational
            return z3.RealVal(f"{e.p}/{e.q}", self.ctx)
        if isinstance(e, sympy.Add):
            return z3.Sum(*[self.term(a) for a in e.args])
        if isinstance(e, sympy.Mul):
            return z3.Product(*[self.term(a) for a in e.args])
        if isinstance(e, sympy.Pow):
            return self._power(e)
        if isinstance(e, (sympy.Max, sympy.Min)):
            pick = (lambda a, b: a >= b) if isinstance(e, sympy.Max) else (lambda a, b: a <= b)
            terms = [self.term(a) for a in e.args]
            acc = terms[0]
            for t in terms[1:]:
                acc = z3.If(pick(acc, t), acc, t)
            return acc
        if isinstance(e, sympy.Abs):
            t = self.term(e.args[0])
            return z3.If(t >= 0, t, -t)
        raise SolverError(f"cannot translate the term {e!s} for z3")

    def _power(self, e: sympy.Pow) -> z3.ArithRef:
        base, exp = e.args
        if isinstance(exp, sympy.Integer):
            n = int(exp)
            if n >= 0:
                b = self.term(base)
                return z3.Product(*([b] * n)) if n > 0 else z3.RealVal(1, self.ctx)
            if not base.free_symbols:
                return 1 / self._power(sympy.Pow(base, -exp, evaluate=False))
        if isinstance(exp, sympy.Rational) and exp.q == 2:
            root = self._sqrt(base)
            n = int(exp.p)
            if n > 0:
                return z3.Product(*([root] * n))
            if not base.free_symbols:
                return 1 / z3.Product(*([root] * (-n)))
        raise SolverError(f"cannot translate the power {e!s} for z3")

    def _sqrt(self, base: sympy.Expr) -> z3.ArithRef:
        if base not in self._roots:
            root = z3.Real(f"sqrt!{len(self._roots)}", self.ctx)
            inner = self.term(base)
            self.side.extend([root >= 0, root * root == inner])
            self._roots[base] = root
        return self._roots[base]


def is_nonlinear(f: sympy.Basic) -> bool:
    """Does the formula need nonlinear real arithmetic (products of variables, sqrt of terms)?"""
    for node in sympy.preorder_traversal(f):
        if isinstance(node, sympy.Pow) and node.free_symbols:
            return True
        if isinstance(node, sympy.Pow) and not isinstance(node.exp, sympy.Integer):
            return True  # sqrt of a constant: an algebraic number
        if isinstance(node, sympy.Mul) and sum(1 for a in node.args if a.free_symbols) > 1:
            return True
    return False
