"""Plans as RDF: individuals of the sous ontology, one named graph per plan (DESIGN.md, "Plans").

Seed 000, section 3.1: a task graph is functional units joining object nodes and hand nodes through one
motion node; this module writes a :class:`kb.model.Plan` as individuals of those ontology classes and
reads it back.  The RDF alone rebuilds the plan: ``graph_to_plan(plan_to_graph(p)) == p``.

Layout of one plan graph (its name is the plan IRI ``https://w3id.org/sous/plan/<id>``)::

    <plan/ID>              a sous:Plan ; sous:hasUnit <plan/ID/unit/u5> ; sous:usesHand sous:left ...
    <plan/ID/unit/u5>      a sous:FunctionalUnit, sous:MainUnit ; sous:unitId "u5" ;
                           sous:hasMotionNode <plan/ID/unit/u5/motion> ; sous:assignedHand sous:right ;
                           sous:startTime 8.0 ; sous:endTime 14.0 ; sous:hasInput <plan/ID/node/...>
    <plan/ID/object/knife> a sous:Knife ; sous:objectName "knife"
    <plan/ID/node/o/...>   a sous:ObjectNode ; sous:ofObject ... ; sous:hasPlace ... ; sous:hasState ...
    <plan/ID/node/h/...>   a sous:HandNode ; sous:ofHand sous:right ; sous:holdsObject <plan/ID/object/knife>

Nodes are named by their content (object, place, states; hand, held object), so the output node of one
unit *is* the input node of the next, as in the paper's graph.  OWL has no order; the order of the plan's
units, hands, initial and final nodes, and of each unit's inputs, outputs and hands, is kept as ``rdf:List``
values of the small :class:`SOUS_PLAN` vocabulary, together with the plan's solver statistics.
"""

from __future__ import annotations

import functools
import hashlib
import json
import re
from collections.abc import Iterable
from decimal import Decimal
from pathlib import Path
from urllib.parse import quote

from rdflib import OWL, RDF, RDFS, XSD, BNode, Dataset, Graph, Literal, Namespace, URIRef
from rdflib.collection import Collection
from rdflib.namespace import DefinedNamespace
from rdflib.term import Node as RDFNode

from kb.model import (
    FunctionalUnit,
    HandNode,
    InsertedFor,
    MotionNode,
    Node,
    ObjectNode,
    Plan,
    SourceSpan,
)
from ontology.namespace import ONTOLOGY_IRI, SOUS, SOUS_IRI, bind_prefixes

__all__ = [
    "PLAN_BASE",
    "PLAN_NS",
    "SOUS_PLAN",
    "ONTOLOGY_GRAPH",
    "PlanRDFError",
    "plan_id",
    "plan_iri",
    "plan_to_graph",
    "graph_to_plan",
    "plans_to_dataset",
    "dataset_to_plans",
    "write_plan_ttl",
    "read_plan_file",
    "plan_graphs_in",
    "ordering_triples",
]

PLAN_BASE = "https://w3id.org/sous/plan/"
"""Every plan IRI is ``PLAN_BASE + id``; its individuals live below it."""

PLAN_NS = Namespace(PLAN_BASE)

ONTOLOGY_GRAPH = ONTOLOGY_IRI
"""Name of the graph that holds the ontology in a store or query dataset (queries use its classes)."""

_ID_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")


class SOUS_PLAN(DefinedNamespace):  # noqa: N801 - named like rdflib's namespaces
    """What a plan's RDF keeps beyond the ontology: the order of collections OWL leaves unordered."""

    _NS = Namespace("https://w3id.org/sous/plan-order#")
    _fail = True

    unitOrder: URIRef  # Plan -> rdf:List of its units, in the plan's order
    handOrder: URIRef  # Plan or FunctionalUnit -> rdf:List of hands (a unit's acting hand first)
    initialOrder: URIRef  # Plan -> rdf:List of initial object nodes
    finalOrder: URIRef  # Plan -> rdf:List of final object nodes
    inputOrder: URIRef  # FunctionalUnit -> rdf:List of its input nodes
    outputOrder: URIRef  # FunctionalUnit -> rdf:List of its output nodes
    stats: URIRef  # Plan -> JSON text of the solver statistics
    termName: URIRef  # a class or state of the plan's extension -> its name in the plan (Plan.extension)


END_OF_PLAN = "end"
"""What kb.model.InsertedFor.unit says for a unit inserted for the plan's final nodes."""


class PlanRDFError(ValueError):
    """A plan cannot be written as, or read from, RDF; the message names the unit, term or triple."""


# ---------------------------------------------------------------------------------------------- naming


def plan_id(plan: Plan) -> str:
    """A stable content hash of ``plan`` (its JSON without solver statistics), 16 hex digits."""
    return _content_hash(plan)


def _content_hash(plan: Plan) -> str:
    data = plan.to_json()
    data.pop("stats", None)
    text = json.dumps(data, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def plan_iri(pid: str) -> URIRef:
    """The IRI ``https://w3id.org/sous/plan/<pid>`` of a plan (and of its named graph)."""
    if not _ID_RE.match(pid):
        raise PlanRDFError(f"plan id {pid!r} is not usable in an IRI: use letters, digits, '.', '_', '-'")
    return PLAN_NS[pid]


def _seg(text: str) -> str:
    return quote(text, safe="")


@functools.cache
def _ontology_terms() -> tuple[frozenset[str], frozenset[str], frozenset[str], frozenset[str]]:
    """Local names of the ontology's location individuals, states, hands, and all classes."""
    from ontology.load import load_graph

    graph = load_graph()
    local = len(SOUS_IRI)

    def names(cls: URIRef) -> frozenset[str]:
        classes = set(graph.transitive_subjects(RDFS.subClassOf, cls))
        return frozenset(
            str(s)[local:]
            for c in classes
            for s in graph.subjects(RDF.type, c)
            if isinstance(s, URIRef) and str(s).startswith(SOUS_IRI)
        )

    owl_class = URIRef("http://www.w3.org/2002/07/owl#Class")
    classes = frozenset(
        str(s)[local:]
        for s in graph.subjects(RDF.type, owl_class)
        if isinstance(s, URIRef) and str(s).startswith(SOUS_IRI)
    )
    return names(SOUS.Location), names(SOUS.ObjectState), names(SOUS.Hand), classes


def _term(name: str, kind: str, where: str) -> URIRef:
    """The sous IRI of ``name``, which must be an ontology term of ``kind`` (class, state, hand)."""
    locations, states, hands, classes = _ontology_terms()
    known = {"class": classes, "state": states, "hand": hands}[kind]
    if name not in known:
        raise PlanRDFError(
            f"{where}: {name!r} is not a {kind} of the sous ontology (known: {', '.join(sorted(known))})"
        )
    return URIRef(SOUS_IRI + name)


def _local(term: RDFNode, where: str) -> str:
    if not isinstance(term, URIRef) or not str(term).startswith(SOUS_IRI):
        raise PlanRDFError(f"{where}: {term!r} is not a sous ontology term")
    return str(term)[len(SOUS_IRI) :]


def _decimal(value: float) -> Literal:
    return Literal(Decimal(repr(float(value))), datatype=XSD.decimal)


# ---------------------------------------------------------------------------------------------- writing


class _Writer:
    """Builds the graph of one plan; nodes and objects are minted once per distinct content."""

    def __init__(self, plan: Plan, pid: str) -> None:
        self.plan = plan
        self.iri = plan_iri(pid)
        self.base = str(self.iri) + "/"
        self.graph = bind_prefixes(Graph(identifier=self.iri))
        self.graph.bind("plan", PLAN_NS)
        self.graph.bind("order", SOUS_PLAN._NS)
        self.objects: dict[str, URIRef] = {}
        self.types: dict[str, str] = {}
        self.extension = {name: (iri, parent) for name, iri, parent in plan.extension}
        self.declared: set[str] = set()

    def term(self, name: str, kind: str, where: str) -> URIRef:
        """An ontology term (:func:`_term`), or a class or state of the plan's extension, declared in
        the graph the first time: a subclass of its parent, or an individual of sous:ObjectState."""
        if name not in self.extension:
            return _term(name, kind, where)
        iri_text, parent = self.extension[name]
        if (parent == "ObjectState") != (kind == "state"):
            raise PlanRDFError(f"{where}: {name!r} of the plan's extension is not a {kind} (its parent is {parent})")
        iri = URIRef(iri_text)
        if name not in self.declared:
            self.declared.add(name)
            if kind == "state":
                self.add(iri, RDF.type, OWL.NamedIndividual)
                self.add(iri, RDF.type, SOUS.ObjectState)
            else:
                self.add(iri, RDF.type, OWL.Class)
                self.add(iri, RDFS.subClassOf, _term(parent, "class", f"{where}: parent of {name!r}"))
            self.add(iri, SOUS_PLAN.termName, Literal(name))
        return iri

    def add(self, s: RDFNode, p: URIRef, o: RDFNode) -> None:
        self.graph.add((s, p, o))

    def object_iri(self, name: str) -> URIRef:
        iri = self.objects.get(name)
        if iri is None:
            iri = self.objects[name] = URIRef(self.base + "object/" + _seg(name))
            self.add(iri, SOUS.objectName, Literal(name))
        return iri

    def place(self, place: str, where: str) -> URIRef:
        locations, _, hands, _ = _ontology_terms()
        if place in locations:
            return URIRef(SOUS_IRI + place)
        if place.endswith("_hand") and place[:-5] in hands:
            return URIRef(SOUS_IRI + place[:-5])
        return self.object_iri(place)

    def node(self, node: Node, where: str) -> URIRef:
        if isinstance(node, HandNode):
            path = "node/h/" + _seg(node.hand) + ("" if node.holding is None else "/" + _seg(node.holding))
            iri = URIRef(self.base + path)
            self.add(iri, RDF.type, SOUS.HandNode)
            self.add(iri, SOUS.ofHand, _term(node.hand, "hand", where))
            if node.holding is not None:
                self.add(iri, SOUS.holdsObject, self.object_iri(node.holding))
            return iri
        if not isinstance(node, ObjectNode):
            raise PlanRDFError(f"{where}: {node!r} is neither an object node nor a hand node")
        states = "".join("/" + "+".join(_seg(s) for s in node.state) for _ in node.state[:1])
        iri = URIRef(self.base + f"node/o/{_seg(node.name)}/{_seg(node.place)}{states}")
        obj = self.object_iri(node.name)
        known = self.types.setdefault(node.name, node.type)
        if known != node.type:
            raise PlanRDFError(
                f"{where}: object {node.name!r} has type {node.type!r} here but {known!r} elsewhere in the plan"
            )
        self.add(obj, RDF.type, self.term(node.type, "class", where))
        self.add(iri, RDF.type, SOUS.ObjectNode)
        self.add(iri, SOUS.ofObject, obj)
        self.add(iri, SOUS.hasPlace, self.place(node.place, where))
        for state in node.state:
            self.add(iri, SOUS.hasState, self.term(state, "state", where))
        return iri

    def ordered(self, subject: URIRef, prop: URIRef, items: Iterable[RDFNode]) -> None:
        head = BNode()
        Collection(self.graph, head, list(items))
        self.add(subject, prop, head)

    def unit(self, unit: FunctionalUnit) -> URIRef:
        where = f"unit {unit.id}"
        iri = URIRef(self.base + "unit/" + _seg(unit.id))
        g = self.add
        g(iri, RDF.type, SOUS.FunctionalUnit)
        g(iri, RDF.type, SOUS.MainUnit if unit.kind == "main" else SOUS.SubUnit)
        if unit.kind not in ("main", "sub"):
            raise PlanRDFError(f"{where}: kind {unit.kind!r} is neither 'main' nor 'sub'")
        g(iri, SOUS.unitId, Literal(unit.id))
        motion = URIRef(str(iri) + "/motion")
        g(iri, SOUS.hasMotionNode, motion)
        g(motion, RDF.type, SOUS.MotionNode)
        g(motion, RDF.type, _term(unit.motion.motion, "class", where))
        names = [name for name, _ in unit.motion.params]
        for name, value in unit.motion.params:
            # a parameter given twice (FOON's results: raw and wrapped) is a node per value
            param = URIRef(str(motion) + "/" + _seg(name) + ("/" + _seg(value) if names.count(name) > 1 else ""))
            g(motion, SOUS.hasParameter, param)
            g(param, RDF.type, SOUS.Parameter)
            g(param, SOUS.parameterName, Literal(name))
            g(param, SOUS.parameterValue, Literal(value))
        if unit.hand is not None:  # a unit that takes no hand (the food rests) has none
            g(iri, SOUS.assignedHand, _term(unit.hand, "hand", where))
        for hand in unit.occupied:
            g(iri, SOUS.occupiesHand, _term(hand, "hand", where))
        if unit.hands:
            self.ordered(iri, SOUS_PLAN.handOrder, [_term(h, "hand", where) for h in unit.hands])
        g(iri, SOUS.startTime, _decimal(unit.start))
        g(iri, SOUS.endTime, _decimal(unit.end))
        inputs = [self.node(n, where) for n in unit.inputs]
        outputs = [self.node(n, where) for n in unit.outputs]
        for n in inputs:
            g(iri, SOUS.hasInput, n)
        for n in outputs:
            g(iri, SOUS.hasOutput, n)
        self.ordered(iri, SOUS_PLAN.inputOrder, inputs)
        self.ordered(iri, SOUS_PLAN.outputOrder, outputs)
        if unit.inserted_for is not None:
            why = unit.inserted_for
            if why.unit == END_OF_PLAN:
                g(iri, SOUS.satisfiesGoalOf, self.iri)
            else:
                g(iri, SOUS.insertedFor, URIRef(self.base + "unit/" + _seg(why.unit)))
            g(iri, SOUS.satisfiesInput, self.node(why.input, where))
            g(iri, SOUS.insertionReason, Literal(why.reason))
        if unit.source is not None:
            span = URIRef(str(iri) + "/source")
            g(iri, SOUS.derivedFrom, span)
            g(span, RDF.type, SOUS.TextSpan)
            g(span, SOUS.instructionIndex, Literal(unit.source.instruction))
            g(span, SOUS.spanStart, Literal(unit.source.start))
            g(span, SOUS.spanEnd, Literal(unit.source.end))
            g(span, SOUS.spanText, Literal(unit.source.text))
        return iri

    def build(self) -> Graph:
        plan, iri, g = self.plan, self.iri, self.add
        g(iri, RDF.type, SOUS.Plan)
        g(iri, SOUS.recipeText, Literal(plan.recipe))
        g(iri, SOUS.sceneName, Literal(plan.scene))
        g(iri, SOUS.makespan, _decimal(plan.makespan))
        g(iri, SOUS.lowerBound, _decimal(plan.lower_bound))
        g(iri, SOUS.isOptimal, Literal(bool(plan.optimal)))
        hands = [_term(h, "hand", "plan hands") for h in plan.hands]
        for h in hands:
            g(iri, SOUS.usesHand, h)
        self.ordered(iri, SOUS_PLAN.handOrder, hands)
        ids = [u.id for u in plan.units]
        if len(set(ids)) != len(ids):
            raise PlanRDFError(f"unit ids repeat: {sorted({i for i in ids if ids.count(i) > 1})}")
        units = [self.unit(u) for u in plan.units]
        for u in units:
            g(iri, SOUS.hasUnit, u)
        self.ordered(iri, SOUS_PLAN.unitOrder, units)
        for prop, order, nodes in (
            (SOUS.initialNode, SOUS_PLAN.initialOrder, plan.initial),
            (SOUS.finalNode, SOUS_PLAN.finalOrder, plan.final),
        ):
            iris = [self.node(n, "plan " + ("initial" if prop == SOUS.initialNode else "final")) for n in nodes]
            for n in iris:
                g(iri, prop, n)
            self.ordered(iri, order, iris)
        g(iri, SOUS_PLAN.stats, Literal(json.dumps(plan.stats, sort_keys=True, default=str)))
        return self.graph


def plan_to_graph(plan: Plan, plan_id: str | None = None) -> Graph:
    """The plan as ontology individuals, in a graph named by the plan IRI (seed 000, 3.1-3.3).

    ``plan_id`` names the plan (``paper-potato``); by default it is :func:`plan_id`'s content hash.
    Raises PlanRDFError for a type, state, hand or motion that neither the ontology nor the plan's
    extension (:attr:`kb.model.Plan.extension`, declared in the graph) defines.
    """
    return _Writer(plan, plan_id if plan_id is not None else _content_hash(plan)).build()


def write_plan_ttl(plan: Plan, path: str | Path, plan_id: str | None = None) -> Path:
    """Write the plan's RDF as Turtle (``plan.ttl``, the twin of ``plan.json``); return the path."""
    path = Path(path)
    plan_to_graph(plan, plan_id).serialize(destination=path, format="turtle", encoding="utf-8")
    return path


def plans_to_dataset(plans: Iterable[tuple[str | None, Plan]], with_ontology: bool = True) -> Dataset:
    """A dataset with one named graph per plan and, optionally, the ontology in :data:`ONTOLOGY_GRAPH`."""
    ds = Dataset()
    bind_prefixes(ds)
    ds.bind("plan", PLAN_NS)
    if with_ontology:
        add_ontology(ds)
    for pid, plan in plans:
        add_graph(ds, plan_to_graph(plan, pid))
    return ds


def add_graph(ds: Dataset, graph: Graph) -> None:
    """Copy ``graph`` into ``ds`` as the named graph ``graph.identifier``."""
    target = ds.graph(graph.identifier)
    target += graph


def add_ontology(ds: Dataset) -> None:
    """Put the ontology into ``ds`` as the graph :data:`ONTOLOGY_GRAPH`."""
    from ontology.load import load_graph

    target = ds.graph(ONTOLOGY_GRAPH)
    target += load_graph()


# ---------------------------------------------------------------------------------------------- reading


class _Reader:
    def __init__(self, graph: Graph, iri: URIRef) -> None:
        self.graph = graph
        self.iri = iri
        self.nodes: dict[RDFNode, Node] = {}
        self.extension: dict[RDFNode, str] = dict(graph.subject_objects(SOUS_PLAN.termName))

    def term(self, value: RDFNode, where: str) -> str:
        """The name of an ontology term, or of a class or state of the plan's extension."""
        return str(self.extension[value]) if value in self.extension else _local(value, where)

    def extension_terms(self) -> tuple[tuple[str, str, str], ...]:
        """Plan.extension: each extension term with its IRI and parent (its superclass, or ObjectState)."""
        terms = []
        for iri, name in self.extension.items():
            parent = self.maybe(iri, RDFS.subClassOf)
            if parent is None:
                parent = next((t for t in self.graph.objects(iri, RDF.type) if t == SOUS.ObjectState), None)
            if parent is None:
                raise PlanRDFError(f"<{iri}> ({name}) of the plan's extension is neither a subclass nor a state")
            terms.append((str(name), str(iri), _local(parent, f"parent of <{iri}>")))
        return tuple(sorted(terms))

    def one(self, s: RDFNode, p: URIRef, what: str) -> RDFNode:
        values = list(self.graph.objects(s, p))
        if len(values) != 1:
            found = "no" if not values else f"{len(values)} values of"
            raise PlanRDFError(f"{what} <{s}> has {found} {self.graph.qname(p)}; expected exactly one")
        return values[0]

    def maybe(self, s: RDFNode, p: URIRef) -> RDFNode | None:
        return next(iter(self.graph.objects(s, p)), None)

    def text(self, s: RDFNode, p: URIRef, what: str) -> str:
        return str(self.one(s, p, what))

    def number(self, s: RDFNode, p: URIRef, what: str) -> float:
        value = self.one(s, p, what)
        try:
            return float(value.toPython() if isinstance(value, Literal) else "x")
        except (TypeError, ValueError) as exc:
            raise PlanRDFError(f"{what} <{s}>: {self.graph.qname(p)} {value!r} is not a number") from exc

    def integer(self, s: RDFNode, p: URIRef, what: str) -> int:
        value = self.one(s, p, what)
        if not isinstance(value, Literal) or not isinstance(value.toPython(), int):
            raise PlanRDFError(f"{what} <{s}>: {self.graph.qname(p)} {value!r} is not an integer")
        return int(value.toPython())

    def items(self, s: RDFNode, p: URIRef, what: str) -> list[RDFNode]:
        head = self.one(s, p, what)
        try:
            return list(Collection(self.graph, head))
        except Exception as exc:  # noqa: BLE001 - rdflib raises bare Exception on broken lists
            raise PlanRDFError(f"{what} <{s}>: {self.graph.qname(p)} is not a well-formed rdf:List") from exc

    def object_name(self, obj: RDFNode, what: str) -> str:
        return self.text(obj, SOUS.objectName, what)

    def place(self, value: RDFNode, what: str) -> str:
        if isinstance(value, URIRef) and str(value).startswith(SOUS_IRI):
            name = str(value)[len(SOUS_IRI) :]
            return name + "_hand" if name in _ontology_terms()[2] else name
        return self.object_name(value, what)

    def node(self, iri: RDFNode) -> Node:
        if iri in self.nodes:
            return self.nodes[iri]
        types = set(self.graph.objects(iri, RDF.type))
        node: Node
        if SOUS.HandNode in types:
            hand = _local(self.one(iri, SOUS.ofHand, "hand node"), f"hand node <{iri}>")
            held = self.maybe(iri, SOUS.holdsObject)
            node = HandNode(hand, None if held is None else self.object_name(held, "held object"))
        elif SOUS.ObjectNode in types:
            obj = self.one(iri, SOUS.ofObject, "object node")
            classes = [t for t in self.graph.objects(obj, RDF.type) if isinstance(t, URIRef)]
            if len(classes) != 1:
                raise PlanRDFError(f"object <{obj}> has {len(classes)} rdf:type values; expected its one class")
            states = sorted(self.term(s, f"object node <{iri}>") for s in self.graph.objects(iri, SOUS.hasState))
            node = ObjectNode(
                self.object_name(obj, "object"),
                self.term(classes[0], f"object <{obj}>"),
                self.place(self.one(iri, SOUS.hasPlace, "object node"), "place"),
                tuple(states),
            )
        else:
            raise PlanRDFError(f"<{iri}> is neither a sous:ObjectNode nor a sous:HandNode")
        self.nodes[iri] = node
        return node

    def unit(self, iri: RDFNode) -> FunctionalUnit:
        what = "unit"
        types = set(self.graph.objects(iri, RDF.type))
        if SOUS.MainUnit in types:
            kind = "main"
        elif SOUS.SubUnit in types:
            kind = "sub"
        else:
            raise PlanRDFError(f"unit <{iri}> is neither a sous:MainUnit nor a sous:SubUnit")
        motion_iri = self.one(iri, SOUS.hasMotionNode, what)
        motions = [t for t in self.graph.objects(motion_iri, RDF.type) if t != SOUS.MotionNode]
        if len(motions) != 1:
            raise PlanRDFError(f"motion node <{motion_iri}> has {len(motions)} motion classes; expected one")
        params = sorted(
            (self.text(p, SOUS.parameterName, "parameter"), self.text(p, SOUS.parameterValue, "parameter"))
            for p in self.graph.objects(motion_iri, SOUS.hasParameter)
        )
        hands: tuple[str, ...] = ()
        if self.maybe(iri, SOUS_PLAN.handOrder) is not None:
            hands = tuple(_local(h, f"unit <{iri}>") for h in self.items(iri, SOUS_PLAN.handOrder, what))
        inserted = None
        target = self.maybe(iri, SOUS.insertedFor)
        for_goal = self.maybe(iri, SOUS.satisfiesGoalOf)
        if target is not None or for_goal is not None:
            inserted = InsertedFor(
                END_OF_PLAN if target is None else self.text(target, SOUS.unitId, "unit named by sous:insertedFor"),
                self.node(self.one(iri, SOUS.satisfiesInput, what)),
                str(self.maybe(iri, SOUS.insertionReason) or ""),
            )
        source = None
        span = self.maybe(iri, SOUS.derivedFrom)
        if span is not None:
            source = SourceSpan(
                self.integer(span, SOUS.instructionIndex, "text span"),
                self.integer(span, SOUS.spanStart, "text span"),
                self.integer(span, SOUS.spanEnd, "text span"),
                self.text(span, SOUS.spanText, "text span"),
            )
        return FunctionalUnit(
            id=self.text(iri, SOUS.unitId, what),
            motion=MotionNode(_local(motions[0], f"motion node <{motion_iri}>"), tuple(params)),
            kind=kind,
            hand=(None if self.maybe(iri, SOUS.assignedHand) is None
                  else _local(self.one(iri, SOUS.assignedHand, what), f"unit <{iri}>")),
            start=self.number(iri, SOUS.startTime, what),
            end=self.number(iri, SOUS.endTime, what),
            inputs=tuple(self.node(n) for n in self.items(iri, SOUS_PLAN.inputOrder, what)),
            outputs=tuple(self.node(n) for n in self.items(iri, SOUS_PLAN.outputOrder, what)),
            hands=hands,
            inserted_for=inserted,
            source=source,
        )

    def plan(self) -> Plan:
        iri, what = self.iri, "plan"
        optimal = self.one(iri, SOUS.isOptimal, what)
        stats_text = self.maybe(iri, SOUS_PLAN.stats)
        try:
            stats = json.loads(str(stats_text)) if stats_text is not None else {}
        except json.JSONDecodeError as exc:
            raise PlanRDFError(f"plan <{iri}>: its statistics are not JSON ({exc})") from exc
        return Plan(
            units=tuple(self.unit(u) for u in self.items(iri, SOUS_PLAN.unitOrder, what)),
            hands=tuple(_local(h, "plan hands") for h in self.items(iri, SOUS_PLAN.handOrder, what)),
            makespan=self.number(iri, SOUS.makespan, what),
            optimal=bool(optimal.toPython()) if isinstance(optimal, Literal) else False,
            lower_bound=self.number(iri, SOUS.lowerBound, what),
            initial=tuple(self.node(n) for n in self.items(iri, SOUS_PLAN.initialOrder, what)),  # type: ignore[misc]
            final=tuple(self.node(n) for n in self.items(iri, SOUS_PLAN.finalOrder, what)),  # type: ignore[misc]
            recipe=self.text(iri, SOUS.recipeText, what),
            scene=self.text(iri, SOUS.sceneName, what),
            stats=stats,
            extension=self.extension_terms(),
        )


def plan_iris_in(graph: Graph) -> list[URIRef]:
    """The IRIs of the ``sous:Plan`` individuals of ``graph``, sorted."""
    return sorted(s for s in graph.subjects(RDF.type, SOUS.Plan) if isinstance(s, URIRef))


def graph_to_plan(graph: Graph, iri: URIRef | None = None) -> Plan:
    """Rebuild the plan that :func:`plan_to_graph` wrote (the inverse; seed 000, 3.1-3.3).

    ``graph`` must hold exactly one ``sous:Plan`` unless ``iri`` picks one.  Raises PlanRDFError
    naming the first missing or malformed triple.
    """
    if iri is None:
        plans = plan_iris_in(graph)
        if len(plans) != 1:
            raise PlanRDFError(f"the graph holds {len(plans)} sous:Plan individuals; expected exactly one")
        iri = plans[0]
    return _Reader(graph, iri).plan()


def plan_graphs_in(ds: Dataset) -> list[Graph]:
    """The named graphs of ``ds`` that hold a plan, sorted by name."""
    graphs = [
        g
        for g in ds.graphs()
        if isinstance(g.identifier, URIRef)
        and str(g.identifier).startswith(PLAN_BASE)
        and (g.identifier, RDF.type, SOUS.Plan) in g
    ]
    return sorted(graphs, key=lambda g: str(g.identifier))


def dataset_to_plans(ds: Dataset) -> dict[str, Plan]:
    """Every plan of ``ds``, by plan id."""
    return {str(g.identifier)[len(PLAN_BASE) :]: graph_to_plan(g, g.identifier) for g in plan_graphs_in(ds)}


def ordering_triples(graph: Graph) -> Graph:
    """The triples of ``graph`` that only keep order (``SOUS_PLAN`` values and their lists)."""
    out = Graph()
    for s, p, o in graph.triples((None, None, None)):
        if str(p).startswith(str(SOUS_PLAN._NS)):
            out.add((s, p, o))
            if isinstance(o, BNode):
                for cell in _list_cells(graph, o):
                    for t in graph.triples((cell, None, None)):
                        out.add(t)
    return out


def _list_cells(graph: Graph, head: BNode) -> list[RDFNode]:
    cells: list[RDFNode] = []
    node: RDFNode | None = head
    while node is not None and node != RDF.nil and node not in cells:
        cells.append(node)
        node = graph.value(node, RDF.rest)
    return cells


def read_plan_file(path: str | Path) -> tuple[str, Plan, Graph]:
    """Read ``plan.json`` or ``plan.ttl``; return (plan id, plan, plan graph).

    The id of a Turtle plan is the one in its plan IRI; a JSON plan gets its content hash.
    Raises PlanRDFError (a ValueError) naming the file when it is not a readable plan.
    """
    path = Path(path)
    text = path.read_text(encoding="utf-8")
    if path.suffix == ".json":
        try:
            plan = Plan.from_json(json.loads(text))
        except json.JSONDecodeError as exc:
            raise PlanRDFError(f"{path}:{exc.lineno}:{exc.colno}: not a plan JSON file: {exc.msg}") from exc
        except (KeyError, TypeError, ValueError) as exc:
            raise PlanRDFError(f"{path}: not a plan JSON file: {exc!s}") from exc
        pid = plan_id(plan)
        try:
            return pid, plan, plan_to_graph(plan, pid)
        except PlanRDFError as exc:
            raise PlanRDFError(f"{path}: {exc}") from exc
    graph = Graph()
    try:
        graph.parse(data=text, format="turtle")
    except Exception as exc:  # noqa: BLE001 - rdflib's parsers raise many unrelated types
        raise PlanRDFError(f"{path}: not a Turtle plan file: {exc}") from exc
    try:
        plan = graph_to_plan(graph)
    except PlanRDFError as exc:
        raise PlanRDFError(f"{path}: {exc}") from exc
    iri = plan_iris_in(graph)[0]
    if not str(iri).startswith(PLAN_BASE):
        raise PlanRDFError(f"{path}: the plan IRI <{iri}> is not under {PLAN_BASE}")
    pid = str(iri)[len(PLAN_BASE) :]
    named = Graph(identifier=iri)
    named += graph
    return pid, plan, named
