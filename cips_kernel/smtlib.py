"""A tiny SMT-LIB2 reader and exact evaluator over the rationals, for the re-checker.

Solvers are trusted to answer unsat; a sat answer or a recorded counterexample need not be
trusted at all: substituting the values into the formula and evaluating it with
`fractions.Fraction` decides it exactly. This reads the fragment cips-verify writes (QF_NRA:
declare-fun/declare-const of Real constants, assert, let, and/or/not/=>/ite, = distinct <= >=
< >, + - * /, numerals and decimals) and refuses anything else, so an unexpected construct is
an error, never a silent pass.

This module imports nothing from cips_verify.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from fractions import Fraction

Term = str | Fraction | tuple["Term", ...]  # a symbol, a constant, or (head, *arguments)
Value = bool | Fraction  # what a term evaluates to: a formula's truth or a number
Env = Mapping[str, Value]

_TOKEN = re.compile(r"\s+|;[^\n]*|\(|\)|\|[^|]*\||\"(?:[^\"]|\"\")*\"|[^\s()|\";]+")
_NUMBER = re.compile(r"[0-9]+(\.[0-9]+)?")


class SmtError(ValueError):
    """The text is outside the fragment, or a value cannot be computed exactly."""


@dataclass(frozen=True, slots=True)
class Script:
    constants: tuple[str, ...]  # declared Real constants, in declaration order
    assertions: tuple[Term, ...]


def _tokens(text: str) -> list[str]:
    out, pos = [], 0
    while pos < len(text):
        match = _TOKEN.match(text, pos)
        if match is None:
            raise SmtError(f"unreadable SMT-LIB2 text at offset {pos}")
        token = match.group()
        pos = match.end()
        if not token.isspace() and not token.startswith(";"):
            out.append(token)
    return out


def _read(tokens: list[str], at: int) -> tuple[Term, int]:
    token = tokens[at]
    if token == ")":
        raise SmtError("unbalanced ')' in SMT-LIB2 text")
    if token != "(":
        if _NUMBER.fullmatch(token):
            return Fraction(token), at + 1
        return token.strip("|"), at + 1
    items, at = [], at + 1
    while at < len(tokens) and tokens[at] != ")":
        item, at = _read(tokens, at)
        items.append(item)
    if at >= len(tokens):
        raise SmtError("unbalanced '(' in SMT-LIB2 text")
    return tuple(items), at + 1


def parse(text: str) -> Script:
    tokens, at = _tokens(text), 0
    constants: list[str] = []
    assertions: list[Term] = []
    while at < len(tokens):
        command, at = _read(tokens, at)
        if not isinstance(command, tuple) or not command:
            raise SmtError(f"expected a command, got {command!r}")
        head = command[0]
        if (
            head == "declare-fun"
            and len(command) == 4
            and command[2] == ()
            and command[3] == "Real"
            and isinstance(command[1], str)
        ):
            constants.append(command[1])
        elif head == "declare-const" and len(command) == 3 and command[2] == "Real" and isinstance(command[1], str):
            constants.append(command[1])
        elif head == "assert" and len(command) == 2:
            assertions.append(command[1])
        elif head not in ("set-info", "set-logic", "set-option", "check-sat", "exit"):
            raise SmtError(f"the command '{head}' is outside the fragment cips-verify writes")
    return Script(tuple(constants), tuple(assertions))


def holds(script: Script, values: dict[str, Fraction]) -> bool:
    """Do all assertions evaluate to true under `values` (one for every declared constant)?"""
    missing = [c for c in script.constants if c not in values]
    if missing:
        raise SmtError(f"no value for {', '.join(missing)}")
    return all(_bool(a, dict(values)) for a in script.assertions)


def _bool(term: Term, env: Env) -> bool:
    value = _eval(term, env)
    if not isinstance(value, bool):
        raise SmtError(f"expected a formula, got the number {value}")
    return value


def _num(term: Term, env: Env) -> Fraction:
    value = _eval(term, env)
    if isinstance(value, bool):
        raise SmtError("expected a number, got a formula")
    return value


def _chain(op: Callable[[Fraction, Fraction], bool], args: tuple[Term, ...], env: Env) -> bool:
    values = [_num(a, env) for a in args]
    return all(op(a, b) for a, b in zip(values, values[1:]))


_COMPARE = {"<=": Fraction.__le__, ">=": Fraction.__ge__, "<": Fraction.__lt__, ">": Fraction.__gt__}


def _eval(term: Term, env: Env) -> Value:
    if isinstance(term, Fraction):
        return term
    if isinstance(term, str):
        if term in ("true", "false"):
            return term == "true"
        if term not in env:
            raise SmtError(f"unknown symbol '{term}'")
        return env[term]
    head, args = term[0], term[1:]
    if head == "let" and isinstance(args[0], tuple):
        inner = dict(env)
        for binding in args[0]:
            match binding:
                case (str() as name, bound):
                    inner[name] = _eval(bound, env)  # let binds in parallel
                case _:
                    raise SmtError(f"the let binding {binding!r} is not (symbol term)")
        return _eval(args[1], inner)
    if head == "and":
        return all(_bool(a, env) for a in args)
    if head == "or":
        return any(_bool(a, env) for a in args)
    if head == "not" and len(args) == 1:
        return not _bool(args[0], env)
    if head == "=>":
        *premises, conclusion = args
        return not all(_bool(p, env) for p in premises) or _bool(conclusion, env)
    if head == "ite" and len(args) == 3:
        return _eval(args[1] if _bool(args[0], env) else args[2], env)
    if head == "=":
        items = [_eval(a, env) for a in args]
        return all(a == b for a, b in zip(items, items[1:]))
    if head == "distinct":
        items = [_eval(a, env) for a in args]
        return len(set(items)) == len(items)
    if isinstance(head, str) and head in _COMPARE:
        return _chain(_COMPARE[head], args, env)
    if head == "+":
        return sum((_num(a, env) for a in args), Fraction(0))
    if head == "-":
        values = [_num(a, env) for a in args]
        return -values[0] if len(values) == 1 else values[0] - sum(values[1:], Fraction(0))
    if head == "*":
        product = Fraction(1)
        for a in args:
            product *= _num(a, env)
        return product
    if head == "/":
        values = [_num(a, env) for a in args]
        if any(v == 0 for v in values[1:]):
            raise SmtError("division by zero has no exact value in SMT-LIB2")
        quotient = values[0]
        for v in values[1:]:
            quotient /= v
        return quotient
    raise SmtError(f"the operator '{head}' is outside the fragment cips-verify writes")


def literal(value: Fraction) -> str:
    """A rational as an SMT-LIB2 Real term that z3 and cvc5 both read."""
    magnitude = f"{abs(value.numerator)}.0" if value.denominator == 1 else f"(/ {abs(value.numerator)}.0 {value.denominator}.0)"
    return f"(- {magnitude})" if value < 0 else magnitude
