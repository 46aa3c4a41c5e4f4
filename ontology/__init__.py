"""The sous OWL ontology (Turtle package data) and the thin code that loads and checks it.

Seed 000, sections 3.1-3.2: objects, places, states, hands, motions and the task graph of functional
units. ``ontology.namespace`` names every term; ``ontology.load`` reads and reasons.
"""

from ontology.load import (
    ConsistencyReport,
    ReasonerFailedError,
    ReasonerUnavailableError,
    check_consistency,
    load_graph,
    ontology_files,
    subclasses_closure,
    superclasses,
)
from ontology.namespace import SOUS, SOUS_IRI, bind_prefixes

__all__ = [
    "SOUS",
    "SOUS_IRI",
    "ConsistencyReport",
    "ReasonerFailedError",
    "ReasonerUnavailableError",
    "bind_prefixes",
    "check_consistency",
    "load_graph",
    "ontology_files",
    "subclasses_closure",
    "superclasses",
]
