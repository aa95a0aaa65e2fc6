"""The whitelisting expression parser: exact numbers, the grammar, every refusal and its column."""

from __future__ import annotations

import ast
import builtins
import importlib
import inspect
from pathlib import Path

import pytest
import sympy

import cips_verify.spec.expr as expr_module
from cips_verify.foundation.errors import Location, SpecError
from cips_verify.spec import H, S, parse_constraint, parse_expression

GAP = sympy.Symbol("gap", real=True)
E = sympy.Symbol("e", real=True)
VARS = {"gap": GAP, "e": E}
LOC = Location("f.yaml", 7, 5)


def parse(text: str, variables=VARS, polynomial: bool = False, **kwargs) -> sympy.Expr:
    return parse_expression(text, variables, location=LOC, path="p", polynomial=polynomial, **kwargs)


def refused(text: str, variables=VARS, polynomial: bool = False, **kwargs) -> SpecError:
    with pytest.raises(SpecError) as info:
        parse(text, variables, polynomial, **kwargs)
    return info.value


def constraint(text: str, path: str = "admissible[0]"):
    return parse_constraint(text, VARS, location=LOC, path=path)


def constraint_refused(text: str, path: str = "admissible[0]") -> SpecError:
    with pytest.raises(SpecError) as info:
        constraint(text, path)
    return info.value


# -- exact numbers -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("5.55", sympy.Rational(111, 20)),
        ("0.1 + 0.2", sympy.Rational(3, 10)),
        ("1e-3", sympy.Rational(1, 1000)),
        ("2.5E2", sympy.Integer(250)),
        ("2.5e+2", sympy.Integer(250)),
        (".5", sympy.Rational(1, 2)),
        ("5.", sympy.Integer(5)),
        ("1/30", sympy.Rational(1, 30)),
        ("0.1*3", sympy.Rational(3, 10)),
        ("1e15", sympy.Integer(10**15)),
        ("1e-15", sympy.Rational(1, 10**15)),
        ("0.000", sympy.Integer(0)),
        ("0e0", sympy.Integer(0)),
        (
            "1234567890123456789012345678901234567890e-30",
            sympy.Rational(1234567890123456789012345678901234567890, 10**30),
        ),
    ],
)
def test_numbers_are_exact_rationals(text: str, value: sympy.Rational) -> None:
    result = parse(text)
    assert result == value
    assert isinstance(result, sympy.Rational)  # never a Float


def test_point_one_plus_point_two_is_exactly_three_tenths() -> None:
    assert parse("0.1 + 0.2") - sympy.Rational(3, 10) == 0
    assert not parse("0.1 + 0.2").has(sympy.Float)


# -- grammar -------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("-2**2", -4),
        ("2**3**2", 512),
        ("2**-1", sympy.Rational(1, 2)),
        ("(1 + 2) * 3", 9),
        ("1 + 2 * 3", 7),
        ("10 - 4 - 3", 3),
        ("12 / 3 / 2", 2),
        ("+3", 3),
        ("--3", 3),
        ("2**0", 1),
        ("4**(1/2)", 2),
        ("8**(2/3)", 4),
        ("max(1, 3, 2)", 3),
        ("min(1, -3)", -3),
        ("abs(-2.5)", sympy.Rational(5, 2)),
        ("sqrt(16)", 4),
    ],
)
def test_precedence_and_constants(text: str, value: object) -> None:
    assert parse(text) == value


def test_expressions_build_the_expected_sympy_objects() -> None:
    assert parse("20 - 8.5*s", {"s": S}) == 20 - sympy.Rational(17, 2) * S
    modulus = parse("max(0.55*h, 0.95*sqrt(h))", {"h": H})
    assert modulus == sympy.Max(sympy.Rational(11, 20) * H, sympy.Rational(19, 20) * sympy.sqrt(H))
    assert parse("abs(gap)") == sympy.Abs(GAP)
    assert parse("min(gap, e)") == sympy.Min(GAP, E)
    assert parse("2**(1/2)") == sympy.sqrt(2)
    assert parse("gap**2 + 2*gap*e") == GAP**2 + 2 * GAP * E
    assert parse("gap/2") == GAP / 2
    assert parse("gap/sqrt(2)") == GAP / sympy.sqrt(2)
    assert parse("(gap**8)**8") == GAP**64


def test_symbols_are_the_given_objects() -> None:
    assert parse("s", {"s": S}) is S
    assert parse("h", {"h": H}) is H


# -- refusals: alphabet and syntax -------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "column", "fragment"),
    [
        ("__import__('os')", 5 + 11, 'unexpected character "\'"'),
        ("gap^2", 5 + 3, "'**'"),
        ("gap;1", 5 + 3, "';'"),
        ("gap.real", 5 + 3, "'.'"),
        ("[gap]", 5, "'['"),
        ('"gap"', 5, "Quotes"),
        ("gap # 1", 5 + 4, "'#'"),
        ("lambda: 1", 5 + 6, "':'"),
        ("gap \u2212 1", 5 + 4, "ASCII minus"),
        ("gap @ e", 5 + 4, "'@'"),
    ],
)
def test_characters_outside_the_grammar_are_refused_with_their_column(text: str, column: int, fragment: str) -> None:
    error = refused(text)
    assert error.location == Location("f.yaml", 7, column)
    assert fragment in str(error)
    assert error.path == "p"


@pytest.mark.parametrize(
    ("text", "column", "fragment"),
    [
        ("lambda", 5, "unknown name 'lambda'"),
        ("eval", 5, "unknown name 'eval'"),
        ("os(1)", 5, "unknown function 'os'"),
        ("2 gap", 7, "For a product write '2*gap'"),
        ("gap (e)", 5, "For a product write 'gap*(...)'"),
        ("(gap) e", 11, "For a product write ')*e'"),
        ("gap)", 8, "unmatched ')'"),
        ("(gap", 5, "never closed"),
        ("max(gap, e", 8, "never closed"),
        ("gap +", 10, "ends where a number"),
        ("gap + * e", 11, "unexpected '*'"),
        ("", 5, "empty"),
        ("gap = 1", 9, "comparison '='"),
        ("gap >= 1", 9, "comparison '>='"),
        ("sqrt", 5, "is a function"),
        ("gap(2)", 5, "'gap' is not a function"),
        ("sqrt(1, 2)", 5, "one argument"),
        ("max(gap)", 5, "at least two arguments"),
        ("min()", 9, "unexpected ')'"),
        ("max(gap,)", 13, "unexpected ')'"),
        ("max(gap", 8, "never closed"),
    ],
)
def test_syntax_errors_point_at_the_offending_token(text: str, column: int, fragment: str) -> None:
    error = refused(text)
    assert fragment in str(error)
    assert error.location == Location("f.yaml", 7, column)


def test_unknown_names_suggest_a_close_one_and_list_the_allowed() -> None:
    error = refused("gpa + 1")
    assert "unknown name 'gpa'" in error.message
    assert "Did you mean 'gap'?" in str(error)
    assert "Names allowed here: e, gap." in str(error)
    assert refused("sqr(2)").hint is not None and "'sqrt'" in refused("sqr(2)").hint


def test_reserved_names_say_where_they_belong() -> None:
    assert "only allowed in trajectories" in str(refused("s + gap"))
    assert "only allowed in drift moduli" in str(refused("h"))


def test_numbers_only_context_says_so() -> None:
    assert "Only numbers are allowed here" in str(refused("x", {}))


def test_columns_fall_back_to_the_node_when_the_text_is_not_verbatim() -> None:
    error = refused("gap + $", exact_columns=False)
    assert error.location == LOC
    multiline = refused("gap +\n $")
    assert multiline.location == LOC
    with pytest.raises(SpecError) as info:
        parse_expression("gap + $", VARS, location=None, path="x", polynomial=False)
    assert info.value.location is None and info.value.path == "x"


# -- refusals: arithmetic ------------------------------------------------------------------------


def test_division_only_by_nonzero_constants() -> None:
    error = refused("1/gap")
    assert "division by an expression is not supported; divide by a number" in error.message
    assert error.location == Location("f.yaml", 7, 6)
    assert "division by zero" in refused("gap/0").message
    assert "division by zero" in refused("gap/(2 - 2)").message
    assert "division by zero" in refused("gap/(e - e)").message
    assert "division by zero" in refused("0**-1").message


def test_square_roots_and_roots_of_negative_constants_are_refused() -> None:
    assert "negative" in refused("sqrt(-1)").message
    assert "negative" in refused("sqrt(1 - 2)").message
    assert "not a real number" in refused("(-8)**(1/3)").message
    assert "negative" in refused("sqrt(-gap**2 - 1)").message


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("gap**0.5", "integer from 0 to 64"),
        ("gap**-1", "integer from 0 to 64"),
        ("gap**e", "not a rational number"),
        ("2**sqrt(2)", "not a rational number"),
        ("gap**65", "larger than 64"),
        ("2**(10**10)", "larger than 64"),
        ("(gap**8)**9", "degree above 64"),
        ("(2**64)**64", "absurdly large"),
        ("((((9**64)**64)**64)**64)", "absurdly large"),
    ],
)
def test_exponents_are_small_constants(text: str, fragment: str) -> None:
    assert fragment in refused(text).message


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("12345678901234567890123456789012345678901", "more than 40 significant digits"),
        ("1e16", "too large"),
        ("1.0000000000000001e15", "too large"),
        ("1e-16", "too small"),
        ("0.0000000000000001", "too small"),
        ("1e99999999999", "absurd exponent"),
        ("1e-99999999", "absurd exponent"),
    ],
)
def test_absurd_literals_are_refused(text: str, fragment: str) -> None:
    error = refused(f"gap + {text}")
    assert fragment in error.message
    assert error.location == Location("f.yaml", 7, 11)


def test_depth_and_length_limits_never_recurse_too_deep() -> None:
    assert parse("(" * 45 + "1" + ")" * 45) == 1
    assert "nested more than 50" in refused("(" * 60 + "1" + ")" * 60).message
    assert "nested more than 50" in refused("-" * 1999 + "1").message
    assert "nested more than 50" in refused("2**" * 300 + "1").message
    assert "nested more than 50" in refused("sqrt(" * 300 + "1" + ")" * 300).message
    assert "more than 2000" in refused("1+" * 1001 + "1").message
    assert "more than 2000" in refused("(" * 5000).message


def test_max_and_min_have_a_bounded_number_of_terms() -> None:
    assert "more than the 16" in refused("max(" + ", ".join(["gap"] * 17) + ")").message
    first = ", ".join(f"gap**{k}" for k in range(1, 10))
    second = ", ".join(f"e**{k}" for k in range(1, 10))
    nested = f"max(max({first}), max({second}))"
    assert "more than the 16" in refused(nested).message


def test_polynomial_mode_refuses_functions_of_variables_but_not_of_constants() -> None:
    for text in ("sqrt(gap)", "abs(gap)", "max(gap, 1)", "min(e, gap)"):
        error = refused(text, polynomial=True)
        assert "constraints must be polynomial in the coordinates" in error.message
    assert parse("gap + sqrt(2) + abs(-1) + max(1, 2)", polynomial=True) == GAP + sympy.sqrt(2) + 3


# -- constraints ---------------------------------------------------------------------------------


def test_constraints_are_normalised() -> None:
    c = constraint("gap >= 3")
    assert (c.expr, c.relation, c.text, c.location) == (GAP - 3, ">=", "gap >= 3", LOC)
    c = constraint("e <= 1.5")
    assert (c.expr, c.relation) == (sympy.Rational(3, 2) - E, ">=")
    c = constraint("gap == 2*e")
    assert (c.expr, c.relation) == (GAP - 2 * E, "==")
    c = constraint("3 <= gap")
    assert (c.expr, c.relation) == (GAP - 3, ">=")
    c = constraint("gap**2 + e**2 <= 1")
    assert (c.expr, c.relation) == (1 - GAP**2 - E**2, ">=")


def test_strict_inequalities_are_refused_because_regions_are_closed() -> None:
    error = constraint_refused("gap > 3")
    assert str(error) == (
        "f.yaml:7:5: admissible[0]: 'gap > 3' is a strict inequality; the admissible region must be closed. Write 'gap >= 3'."
    )
    error = constraint_refused("e < 1.5", path="claims.robust_region[0]")
    assert "the robust region must be closed" in error.message
    assert error.hint == "Write 'e <= 1.5'."
    assert "the domain of the space must be closed" in constraint_refused("e>0", "space.domain[0]").message
    assert constraint_refused("e>0", "space.domain[0]").hint == "Write 'e>=0'."
    error = constraint_refused("gap != 3")
    assert "open set" in error.message and "must be closed" in error.message


def test_other_malformed_constraints() -> None:
    assert "'==' " not in constraint_refused("gap = 3").message
    assert constraint_refused("gap = 3").hint.startswith("For equality write 'gap == 3'")
    chained = constraint_refused("0 <= gap <= 1")
    assert "chains 2 comparisons" in chained.message
    assert chained.location == Location("f.yaml", 7, 5 + 9)
    assert "is not a constraint" in constraint_refused("gap").message
    assert "nothing before '>='" in constraint_refused(">= 3").message
    assert "nothing after '<='" in constraint_refused("gap <=").message
    assert "does not depend on any coordinate" in constraint_refused("3 >= 2").message
    assert "does not depend on any coordinate" in constraint_refused("gap >= gap").message
    assert "polynomial" in constraint_refused("sqrt(gap) >= 1").message
    assert "polynomial" in constraint_refused("1 >= abs(e)").message
    assert "only allowed in trajectories" in constraint_refused("s >= 1").message
    assert "comparison" in constraint_refused("(gap >= 1) >= 0").message


# -- no eval, ever ------------------------------------------------------------------------------

FORBIDDEN = {"eval", "exec", "sympify", "parse_expr", "S", "__import__", "simplify", "lambdify"}


EXPR_SOURCES = sorted(Path(inspect.getfile(expr_module)).parent.glob("*.py"))


@pytest.mark.parametrize("source", EXPR_SOURCES, ids=lambda path: path.name)
def test_the_parser_never_calls_an_interpreter_of_strings(source: Path) -> None:
    """Look at the code, not the docstrings: no call or attribute named like an interpreter."""
    tree = ast.parse(source.read_text(encoding="utf-8"))
    used = {node.id for node in ast.walk(tree) if isinstance(node, ast.Name)}
    used |= {node.attr for node in ast.walk(tree) if isinstance(node, ast.Attribute)}
    imported = {alias.name for node in ast.walk(tree) if isinstance(node, (ast.Import, ast.ImportFrom)) for alias in node.names}
    assert not (used | imported) & FORBIDDEN
    names = {node.id for node in ast.walk(tree) if isinstance(node, ast.Name)}
    assert "compile" not in names  # re.compile is an attribute, the builtin would be a Name
    assert "sympy.parsing" not in source.read_text(encoding="utf-8")


def test_parsing_works_with_the_interpreters_disabled(monkeypatch: pytest.MonkeyPatch) -> None:
    """sympy sympifies numbers internally; what must never happen is a *string* being read."""
    parse("max(0.55*gap, 0.95*sqrt(e)) + 2**(1/2) - abs(-1)/3")  # let sympy finish its lazy imports first
    sympify_module = importlib.import_module("sympy.core.sympify")
    real_sympify = sympify_module.sympify

    def no_strings(a: object, *args: object, **kwargs: object) -> object:
        if isinstance(a, str):
            raise AssertionError(f"sympify was asked to read the string {a!r}")
        return real_sympify(a, *args, **kwargs)

    def boom(*args: object, **kwargs: object) -> None:
        raise AssertionError("eval/exec was called")

    monkeypatch.setattr(builtins, "eval", boom)
    monkeypatch.setattr(builtins, "exec", boom)
    monkeypatch.setattr(sympy, "sympify", no_strings)
    monkeypatch.setattr(sympify_module, "sympify", no_strings)
    assert parse("max(0.55*gap, 0.95*sqrt(e)) + 2**(1/2) - abs(-1)/3") is not None
    assert constraint("gap**2 <= 4").relation == ">="
    error = refused("__import__('os').system('echo hi')")
    assert error.location == Location("f.yaml", 7, 5 + 11)
