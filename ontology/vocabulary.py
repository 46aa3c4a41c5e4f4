"""The recipe reader's vocabulary: an index of the ontology's labels (seed 000, 3.2.2).

Seed 000, 3.2.2 parses a recipe sentence "to obtain the relation between the object and the motion"; the
words it may recognise are the ``rdfs:label`` and ``skos:altLabel`` of the ontology's classes (``sous.ttl``
and the cooking lexicon ``lexicon.ttl``). :class:`Vocabulary` indexes them by lemma:

- motions: every subclass of ``MainMotion``; a label is a verb plus optional particles
  ("turn on", "bring to a boil");
- objects: every subclass of ``PhysicalObject`` and of ``Location``; a label is a noun phrase
  ("cutting board", "olive oil"), matched on noun lemmas so that plurals need no listing.

No word list lives here: only the lemmatiser, which uses ``lemminflect`` (its dictionaries ship in the
wheel) when it is installed and plain English suffix rules otherwise.
"""

from __future__ import annotations

import copy
import difflib
import functools
import re
import unicodedata
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from rdflib import Graph, URIRef
from rdflib.namespace import RDF, RDFS, SKOS

__all__ = ["Vocabulary", "Lemmatizer", "LEXICON_IRI", "normalize_word"]

SOUS_IRI = "https://w3id.org/sous/ontology#"
LEXICON_IRI = "https://w3id.org/sous/lexicon#"
_MANNER = URIRef(LEXICON_IRI + "manner")
_DETERMINERS = frozenset({"a", "an", "the", "some", "your", "its", "their"})

try:  # optional: an English lemmatiser whose data ships in its wheel (no download at run time)
    import lemminflect as _lemminflect
except ImportError:  # pragma: no cover - exercised only where lemminflect is absent
    _lemminflect = None


def normalize_word(word: str) -> str:
    """Lower case, accents stripped, typographic apostrophes made plain ("Sauté" -> "saute")."""
    word = word.replace("\u2019", "'").replace("\u2018", "'")
    decomposed = unicodedata.normalize("NFKD", word.lower())
    return "".join(ch for ch in decomposed if not unicodedata.combining(ch))


_VOWELS = set("aeiou")


def _suffix_noun(word: str) -> tuple[str, ...]:
    """Singular candidates by English suffix rules (the fallback when lemminflect is absent)."""
    out: list[str] = []
    if len(word) > 3 and word.endswith("ies"):
        out.append(word[:-3] + "y")
    if len(word) > 3 and word.endswith("ves"):
        out += [word[:-3] + "f", word[:-3] + "fe"]
    if len(word) > 3 and word.endswith(("ches", "shes", "sses", "xes", "zes", "oes")):
        out.append(word[:-2])
    if len(word) > 2 and word.endswith("s") and not word.endswith(("ss", "us", "is")):
        out.append(word[:-1])
    out.append(word)
    return tuple(dict.fromkeys(out))


def _suffix_verb(word: str) -> tuple[str, ...]:
    """Base-form candidates by English suffix rules (the fallback when lemminflect is absent)."""
    out: list[str] = []
    for suffix in ("ing", "ed"):
        if len(word) > len(suffix) + 2 and word.endswith(suffix):
            stem = word[: -len(suffix)]
            if len(stem) > 2 and stem[-1] == stem[-2] and stem[-1] not in "sl":
                out.append(stem[:-1])  # chopped -> chop
            out += [stem + "e", stem]
            if suffix == "ed" and stem.endswith("i"):
                out.append(stem[:-1] + "y")  # fried -> fry
    if len(word) > 3 and word.endswith("ies"):
        out.append(word[:-3] + "y")
    if len(word) > 3 and word.endswith(("ches", "shes", "sses", "xes", "zes")):
        out.append(word[:-2])
    if len(word) > 2 and word.endswith("s") and not word.endswith("ss"):
        out.append(word[:-1])
    out.append(word)
    return tuple(dict.fromkeys(out))


class Lemmatizer:
    """English lemmas of a word as a noun or a verb, most likely first.

    Uses lemminflect's dictionaries and out-of-vocabulary rules when the package is installed, English
    suffix rules otherwise; ``available`` says which.
    """

    available: bool = _lemminflect is not None

    @staticmethod
    @functools.lru_cache(maxsize=65536)
    def noun(word: str) -> tuple[str, ...]:
        word = normalize_word(word)
        if not word.isalpha() and "-" not in word and "'" not in word:
            return (word,)
        if _lemminflect is not None:
            found = _lemminflect.getAllLemmas(word, upos="NOUN").get("NOUN")
            if found:
                return tuple(dict.fromkeys(found))
            if word.endswith(("ss", "us", "is")) or not word.endswith("s"):
                return (word,)
            guess = _lemminflect.getLemma(word, upos="NOUN", lemmatize_oov=True)
            return tuple(dict.fromkeys([*guess, *_suffix_noun(word)]))
        return _suffix_noun(word)

    @staticmethod
    @functools.lru_cache(maxsize=65536)
    def verb(word: str) -> tuple[str, ...]:
        word = normalize_word(word)
        if not word.replace("-", "").isalpha():
            return (word,)
        if _lemminflect is not None:
            found = _lemminflect.getAllLemmas(word, upos="VERB").get("VERB")
            if found:
                return tuple(dict.fromkeys([*found, *_suffix_verb(word)]))
            guess = _lemminflect.getLemma(word, upos="VERB", lemmatize_oov=True)
            return tuple(dict.fromkeys([*guess, *_suffix_verb(word)]))
        return _suffix_verb(word)


@dataclass(frozen=True)
class _Entry:
    cls: str
    preferred: bool  # the class's rdfs:label (True) or an skos:altLabel (False)
    depth: int


def _local(iri: URIRef | str) -> str:
    text = str(iri)
    return text.rsplit("#", 1)[-1] if "#" in text else text.rsplit("/", 1)[-1]


def _words(label: str) -> list[str]:
    return [w for w in re.split(r"[\s]+", normalize_word(label).strip()) if w]


class Vocabulary:
    """Index of the ontology's motion and object labels by lemma (seed 000, 3.2.2).

    Build it from a merged ontology graph, or take the cached one of the package with :meth:`default`.
    Class names are local names (``"Cut"``, ``"CuttingBoard"``).
    """

    def __init__(self, graph: Graph) -> None:
        self._graph = graph
        self._parents: dict[str, set[str]] = {}
        self._ancestors: dict[str, tuple[str, ...]] = {}  # superclasses(), worked out once a class
        for sub, sup in graph.subject_objects(RDFS.subClassOf):
            if isinstance(sup, URIRef) and isinstance(sub, URIRef):
                self._parents.setdefault(_local(sub), set()).add(_local(sup))
        self._labels: dict[str, list[str]] = {}
        self._preferred: dict[str, set[str]] = {}
        for pred in (RDFS.label, SKOS.altLabel):
            for subj, obj in graph.subject_objects(pred):
                if isinstance(subj, URIRef) and str(subj).startswith(SOUS_IRI):
                    name = _local(subj)
                    self._labels.setdefault(name, []).append(str(obj))
                    if pred == RDFS.label:
                        self._preferred.setdefault(name, set()).add(normalize_word(str(obj)))
        self._manner = {_local(s): str(o) for s, o in graph.subject_objects(_MANNER)}
        # classes of the ontology's named places (sous:stove a sous:StoveArea) index the place's labels
        individuals: dict[str, str] = {}
        for subj, cls in graph.subject_objects(RDF.type):
            if str(subj).startswith(SOUS_IRI) and str(cls).startswith(SOUS_IRI):
                individuals[_local(subj)] = _local(cls)
        # motion phrases: first word's lemma -> [(rest words, entry)]; objects: lemma tuple -> [entry]
        self._motion_phrases: dict[str, list[tuple[tuple[str, ...], _Entry]]] = {}
        self._objects: dict[tuple[str, ...], list[_Entry]] = {}
        self._motion_classes: set[str] = set()
        self._object_classes: set[str] = set()
        for name, labels in self._labels.items():
            owner = name
            if name in individuals and self.is_a(individuals[name], "Location"):
                owner = individuals[name]
            elif name in individuals:
                continue
            ancestors = self.superclasses(owner)
            if "MainMotion" in ancestors:
                self._motion_classes.add(owner)
                for label in labels:
                    words = [w for w in _words(label) if w not in _DETERMINERS]
                    if not words:
                        continue
                    entry = _Entry(
                        owner, normalize_word(label) in self._preferred.get(name, ()), len(ancestors)
                    )
                    for lemma in Lemmatizer.verb(words[0])[:1] + (words[0],):
                        self._motion_phrases.setdefault(lemma, []).append((tuple(words[1:]), entry))
            elif "PhysicalObject" in ancestors or "Location" in ancestors or owner == "Location":
                self._object_classes.add(owner)
                for label in labels:
                    words = tuple(Lemmatizer.noun(w)[0] for w in _words(label) if w not in _DETERMINERS)
                    if words:
                        entry = _Entry(
                            owner,
                            normalize_word(label) in self._preferred.get(name, ()) and name == owner,
                            len(ancestors),
                        )
                        self._objects.setdefault(words, []).append(entry)
        for phrases in self._motion_phrases.values():
            phrases.sort(key=lambda p: (-len(p[0]), not p[1].preferred, -p[1].depth, p[1].cls))
        self._object_words = {w for key in self._objects for w in key}
        self._max_object_len = max((len(k) for k in self._objects), default=1)

    # -- construction -----------------------------------------------------------------------------------

    @classmethod
    def from_graph(cls, graph: Graph) -> Vocabulary:
        return cls(graph)

    @staticmethod
    @functools.lru_cache(maxsize=1)
    def default() -> Vocabulary:
        """The vocabulary of the package's ontology (every ``*.ttl`` but alignments), built once."""
        try:
            from ontology.load import load_graph
        except ImportError:  # pragma: no cover - load.py is part of the package
            from importlib import resources

            graph = Graph()
            for item in resources.files("ontology").iterdir():
                if item.name.endswith(".ttl") and not item.name.endswith("-alignment.ttl"):
                    graph.parse(data=item.read_text(encoding="utf-8"), format="turtle")
            return Vocabulary(graph)
        return Vocabulary(load_graph())

    def with_subclasses(self, parents: dict[str, str]) -> Vocabulary:
        """This vocabulary with more classes, each the subclass of a class it has (``{"Grinder":
        "Container"}``: the terms a FOON import adds, kb.foon.FoonMapping).  The labels stay this
        vocabulary's; only the class hierarchy grows, without rebuilding the index."""
        view = copy.copy(self)
        view._parents = {**self._parents}
        view._ancestors = {}
        for cls, parent in parents.items():
            view._parents[cls] = {*view._parents.get(cls, ()), parent}
        return view

    # -- the class hierarchy ----------------------------------------------------------------------------

    def superclasses(self, cls: str) -> tuple[str, ...]:
        """All named superclasses of ``cls`` (transitive, local names, nearest first, ``cls`` excluded)."""
        found = self._ancestors.get(cls)
        if found is None:
            found = self._ancestors[cls] = self._superclasses(cls)
        return found

    def _superclasses(self, cls: str) -> tuple[str, ...]:
        seen: dict[str, None] = {}
        frontier = sorted(self._parents.get(cls, ()))
        while frontier:
            nxt: list[str] = []
            for parent in frontier:
                if parent not in seen and parent != cls:
                    seen[parent] = None
                    nxt += sorted(self._parents.get(parent, ()))
            frontier = nxt
        return tuple(seen)

    def class_names(self) -> frozenset[str]:
        """The local names of every class the vocabulary knows (with a label or a superclass)."""
        return frozenset(self._parents) | frozenset(self._labels)

    def is_a(self, cls: str, ancestor: str) -> bool:
        """True when ``cls`` is ``ancestor`` or one of its subclasses."""
        return cls == ancestor or ancestor in self.superclasses(cls)

    def labels(self, cls: str) -> tuple[str, ...]:
        """The class's rdfs:label first, then its skos:altLabels (as written in the ontology)."""
        labels = self._labels.get(cls, [])
        preferred = self._preferred.get(cls, set())
        return tuple(sorted(dict.fromkeys(labels), key=lambda s: (normalize_word(s) not in preferred, s)))

    def manner(self, cls: str) -> str | None:
        """The ``lex:manner`` of a motion class that only refines how its superclass is done, else None."""
        return self._manner.get(cls)

    def reported_motion(self, cls: str) -> tuple[str, tuple[str, ...]]:
        """The motion the reader reports for ``cls`` and the manners it implies ("Dice" -> Cut, diced)."""
        manners: list[str] = []
        while cls in self._manner:
            manners.append(self._manner[cls])
            parents = [p for p in sorted(self._parents.get(cls, ())) if p in self._motion_classes]
            if not parents:
                break
            cls = parents[0]
        return cls, tuple(manners)

    @property
    def motion_classes(self) -> frozenset[str]:
        return frozenset(self._motion_classes)

    @property
    def object_classes(self) -> frozenset[str]:
        return frozenset(self._object_classes)

    # -- look-ups ---------------------------------------------------------------------------------------

    def lookup_motion(self, lemma: str) -> str | None:
        """The MainMotion class a verb lemma (or "verb particle ..." phrase) names, or None."""
        words = [w for w in _words(lemma) if w not in _DETERMINERS]
        if not words:
            return None
        for rest, entry in self._motion_phrases.get(words[0], ()):
            if rest == tuple(words[1:]):
                return entry.cls
        return None

    def motion_phrases(self, lemma: str) -> Sequence[tuple[tuple[str, ...], str]]:
        """Every motion label starting with the verb ``lemma``: (remaining words, class), longest first."""
        return tuple((rest, entry.cls) for rest, entry in self._motion_phrases.get(lemma, ()))

    def is_verb(self, lemma: str) -> bool:
        return lemma in self._motion_phrases

    def is_object_word(self, lemma: str) -> bool:
        """True when the lemma occurs in some object label ("board" of "cutting board")."""
        return lemma in self._object_words

    def object_noun(self, word: str) -> str:
        """The noun lemma of ``word``, preferring a lemma the vocabulary knows ("leaves" -> "leaf")."""
        candidates = Lemmatizer.noun(word)
        for candidate in candidates:
            if candidate in self._object_words:
                return candidate
        return candidates[0]

    def lookup_object(self, phrase_lemmas: Sequence[str]) -> str | None:
        """The object class of a noun phrase given as noun lemmas, by the longest label match.

        A match ending at the phrase's last word (its head) wins over one ending earlier; among those the
        longest wins ("large mixing bowl" -> mixing bowl's class).
        """
        match = self.match_object(phrase_lemmas)
        return match[0] if match else None

    def match_object(self, phrase_lemmas: Sequence[str]) -> tuple[str, int, int] | None:
        """Like :meth:`lookup_object`, with the matched word range ``(cls, start, end)``."""
        words = [normalize_word(w) for w in phrase_lemmas]
        n = len(words)
        for end in range(n, 0, -1):
            for start in range(max(0, end - self._max_object_len), end):
                entries = self._objects.get(tuple(words[start:end]))
                if entries:
                    best = min(entries, key=lambda e: (not e.preferred, -e.depth, e.cls))
                    return best.cls, start, end
        return None

    def nearest(self, word: str, kind: str = "motion", n: int = 3) -> list[str]:
        """Known words closest in spelling to ``word`` (difflib), for error messages; never ``word``.

        ``kind`` is ``"motion"`` (verbs) or ``"object"`` (nouns and noun phrases).  An object word that is
        only a word of longer labels ("powder" of "baking powder") is nearest to those labels, the
        shortest first.
        """
        return list(self._nearest(normalize_word(word), kind, n))

    @functools.lru_cache(maxsize=8192)  # noqa: B019 - a Vocabulary lives as long as the process
    def _nearest(self, word: str, kind: str, n: int) -> tuple[str, ...]:
        if kind == "motion":
            pool: Iterable[str] = self._motion_phrases.keys()
        else:
            if word in self._object_words and (word,) not in self._objects:
                within = sorted((" ".join(k) for k in self._objects if word in k), key=lambda w: (len(w), w))
                return tuple(within[:n])
            pool = self._object_words | {" ".join(k) for k in self._objects}
        pool = [w for w in pool if w != word]
        # a ratio >= 0.6 needs lengths within a factor of 2 and a shared letter pair: filter before difflib
        pairs = {word[k : k + 2] for k in range(len(word) - 1)} or {word}
        close = sorted(
            w for w in pool if len(word) / 2 <= len(w) <= len(word) * 2 and any(p in w for p in pairs)
        )
        return tuple(difflib.get_close_matches(word, close, n=n, cutoff=0.6))
