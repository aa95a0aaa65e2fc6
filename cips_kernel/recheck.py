"""The independent re-checker: re-verify a certificate from the file alone.

    cips-verify recheck FILE... [--timeout S] [--root DIR]
    python -m cips_kernel.recheck FILE...      (the same, without the CLI)

It trusts neither the code that wrote the certificate nor a single solver:

- the digests must match (an edited threshold, a deleted or added obligation is named);
- the spec file on disk must have the recorded sha256 (else the certificate is stale);
- every decided query's SMT-LIB2 text goes to z3 AND cvc5; both must give the recorded answer;
  a disagreement or an undecided solver is an error, never a pass;
- every sat model a solver returns, and every recorded counterexample, is re-evaluated in
  exact rational arithmetic (`smtlib`); values a solver gives as irrational algebraic numbers
  are left to the two solvers by substitution;
- each obligation's verdict must follow from its queries' answers, and the spec's from those.

Exit codes: 0 everything the certificates claim re-verified (a certificate may record a
refutation: it is then a re-verified refutation); 1 a certificate is refuted, tampered with or
stale; 2 a solver could not decide or the solvers disagreed; 3 not a readable certificate, or
one from a newer format. With several files the worst wins: 3, then 1, then 2.

- every query decided by an exact SOS or identity certificate is re-verified by the kernel's
  own exact checker (`sos`: the identity in exact rationals, exact PSD Gram matrices, a second
  implementation independent of `cips_verify.sos.verify`), and its claim must cover the query
  it is attached to (its constraint, region, norm and radius), so a certificate of another
  claim is refused.

It lives in `cips_kernel`, which imports nothing of `cips_verify` (tests/kernel/test_isolation.py).
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import stat
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any, TextIO

from . import smtlib
from .judge import judge as kernel_judge
from . import sos as exact
from .poly import Unsupported
from .reader import read as kernel_read
from .format import FORMAT, STATUSES, VERDICTS, VERSION, digest, spec_sha256
from .solvers import Pair

OK, REFUTED, UNDECIDED, INVALID = 0, 1, 2, 3
RANK = (INVALID, REFUTED, UNDECIDED)  # the worst code wins, in this order
Reset = tuple[Fraction, ...] | None


class InvalidCertificate(Exception):
    """The file is not a certificate this re-checker can read."""


@dataclass(frozen=True, slots=True)
class Finding:
    code: int  # REFUTED, UNDECIDED or INVALID
    where: str  # an obligation id (and query), or the certificate part
    message: str


@dataclass(slots=True)
class RecheckReport:
    """What re-checking one certificate file found, filled in as the checks run (not an
    obligation's `Outcome`)."""

    path: str
    spec: str = ""
    verdict: str = ""
    findings: list[Finding] = field(default_factory=list)
    solved: int = 0  # queries re-solved by both solvers with the recorded answer
    exact: int = 0  # sat models and counterexamples re-evaluated exactly
    certified: int = 0  # queries decided by an exact certificate, re-verified by `exact`
    unchecked: list[str] = field(default_factory=list)  # decided without queries: nothing to re-solve
    rederived: list[str] = field(default_factory=list)  # statements the kernel built and decided from the spec

    @property
    def code(self) -> int:
        return worst([f.code for f in self.findings])

    def add(self, code: int, where: str, message: str) -> None:
        self.findings.append(Finding(code, where, message))


def worst(codes: list[int]) -> int:
    for code in RANK:
        if code in codes:
            return code
    return OK


# -- reading ----------------------------------------------------------------------------------


def _need(obj: dict[str, Any], key: str, kind: type | tuple[type, ...], where: str) -> Any:
    if not isinstance(obj, dict) or key not in obj or not isinstance(obj[key], kind):
        name = kind.__name__ if isinstance(kind, type) else " or ".join(k.__name__ for k in kind)
        raise InvalidCertificate(f"{where}.{key}: missing or not a {name}")
    return obj[key]


def load(path: Path) -> dict[str, Any]:
    try:
        if not stat.S_ISREG(path.stat().st_mode):
            raise InvalidCertificate("not a regular file (a FIFO, device or directory is not read)")
        data = json.loads(path.read_text(encoding="utf-8"))
    except RecursionError:
        raise InvalidCertificate("JSON nested too deeply to be a certificate") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InvalidCertificate(f"not a readable JSON file ({exc})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise InvalidCertificate(f"not a cips-verify certificate (format is not {FORMAT!r})")
    version = _need(data, "version", int, "certificate")
    if version > VERSION:
        raise InvalidCertificate(
            f"written by a newer cips-verify (certificate format version {version}; this re-checker reads "
            f"version {VERSION} and older): upgrade cips-verify to re-check it"
        )
    if version < 1:
        raise InvalidCertificate(f"format version {version} does not exist")
    _need(data, "digest", str, "certificate")
    body = _need(data, "body", dict, "certificate")
    for key in ("spec", "tool", "quantities", "manifest"):
        _need(body, key, dict, "body")
    for key in ("file", "name", "sha256"):
        _need(body["spec"], key, str, "body.spec")
    _need(body["manifest"], "count", int, "body.manifest")
    for i, entry in enumerate(_need(body["manifest"], "obligations", list, "body.manifest")):
        _need(entry, "id", str, f"body.manifest.obligations[{i}]")
        _need(entry, "digest", str, f"body.manifest.obligations[{i}]")
    if _need(body, "verdict", str, "body") not in VERDICTS:
        raise InvalidCertificate(f"body.verdict: {body['verdict']!r} is not one of {', '.join(VERDICTS)}")
    for i, ob in enumerate(_need(data, "obligations", list, "certificate")):
        where = f"obligations[{i}]"
        _need(ob, "id", str, where)
        if _need(ob, "verdict", str, where) not in VERDICTS:
            raise InvalidCertificate(f"{where}.verdict: {ob['verdict']!r} is not one of {', '.join(VERDICTS)}")
        for j, q in enumerate(_need(ob, "queries", list, where)):
            for key in ("name", "expect", "status", "smt2", "engine"):
                _need(q, key, str, f"{where}.queries[{j}]")
            if q["status"] not in STATUSES or q["expect"] not in ("sat", "unsat"):
                raise InvalidCertificate(f"{where}.queries[{j}]: status {q['status']!r} or expect {q['expect']!r} is not valid")
        witness = ob.get("witness")
        if witness is not None:
            _need(witness, "query", (int, type(None)), f"{where}.witness")
            _need(witness, "values", dict, f"{where}.witness")
    return data


# -- the checks -------------------------------------------------------------------------------


def _integrity(data: dict[str, Any], out: RecheckReport) -> None:
    """Digests: the body as a whole, then each obligation against the signed manifest."""
    body = data["body"]
    if digest(body) != data["digest"]:
        out.add(
            REFUTED,
            "certificate",
            "the body (spec, tool, verdict, quantities or manifest) was edited after the "
            "certificate was written: its digest does not match",
        )
    manifest = body["manifest"]["obligations"]
    if body["manifest"]["count"] != len(manifest):
        out.add(REFUTED, "certificate", f"the manifest counts {body['manifest']['count']} obligations but lists {len(manifest)}")
    present: dict[str, dict[str, Any]] = {}
    for ob in data["obligations"]:
        if ob["id"] in present:
            out.add(REFUTED, ob["id"], "appears twice in the certificate")
        present[ob["id"]] = ob
    listed = {entry["id"] for entry in manifest}
    for entry in manifest:
        ob = present.get(entry["id"])
        if ob is None:
            out.add(REFUTED, entry["id"], "is in the signed manifest but missing from the certificate (deleted)")
        elif digest(ob) != entry["digest"]:
            out.add(
                REFUTED,
                entry["id"],
                "was edited after the certificate was written (its digest does not match "
                "the manifest): a threshold, formula, answer or verdict changed",
            )
    for name in present:
        if name not in listed:
            out.add(REFUTED, name, "is not in the signed manifest (added after the certificate was written)")


def _spec(data: dict[str, Any], path: str, root: Path, given: Path | None, out: RecheckReport) -> str | None:
    """The spec's text (None when it cannot be read): the recorded relative path, or `given`."""
    spec = data["body"]["spec"]
    regenerate = f"regenerate it with: cips-verify check {spec['file']} --certificate {path}"
    file = given if given is not None else root / spec["file"]
    try:
        if not stat.S_ISREG(file.stat().st_mode):
            raise OSError
        raw = file.read_bytes()
    except OSError:
        out.add(
            REFUTED,
            "spec",
            f"{file} is not there (or not a regular file): the certificate is stale or "
            f"re-checked from the wrong directory (pass --root DIR, the directory check ran in, or --spec "
            f"SPEC); {regenerate}",
        )
        return None
    actual = spec_sha256(raw)
    if actual != spec["sha256"]:
        out.add(
            REFUTED,
            "spec",
            f"{file} changed since the certificate was written (sha256 {actual[:12]} on "
            f"disk, {spec['sha256'][:12]} certified): the certificate is stale; {regenerate}",
        )
    try:  # as check decodes it: a leading BOM stays for the YAML scanner, which skips one
        return raw.decode("utf-8")
    except UnicodeDecodeError:
        out.add(INVALID, "spec", f"{file} is not UTF-8 text")
        return None


def _kernel(data: dict[str, Any], text: str, out: RecheckReport, pair: Pair, timeout_s: float) -> set[str]:
    """The kernel's judgement (`judge`): the obligations it re-derived from the spec, and the
    held queries that judgement rests on, each re-solved: both solvers unsat, or not re-verified."""
    verdict = kernel_judge(data, text)
    for j, smt2 in enumerate(verdict.needs):
        answers = pair.solve(smt2, timeout_s)
        said = ", ".join(f"{a.solver} {a.status}" for a in answers)
        if all(a.status == "unsat" for a in answers):
            out.solved += 1
        else:
            out.add(
                REFUTED if any(a.status == "sat" for a in answers) else UNDECIDED,
                f"evidence: held query {j}",
                f"a distance bracket rests on this query being unsat, but {said}",
            )
    for where, why in verdict.refused:
        out.add(REFUTED, where, f"does not follow from the spec: {why}")
    for where, why in verdict.undecided:
        out.add(UNDECIDED, where, why)
    out.rederived = list(verdict.rederived)
    return set(verdict.rederived)


def _reset(text: str | None) -> Reset:
    """The spec's reset point as the kernel reads it: where a query from the reset starts (never
    taken from the certificate); None for a reset set or a spec the kernel cannot read."""
    try:
        return None if text is None else kernel_read(text).reset
    except (Unsupported, KeyError, TypeError, ValueError):
        return None


def answered(queries: list[dict[str, Any]]) -> list[tuple[str, str]]:
    """(status, expect) per distinct formula: the same text asked twice (an exact certificate
    and a solver's cross-check) counts once, by its decided answer; two different decided
    answers to one text are an error."""
    groups: dict[str, list[dict[str, Any]]] = {}
    for q in queries:
        groups.setdefault(q["smt2"], []).append(q)
    out = []
    for group in groups.values():
        decided = {q["status"] for q in group if q["status"] in ("sat", "unsat")}
        if len(decided) > 1:
            status = "error"
        elif decided:
            status = decided.pop()
        else:
            status = "error" if any(q["status"] == "error" for q in group) else "unknown"
        out.append((status, group[0]["expect"]))
    return out


def expected_verdict(queries: list[dict[str, Any]]) -> str | None:
    """The verdict an obligation's answers imply (None: no queries, nothing to infer).

    Proved when every answer is the expected one; a decided answer that is not refutes it;
    otherwise error outranks unknown. Only `proved` is a pass.
    """
    if not queries:
        return None
    statuses = answered(queries)
    if any(s in ("sat", "unsat") and s != e for s, e in statuses):
        return "refuted"
    if all(s == e for s, e in statuses):
        return "proved"
    return "error" if any(s == "error" for s, _ in statuses) else "unknown"


def follows(recorded: str, implied: str) -> bool:
    """May an obligation record this verdict, given the verdict its answers imply?

    Its own, or unknown/error where the answers imply refuted: an answer that is not the expected
    one is only a candidate counterexample (a refutation needs a witness re-checked exactly, and
    an absence about an SOS inner set, an under-approximation, refutes nothing; correction E6), so
    `check` may honestly leave it undecided. Unknown where they imply proved: every answer can be
    the expected one about a quantity `check` computed from an under-approximation (tau_dt of a
    disk eroded inexactly inside a domain, tests/corpus/disk_in_strip.yaml), which says less
    than the obligation. Unknown is never a pass; never proved against a contrary answer.
    """
    return (
        recorded == implied
        or (implied == "refuted" and recorded in ("unknown", "error"))
        or (implied == "proved" and recorded == "unknown")
    )


def _exact_model(script: smtlib.Script, model: tuple[tuple[str, Fraction | None], ...]) -> bool | None:
    """Does the solver's model satisfy the formula exactly? None: irrational values, undecidable here."""
    values = {name: v for name, v in model if v is not None}
    if any(c not in values for c in script.constants):
        return None
    try:
        return smtlib.holds(script, values)
    except smtlib.SmtError:  # e.g. a division by zero, which SMT-LIB2 leaves unspecified
        return None


def _query(pair: Pair, ob: dict[str, Any], j: int, q: dict[str, Any], timeout_s: float, out: RecheckReport, reset: Reset) -> None:
    where = f"{ob['id']}: query {j} '{q['name']}'"
    try:
        script = smtlib.parse(q["smt2"])
    except smtlib.SmtError as exc:
        out.add(INVALID, where, f"its SMT-LIB2 text cannot be read: {exc}")
        return
    recorded = q["status"]
    truth = _exact_model(script, ()) if not script.constants else None
    if truth is not None:  # a closed formula: exact evaluation decides it outright
        if truth != (recorded == "sat"):
            out.add(
                REFUTED,
                where,
                f"the certificate records {recorded}, but the closed formula is "
                f"{'true' if truth else 'false'} in exact arithmetic",
            )
            return
        out.exact += 1
    if q.get("certificate"):
        _certified(pair, where, q, script, timeout_s, out, reset)
        return
    answers = pair.solve(q["smt2"], timeout_s)
    decided = [a for a in answers if a.status in ("sat", "unsat")]
    said = ", ".join(f"{a.solver} {a.status}" + (f" ({a.reason})" if a.reason else "") for a in answers)
    if len(decided) == len(answers) and all(a.status != recorded for a in decided):
        out.add(REFUTED, where, f"the certificate records {recorded}, but {said}")
        return
    if len({a.status for a in decided}) > 1:
        out.add(UNDECIDED, where, f"the solvers disagree: {said} (recorded {recorded})")
        return
    if len(decided) < len(answers):
        out.add(UNDECIDED, where, f"not re-verified: {said} (recorded {recorded})")
        return
    for a in decided:
        if a.status == "sat":
            exact = _exact_model(script, a.model)
            if exact is False:
                out.add(UNDECIDED, where, f"{a.solver}'s model does not satisfy the formula in exact arithmetic")
                return
            out.exact += exact is True
    out.solved += 1


def _certified(
    pair: Pair, where: str, q: dict[str, Any], script: smtlib.Script, timeout_s: float, out: RecheckReport, reset: Reset
) -> None:
    """A query decided by an exact erosion certificate: check the certificate ourselves.

    (b) `exact.failure`: its identity holds and its Gram matrices are PSD, in exact rationals,
    with premises rebuilt from its claim; (a) `exact.cover`: the claim makes this very query
    unsat (its g(x + u) < 0 atom is the claim's constraint, and the query entails each premise:
    as an atom of its own, or by a small residual query both z3 and cvc5 must answer unsat).
    Neither solver is asked the query itself: z3 and cvc5 do not decide such inclusions in time.
    """
    if q["status"] != "unsat" or q["expect"] != "unsat":
        out.add(REFUTED, where, f"records {q['status']} from an exact certificate, which can only prove unsat")
        return
    try:
        claim = exact.read(q["certificate"])
    except exact.ExactError as exc:
        out.add(INVALID, where, f"its exact certificate cannot be read: {exc}")
        return
    why = exact.failure(claim)
    if why is not None:
        out.add(REFUTED, where, f"its exact certificate ({q['engine']}) does not prove its claim: {why}")
        return
    covered = exact.cover(claim, script.constants, script.assertions, reset)
    if covered.mismatch is not None:
        out.add(REFUTED, where, f"its exact certificate does not decide this query: {covered.mismatch}")
        return
    for premise, text in covered.residuals:
        answers = pair.solve(text, timeout_s)
        said = ", ".join(f"{a.solver} {a.status}" + (f" ({a.reason})" if a.reason else "") for a in answers)
        if all(a.status == "unsat" for a in answers):
            continue
        if any(a.status == "sat" for a in answers) and not any(a.status == "unsat" for a in answers):
            out.add(
                REFUTED,
                where,
                f"its exact certificate does not decide this query: the query does not imply "
                f"the claim's {premise} ({said}): it is a certificate of another claim (region, radius or norm)",
            )
        else:
            out.add(
                UNDECIDED, where, f"the exact certificate verified, but not that the query implies the claim's {premise}: {said}"
            )
        return
    out.certified += 1


def _evidence(pair: Pair, ob: dict[str, Any], timeout_s: float, out: RecheckReport, reset: Reset) -> None:
    """The exact certificates of an obligation the kernel re-derived: each must prove its claim
    and its claim must cover the query it is filed under (`_certified`), so evidence that was
    edited or swapped is refused even where the kernel did not need it."""
    for j, q in enumerate(ob["queries"]):
        if not q.get("certificate"):
            continue
        where = f"{ob['id']}: query {j} '{q['name']}'"
        try:
            script = smtlib.parse(q["smt2"])
        except smtlib.SmtError as exc:
            out.add(INVALID, where, f"its SMT-LIB2 text cannot be read: {exc}")
            continue
        _certified(pair, where, q, script, timeout_s, out, reset)


def _witness(pair: Pair, ob: dict[str, Any], timeout_s: float, out: RecheckReport) -> None:
    """A recorded counterexample must satisfy its query: exactly, or by substitution."""
    witness = ob.get("witness")
    if witness is None or witness["query"] is None:
        return  # values behind a summary, tied to no sat answer: nothing to evaluate
    where = f"{ob['id']}: counterexample"
    index = witness["query"]
    if not 0 <= index < len(ob["queries"]) or ob["queries"][index]["status"] != "sat":
        out.add(REFUTED, where, f"points at query {index}, which has no sat answer")
        return
    text = ob["queries"][index]["smt2"]
    try:
        script = smtlib.parse(text)
    except smtlib.SmtError as exc:
        out.add(INVALID, where, f"its query's SMT-LIB2 text cannot be read: {exc}")
        return
    values: dict[str, Fraction] = {}
    for name, value in witness["values"].items():
        if name not in script.constants:
            out.add(REFUTED, where, f"names '{name}', which its query does not have")
            return
        try:
            values[name] = Fraction(value)
        except (TypeError, ValueError, ZeroDivisionError):
            continue  # an approximate value ("~1.41"): left to the solvers below
    exact = _exact_model(script, tuple(values.items())) if len(values) == len(script.constants) else None
    if exact is not None:
        if exact:
            out.exact += 1
        else:
            out.add(REFUTED, where, f"{_show(values)} does not satisfy query {index} in exact arithmetic")
        return
    fixed = text.replace(
        "(check-sat)", "".join(f"(assert (= {n} {smtlib.literal(v)}))\n" for n, v in values.items()) + "(check-sat)"
    )
    answers = pair.solve(fixed, timeout_s)
    statuses = {a.status for a in answers}
    if statuses == {"sat"}:
        out.solved += 1
    elif statuses == {"unsat"}:
        out.add(REFUTED, where, f"{_show(values)} cannot be completed to a model of query {index} (z3 and cvc5: unsat)")
    else:
        out.add(UNDECIDED, where, "not re-verified by substitution: " + ", ".join(f"{a.solver} {a.status}" for a in answers))


def _show(values: dict[str, Fraction]) -> str:
    return ", ".join(f"{k} = {v}" for k, v in sorted(values.items()))


def recheck(
    path: Path, root: Path, timeout_s: float, pair: Pair, shown: str | None = None, spec: Path | None = None
) -> RecheckReport:
    out = RecheckReport(shown or str(path))
    try:
        data = load(path)
    except InvalidCertificate as exc:
        out.add(INVALID, "certificate", str(exc))
        return out
    out.spec, out.verdict = data["body"]["spec"]["file"], data["body"]["verdict"]
    _integrity(data, out)
    text = _spec(data, out.path, root, spec, out)
    rederived = _kernel(data, text, out, pair, timeout_s) if text is not None else set()
    reset = _reset(text)
    verdicts = []
    for ob in data["obligations"]:
        implied = expected_verdict(ob["queries"])
        if implied is None:
            out.unchecked.append(ob["id"])
        elif not follows(ob["verdict"], implied):
            out.add(REFUTED, ob["id"], f"records the verdict {ob['verdict']}, but its queries' answers give {implied}")
        verdicts.append(ob["verdict"])
        if ob["id"] in rederived:  # decided by the kernel from the spec: its queries are only hints,
            _evidence(pair, ob, timeout_s, out, reset)  # but every exact certificate it carries must still be one
            _witness(pair, ob, timeout_s, out)
            continue
        seen = set()
        for j, q in enumerate(ob["queries"]):
            if q["status"] in ("sat", "unsat") and q["smt2"] not in seen:
                seen.add(q["smt2"])
                _query(pair, ob, j, q, timeout_s, out, reset)
        _witness(pair, ob, timeout_s, out)
    overall = next((v for v in ("refuted", "error", "unknown") if v in verdicts), "proved")
    if overall != out.verdict:
        out.add(REFUTED, "certificate", f"records the verdict {out.verdict}, but its obligations give {overall}")
    return out


# -- the command ------------------------------------------------------------------------------

LABEL = {OK: "RE-VERIFIED", REFUTED: "FAILED", UNDECIDED: "UNDECIDED", INVALID: "INVALID"}


def describe(out: RecheckReport) -> str:
    head = f"{out.path}: {LABEL[out.code]}"
    if out.spec:
        head += (
            f"  {out.spec}, verdict {out.verdict}; {out.solved} queries re-solved by z3 and cvc5, {out.exact} models "
            f"and counterexamples re-evaluated exactly"
        )
        if out.certified:
            head += f", {out.certified} exact certificates re-verified"
        head += f"; {len(out.rederived)} obligations re-derived from the spec by the kernel"
        if out.unchecked:
            head += f"; no queries to re-solve: {', '.join(out.unchecked)}"
    lines = [head] + [f"  {LABEL[f.code]:11} {f.where}: {f.message}" for f in out.findings]
    return "\n".join(lines) + "\n"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="cips-verify recheck", description="Re-verify certificates with z3 and cvc5, without the code that wrote them."
    )
    p.add_argument("files", nargs="+", help="certificate files (certificates/*.json)")
    p.add_argument("--timeout", type=float, default=20.0, help="seconds per solver per query (default 20)")
    p.add_argument("--root", default=".", help="the directory spec paths are relative to (default: the current one)")
    p.add_argument("--spec", default=None, help="the spec to hold the (one) certificate against, instead of its recorded path")
    return p


INSTALL = "pip install 'cvc5==1.4.2'"  # pyproject.toml's pin (tests/foundation/test_errors.py holds them equal)


def run(
    files: list[str],
    root: str,
    timeout_s: float,
    stream: TextIO | None = None,
    judge: Callable[[RecheckReport], int] = lambda outcome: outcome.code,
    spec: str | None = None,
) -> int:
    """Re-check each file in turn, print what was found, and return the worst judged code. The
    stream is looked up at call time (sys.stdout as it is then, redirected or not), not bound when
    the module was first imported."""
    stream = sys.stdout if stream is None else stream
    if importlib.util.find_spec("cvc5") is None:
        sys.stderr.write(f"cips-verify recheck: recheck (the second solver) needs cvc5, which is not installed: {INSTALL}\n")
        return INVALID
    if spec is not None and len(files) != 1:
        sys.stderr.write(f"cips-verify recheck: --spec takes one certificate, got {len(files)}\n")
        return INVALID
    pair = Pair()
    codes = []
    try:
        for name in files:
            out = recheck(Path(name), Path(root), timeout_s, pair, name, Path(spec) if spec else None)
            stream.write(describe(out))
            stream.flush()
            codes.append(judge(out))
    finally:
        pair.close()
    return worst(codes)


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if not 0 < args.timeout <= 86400:
        sys.stderr.write(f"cips-verify recheck: --timeout {args.timeout:g}: give seconds per query between 0 and 86400\n")
        return INVALID
    return run(args.files, args.root, args.timeout, spec=args.spec)


if __name__ == "__main__":
    raise SystemExit(main())
