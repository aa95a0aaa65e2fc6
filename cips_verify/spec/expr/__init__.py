"""A whitelisting parser for the expressions of a spec: text -> sympy, numbers kept exact.

Why our own parser: `sympify` and `parse_expr` call `eval`, so a spec containing
`__import__('os').system(...)` would run it, and they read `5.55` as a float. Here a tokenizer
knows numbers, names, `+ - * / **`, parentheses, commas and the comparisons; a
recursive-descent parser builds sympy objects directly from that grammar.

Everything else is refused with the column of the offending character. Limits keep any input
cheap (no RecursionError, no billion-digit integers): length, nesting depth, literal size,
exponents, a bound on the polynomial degree and on the digits of constant powers.

    tokens.py       text -> tokens, exact number literals, where an offset is in the file
    parser.py       tokens -> sympy (`parse_expression`), the grammar and its guards
    constraints.py  closed polynomial constraints (`parse_constraint`)
"""

from .constraints import parse_constraint
from .parser import (
    FUNCTIONS,
    MAX_CONSTANT_BITS,
    MAX_DEGREE,
    MAX_DEPTH,
    MAX_EXPONENT,
    MAX_MINMAX_ARGS,
    parse_expression,
)
from .tokens import (
    MAX_LENGTH,
    MAX_MAGNITUDE,
    MAX_SIGNIFICANT_DIGITS,
    MIN_MAGNITUDE,
    RELATIONS,
    Token,
    number_value,
    tokenize,
)

__all__ = [
    "FUNCTIONS",
    "MAX_CONSTANT_BITS",
    "MAX_DEGREE",
    "MAX_DEPTH",
    "MAX_EXPONENT",
    "MAX_LENGTH",
    "MAX_MAGNITUDE",
    "MAX_MINMAX_ARGS",
    "MAX_SIGNIFICANT_DIGITS",
    "MIN_MAGNITUDE",
    "RELATIONS",
    "Token",
    "number_value",
    "parse_constraint",
    "parse_expression",
    "tokenize",
]
