"""Text -> tokens: numbers, names, `+ - * / **`, parentheses, commas and the comparisons.

A number literal becomes an exact `Fraction` (`5.55` is 111/20, never a float), within limits
on its digits and magnitude. `_Origin` turns an offset in the text into a file location, so
every error points at the offending character.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

from ...foundation.errors import Location, SpecError

MAX_LENGTH = 2000  # characters of one expression
MAX_SIGNIFICANT_DIGITS = 40
MAX_MAGNITUDE = Fraction(10**15)
MIN_MAGNITUDE = Fraction(1, 10**15)

RELATIONS = ("<=", ">=", "==", "<", ">", "!=", "=")

_TOKEN = re.compile(
    r"(?P<space>[ \t\r\n]+)"
    r"|(?P<number>(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?)"
    r"|(?P<name>[A-Za-z_][A-Za-z0-9_]*)"
    r"|(?P<op>\*\*|<=|>=|==|!=|[-+*/(),<>=])"
)
_CHARACTER_HINTS = {
    "^": "Write powers with '**', e.g. 'x**2'.",
    "'": "Quotes are not part of an expression; write numbers and names only.",
    '"': "Quotes are not part of an expression; write numbers and names only.",
    "[": "Use parentheses '(' ')' for grouping.",
    "]": "Use parentheses '(' ')' for grouping.",
    "{": "Use parentheses '(' ')' for grouping.",
    "}": "Use parentheses '(' ')' for grouping.",
    ".": "Attribute access is not part of an expression; a decimal needs a digit, e.g. '0.5'.",
    "\u2212": "Use the ASCII minus '-'.",
    "\u2264": "Write '<='.",
    "\u2265": "Write '>='.",
    "\u00d7": "Write '*' for multiplication.",
    "\u00b7": "Write '*' for multiplication.",
    "%": "Write the fraction, e.g. '0.05' for 5%.",
}


@dataclass(frozen=True, slots=True)
class Token:
    kind: str  # "number", "name", "op", "end"
    text: str
    offset: int


@dataclass(frozen=True, slots=True)
class _Origin:
    """Maps an offset in the text to a file location, for error messages."""

    location: Location | None
    exact: bool  # the text is a verbatim single-line copy of the file starting at `location`
    path: str

    def at(self, offset: int) -> Location | None:
        if self.location is None or not self.exact:
            return self.location
        return Location(self.location.file, self.location.line, self.location.column + offset)

    def error(self, message: str, offset: int, hint: str | None = None) -> SpecError:
        return SpecError(message, self.at(offset), self.path or None, hint)


def _origin(text: object, location: Location | None, path: str, exact: bool) -> _Origin:
    origin = _Origin(location, exact and isinstance(text, str) and "\n" not in text, path)
    if not isinstance(text, str):
        raise origin.error(f"expected an expression as text, got {type(text).__name__}", 0)
    if len(text) > MAX_LENGTH:
        raise origin.error(
            f"the expression is {len(text)} characters long, more than {MAX_LENGTH}",
            0,
            "Simplify it; spec expressions are short formulas.",
        )
    return origin


def _quote(text: str, limit: int = 60) -> str:
    """Quote what was written for a message, cut if it is very long."""
    text = text.strip()
    return repr(text if len(text) <= limit else text[: limit - 3] + "...")


# YAML's special floats (YAML 1.1 and 1.2): `.nan`, `.inf`, `-.inf` and their capitalisations
_YAML_SPECIAL = re.compile(r"\s*[-+]?\.(?:(?P<inf>inf|Inf|INF)|nan|NaN|NAN)\s*")


def tokenize(text: str, origin: _Origin) -> list[Token]:
    """Split `text` into tokens, refusing any character outside the grammar's alphabet."""
    special = _YAML_SPECIAL.fullmatch(text)
    if special:
        what = "infinity" if special.group("inf") else "not-a-number"
        raise origin.error(
            f"{_quote(text)} is YAML's {what}; every number in a spec is finite and exact",
            0,
            "Write a finite decimal or fraction, e.g. '8.5' or '1/30'.",
        )
    tokens: list[Token] = []
    position = 0
    while position < len(text):
        match = _TOKEN.match(text, position)
        if match is None:
            char = text[position]
            shown = repr(char) if char.isprintable() else f"U+{ord(char):04X}"
            raise origin.error(
                f"unexpected character {shown} in {_quote(text)}",
                position,
                _CHARACTER_HINTS.get(char, "Expressions use numbers, names, + - * / **, parentheses and commas."),
            )
        kind = match.lastgroup or ""
        if kind != "space":
            tokens.append(Token(kind, match.group(), position))
        position = match.end()
    tokens.append(Token("end", "", len(text)))
    return tokens


def number_value(literal: str, origin: _Origin, offset: int) -> Fraction:
    """The exact value of a decimal literal such as `5.55` or `2.5E2`, within sane limits."""
    mantissa, _, exponent_text = literal.lower().partition("e")
    whole, _, fraction = mantissa.partition(".")
    if len(exponent_text.lstrip("+-").lstrip("0")) > 4:
        raise origin.error(
            f"the number {_quote(literal)} has an absurd exponent",
            offset,
            "Use a unit that keeps numbers between 1e-15 and 1e15.",
        )
    digits = (whole + fraction).lstrip("0")
    if not digits:
        return Fraction(0)
    if len(digits.rstrip("0")) > MAX_SIGNIFICANT_DIGITS:
        raise origin.error(
            f"the number {_quote(literal)} has more than {MAX_SIGNIFICANT_DIGITS} significant digits",
            offset,
            "Round it; no measured quantity is known that precisely.",
        )
    exponent = int(exponent_text) if exponent_text else 0
    order = len(digits) - 1 - len(fraction) + exponent  # floor(log10(value))
    if order > 16 or order < -17:
        value = None
    else:
        value = Fraction(int(whole + fraction)) * Fraction(10) ** (exponent - len(fraction))
    if value is None or value > MAX_MAGNITUDE or value < MIN_MAGNITUDE:
        size = "large (above 1e15)" if order > 0 else "small (below 1e-15)"
        raise origin.error(
            f"the number {_quote(literal)} is too {size}",
            offset,
            "Use a unit that keeps numbers between 1e-15 and 1e15.",
        )
    return value
