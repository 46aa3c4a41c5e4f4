"""Checking plans against the ontology (HermiT) and the plan structure (SHACL), in domain words.

Seed 000, 3.1.2: a hand holds at most one object; 3.1.1: an object node has one place.  A plan breaks
these when, at some moment, the units running then need one hand to hold two objects or one object to be
in two places.  :func:`situations` writes each moment as ontology individuals (the hand at time t, the
object at time t); HermiT (``ontology.load.check_consistency``) finds them inconsistent with the
functional properties ``holdsObject`` and ``hasPlace``, and the report says which moment, hand, object and
units, as a cook would.  The SHACL shapes (``kb/shapes/plan.shacl.ttl``) check the structure: every unit
has one motion node, every step a hand, a start and an end, no hand does two steps at once.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Mapping
from dataclasses import dataclass, field
from decimal import Decimal
from importlib import resources

from rdflib import RDF, Graph, URIRef
from rdflib.collection import Collection
from rdflib.namespace import OWL
from rdflib.term import BNode, Literal

from kb.rdf import PLAN_BASE, ordering_triples
from ontology.namespace import SOUS, SOUS_IRI

__all__ = ["Finding", "CheckReport", "situations", "check_plan_graphs", "check_shapes", "shapes_graph"]


@dataclass(frozen=True)
class Finding:
    """One problem: ``check`` is ``ontology`` (HermiT) or ``shape`` (SHACL); ``where`` names plan and unit."""

    check: str
    plan: str
    where: str
    message: str

    def __str__(self) -> str:
        return f"{self.plan}: {self.where}: {self.message}" if self.where else f"{self.plan}: {self.message}"


@dataclass
class CheckReport:
    """The outcome of :func:`check_plan_graphs` over some plans."""

    plans: list[str]
    findings: list[Finding] = field(default_factory=list)
    consistent: bool | None = None  # None when the reasoner was not run
    conforms: bool = True
    reasoner_seconds: float = 0.0

    @property
    def ok(self) -> bool:
        return not self.findings and self.consistent is not False and self.conforms


def _pid(iri: URIRef) -> str:
    return str(iri)[len(PLAN_BASE) :] if str(iri).startswith(PLAN_BASE) else str(iri)


def _name(graph: Graph, term) -> str:
    named = graph.value(term, SOUS.objectName)
    if named is not None:
        return str(named)
    return str(term)[len(SOUS_IRI) :] if str(term).startswith(SOUS_IRI) else str(term)


def _seconds(value: Decimal) -> str:
    return f"{value.normalize():f} s"


def situations(graph: Graph) -> tuple[Graph, list[tuple[str, str]]]:
    """The plan's moments as individuals, and the clashes among them in domain words.

    For each unit start t, every unit running at t (start <= t < end) contributes its input hand nodes
    (what each hand holds) and input object nodes (where each object is) to "the hand at t" and "the
    object at t".  Returns (graph of those individuals plus owl:AllDifferent over the plan's objects,
    [(unit ids, message)] for every moment where a hand holds two objects or an object is in two places).
    """
    out = Graph()
    clashes: list[tuple[str, str]] = []
    for plan in graph.subjects(RDF.type, SOUS.Plan):
        units = []
        for u in graph.objects(plan, SOUS.hasUnit):
            start, end = graph.value(u, SOUS.startTime), graph.value(u, SOUS.endTime)
            if isinstance(start, Literal) and isinstance(end, Literal):
                units.append((Decimal(str(start)), Decimal(str(end)), str(graph.value(u, SOUS.unitId)), u))
        base = str(plan) + "/check/"
        for t in sorted({s for s, _, _, _ in units}):
            active = sorted((uid, u) for s, e, uid, u in units if s <= t < e)
            holds: dict[URIRef, dict] = defaultdict(dict)
            places: dict[URIRef, dict] = defaultdict(dict)
            for uid, u in active:
                for node in graph.objects(u, SOUS.hasInput):
                    hand, held = graph.value(node, SOUS.ofHand), graph.value(node, SOUS.holdsObject)
                    if hand is not None and held is not None:
                        holds[hand].setdefault(held, []).append(uid)
                    obj, place = graph.value(node, SOUS.ofObject), graph.value(node, SOUS.hasPlace)
                    if obj is not None and place is not None:
                        places[obj].setdefault(place, []).append(uid)
            stamp = f"t{t.normalize():f}"
            for hand, held in holds.items():
                iri = URIRef(base + f"{stamp}/hand/{_name(graph, hand)}")
                out.add((iri, RDF.type, SOUS.HandNode))
                out.add((iri, SOUS.ofHand, hand))
                for obj in held:
                    out.add((iri, SOUS.holdsObject, obj))
                if len(held) > 1:
                    what = " and ".join(sorted(_name(graph, o) for o in held))
                    who = ", ".join(sorted({x for ids in held.values() for x in ids}))
                    clashes.append(
                        (
                            who,
                            f"at {_seconds(t)} the {_name(graph, hand)} hand holds {what} at once "
                            f"(units {who}); a hand holds at most one object",
                        )
                    )
            for obj, where in places.items():
                iri = URIRef(base + f"{stamp}/object/{_name(graph, obj)}")
                out.add((iri, RDF.type, SOUS.ObjectNode))
                out.add((iri, SOUS.ofObject, obj))
                for place in where:
                    out.add((iri, SOUS.hasPlace, place))
                if len(where) > 1:
                    what = " and ".join(sorted(_name(graph, p) for p in where))
                    who = ", ".join(sorted({x for ids in where.values() for x in ids}))
                    clashes.append(
                        (
                            who,
                            f"at {_seconds(t)} {_name(graph, obj)} is in two places at once: {what} (units {who})",
                        )
                    )
        objects = sorted({o for o in graph.subjects(SOUS.objectName, None) if isinstance(o, URIRef)})
        if len(objects) > 1:
            node, members = BNode(), BNode()
            out.add((node, RDF.type, OWL.AllDifferent))
            Collection(out, members, objects)
            out.add((node, OWL.members, members))
    return out, clashes


def shapes_graph() -> Graph:
    """The SHACL shapes of a plan graph (package data ``kb/shapes/plan.shacl.ttl``)."""
    text = resources.files("kb").joinpath("shapes/plan.shacl.ttl").read_text(encoding="utf-8")
    return Graph().parse(data=text, format="turtle")


def check_shapes(pid: str, graph: Graph) -> list[Finding]:
    """SHACL violations of one plan graph (pyshacl), each with the unit it concerns."""
    import pyshacl

    from ontology.load import load_graph

    conforms, results, _ = pyshacl.validate(
        graph,
        shacl_graph=shapes_graph(),
        ont_graph=load_graph(),
        inference="none",
        advanced=True,
        allow_warnings=True,
    )
    if conforms:
        return []
    sh = "http://www.w3.org/ns/shacl#"
    findings = []
    for result in results.subjects(RDF.type, URIRef(sh + "ValidationResult")):
        focus = results.value(result, URIRef(sh + "focusNode"))
        message = str(results.value(result, URIRef(sh + "resultMessage")) or "violates the plan shape")
        value = results.value(result, URIRef(sh + "value"))
        unit = graph.value(focus, SOUS.unitId)
        where = f"unit {unit}" if unit is not None else _name(graph, focus)
        if value is not None and str(value).startswith(SOUS_IRI):
            message += (
                f" ({_name(graph, value)} hand)"
                if (value, RDF.type, SOUS.Hand) in load_graph()
                else f" ({_name(graph, value)})"
            )
        findings.append(Finding("shape", pid, where, message))
    return sorted(set(findings), key=str)


def check_plan_graphs(graphs: Mapping[str, Graph], reasoner: bool = True, shapes: bool = True) -> CheckReport:
    """Check plans (by id) with HermiT over ontology + plans and with the SHACL shapes.

    One reasoner run covers every plan; when it finds the plans inconsistent, the clashing moments are
    reported per plan in domain words (or the reasoner's own explanation when none is found).
    Raises ``ontology.load.ReasonerUnavailableError`` if Java is missing and ``reasoner`` is true.
    """
    report = CheckReport(sorted(graphs))
    for pid in sorted(graphs):
        if shapes:
            report.findings += check_shapes(pid, graphs[pid])
    report.conforms = not report.findings
    if reasoner:
        from ontology.load import check_consistency

        extra: list[Graph] = []
        clashes: list[Finding] = []
        for pid in sorted(graphs):
            graph = graphs[pid]
            plain = Graph()
            plain += graph
            plain -= ordering_triples(graph)
            moments, found = situations(graph)
            extra += [plain, moments]
            clashes += [Finding("ontology", pid, "", message) for _, message in found]
        result = check_consistency(extra)
        report.consistent = result.consistent
        report.reasoner_seconds = result.seconds
        if not result.consistent:
            report.findings += clashes or [
                Finding(
                    "ontology",
                    ", ".join(sorted(graphs)),
                    "",
                    f"inconsistent with the ontology: {result.explanation}",
                )
            ]
        elif result.inconsistent_classes:
            report.findings.append(Finding("ontology", "ontology", "", result.explanation))
    return report
