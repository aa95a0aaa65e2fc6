"""Hold a certificate against the statements the kernel builds from the spec.

What a certificate claims (its spec's name, the obligations it lists, their verdicts, the
radii, the robust region, tau*, tau_dt, the trigger) must be what the kernel derives from the
spec text; what it supplies is only evidence: SOS certificates (used by `statements.share`,
after their own exact check) and its queries, which must at least be about the statement they
are filed under (`relevant`: a safety or horizon query of constraint k has the atom
g_k(z) < 0 or share_k(z) < 0 at the shifted point z = x + u or reset + u). A certificate
cannot change what is proved: an edited threshold, horizon or trigger, a dropped obligation,
a flipped verdict or a certificate moved to another spec is refused with the statement that
does not follow. Where the kernel builds no statement, the obligation is `not re-derived`
(undecided, never re-verified), unless the certificate claims nothing for it (unknown).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from fractions import Fraction
from typing import Any

from . import brackets, dynamics, smtlib, sos
from .format import QUANTITIES, REGION, TIMES
from .redundant import binding
from .poly import Poly, Unsupported, compose, const, multiple, plus, var
from .expressions import constraint, polynomial
from .reader import Refused, Spec, read
from .surd import Surd, compare
from .decision import Decision, Derived
from .shapes import exact_shape
from .statements import derive, same_region


@dataclass(slots=True)
class Judgement:
    refused: list[tuple[str, str]] = field(default_factory=list)  # (statement, why it does not follow)
    undecided: list[tuple[str, str]] = field(default_factory=list)  # (obligation, why not re-derived)
    rederived: list[str] = field(default_factory=list)  # obligations whose claim the kernel derived
    needs: tuple[str, ...] = ()  # queries the judgement rests on: z3 and cvc5 must both find them unsat


def expected(spec: Spec, derived: Derived, decided_class: bool = True) -> list[str]:
    """The obligations this spec has, in check's order (Def 3.1 .. Thm 4.10, claims last). With
    noise: the chance obligations, those after chance.class only where check decided the class
    (`decided_class`: the certificate has chance.horizon; without them its verdict is not proved)."""
    if spec.noise is not None:
        ids = ["wellformed.space", "wellformed.region", "drift.modulus", "chance.class"]
        if decided_class:
            ids += ["chance.robust_region", "chance.axiom", "chance.horizon", "chance.trigger"]
            ids += ["chance.claims.robust_region"] if spec.claimed_region is not None else []
            ids += ["chance.claims.trigger_time"] if spec.claimed_trigger is not None else []
        return ids
    ids = ["wellformed.space", "wellformed.region", "drift.modulus"]
    ids += ["drift.dynamics"] if spec.dynamics is not None else []
    ids += ["drift.trajectory"] if spec.has_trajectory else []
    kinds = [exact_shape(c.g, spec) for c in spec.constraints]
    ids += ["erosion.soundness"] if any(kinds) or derived.radii == [] else []
    ids += ["erosion.sos"] if not all(kinds) else []  # check's SOS path, with or without a `sos:` key
    ids += [
        "erosion.interior",
        "sampling.latency_safety",
        "regeneration.axiom",
        "horizon.continuous",
        "horizon.sampled",
        "regeneration.latency",
        "horizon.trigger",
    ]
    ids += ["horizon.trajectory"] if spec.has_trajectory else []
    ids += ["composition.binding"] if spec.several_drifts else []
    ids += ["claims.robust_region"] if spec.claimed_region is not None else []
    ids += ["claims.trigger_time"] if spec.claimed_trigger is not None else []
    return ids


def _claims(certificate: dict[str, Any]) -> dict[int, sos.Embedded]:
    out = {}
    for ob in certificate.get("obligations", []):
        for q in ob.get("queries", []):
            index = _index(q.get("name", ""))
            if q.get("certificate") and ob.get("id") == "erosion.sos" and index is not None:
                try:
                    out[index] = sos.read(q["certificate"])
                except sos.ExactError:
                    continue
    return out


def _rate(spec: Spec, certificate: dict[str, Any]) -> tuple[Spec, dynamics.Bound | None]:
    """A `dynamics:` spec with the drift bound the kernel proves (`dynamics.derive`) as its drift
    when the spec states none; the certificate's bound and witness are the evidence."""
    if spec.dynamics is None:
        return spec, None
    stated = spec.drift[0][0] if spec.drift is not None and len(spec.drift) == 1 and not spec.drift[0][1] else None
    claimed = _number(certificate.get("body", {}).get("quantities", {}), "drift_bound")
    bound = dynamics.derive(spec.dynamics, spec.norm, spec.weights, claimed, _escape(certificate, "drift.dynamics"), stated)
    if spec.drift is None:
        rate = bound.value if isinstance(bound.value, Fraction) else None
        spec = replace(spec, drift=None if rate is None else ((rate, Fraction(0)),))
    return spec, bound


def _escape(certificate: dict[str, Any], oid: str = "regeneration.axiom") -> dict[str, Fraction]:
    """The values of an obligation's recorded counterexample or witness (evidence: the axiom's is
    checked by `statements._axiom`, the drift bound's by `dynamics.at_witness`)."""
    ob: dict[str, Any] = next((o for o in certificate.get("obligations", []) if o.get("id") == oid), {})
    values = (ob.get("witness") or {}).get("values", {})
    out = {}
    for name, value in values.items() if isinstance(values, dict) else ():
        try:
            out[name] = Fraction(value)
        except (TypeError, ValueError, ZeroDivisionError):
            continue
    return out


def _index(name: str) -> int | None:
    match = re.match(r"admissible\[(\d+)\]", name)
    return int(match.group(1)) if match else None


def _number(data: dict[str, Any], key: str) -> Fraction | Surd | None:
    return _exact(data.get(key))


def _exact(value: object) -> Fraction | Surd | None:
    """A recorded {"exact": text} as a number (None: none recorded, or not one the kernel reads)."""
    if not isinstance(value, dict) or not isinstance(value.get("exact"), str):
        return None
    try:
        return polynomial(value["exact"], ()).get((), Fraction(0))
    except Unsupported:
        return None


def _quantities(spec: Spec, derived: Derived, q: dict[str, Any], claims: dict[int, sos.Embedded], out: Judgement) -> None:
    """Every stated quantity against the kernel's (the inventory in `format`): a field outside
    the format is refused, a value that differs is refused, a value the kernel does not derive
    for this spec leaves the certificate undecided (never re-verified)."""
    for key, value in q.items():
        fields = QUANTITIES.get(key)
        entries = value if key == "erosion_radii" else [value]
        if (
            fields is None
            or not isinstance(entries, list)
            or not all(isinstance(e, dict) and set(e) <= set(fields) for e in entries)
        ):
            out.refused.append(
                (
                    f"quantities.{key}",
                    f"states {sorted(value) if isinstance(value, dict) else value!r}, "
                    "which is not a field of the format's quantities: nothing the kernel derives",
                )
            )
            return
    _radii(spec, derived, q, out)
    _region(spec, derived, q, claims, out)
    underived: Callable[[str, str], None] = lambda key, why: out.undecided.append((f"quantities.{key}", f"stated, but {why}"))  # noqa: E731
    for key in ("tau_star",) + TIMES + ("drift_bound",):
        recorded = _number(q, key)
        if key in derived.brackets:
            lo, hi = derived.brackets[key]
            if recorded is None or compare(recorded, lo) != 0:
                out.refused.append(
                    (
                        f"quantities.{key}",
                        f"the certificate says {_said(recorded)}; from the spec and the "
                        f"checked evidence {key} is only bracketed in [{lo}, {hi}], so what may be stated "
                        f"is the certified lower end {lo}",
                    )
                )
        elif key in derived.quantities:
            if recorded != derived.quantities[key]:
                out.refused.append(
                    (
                        f"quantities.{key}",
                        f"the certificate says {_said(recorded)}; from the spec {key} = {derived.quantities[key]}",
                    )
                )
        elif key in q:
            underived(key, "the kernel does not derive it for this spec")
    binding = q.get("tau_star", {}).get("binding")
    if binding is not None and derived.binding is None:
        underived("tau_star.binding", "the kernel derives no binding constraint for this spec")
    elif binding is not None and derived.binding is not None and str(binding).strip() != derived.binding.strip():
        out.refused.append(
            (
                "quantities.tau_star.binding",
                f"the certificate names {binding!r}; the spec's binding constraint is {derived.binding.strip()!r}",
            )
        )


def _said(value: object) -> str:
    return "nothing" if value is None else str(value)


def _radii(spec: Spec, derived: Derived, q: dict[str, Any], out: Judgement) -> None:
    """erosion_radii: each constraint's text and r_k = w_k(dt + L_eff)."""
    radii = q.get("erosion_radii", [])
    if not derived.radii or None in derived.radii:
        if radii:
            out.undecided.append(("quantities.erosion_radii", "stated, but the kernel does not read every drift bound"))
        return
    recorded = [_exact(r) for r in radii]
    texts = [r.get("constraint") for r in radii]
    if recorded != derived.radii:
        out.refused.append(
            (
                "quantities.erosion_radii",
                f"the certificate says r = {', '.join(map(str, recorded))}; "
                f"from the spec r = w(dt + L_reg) = {', '.join(map(str, derived.radii))}",
            )
        )
    elif texts != [c.text.strip() for c in spec.constraints]:
        out.refused.append(
            (
                "quantities.erosion_radii",
                f"the certificate names the constraints {texts}; the spec's are {[c.text.strip() for c in spec.constraints]}",
            )
        )


def _region(spec: Spec, derived: Derived, q: dict[str, Any], claims: dict[int, sos.Embedded], out: Judgement) -> None:
    """robust_region: the same set as the kernel's shares, each SOS inner set the one its
    certificate claims."""
    stated = q.get("robust_region", {}).get("constraints", []) if isinstance(q.get("robust_region"), dict) else []
    if derived.unshared or not derived.radii:
        if stated:
            out.undecided.append(("quantities.robust_region", "stated, but the kernel has no share of every constraint"))
        return
    if not isinstance(stated, list) or not all(isinstance(c, dict) and set(c) <= set(REGION) for c in stated):
        extra = sorted({k for c in stated if isinstance(c, dict) for k in c} - set(REGION))
        out.refused.append(
            (
                "quantities.robust_region",
                f"its constraints state {extra or stated!r}, which is not a field "
                "of the format's quantities: nothing the kernel derives",
            )
        )
        return
    texts = [c.get("exact", "") for c in stated]
    try:
        recorded = [constraint(t, spec.coordinates) for t in texts]
    except Unsupported as exc:
        out.refused.append(("quantities.robust_region", f"cannot be read: {exc}"))
        return
    if not same_region(recorded, [p for p, _ in derived.region]):
        out.refused.append(
            (
                "quantities.robust_region",
                f"the certificate says {' and '.join(texts) or 'nothing'}; "
                f"the spec gives {' and '.join(_show(p, spec) for p, _ in derived.region)}",
            )
        )
        return
    for c, p in zip(stated, recorded):
        k = _index(str(c.get("inner", "")))
        if "inner" in c and (k not in claims or not any(multiple(p, r) for r in claims[k].region)):
            out.refused.append(
                (
                    "quantities.robust_region",
                    f"marks {c['exact']} as the SOS inner set of {c['inner']}, which is not the set that certificate claims",
                )
            )


def _show(p: Poly, spec: Spec) -> str:
    terms = []
    for mono, c in sorted(p.items(), reverse=True):
        names = "*".join(f"{n}**{e}" if e > 1 else n for n, e in zip(spec.coordinates, mono) if e)
        terms.append(f"{c}*{names}" if names else str(c))
    return " + ".join(terms) + " >= 0"


SHIFTED = (
    "erosion.soundness",
    "sampling.latency_safety",
    "claims.robust_region",
    "horizon.continuous",
    "horizon.sampled",
    "horizon.trigger",
    "claims.trigger_time",
    "composition.binding",
)


def _either(term: smtlib.Term) -> smtlib.Term:
    """The term with each `or` read as `and`: every disjunct's atoms count as stated (the vertex
    rule's bad event is a disjunction over the vertices). For matching a query to its statement
    only, never for deciding it."""
    if isinstance(term, tuple | list):
        items = [_either(t) for t in term]
        if items and items[0] == "or":
            items[0] = "and"
        return type(term)(items)
    return term


def relevant(spec: Spec, derived: Derived, k: int, text: str) -> bool:
    """Does this query state a bad event of constraint k: g_k(z) < 0 or share_k(z) < 0, z shifted?
    A constraint the domain never lets the certificate violate has no bad event to state (its
    query asserts false): any query of it is only a hint."""
    if k in derived.never:
        return True
    try:
        script = smtlib.parse(text)
    except smtlib.SmtError:
        return False
    if script.assertions and all(t == "false" for t in script.assertions):
        return True  # asserts false: proves nothing and claims nothing, a hint at most (check writes one
        # for a claimed share it decided without a solver), so it cannot stand for a statement
    index = {name: i for i, name in enumerate(script.constants)}
    nv = len(script.constants)
    atoms = [a for t in script.assertions for a in sos.as_atoms(_either(t), {}, index, nv)]
    n = len(spec.coordinates)

    def point(i: int, base: str) -> Poly:
        name = spec.coordinates[i]
        # a coordinate is always the constant c!name (cips_verify.foundation.names): read bare, the coordinate
        # `delta` was the blind time, and every true certificate of such a spec failed
        coordinate = var(nv, index[f"c!{name}"]) if f"c!{name}" in index else {}
        shift = next((var(nv, index[p]) for p in (f"u_{name}", f"u!{name}") if p in index), {})
        start = coordinate if base == "x" else (const(nv, spec.reset[i]) if spec.reset else {})
        return plus(start, shift)

    shapes = [spec.constraints[k].g] + [p for p, _ in derived.region] if k < len(spec.constraints) else []
    if any(not isinstance(c, Fraction) for g in shapes for c in g.values()):
        return True  # an irrational share is a sqrt!N constant in SMT-LIB2: its queries are hints, not matched
    for base in ("x", "reset"):
        z = [point(i, base) for i in range(n)]
        for g in shapes:
            target = {m: -c for m, c in compose(g, z, nv).items() if c}
            if target and any(rel == ">" and multiple(p, target) for p, rel in atoms):
                return True
    return False


def _statements(
    certificate: dict[str, Any], spec_text: str, claimed_tau: Fraction | Surd | None
) -> tuple[Spec, Derived, dynamics.Bound | None]:
    """The spec as the kernel reads it, what it derives (with the certificate's evidence), and
    the drift bound of a `dynamics:` spec (None without one)."""
    spec, bound = _rate(binding(read(spec_text)), certificate)
    q = certificate.get("body", {}).get("quantities", {})
    radii = {str(r.get("exact")) for r in q.get("erosion_radii", []) if isinstance(r, dict)}
    stated = {
        "tau_star": _number(q, "tau_star"),
        "tau_dt": _number(q, "tau_dt"),
        "radius": _exact({"exact": radii.pop()}) if len(radii) == 1 else None,
    }
    evidence = brackets.collect(certificate, spec)
    derived = derive(spec, _claims(certificate), _escape(certificate), evidence, claimed_tau, stated)
    derived.needs = evidence.queries
    if bound is not None:
        derived.decisions["drift.dynamics"] = Decision(bound.verdict, bound.reason)
        if bound.value is not None:  # proved from both ends: the cover above, the witness below
            derived.quantities["drift_bound"] = bound.value
    return spec, derived, bound


def restated(certificate: dict[str, Any], spec_text: str) -> dict[str, Any]:
    """The certificate's quantities with tau* and the times built from it (trigger, trigger
    sample) restated from the certified lower end where the kernel only brackets tau*: what a
    certificate may state there (`check --certificates` writes these). Unchanged where the
    kernel derives tau* exactly, or cannot read the spec."""
    q: dict[str, Any] = certificate["body"]["quantities"]
    try:
        bracket = _statements(certificate, spec_text, None)[1].brackets.get("tau_star")
        if bracket is None or "tau_star" not in q:
            return q
        derived = _statements(certificate, spec_text, bracket[0])[1]
    except (Unsupported, KeyError, TypeError, ValueError):
        return q
    out = {**q, "tau_star": {**q["tau_star"], "exact": str(bracket[0])}}
    for key in ("trigger_time", "trigger_sample"):
        if key in q and key in derived.quantities:
            out[key] = {**q[key], "exact": str(derived.quantities[key])}
    return out


def judge(certificate: dict[str, Any], spec_text: str) -> Judgement:
    out = Judgement()
    try:
        claimed_tau = _number(certificate.get("body", {}).get("quantities", {}), "tau_star")
        spec, derived, bound = _statements(certificate, spec_text, claimed_tau)
        if bound is not None and bound.below is not None:
            out.refused.append(("quantities.drift_bound", bound.below))
    except Refused as exc:
        out.refused.append(("spec", f"check refuses this spec (exit 3), so no certificate of it is genuine: {exc}"))
        return out
    except (Unsupported, KeyError, TypeError, ValueError) as exc:
        out.undecided.append(("spec", f"the kernel cannot build the statements of this spec: {exc}"))
        return out
    body = certificate.get("body", {})
    if body.get("spec", {}).get("name") != spec.name:
        out.refused.append(
            (
                "spec.name",
                f"the certificate is of {body.get('spec', {}).get('name')!r}, the spec is "
                f"{spec.name!r}: it was moved to another spec",
            )
        )
    obligations = {ob.get("id"): ob for ob in certificate.get("obligations", [])}
    wanted = expected(spec, derived, decided_class="chance.horizon" in obligations)
    for oid in wanted:
        if oid not in obligations:
            out.refused.append((oid, "is an obligation of this spec, but the certificate does not have it (dropped)"))
    for oid in obligations:
        if oid not in wanted:
            out.refused.append((oid, "is not an obligation of this spec"))
    _quantities(spec, derived, body.get("quantities", {}), _claims(certificate), out)
    out.refused += derived.refused
    out.needs = derived.needs
    for oid, ob in obligations.items():
        if oid not in wanted:
            continue
        decision = derived.decisions.get(oid)
        claimed = ob.get("verdict")
        if decision is None or decision.verdict is None:
            if claimed in ("proved", "refuted"):
                out.undecided.append((oid, "not re-derived: " + (decision.reason if decision else "no statement built")))
            continue
        if claimed in ("proved", "refuted") and claimed != decision.verdict:
            out.refused.append(
                (oid, f"the certificate records {claimed}, but from the spec it is {decision.verdict}: {decision.reason}")
            )
            continue
        bad = [
            q.get("name", "")
            for q in ob.get("queries", [])
            if oid in SHIFTED
            and (k := _index(q.get("name", ""))) is not None
            and q.get("status") == "unsat"
            and not relevant(spec, derived, k, q.get("smt2", ""))
        ]
        if bad:
            out.refused.append(
                (oid, f"query '{bad[0]}' does not state the spec's statement (no bad event of {bad[0].split(' ')[0]} in it)")
            )
            continue
        out.rederived.append(oid)
    return out
