"""The sous ontology's namespace: every term of ``sous.ttl`` as an attribute (seed 000, 3.1-3.2).

``SOUS`` is an rdflib ``DefinedNamespace``, so a misspelt term is an ``AttributeError`` instead of a
silent new IRI::

    >>> SOUS.CuttingBoard
    rdflib.term.URIRef('https://w3id.org/sous/ontology#CuttingBoard')
    >>> SOUS.CutingBoard
    Traceback (most recent call last):
    ...
    AttributeError: term 'CutingBoard' not in namespace 'https://w3id.org/sous/ontology#'

Terms that other ontology files of the package add (the recipe reader's ``lexicon.ttl``: ``Dice``,
``Bake``, ...) are not listed here; build their IRIs with ``SOUS_OPEN.Dice`` or
``URIRef(SOUS_IRI + name)`` and check them against ``ontology.load.load_graph()``.
"""

from __future__ import annotations

from rdflib import Graph, Namespace, URIRef
from rdflib.namespace import OWL, RDF, RDFS, SKOS, XSD, DefinedNamespace

__all__ = ["SOUS", "SOUS_IRI", "SOUS_OPEN", "ONTOLOGY_IRI", "bind_prefixes"]

SOUS_IRI = "https://w3id.org/sous/ontology#"
"""The namespace IRI of every sous term."""

ONTOLOGY_IRI = URIRef("https://w3id.org/sous/ontology")
"""The IRI of the ``owl:Ontology`` that ``sous.ttl`` declares."""

SOUS_OPEN = Namespace(SOUS_IRI)
"""Open namespace for terms that other files of the package add; any attribute makes an IRI."""


class SOUS(DefinedNamespace):
    """Every class, property and individual that ``sous.ttl`` defines (the term contract)."""

    _NS = Namespace(SOUS_IRI)
    _fail = True

    # Physical objects (seed 000, 3.1.1, Table 1)
    PhysicalObject: URIRef
    Food: URIRef
    Seasoning: URIRef
    Tool: URIRef
    Container: URIRef
    Appliance: URIRef
    Potato: URIRef
    Pork: URIRef
    Onion: URIRef
    Carrot: URIRef
    Tomato: URIRef
    Egg: URIRef
    Garlic: URIRef
    Oil: URIRef
    Salt: URIRef
    Pepper: URIRef
    Water: URIRef
    Sugar: URIRef
    Knife: URIRef
    Spatula: URIRef
    Peeler: URIRef
    Spoon: URIRef
    Whisk: URIRef
    Ladle: URIRef
    CuttingBoard: URIRef
    Bowl: URIRef
    FryingPan: URIRef
    Pot: URIRef
    Plate: URIRef
    Cup: URIRef
    Jug: URIRef
    SaltShaker: URIRef
    PepperShaker: URIRef
    Stove: URIRef

    # Places (Table 1 'Place') and their individuals
    Location: URIRef  # the class of places; ``Place`` is the main motion (put)
    StorageSpace: URIRef
    WorkSpace: URIRef
    StoveArea: URIRef
    left_storage: URIRef
    right_storage: URIRef
    work_space: URIRef
    stove: URIRef

    # Object states (individuals of ObjectState)
    ObjectState: URIRef
    whole: URIRef
    cut_half: URIRef
    sliced: URIRef
    chopped: URIRef
    diced: URIRef
    peeled: URIRef
    mixed: URIRef
    stirred: URIRef
    hot: URIRef
    boiled: URIRef
    fried: URIRef
    stir_fried: URIRef
    flipped: URIRef
    seasoned: URIRef
    covered: URIRef
    coated: URIRef
    spread: URIRef
    rolled: URIRef
    marinated: URIRef
    drained: URIRef
    dried: URIRef
    divided: URIRef
    lined: URIRef
    kneaded: URIRef
    shaped: URIRef
    pressed: URIRef
    mashed: URIRef
    squeezed: URIRef
    on: URIRef
    off: URIRef
    clean: URIRef
    dirty: URIRef
    raw: URIRef
    cooled: URIRef
    rested: URIRef

    # Hands (seed 000, 3.1.2)
    Hand: URIRef
    left: URIRef
    right: URIRef

    # Motions (seed 000, 3.1.3, Table 2)
    Motion: URIRef
    MainMotion: URIRef
    SubMotion: URIRef
    Cut: URIRef
    Peel: URIRef
    Pour: URIRef
    Place: URIRef  # the motion of putting something somewhere; places are ``Location``s
    Mix: URIRef
    Stir: URIRef
    Heat: URIRef
    Boil: URIRef
    Fry: URIRef
    StirFry: URIRef
    TurnOn: URIRef
    TurnOff: URIRef
    Season: URIRef
    PickAndPlace: URIRef
    Grasp: URIRef
    Release: URIRef
    HandOver: URIRef

    # Task graph (seed 000, 3.1, 3.2)
    Node: URIRef
    ObjectNode: URIRef
    HandNode: URIRef
    MotionNode: URIRef
    FunctionalUnit: URIRef
    MainUnit: URIRef
    SubUnit: URIRef
    Plan: URIRef
    TextSpan: URIRef
    Parameter: URIRef

    # Object properties
    hasInput: URIRef
    hasOutput: URIRef
    hasMotionNode: URIRef
    ofObject: URIRef
    hasPlace: URIRef
    hasState: URIRef
    ofHand: URIRef
    holdsObject: URIRef
    assignedHand: URIRef
    occupiesHand: URIRef
    insertedFor: URIRef
    satisfiesGoalOf: URIRef
    satisfiesInput: URIRef
    derivedFrom: URIRef
    hasParameter: URIRef
    hasUnit: URIRef
    usesHand: URIRef
    initialNode: URIRef
    finalNode: URIRef

    # Datatype properties
    unitId: URIRef
    startTime: URIRef
    endTime: URIRef
    insertionReason: URIRef
    parameterName: URIRef
    parameterValue: URIRef
    spanStart: URIRef
    spanEnd: URIRef
    spanText: URIRef
    instructionIndex: URIRef
    makespan: URIRef
    lowerBound: URIRef
    isOptimal: URIRef
    recipeText: URIRef
    sceneName: URIRef
    objectName: URIRef


def bind_prefixes(graph: Graph) -> Graph:
    """Bind the ``sous``, ``owl``, ``rdf``, ``rdfs``, ``skos`` and ``xsd`` prefixes on ``graph``.

    Returns ``graph`` itself, so ``bind_prefixes(Graph())`` makes a ready graph.
    """
    graph.bind("sous", SOUS_IRI, replace=True)
    for prefix, ns in (("owl", OWL), ("rdf", RDF), ("rdfs", RDFS), ("skos", SKOS), ("xsd", XSD)):
        graph.bind(prefix, ns, replace=True)
    return graph
