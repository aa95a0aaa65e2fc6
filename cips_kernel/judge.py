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
from dataclasses import dataclass, field, replace
from fractions import Fraction

from . import brackets, dynamics, smtlib, sos
from .redundant import binding
from .poly import Poly, Unsupported, compose, const, multiple, plus, var
from .expressions import constraint, polynomial
from .reader import Spec, read
from .surd import Surd, compare
from .decision import Decision, Derived
from .shapes import exact_shape
from .statements import derive, same_region


@dataclass(slots=True)
class Judgement:
    refused: list[tuple[str, str]] = field(default_factory=list)  # (statement, why it does not follow)
    undecided: list[tuple[str, str]] = field(default_factory=list)  # (obligation, why not re-derived)
    rederived: list[str] = field(default_factory=list)  # obligations whose claim the kernel derived


def expected(spec: Spec, derived: Derived) -> list[str]:
    """The obligations this spec has, in check's order (Def 3.1 .. Thm 4.10, claims last)."""
    ids = ["wellformed.space", "wellformed.region", "drift.modulus"]
    ids += ["drift.dynamics"] if spec.dynamics is not None else []
    ids += ["drift.trajectory"] if spec.has_trajectory else []
    kinds = [exact_shape(c.g, spec) for c in spec.constraints]
    ids += ["erosion.soundness"] if any(kinds) or derived.radii == [] else []
    ids += ["erosion.sos"] if not all(kinds) else []  # check's SOS path, with or without a `sos:` key
    ids += ["erosion.interior", "sampling.latency_safety", "regeneration.axiom", "horizon.continuous",
            "horizon.sampled", "regeneration.latency", "horizon.trigger"]
    ids += ["horizon.trajectory"] if spec.has_trajectory else []
    ids += ["composition.binding"] if spec.several_drifts else []
    ids += ["claims.robust_region"] if spec.claimed_region is not None else []
    ids += ["claims.trigger_time"] if spec.claimed_trigger is not None else []
    return ids


def _claims(certificate: dict) -> dict[int, sos.Embedded]:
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


def _rate(spec: Spec, certificate: dict) -> tuple[Spec, dynamics.Bound | None]:
    """A `dynamics:` spec with the drift bound the kernel proves (`dynamics.derive`) as its drift
    when the spec states none; the certificate's bound and witness are the evidence."""
    if spec.dynamics is None:
        return spec, None
    stated = spec.drift[0][0] if spec.drift is not None and len(spec.drift) == 1 and not spec.drift[0][1] else None
    claimed = _number(certificate.get("body", {}).get("quantities", {}), "drift_bound")
    bound = dynamics.derive(spec.dynamics, spec.norm, spec.weights, claimed, _escape(certificate, "drift.dynamics"),
                            stated)
    if spec.drift is None:
        rate = bound.value if isinstance(bound.value, Fraction) else None
        spec = replace(spec, drift=None if rate is None else ((rate, Fraction(0)),))
    return spec, bound


def _escape(certificate: dict, oid: str = "regeneration.axiom") -> dict[str, Fraction]:
    """The values of an obligation's recorded counterexample or witness (evidence: the axiom's is
    checked by `statements._axiom`, the drift bound's by `dynamics.at_witness`)."""
    ob = next((o for o in certificate.get("obligations", []) if o.get("id") == oid), {})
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


def _number(data: dict, key: str) -> Fraction | Surd | None:
    return _exact(data.get(key))


def _exact(value: object) -> Fraction | Surd | None:
    """A recorded {"exact": text} as a number (None: none recorded, or not one the kernel reads)."""
    if not isinstance(value, dict) or not isinstance(value.get("exact"), str):
        return None
    try:
        return polynomial(value["exact"], ()).get((), Fraction(0))
    except Unsupported:
        return None


def _quantities(spec: Spec, derived: Derived, q: dict, out: Judgement) -> None:
    radii = q.get("erosion_radii", [])
    if derived.radii:
        recorded = [_exact(r) for r in radii]
        if recorded != derived.radii:
            out.refused.append(("quantities.erosion_radii", f"the certificate says r = {', '.join(map(str, recorded))}; "
                                f"from the spec r = w(dt + L_reg) = {', '.join(map(str, derived.radii))}"))
    if not derived.unshared and derived.radii:
        texts = [c.get("exact", "") for c in q.get("robust_region", {}).get("constraints", [])]
        try:
            recorded = [constraint(t, spec.coordinates) for t in texts]
        except Unsupported as exc:
            out.refused.append(("quantities.robust_region", f"cannot be read: {exc}"))
            recorded = None
        if recorded is not None and not same_region(recorded, [p for p, _ in derived.region]):
            out.refused.append(("quantities.robust_region", f"the certificate says {' and '.join(texts) or 'nothing'}; "
                                f"the spec gives {' and '.join(_show(p, spec) for p, _ in derived.region)}"))
    for key, value in derived.quantities.items():
        recorded = _number(q, key)
        if recorded != value:
            out.refused.append((f"quantities.{key}", f"the certificate says {recorded if recorded is not None else 'nothing'}; "
                                f"from the spec {key} = {value}"))
    for key, (lo, hi) in derived.brackets.items():
        recorded = _number(q, key)
        if recorded is None or compare(recorded, lo) < 0 or compare(recorded, hi) > 0:
            out.refused.append((f"quantities.{key}", f"the certificate says {recorded if recorded is not None else 'nothing'}; "
                                f"from the spec and the checked evidence {key} lies in [{lo}, {hi}]"))
    binding = q.get("tau_star", {}).get("binding")
    if derived.binding is not None and len(spec.constraints) > 1 and binding != derived.binding:
        out.refused.append(("quantities.tau_star.binding", f"the certificate names {binding!r}; the spec's binding "
                            f"constraint is {derived.binding!r}"))


def _show(p: Poly, spec: Spec) -> str:
    terms = []
    for mono, c in sorted(p.items(), reverse=True):
        names = "*".join(f"{n}**{e}" if e > 1 else n for n, e in zip(spec.coordinates, mono) if e)
        terms.append(f"{c}*{names}" if names else str(c))
    return " + ".join(terms) + " >= 0"


SHIFTED = ("erosion.soundness", "sampling.latency_safety", "claims.robust_region", "horizon.continuous",
           "horizon.sampled", "horizon.trigger", "claims.trigger_time", "composition.binding")


def _either(term):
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
    index = {name: i for i, name in enumerate(script.constants)}
    nv = len(script.constants)
    atoms = [a for t in script.assertions for a in sos.as_atoms(_either(t), {}, index, nv)]
    n = len(spec.coordinates)

    def point(i: int, base: str) -> Poly:
        name = spec.coordinates[i]
        # a coordinate is always the constant c!name (cips_verify.names): read bare, the coordinate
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


def judge(certificate: dict, spec_text: str) -> Judgement:
    out = Judgement()
    try:
        spec, bound = _rate(binding(read(spec_text)), certificate)
        claimed_tau = _number(certificate.get("body", {}).get("quantities", {}), "tau_star")
        derived = derive(spec, _claims(certificate), _escape(certificate), brackets.collect(certificate, spec),
                         claimed_tau)
        if bound is not None:
            derived.decisions["drift.dynamics"] = Decision(bound.verdict, bound.reason)
            if bound.below is not None:
                out.refused.append(("quantities.drift_bound", bound.below))
    except (Unsupported, KeyError, TypeError, ValueError) as exc:
        out.undecided.append(("spec", f"the kernel cannot build the statements of this spec: {exc}"))
        return out
    body = certificate.get("body", {})
    if body.get("spec", {}).get("name") != spec.name:
        out.refused.append(("spec.name", f"the certificate is of {body.get('spec', {}).get('name')!r}, the spec is "
                            f"{spec.name!r}: it was moved to another spec"))
    obligations = {ob.get("id"): ob for ob in certificate.get("obligations", [])}
    wanted = expected(spec, derived)
    for oid in wanted:
        if oid not in obligations:
            out.refused.append((oid, "is an obligation of this spec, but the certificate does not have it (dropped)"))
    for oid in obligations:
        if oid not in wanted:
            out.refused.append((oid, "is not an obligation of this spec"))
    _quantities(spec, derived, body.get("quantities", {}), out)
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
            out.refused.append((oid, f"the certificate records {claimed}, but from the spec it is {decision.verdict}: "
                                f"{decision.reason}"))
            continue
        bad = [q.get("name", "") for q in ob.get("queries", []) if oid in SHIFTED and _index(q.get("name", "")) is not None
               and q.get("status") == "unsat" and not relevant(spec, derived, _index(q["name"]), q.get("smt2", ""))]
        if bad:
            out.refused.append((oid, f"query '{bad[0]}' does not state the spec's statement (no bad event of "
                                f"{bad[0].split(' ')[0]} in it)"))
            continue
        out.rederived.append(oid)
    return out
