"""The sous ontology (seed 000, 3.1-3.2): the term contract, labels, OWL 2 DL hygiene, HermiT consistency."""

from __future__ import annotations

import shutil
from collections import defaultdict
from importlib import resources

import pytest
from rdflib import Graph, Literal, URIRef
from rdflib.namespace import OWL, RDF, RDFS, SKOS

from ontology import SOUS, SOUS_IRI, ReasonerUnavailableError, check_consistency, load_graph, ontology_files
from ontology.load import explain_clashes, subclasses_closure, superclasses
from ontology.namespace import ONTOLOGY_IRI, bind_prefixes

requires_java = pytest.mark.skipif(shutil.which("java") is None, reason="HermiT needs Java on PATH")

# The term contract (notes/ontology-terms.md), written out independently of the ontology file.
FOODS = "Potato Pork Onion Carrot Tomato Egg Garlic".split()
SEASONINGS = "Oil Salt Pepper Water Sugar".split()
TOOLS = "Knife Spatula Peeler Spoon Whisk Ladle".split()
CONTAINERS = "CuttingBoard Bowl FryingPan Pot Plate Cup Jug SaltShaker PepperShaker".split()
APPLIANCES = ["Stove"]
OBJECT_TYPES = {"Food": FOODS, "Seasoning": SEASONINGS, "Tool": TOOLS, "Container": CONTAINERS,
                "Appliance": APPLIANCES}
MAIN_MOTIONS = "Cut Peel Pour Place Mix Stir Heat Boil Fry StirFry TurnOn TurnOff Season".split()
SUB_MOTIONS = "PickAndPlace Grasp Release HandOver".split()
STATES = ("whole cut_half sliced chopped diced peeled mixed stirred hot boiled fried stir_fried flipped seasoned "
          "covered coated spread rolled marinated drained dried divided lined kneaded shaped pressed mashed squeezed "
          "on off clean dirty raw cooled rested").split()
PLACES = {"left_storage": "StorageSpace", "right_storage": "StorageSpace", "work_space": "WorkSpace",
          "stove": "StoveArea"}
HANDS = ["left", "right"]
GRAPH_CLASSES = {"Node": None, "ObjectNode": "Node", "HandNode": "Node", "MotionNode": "Node",
                 "FunctionalUnit": None, "MainUnit": "FunctionalUnit", "SubUnit": "FunctionalUnit",
                 "Plan": None, "TextSpan": None, "Parameter": None}
# Object properties: (domain, range, functional); range None = a union class.
OBJECT_PROPERTIES = {
    "hasInput": ("FunctionalUnit", "Node", False), "hasOutput": ("FunctionalUnit", "Node", False),
    "hasMotionNode": ("FunctionalUnit", "MotionNode", True),
    "ofObject": ("ObjectNode", "PhysicalObject", True),
    "hasPlace": ("ObjectNode", None, True), "hasState": ("ObjectNode", "ObjectState", False),
    "ofHand": ("HandNode", "Hand", True), "holdsObject": ("HandNode", "PhysicalObject", True),
    "assignedHand": ("FunctionalUnit", "Hand", True), "occupiesHand": ("FunctionalUnit", "Hand", False),
    "insertedFor": ("FunctionalUnit", "FunctionalUnit", False), "satisfiesInput": ("FunctionalUnit", "Node", False),
    "satisfiesGoalOf": ("FunctionalUnit", "Plan", False),
    "derivedFrom": ("MainUnit", "TextSpan", False), "hasParameter": ("MotionNode", "Parameter", False),
    "hasUnit": ("Plan", "FunctionalUnit", False), "usesHand": ("Plan", "Hand", False),
    "initialNode": ("Plan", "ObjectNode", False), "finalNode": ("Plan", "ObjectNode", False),
}
DATATYPE_PROPERTIES = {
    "unitId": "string", "startTime": "decimal", "endTime": "decimal", "insertionReason": "string",
    "parameterName": "string", "parameterValue": "string", "spanStart": "integer", "spanEnd": "integer",
    "spanText": "string", "instructionIndex": "integer", "makespan": "decimal", "lowerBound": "decimal",
    "isOptimal": "boolean", "recipeText": "string", "sceneName": "string", "objectName": "string",
}
XSD_NS = "http://www.w3.org/2001/XMLSchema#"

PREFIXES = """@prefix sous: <https://w3id.org/sous/ontology#> .
@prefix ex: <https://example.org/test#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
"""

# Seed 000, Fig. 3: "cut potato in half" as one functional unit, with the knife in the right hand.
FIG3_CUT_POTATO = PREFIXES + """
ex:potato a sous:Potato ; sous:objectName "potato" .
ex:board a sous:CuttingBoard ; sous:objectName "cutting_board" .
ex:knife a sous:Knife ; sous:objectName "knife" .
ex:potato_whole a sous:ObjectNode ; sous:ofObject ex:potato ; sous:hasPlace ex:board ;
    sous:hasState sous:whole .
ex:potato_half a sous:ObjectNode ; sous:ofObject ex:potato ; sous:hasPlace ex:board ;
    sous:hasState sous:cut_half .
ex:knife_held a sous:ObjectNode ; sous:ofObject ex:knife ; sous:hasPlace sous:right ;
    sous:hasState sous:clean .
ex:knife_used a sous:ObjectNode ; sous:ofObject ex:knife ; sous:hasPlace sous:right ;
    sous:hasState sous:dirty .
ex:right_knife a sous:HandNode ; sous:ofHand sous:right ; sous:holdsObject ex:knife .
ex:cut a sous:MotionNode, sous:Cut ; sous:hasParameter ex:half .
ex:half a sous:Parameter ; sous:parameterName "manner" ; sous:parameterValue "half" .
ex:span a sous:TextSpan ; sous:instructionIndex 0 ; sous:spanStart 0 ; sous:spanEnd 25 ;
    sous:spanText "Cut a potato into half" .
ex:u1 a sous:MainUnit ; sous:unitId "u1" ; sous:hasMotionNode ex:cut ;
    sous:hasInput ex:potato_whole, ex:knife_held, ex:right_knife ;
    sous:hasOutput ex:potato_half, ex:knife_used, ex:right_knife ;
    sous:assignedHand sous:right ; sous:occupiesHand sous:right ; sous:derivedFrom ex:span ;
    sous:startTime 0.0 ; sous:endTime 4.5 .
ex:plan a sous:Plan ; sous:hasUnit ex:u1 ; sous:usesHand sous:left, sous:right ;
    sous:initialNode ex:potato_whole ; sous:finalNode ex:potato_half ; sous:makespan 4.5 ;
    sous:isOptimal true ; sous:sceneName "paper-potato" ; sous:recipeText "Cut a potato into half." .
"""


def _turtle(text: str) -> Graph:
    return Graph().parse(data=text, format="turtle")


@pytest.fixture(scope="module")
def core() -> Graph:
    """sous.ttl alone (without the reader's lexicon.ttl), the file this contract is about."""
    text = (resources.files("ontology") / "sous.ttl").read_text(encoding="utf-8")
    return bind_prefixes(Graph()).parse(data=text, format="turtle")


def _english_label(graph: Graph, term: URIRef) -> str:
    labels = [o for o in graph.objects(term, RDFS.label) if isinstance(o, Literal) and o.language == "en"]
    assert len(labels) == 1, f"{term} has {len(labels)} English labels"
    return str(labels[0])


def test_sous_ttl_is_an_owl_ontology_with_version_and_comment(core: Graph) -> None:
    assert (ONTOLOGY_IRI, RDF.type, OWL.Ontology) in core
    assert core.value(ONTOLOGY_IRI, OWL.versionInfo) == Literal("0.1.0")
    assert "functional unit" in str(core.value(ONTOLOGY_IRI, RDFS.comment))


def test_object_classes_follow_table_1(core: Graph) -> None:
    physical = subclasses_closure(core, SOUS.PhysicalObject)
    for type_name, members in OBJECT_TYPES.items():
        assert (SOUS[type_name], RDFS.subClassOf, SOUS.PhysicalObject) in core
        for name in members:
            assert (SOUS[name], RDF.type, OWL.Class) in core
            assert superclasses(core, SOUS[name]) == {SOUS[name], SOUS[type_name], SOUS.PhysicalObject}
            assert SOUS[name] in physical
    assert len(physical) == 1 + len(OBJECT_TYPES) + sum(map(len, OBJECT_TYPES.values()))


def test_motions_follow_table_2(core: Graph) -> None:
    for name in MAIN_MOTIONS:
        assert superclasses(core, SOUS[name]) == {SOUS[name], SOUS.MainMotion, SOUS.Motion}
    for name in SUB_MOTIONS:
        assert superclasses(core, SOUS[name]) == {SOUS[name], SOUS.SubMotion, SOUS.Motion}


def test_task_graph_classes_follow_section_3_1(core: Graph) -> None:
    for name, parent in GRAPH_CLASSES.items():
        assert (SOUS[name], RDF.type, OWL.Class) in core
        expected = {SOUS[name]} | ({SOUS[parent]} if parent else set())
        assert superclasses(core, SOUS[name]) == expected


def test_individuals_are_typed_and_pairwise_different(core: Graph) -> None:
    groups = {"ObjectState": {s: "ObjectState" for s in STATES}, "Location": PLACES,
              "Hand": {h: "Hand" for h in HANDS}}
    all_different = []
    for node in core.subjects(RDF.type, OWL.AllDifferent):
        all_different.append({str(m)[len(SOUS_IRI):] for m in core.items(core.value(node, OWL.members))})
    for group, members in groups.items():
        for name, cls in members.items():
            assert (SOUS[name], RDF.type, OWL.NamedIndividual) in core
            assert (SOUS[name], RDF.type, SOUS[cls]) in core
            assert SOUS[group] in superclasses(core, SOUS[cls])
        assert set(members) in all_different, f"no owl:AllDifferent over exactly the {group} individuals"


def test_properties_have_the_contract_domains_ranges_and_functionality(core: Graph) -> None:
    for name, (domain, rng, functional) in OBJECT_PROPERTIES.items():
        prop = SOUS[name]
        assert (prop, RDF.type, OWL.ObjectProperty) in core
        assert core.value(prop, RDFS.domain) == SOUS[domain]
        if rng is not None:
            assert core.value(prop, RDFS.range) == SOUS[rng]
        assert ((prop, RDF.type, OWL.FunctionalProperty) in core) == functional, name
        _english_label(core, prop)
    union = core.value(SOUS.hasPlace, RDFS.range)
    assert set(core.items(core.value(union, OWL.unionOf))) >= {SOUS.Location, SOUS.PhysicalObject}
    for name, datatype in DATATYPE_PROPERTIES.items():
        prop = SOUS[name]
        assert (prop, RDF.type, OWL.DatatypeProperty) in core
        assert core.value(prop, RDFS.range) == URIRef(XSD_NS + datatype)
        assert ((prop, RDF.type, OWL.FunctionalProperty) in core) == (name in ("startTime", "endTime")), name
        _english_label(core, prop)


def test_every_class_and_individual_has_label_synonym_and_comment(core: Graph) -> None:
    terms = set(core.subjects(RDF.type, OWL.Class)) | set(core.subjects(RDF.type, OWL.NamedIndividual))
    terms = {t for t in terms if isinstance(t, URIRef)}
    contract = (1 + sum(len(m) + 1 for m in OBJECT_TYPES.values()) + 4 + 1 + 1 + 3 + len(MAIN_MOTIONS)
                + len(SUB_MOTIONS) + len(GRAPH_CLASSES) + len(PLACES) + len(STATES) + len(HANDS))
    assert len(terms) == contract == 111
    for term in terms:
        label = _english_label(core, term)
        assert label == label.lower(), f"{term}: label {label!r} is not lower case"
        alts = list(core.objects(term, SKOS.altLabel))
        assert alts and all(a.language == "en" for a in alts), f"{term} has no English skos:altLabel"
        assert core.value(term, RDFS.comment) is not None, f"{term} has no rdfs:comment"
    assert _english_label(core, SOUS.CuttingBoard) == "cutting board"
    assert _english_label(core, SOUS.StirFry) == "stir-fry"
    assert _english_label(core, SOUS.PickAndPlace) == "pick and place"
    assert Literal("saute", lang="en") in set(core.objects(SOUS.StirFry, SKOS.altLabel))
    assert Literal("skillet", lang="en") in set(core.objects(SOUS.FryingPan, SKOS.altLabel))


def test_namespace_lists_exactly_the_terms_of_sous_ttl(core: Graph) -> None:
    in_file = {s for s in core.subjects() if isinstance(s, URIRef) and str(s).startswith(SOUS_IRI)}
    in_namespace = {SOUS[name] for name in SOUS.__annotations__}
    assert in_namespace == in_file
    with pytest.raises(AttributeError):
        _ = SOUS.CutingBoard


def test_owl2_dl_no_punning_and_no_class_as_value(core: Graph) -> None:
    classes = set(core.subjects(RDF.type, OWL.Class))
    individuals = set(core.subjects(RDF.type, OWL.NamedIndividual))
    properties = set(core.subjects(RDF.type, OWL.ObjectProperty)) | set(
        core.subjects(RDF.type, OWL.DatatypeProperty))
    assert not classes & individuals and not classes & properties and not individuals & properties
    for prop in properties:
        for _, value in core.subject_objects(prop):
            assert value not in classes, f"{prop} has the class {value} as a value"


def _used_as_class(graph: Graph) -> set[URIRef]:
    used = set(graph.objects(None, RDFS.subClassOf)) | set(graph.subjects(RDFS.subClassOf, None))
    used |= set(graph.objects(None, RDFS.domain)) | set(graph.objects(None, RDFS.range))
    used |= set(graph.objects(None, OWL.someValuesFrom))
    for node in graph.subjects(RDF.type, OWL.AllDisjointClasses):
        used |= set(graph.items(graph.value(node, OWL.members)))
    for lst in graph.objects(None, OWL.unionOf):
        used |= set(graph.items(lst))
    return {c for c in used if isinstance(c, URIRef) and not str(c).startswith(XSD_NS)}


@pytest.mark.parametrize("name", ["sous.ttl", "soma-alignment.ttl"])
def test_every_class_used_is_declared_in_the_same_file(name: str) -> None:
    """OWL 2 DL (and Protégé) want every class declared; each file must stand on its own."""
    graph = Graph().parse(data=(resources.files("ontology") / name).read_text(encoding="utf-8"),
                          format="turtle")
    undeclared = _used_as_class(graph) - set(graph.subjects(RDF.type, OWL.Class))
    assert not undeclared


def test_top_level_categories_are_disjoint(core: Graph) -> None:
    disjoint_sets = [set(core.items(core.value(n, OWL.members)))
                     for n in core.subjects(RDF.type, OWL.AllDisjointClasses)]
    for group in ({SOUS.Food, SOUS.Seasoning, SOUS.Tool, SOUS.Container, SOUS.Appliance},
                  {SOUS.MainMotion, SOUS.SubMotion}, {SOUS.ObjectNode, SOUS.HandNode, SOUS.MotionNode}):
        assert group in disjoint_sets
    # A motion node is typed with its Motion class too (sous:MotionNode, sous:Cut): never disjoint.
    for pair in ({SOUS.Motion, SOUS.MotionNode}, {SOUS.Motion, SOUS.Node}):
        assert not any(pair <= s for s in disjoint_sets)


def _label_index(graph: Graph, terms: set[URIRef]) -> dict[str, set[URIRef]]:
    index: dict[str, set[URIRef]] = defaultdict(set)
    for term in terms:
        for prop in (RDFS.label, SKOS.altLabel):
            for label in graph.objects(term, prop):
                index[str(label)].add(term)
    return index


def test_labels_are_unique_within_each_vocabulary_group(core: Graph) -> None:
    states = {SOUS[s] for s in STATES}
    groups = {
        "object classes": subclasses_closure(core, SOUS.PhysicalObject),
        "motions": subclasses_closure(core, SOUS.Motion),
        "states": states,
        "places": {SOUS[p] for p in PLACES},
        "hands": {SOUS[h] for h in HANDS},
    }
    for group, terms in groups.items():
        clashes = {label: ts for label, ts in _label_index(core, terms).items() if len(ts) > 1}
        assert not clashes, f"{group}: labels naming several terms: {clashes}"


def test_cook_words_find_their_class_in_the_merged_ontology() -> None:
    graph = load_graph()
    index = _label_index(graph, subclasses_closure(graph, SOUS.PhysicalObject))
    assert index["cutting board"] == {SOUS.CuttingBoard}
    assert index["chopping board"] == {SOUS.CuttingBoard}
    assert index["skillet"] == {SOUS.FryingPan}
    assert index["hob"] == {SOUS.Stove}
    motions = _label_index(graph, subclasses_closure(graph, SOUS.Motion))
    assert motions["saute"] == {SOUS.StirFry}
    assert motions["pick and place"] == {SOUS.PickAndPlace}


def test_a_vocabulary_with_subclasses_knows_them_and_leaves_the_original_alone() -> None:
    # kb.foon: the classes a FOON import adds hang under the ontology's (Grinder under Container)
    from ontology.vocabulary import Vocabulary

    base = Vocabulary.default()
    extended = base.with_subclasses({"Grinder": "Container", "RefinedSugar": "Sugar"})
    assert extended.superclasses("Grinder")[0] == "Container" and extended.is_a("Grinder", "PhysicalObject")
    assert extended.is_a("RefinedSugar", "Seasoning") and not extended.is_a("Grinder", "Seasoning")
    assert extended.superclasses("Bowl") == base.superclasses("Bowl")
    assert base.superclasses("Grinder") == () and not base.is_a("RefinedSugar", "Seasoning")


def test_alignment_files_load_only_on_request() -> None:
    names = [f.name for f in ontology_files()]
    assert names[0] == "sous.ttl" and "soma-alignment.ttl" not in names
    assert "soma-alignment.ttl" in [f.name for f in ontology_files(include_alignment=True)]
    dul_object = URIRef("http://www.ontologydesignpatterns.org/ont/dul/DUL.owl#PhysicalObject")
    assert (SOUS.PhysicalObject, RDFS.subClassOf, dul_object) not in load_graph()
    assert (SOUS.PhysicalObject, RDFS.subClassOf, dul_object) in load_graph(include_alignment=True)


def test_load_graph_returns_an_independent_copy() -> None:
    first = load_graph()
    size = len(first)
    first.remove((None, None, None))
    assert len(load_graph()) == size > 900


def test_structural_explanation_without_reasoner() -> None:
    graph = load_graph() + _turtle(PREFIXES + "ex:thing a sous:Knife, sous:Potato .")
    [clash] = explain_clashes(graph)
    assert clash.endswith("thing is both sous:Food and sous:Tool, which are disjoint")
    assert explain_clashes(load_graph() + _turtle(FIG3_CUT_POTATO)) == []


def test_unknown_reasoner_is_a_clear_error() -> None:
    with pytest.raises(ReasonerUnavailableError, match="unknown reasoner 'fact'"):
        check_consistency(reasoner="fact")


@requires_java
def test_hermit_finds_the_ontology_consistent_and_coherent() -> None:
    report = check_consistency()
    assert report.consistent and report.inconsistent_classes == [] and report.coherent


@requires_java
def test_hermit_accepts_the_fig3_cut_potato_unit() -> None:
    report = check_consistency([_turtle(FIG3_CUT_POTATO)])
    assert report.consistent and report.coherent, report.explanation


@requires_java
def test_hermit_rejects_an_object_that_is_both_tool_and_food() -> None:
    report = check_consistency([_turtle(PREFIXES + "ex:thing a sous:Knife, sous:Potato .")])
    assert not report.consistent
    assert "sous:Food and sous:Tool" in report.explanation


@requires_java
def test_hermit_rejects_a_hand_holding_two_objects() -> None:
    extra = _turtle(PREFIXES + """
ex:knife a sous:PhysicalObject . ex:spatula a sous:PhysicalObject .
ex:knife owl:differentFrom ex:spatula .
ex:right_holding a sous:HandNode ; sous:ofHand sous:right ; sous:holdsObject ex:knife, ex:spatula .
""")
    report = check_consistency([extra])
    assert not report.consistent
    assert "functional sous:holdsObject" in report.explanation


@requires_java
def test_hermit_reports_unsatisfiable_classes() -> None:
    spork = "ex:Spork a owl:Class ; rdfs:subClassOf sous:Spoon, sous:Bowl ."
    report = check_consistency([_turtle(PREFIXES + spork)])
    assert report.consistent and not report.coherent
    assert report.inconsistent_classes == ["https://example.org/test#Spork"]


@requires_java
def test_hermit_finds_the_soma_alignment_consistent() -> None:
    report = check_consistency([_turtle(FIG3_CUT_POTATO)], include_alignment=True)
    assert report.consistent and report.coherent, report.explanation
