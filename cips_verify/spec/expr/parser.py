"""Tokens -> sympy, by recursive descent over the grammar

    expr    := term (('+' | '-') term)*
    term    := unary (('*' | '/') unary)*
    unary   := ('+' | '-') unary | power
    power   := primary ('**' unary)?          # right-associative, binds tighter than unary -
    primary := NUMBER | NAME | FUNC '(' expr (',' expr)* ')' | '(' expr ')'

Each step builds the sympy object directly (no string is ever handed to sympy) and is guarded:
nesting depth, exponents, a bound on the polynomial degree and on the digits of constant powers.
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from dataclasses import dataclass
from fractions import Fraction

import sympy

from ...foundation.errors import Location, SpecError
from ...foundation.numbers import decimal, is_terminating
from .tokens import RELATIONS, Token, _origin, _Origin, _quote, number_value, tokenize

MAX_DEPTH = 50  # nesting of parentheses, calls, unary signs and powers
MAX_EXPONENT = 64
MAX_DEGREE = 64  # polynomial degree bound (irrational constants count as degree 1)
MAX_CONSTANT_BITS = 4096  # numerator/denominator size of a constant power such as 2**64
MAX_MINMAX_ARGS = 16  # sympy's Max/Min compare their arguments pairwise

FUNCTIONS = ("sqrt", "abs", "max", "min")


@dataclass(frozen=True, slots=True)
class _Value:
    """A parsed subexpression with a bound on its degree (to refuse `(x**64)**64`)."""

    expr: sympy.Expr
    degree: int

    @property
    def constant(self) -> bool:
        return not self.expr.free_symbols


def parse_expression(
    text: str,
    variables: Mapping[str, sympy.Symbol],
    *,
    location: Location | None,
    path: str,
    polynomial: bool,
    exact_columns: bool = True,
) -> sympy.Expr:
    """Parse `text` into a sympy expression over `variables`, or raise SpecError.

    `location` is where `text[0]` is in the file; with `exact_columns` an error points at the
    offending character (`location.column + offset`), otherwise at `location` itself. With
    `polynomial`, sqrt/abs/max/min may only be applied to constants.
    """
    origin = _origin(text, location, path, exact_columns)
    tokens = tokenize(text, origin)
    parser = _Parser(tokens, text, variables, polynomial, origin)
    value = parser.parse_all()
    return value.expr


def _short(value: object, limit: int = 40) -> str:
    """A value for a message: huge numbers and formulas cut to a readable length."""
    text = str(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


class _Parser:
    """Recursive descent over a token list; every method returns a `_Value`."""

    def __init__(
        self,
        tokens: list[Token],
        text: str,
        variables: Mapping[str, sympy.Symbol],
        polynomial: bool,
        origin: _Origin,
    ) -> None:
        self.tokens = tokens
        self.text = text
        self.variables = variables
        self.polynomial = polynomial
        self.origin = origin
        self.index = 0
        self.depth = 0

    # -- helpers -------------------------------------------------------------------------------

    @property
    def current(self) -> Token:
        return self.tokens[self.index]

    def advance(self) -> Token:
        token = self.tokens[self.index]
        if token.kind != "end":
            self.index += 1
        return token

    def at_op(self, *ops: str) -> bool:
        return self.current.kind == "op" and self.current.text in ops

    def error(self, message: str, token: Token, hint: str | None = None) -> SpecError:
        return self.origin.error(message, token.offset, hint)

    def enter(self, token: Token) -> None:
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise self.error(
                f"the expression is nested more than {MAX_DEPTH} levels deep",
                token,
                "Simplify it or split it into several constraints.",
            )

    # -- grammar -------------------------------------------------------------------------------

    def parse_all(self, side: str | None = None, op: str | None = None) -> _Value:
        if self.current.kind == "end":
            if side is not None:
                where = "before" if side == "left" else "after"
                raise self.error(
                    f"nothing {where} {op!r} in {_quote(self.text)}",
                    self.current,
                    "Write an expression on both sides, e.g. 'gap >= 3'.",
                )
            raise self.error("the expression is empty", self.current, "Write a number or a formula.")
        value = self.expr()
        token = self.current
        if token.kind != "end":
            raise self._trailing(token)
        return self._finish(value)

    def _trailing(self, token: Token) -> SpecError:
        previous = self.tokens[self.index - 1]  # parse_all consumed at least one token
        if token.kind == "op" and token.text == ")":
            return self.error(f"unmatched ')' in {_quote(self.text)}", token, "Remove it.")
        if token.kind == "op" and token.text in RELATIONS:
            return self.error(
                f"a comparison {token.text!r} is not allowed here; a value is expected",
                token,
                "Write an expression without '<=', '>=' or '=='.",
            )
        hint = "Add an operator between them."
        seconds = None if token.text in self.variables else _seconds(previous, token)
        if seconds is not None:
            hint = f"Times are plain numbers of seconds: write '{seconds}' for {previous.text} {token.text}."
        elif token.kind in ("number", "name") or token.text == "(":
            hint = f"For a product write '{previous.text}*{token.text}'."
        return self.error(
            f"unexpected {token.text!r} after {previous.text!r}; an operator is missing",
            token,
            hint,
        )

    def expr(self) -> _Value:
        start = self.current
        self.enter(start)
        value = self.term()
        while self.at_op("+", "-"):
            op = self.advance()
            right = self.term()
            expr = value.expr + right.expr if op.text == "+" else value.expr - right.expr
            value = self._checked(_Value(expr, max(value.degree, right.degree)), op)
        self.depth -= 1
        return value

    def term(self) -> _Value:
        value = self.unary()
        while self.at_op("*", "/"):
            op = self.advance()
            right = self.unary()
            if op.text == "*":
                value = self._checked(_Value(value.expr * right.expr, value.degree + right.degree), op)
            else:
                value = self._divide(value, right, op)
        return value

    def unary(self) -> _Value:
        if self.at_op("+", "-"):
            op = self.advance()
            self.enter(op)
            operand = self.unary()
            self.depth -= 1
            return operand if op.text == "+" else _Value(-operand.expr, operand.degree)
        return self.power()

    def power(self) -> _Value:
        base = self.primary()
        if not self.at_op("**"):
            return base
        op = self.advance()
        self.enter(op)
        exponent = self.unary()
        self.depth -= 1
        return self._power(base, exponent, op)

    def primary(self) -> _Value:
        token = self.current
        if token.kind == "number":
            self.advance()
            return _Value(sympy.Rational(number_value(token.text, self.origin, token.offset)), 0)
        if token.kind == "name":
            self.advance()
            if self.at_op("("):
                return self.call(token)
            return self.name(token)
        if self.at_op("("):
            self.advance()
            value = self.expr()
            self.expect_close(token)
            return value
        if token.kind == "end":
            raise self.error(
                f"{_quote(self.text)} ends where a number, a name or '(' is expected",
                token,
                "Complete the expression.",
            )
        if token.text in RELATIONS:
            raise self.error(
                f"a comparison {token.text!r} is not allowed here; a value is expected",
                token,
                "Write a number, a name or '(' here.",
            )
        raise self.error(
            f"unexpected {token.text!r}; a number, a name or '(' is expected here",
            token,
            "Check for a doubled operator or a missing operand.",
        )

    def expect_close(self, opening: Token) -> None:
        if self.at_op(")"):
            self.advance()
            return
        hint = (
            "Close the parenthesis. If the expression is inside a YAML flow list or mapping "
            '([...] or {...}) and contains a comma, quote it, e.g. "max(a, b)".'
        )
        if self.current.kind == "end":
            raise self.error(f"this '(' in {_quote(self.text)} is never closed", opening, hint)
        raise self.error(f"expected ')' or an operator, found {self.current.text!r}", self.current, hint)

    def name(self, token: Token) -> _Value:
        if token.text in self.variables:
            return _Value(self.variables[token.text], 1)
        if token.text in FUNCTIONS:
            raise self.error(
                f"{token.text!r} is a function; call it with parentheses",
                token,
                f"Write e.g. '{token.text}(x)'.",
            )
        raise self.error(self._unknown_message(token.text), token, self._unknown_hint(token.text))

    def _unknown_message(self, name: str) -> str:
        if name == "s":
            return "'s' (the time since the last reset) is only allowed in trajectories"
        if name == "h":
            return "'h' (the elapsed time of a modulus of continuity) is only allowed in drift moduli"
        return f"unknown name {name!r}"

    def _unknown_hint(self, name: str) -> str:
        allowed = sorted(self.variables)
        matches = difflib.get_close_matches(name, allowed + list(FUNCTIONS), n=3, cutoff=0.6)
        parts = []
        if matches:
            parts.append("Did you mean " + " or ".join(repr(m) for m in matches) + "?")
        if allowed:
            parts.append("Names allowed here: " + ", ".join(allowed) + ".")
        else:
            parts.append("Only numbers are allowed here, no names.")
        parts.append("Functions: sqrt, abs, max, min.")
        return " ".join(parts)

    def call(self, name: Token) -> _Value:
        if name.text not in FUNCTIONS:
            if name.text in self.variables:
                raise self.error(
                    f"{name.text!r} is not a function",
                    name,
                    f"For a product write '{name.text}*(...)'.",
                )
            raise self.error(
                f"unknown function {name.text!r}",
                name,
                "The functions are sqrt, abs, max and min. " + self._unknown_hint(name.text),
            )
        opening = self.advance()  # '('
        self.enter(opening)
        args = [self.expr()]
        while self.at_op(","):
            self.advance()
            args.append(self.expr())
        self.expect_close(opening)
        self.depth -= 1
        return self._apply(name, args)

    # -- building sympy with guards ---------------------------------------------------------

    def _apply(self, name: Token, args: list[_Value]) -> _Value:
        fn = name.text
        count = len(args)
        if fn in ("sqrt", "abs") and count != 1:
            raise self.error(f"{fn} takes one argument, got {count}", name, f"Write '{fn}(x)'.")
        if fn in ("max", "min") and count < 2:
            raise self.error(f"{fn} takes at least two arguments, got {count}", name, f"Write '{fn}(a, b)'.")
        if self.polynomial and any(not a.constant for a in args):
            raise self.error(
                f"{fn}(...) of a coordinate is not allowed here: constraints must be polynomial in the coordinates",
                name,
                "Rewrite without sqrt/abs/max/min, e.g. 'abs(x) <= 1' as two constraints "
                "'x <= 1' and 'x >= -1', or square both sides of a sqrt.",
            )
        degree = max(a.degree for a in args)
        if fn == "sqrt":
            arg = args[0].expr
            if arg.is_negative:
                raise self.error(
                    f"sqrt of {_short(arg)} is not real: the argument is negative",
                    name,
                    "Take the square root of a non-negative quantity.",
                )
            if args[0].constant and arg.is_nonnegative is not True:
                raise self.error(
                    f"cannot decide that {_short(arg)} is non-negative",
                    name,
                    "Simplify the argument.",
                )
            root = sympy.sqrt(arg)
            return self._checked(_Value(root, 0 if root.is_Rational else max(degree, 1)), name)
        if fn == "abs":
            return self._checked(_Value(sympy.Abs(args[0].expr), degree), name)
        cls = sympy.Max if fn == "max" else sympy.Min
        leaves = sum(len(a.expr.args) if isinstance(a.expr, cls) else 1 for a in args)
        if leaves > MAX_MINMAX_ARGS:
            raise self.error(
                f"{fn} of {leaves} terms is more than the {MAX_MINMAX_ARGS} supported",
                name,
                "Simplify the expression.",
            )
        return self._checked(_Value(self._build(cls, [a.expr for a in args], name), degree), name)

    def _build(self, cls: type, exprs: list[sympy.Expr], where: Token) -> sympy.Expr:
        try:
            return cls(*exprs)
        except (ValueError, TypeError, ArithmeticError) as error:
            raise self.error(
                f"cannot form {where.text}(...): {error}",
                where,
                "The arguments must be real-valued expressions.",
            ) from None

    def _divide(self, left: _Value, right: _Value, op: Token) -> _Value:
        divisor = right.expr
        if not right.constant:
            raise self.error(
                f"division by an expression is not supported; divide by a number (the divisor here is {_short(divisor)})",
                op,
                "Multiply both sides out, or write the constant divisor, e.g. 'x/2'.",
            )
        if divisor.is_zero:
            raise self.error("division by zero", op, "Divide by a nonzero number.")
        if divisor.is_zero is None:
            raise self.error(
                f"cannot decide that the divisor {_short(divisor)} is nonzero",
                op,
                "Simplify the divisor.",
            )
        return self._checked(_Value(left.expr / divisor, left.degree + right.degree), op)

    def _power(self, base: _Value, exponent: _Value, op: Token) -> _Value:
        e = exponent.expr
        if not exponent.constant or not e.is_Rational:
            raise self.error(
                f"the exponent {_short(e)} is not a rational number",
                op,
                "Write a number exponent such as 'x**2'; for a square root write 'sqrt(x)'.",
            )
        value = Fraction(int(e.p), int(e.q))
        if abs(value) > MAX_EXPONENT:
            raise self.error(
                f"the exponent {_short(value)} is larger than {MAX_EXPONENT} in absolute value",
                op,
                "Spec formulas need small exponents; rescale or simplify.",
            )
        b = base.expr
        if not base.constant:
            if value.denominator != 1 or value < 0:
                raise self.error(
                    f"the exponent of an expression with names must be an integer from 0 to {MAX_EXPONENT}, not {_short(value)}",
                    op,
                    "For a square root write 'sqrt(x)'; a negative exponent would divide by an "
                    "expression, which is not supported.",
                )
            return self._checked(_Value(b ** int(value), base.degree * int(value)), op)
        if value < 0 and b.is_zero:
            raise self.error("division by zero: 0 to a negative power", op, "Use a nonzero base.")
        if value < 0 and b.is_zero is None:
            raise self.error(f"cannot decide that {_short(b)} is nonzero", op, "Simplify the base.")
        if value.denominator != 1:
            if b.is_negative:
                raise self.error(
                    f"{_short(b)} to the power {value} is not a real number",
                    op,
                    "Use a non-negative base.",
                )
            if b.is_nonnegative is not True:
                raise self.error(f"cannot decide that {_short(b)} is non-negative", op, "Simplify the base.")
        if b.is_Rational:
            bits = max(int(b.p).bit_length(), int(b.q).bit_length()) * abs(value)
            if bits > MAX_CONSTANT_BITS:
                raise self.error(
                    f"{_short(b)}**{value} is an absurdly large number",
                    op,
                    "Use a unit that keeps numbers between 1e-15 and 1e15.",
                )
        result = b ** sympy.Rational(value.numerator, value.denominator)
        degree = 0 if result.is_Rational else max(base.degree, 1) * max(1, abs(value.numerator))
        return self._checked(_Value(result, degree), op)

    def _checked(self, value: _Value, where: Token) -> _Value:
        if value.degree > MAX_DEGREE:
            raise self.error(
                f"the expression has degree above {MAX_DEGREE}",
                where,
                "Spec formulas are low-degree polynomials; simplify it.",
            )
        return value

    def _finish(self, value: _Value) -> _Value:
        expr = value.expr
        if expr.has(sympy.zoo, sympy.oo, -sympy.oo, sympy.nan, sympy.I):
            raise self.origin.error(f"{_quote(self.text)} is not a finite real value", 0, "Check the formula.")
        return value


# a time unit written after a number (`500 ms`): its length in seconds
TIME_UNITS = {
    "s": Fraction(1),
    "sec": Fraction(1),
    "ms": Fraction(1, 1000),
    "us": Fraction(1, 10**6),
    "min": Fraction(60),
    "h": Fraction(3600),
}


def _seconds(number: Token, unit: Token) -> str | None:
    """`500` then `ms` -> '0.5': the plain number of seconds a user meant, or None."""
    if number.kind != "number" or unit.kind != "name" or unit.text not in TIME_UNITS:
        return None
    value = sympy.Rational(Fraction(number.text) * TIME_UNITS[unit.text])
    return decimal(value) if is_terminating(value) else str(value)
