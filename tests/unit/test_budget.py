"""Every query of an obligation is charged against its one budget (issues 11 and 12).

`--timeout` is seconds per obligation, shared by its queries: a follow-up asked for a clearer
counterexample gets only what is left, and a query asked once the budget has run out is
unknown without reaching the backend. The clock is replaced by one the test backends move by
the time they say they took, so nothing here depends on how fast the machine is.
"""

from __future__ import annotations

import ast
import dataclasses
from pathlib import Path
from types import SimpleNamespace

import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

import cips_verify
from cips_verify.backends.base import Answer, Query
from cips_verify.model import build
from cips_verify.obligations import base, claims, regeneration
from cips_verify.obligations.base import Budget, Context, Verdict, ask, discharge
from cips_verify.quantities.derive import derive
from cips_verify.spec import load_spec, load_spec_text
from tests.conftest import SPECS

x = sympy.Symbol("x", real=True)


class Clock:
    """A monotonic clock that moves only when told to."""

    def __init__(self) -> None:
        self.now = 1000.0

    def monotonic(self) -> float:
        return self.now


@pytest.fixture
def clock(monkeypatch) -> Clock:
    fake = Clock()
    monkeypatch.setattr(base, "time", SimpleNamespace(monotonic=fake.monotonic))
    return fake


class Costly:
    """Answers as expected, taking `costs[k]` seconds of the clock for the k-th query (never
    more than it was offered), and records what it was offered."""

    name = "costly"

    def __init__(self, clock: Clock, costs: list[float]) -> None:
        self.clock, self.costs, self.offered = clock, list(costs), []

    def solve(self, query: Query, timeout_s: float) -> Answer:
        cost = min(self.costs[len(self.offered)], timeout_s)
        self.offered.append(timeout_s)
        self.clock.now += cost
        return Answer(query.expect, cost, "(check-sat)", "costly")

    def close(self) -> None:
        pass


class Refusing:
    name = "refusing"

    def solve(self, query: Query, timeout_s: float) -> Answer:
        raise AssertionError(f"asked {query.name!r} with {timeout_s} s after the budget ran out")

    def close(self) -> None:
        pass


def _queries(n: int) -> list[Query]:
    return [Query(f"q{k}", x > k, "unsat") for k in range(n)]


def test_a_spent_budget_is_unknown_and_asks_nothing(clock):
    spent = Budget(5.0, clock.now - 5.0)
    answer = ask(Refusing(), _queries(1)[0], spent)
    assert answer.status == "unknown" and "5 s budget ran out" in answer.reason
    outcome = discharge(Refusing(), _queries(3), spent)
    assert outcome.verdict is Verdict.UNKNOWN
    assert [s.status for s in outcome.sent] == ["unknown"] * 3


@given(seconds=st.integers(1, 20), costs=st.lists(st.integers(0, 8), min_size=1, max_size=6))
def test_discharge_offers_each_query_what_is_left(seconds, costs):
    fake = Clock()
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(base, "time", SimpleNamespace(monotonic=fake.monotonic))
        backend = Costly(fake, costs)
        outcome = discharge(backend, _queries(len(costs)), Budget.starting(seconds))
    spent, expected = 0, []
    for cost in costs:  # the model: a query is asked while time is left, and offered exactly that
        if spent >= seconds:
            break
        expected.append(seconds - spent)
        spent += min(cost, seconds - spent)
    assert backend.offered == expected
    assert outcome.verdict is (Verdict.PROVED if len(expected) == len(costs) else Verdict.UNKNOWN)


def test_most_caps_a_question_below_what_is_left(clock):
    backend = Costly(clock, [0.0, 0.0])
    budget = Budget.starting(10.0)
    ask(backend, _queries(1)[0], budget, most=2.0)
    clock.now += 9.0
    ask(backend, _queries(1)[0], budget, most=2.0)
    assert backend.offered == [2.0, 1.0]


@dataclasses.dataclass
class Charged:
    """The real solver, each answer charged `charge` seconds of the fake clock (its own time is
    not counted), with the seconds each query was offered."""

    inner: object
    clock: Clock
    charge: float
    offered: list = dataclasses.field(default_factory=list)
    name: str = "charged"

    def solve(self, query: Query, timeout_s: float) -> Answer:
        self.offered.append(timeout_s)
        answer = self.inner.solve(query, 60.0)
        self.clock.now += min(self.charge, timeout_s)
        return answer

    def close(self) -> None:
        pass


def _published(backend, timeout_s: float) -> Context:
    """The published V2V numbers: the 5.55 m region is unsound, and a trigger at 1.95 s lands
    after tau* = 2 s (1.9 s, the published one, is sound)."""
    text = (SPECS / "v2v_platoon_published.yaml").read_text()
    assert "trigger_time: 1.9\n" in text
    model = build(load_spec_text(text.replace("trigger_time: 1.9\n", "trigger_time: 1.95\n"), "<published>"))
    return Context(model, derive(model), backend, timeout_s)


@pytest.mark.parametrize("kind", ["robust_region", "trigger_time"])
def test_a_claims_clearer_counterexample_gets_what_is_left(clock, backend, kind):
    charged = Charged(backend, clock, 4.0)
    ctx = _published(charged, 10.0)
    claim = next(c for c in ctx.model.spec.claims if c.kind == kind)
    found = (claims._region if kind == "robust_region" else claims._trigger)(ctx, claim)
    assert found.verdict is Verdict.REFUTED
    assert charged.offered[-1] == 10.0 - 4.0 * (len(charged.offered) - 1)  # the follow-up: what was left


@pytest.mark.parametrize("kind", ["robust_region", "trigger_time"])
def test_a_claim_refuted_with_its_budget_spent_rests_on_the_checked_model(clock, backend, kind):
    charged = Charged(backend, clock, 10.0)
    ctx = _published(charged, 10.0)
    claim = next(c for c in ctx.model.spec.claims if c.kind == kind)
    found = (claims._region if kind == "robust_region" else claims._trigger)(ctx, claim)
    assert len(charged.offered) == 1  # no follow-up once the budget is spent
    assert found.verdict is Verdict.REFUTED and found.witness  # the failed query's model, exactly re-checked


@pytest.mark.slow
def test_the_regeneration_axiom_shares_one_budget(clock, backend):
    """A reset set: non-emptiness, the robust region and the true erosion, all in one budget."""
    model = build(load_spec(SPECS / "peanut_3d_reset_set.yaml"))
    charged = Charged(backend, clock, 10.0)
    found = regeneration.check_axiom(Context(model, derive(model), charged, 10.0))
    assert len(charged.offered) == 1  # the first query spent it all; the rest were not asked
    assert found.verdict is not Verdict.PROVED


def _concrete_imports(path) -> set[str]:
    """The solver modules a file imports: the z3 backend or z3 itself."""
    tree = ast.parse(path.read_text())
    found = set()
    for node in ast.walk(tree):
        names = [a.name for a in node.names] if isinstance(node, ast.Import) else []
        if isinstance(node, ast.ImportFrom):
            names = [f"{node.module or ''}.{a.name}" for a in node.names]
        found |= {n for n in names if "z3_backend" in n or n == "z3" or n.startswith("z3.")}
    return found


def test_obligations_and_sos_reach_solvers_only_through_the_backend_protocol():
    package = Path(cips_verify.__file__).parent
    importing = {
        str(p.relative_to(package))
        for folder in ("obligations", "sos")
        for p in (package / folder).glob("*.py")
        if _concrete_imports(p)
    }
    assert importing == set(), f"{sorted(importing)} import a concrete solver; record exact evidence with base.decided"
