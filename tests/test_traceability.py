"""Every obligation names the paper result it discharges and a theorem that really exists in
proofs/, so a reader can go from a verdict on a spec to the theorem behind it."""

from __future__ import annotations

import re

from cips_verify import obligations
from cips_verify.obligations.base import Meta
from cips_verify.theorems import THEOREMS

ERRATUM = re.compile(r"^E(1[0-2]|[1-9])(, E(1[0-2]|[1-9]))*$")


def _metas() -> list[Meta]:
    import inspect

    found = []
    for module in (m for name, m in inspect.getmembers(obligations, inspect.ismodule)):
        found.extend(v for v in vars(module).values() if isinstance(v, Meta))
    return found


def test_every_obligation_module_declares_its_labels() -> None:
    ids = {m.id for m in _metas()}
    assert {"erosion.soundness", "sampling.latency_safety", "regeneration.axiom", "horizon.continuous"} <= ids


def test_proof_ids_name_corrected_theorems_that_exist() -> None:
    corrected = {t.id for t in THEOREMS if t.form == "corrected"}
    for meta in _metas():
        if meta.proof is not None:
            assert meta.proof in corrected, f"{meta.id} cites {meta.proof}, which proofs/ does not hold"


def test_errata_are_cited_in_the_errata_numbering() -> None:
    for meta in _metas():
        assert meta.paper, meta.id
        if meta.erratum is not None:
            assert ERRATUM.match(meta.erratum), f"{meta.id}: {meta.erratum!r}"


def test_cited_theorems_are_proved() -> None:
    from cips_verify.theorems import run_theorem

    cited = {m.proof for m in _metas() if m.proof}
    for theorem in (t for t in THEOREMS if t.id in cited):
        assert run_theorem(theorem, 10.0).verdict == "proved", theorem.id
