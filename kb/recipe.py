"""The recipe reader: English imperative recipe text to main-motion instructions (seed 000, 3.2.2).

Seed 000, 3.2.2 (Figure 7(1)): "a sentence included in the cooking recipe is parsed to obtain the relation
between the object and the motion"; the i-th motion found is *main motion (i)*, whose functional unit the
reasoner then takes from the main-motion DB. :func:`read_recipe` does that parse for English text:

- steps ("1. ...", one per line) and sentences are split, headers ("Glaze:", "Bake:") dropped;
- in each sentence the verbs in imperative position are found (also after a leading phrase, "In a large
  bowl, whisk ...", "Using a knife, cut ...", after adverbs, after control verbs, "continue to microwave",
  "let the coffee drain", and as participles, "..., mixing well after each addition");
- each verb's words up to the next verb give its objects (coordinated, "salt and pepper", with quantities,
  "1/2 teaspoon"), tool ("with a knife"), target ("into a bowl") and parameters ("into half", "over high
  heat", durations, temperatures, "until golden");
- pronouns and missing objects ("pour it", "add to the pan") are the product of the previous instruction.

The words are the ontology's labels (:class:`ontology.vocabulary.Vocabulary`); only closed-class words
(determiners, prepositions, pronouns, conjunctions, units of measure, control verbs) are listed here.
The reader never raises on a string: what it cannot read goes to :attr:`Reading.unrecognized`, and
:func:`require_plannable` turns that into a :class:`RecipeError` for callers that must plan.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field
from typing import Any

from ontology.vocabulary import Lemmatizer, Vocabulary, normalize_word

__all__ = [
    "Mention",
    "Instruction",
    "Unrecognized",
    "Reading",
    "RecipeError",
    "duration_seconds",
    "read_recipe",
    "require_plannable",
]


# ---------------------------------------------------------------------------------------------------------
# The reading (the contract the reasoner codes against; see notes/reader-api.md)
# ---------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Mention:
    """A noun phrase an instruction refers to.

    text: as written ("a potato", "it", "the 2 cups flour"); "" for an implicit object.
    span: character offsets [start, end) into the whole input text.
    cls: ontology class local name ("Potato"), None if the words are not in the vocabulary.
    head: lemma of the head noun ("potato"); for a pronoun or implicit object, the antecedent's head.
    quantity: "2 cups", "1/2 teaspoon", "a"; None when not given.
    refers_to: for pronouns and implicit objects, the index of the instruction whose product this is.
    """

    text: str
    span: tuple[int, int]
    cls: str | None
    head: str
    quantity: str | None = None
    refers_to: int | None = None

    def to_json(self) -> dict[str, Any]:
        return {
            "text": self.text,
            "span": list(self.span),
            "cls": self.cls,
            "head": self.head,
            "quantity": self.quantity,
            "refers_to": self.refers_to,
        }


@dataclass(frozen=True)
class Instruction:
    """One main motion of the recipe (seed 000, 3.2.2: main motion (i)) with its arguments.

    index: 0-based, in text order.  motion: MainMotion class local name ("Cut", "Pour", "Bake").
    verb: lemma of the verb as written ("dice", "saute"); for a verbless step ("1 cup flour to the
        bowl") the verb the step implies, with an empty span.
    span: the verb word(s) in the input.  objects: what the motion acts on.  tool: "with a knife".
    target: destination container or place ("into a bowl").  params: sorted (name, value) pairs, e.g.
        ("manner", "half"), ("heat", "high"), ("duration", "30 s"), ("temperature", "350 F").
    sentence: span of the sentence it came from.
    """

    index: int
    motion: str
    verb: str
    span: tuple[int, int]
    objects: tuple[Mention, ...]
    tool: Mention | None
    target: Mention | None
    params: tuple[tuple[str, str], ...]
    sentence: tuple[int, int]

    def param(self, name: str) -> str | None:
        """The first value of parameter ``name``, or None."""
        return next((v for k, v in self.params if k == name), None)

    def to_json(self) -> dict[str, Any]:
        return {
            "index": self.index,
            "motion": self.motion,
            "verb": self.verb,
            "span": list(self.span),
            "objects": [m.to_json() for m in self.objects],
            "tool": self.tool.to_json() if self.tool else None,
            "target": self.target.to_json() if self.target else None,
            "params": [list(p) for p in self.params],
            "sentence": list(self.sentence),
        }


@dataclass(frozen=True)
class Unrecognized:
    """A word the reader could not map to the ontology, e.g. "unknown verb 'blorp' (nearest: blend)"."""

    text: str
    span: tuple[int, int]
    reason: str

    def to_json(self) -> dict[str, Any]:
        return {"text": self.text, "span": list(self.span), "reason": self.reason}


@dataclass(frozen=True)
class Reading:
    """What :func:`read_recipe` read from a text: its instructions and what it could not read."""

    text: str
    instructions: tuple[Instruction, ...]
    unrecognized: tuple[Unrecognized, ...]

    def to_json(self) -> dict[str, Any]:
        return {
            "instructions": [i.to_json() for i in self.instructions],
            "unrecognized": [u.to_json() for u in self.unrecognized],
        }


class RecipeError(ValueError):
    """A recipe word that blocks planning: names the word, its span and the nearest known words."""

    def __init__(
        self, message: str, word: str = "", span: tuple[int, int] = (0, 0), nearest: tuple[str, ...] = ()
    ) -> None:
        super().__init__(message)
        self.word = word
        self.span = span
        self.nearest = nearest


# ---------------------------------------------------------------------------------------------------------
# Closed-class words (function words, units, control verbs); everything else comes from the ontology
# ---------------------------------------------------------------------------------------------------------

_DETERMINERS = frozenset(
    "a an the this that these those some any each every all both your my our its their his her another "
    "other remaining reserved prepared".split()
)
_PRONOUNS = frozenset("it them they this these those everything all one ones".split())
_PREPOSITIONS = frozenset(
    "into in inside to onto on over with using from for at until till about around approximately "
    "through under off by across along between within without onto upon atop beside near per via "
    "toward towards throughout alongside below above against out after before among amongst".split()
)
_DIRECTIONAL = frozenset("into onto to inside atop in on over".split())
_CONJUNCTIONS = frozenset("and or then plus".split())
_SUBORDINATORS = frozenset("when once while if as because since unless whenever so though although".split())
_NEGATIONS = frozenset("not never don't dont avoid".split())
_ADVERBS = frozenset(
    "then also just now again first next finally together well further still immediately meanwhile "
    "afterwards gradually very really quite even more less too already only always often occasionally "
    "frequently constantly lightly evenly slowly quickly gently carefully thoroughly briefly completely "
    "halfway back aside away down up".split()
)
_NOT_MANNER = frozenset(
    "only early nearly approximately immediately finally usually really likely exactly daily fully "
    "meanwhile".split()
)
_CONTROL = frozenset("continue keep begin start try remember proceed".split())
_LET = frozenset("let allow leave".split())
_USE = frozenset("use".split())
_PARTICLES = frozenset("on off up down out over in aside away back together through".split())
_NUMBER_WORDS = {
    "a": "1",
    "an": "1",
    "one": "1",
    "two": "2",
    "three": "3",
    "four": "4",
    "five": "5",
    "six": "6",
    "seven": "7",
    "eight": "8",
    "nine": "9",
    "ten": "10",
    "eleven": "11",
    "twelve": "12",
    "fifteen": "15",
    "twenty": "20",
    "thirty": "30",
    "half": "1/2",
    "quarter": "1/4",
    "dozen": "12",
    "few": "few",
    "several": "several",
    "couple": "2",
}
_UNITS = frozenset(
    "cup tablespoon tbsp tbs tbl teaspoon tsp ounce oz pound lb lbs gram g kilogram kg kilo milligram mg "
    "milliliter millilitre ml liter litre l deciliter dl quart qt pint pt gallon gal pinch dash drop "
    "handful sprig bunch clove head stalk stick can jar package pkg packet envelope bag box bottle "
    "container piece slice strip cube sheet inch cm centimeter mm scoop spoonful tablespoonful "
    "teaspoonful knob splash drizzle glass mug fl fluid heaped heaping level rounded scant generous "
    "large medium small big".split()
)
_SIZE_WORDS = frozenset("large medium small big heaped heaping level rounded scant generous fl fluid".split())
_TIME_UNITS = {
    "second": "s",
    "sec": "s",
    "secs": "s",
    "s": "s",
    "minute": "min",
    "min": "min",
    "mins": "min",
    "hour": "h",
    "hr": "h",
    "hrs": "h",
    "h": "h",
    "day": "d",
    "days": "d",
    "overnight": "overnight",
}
_SECONDS = {"s": 1, "min": 60, "h": 3600, "d": 86400}
OVERNIGHT_SECONDS = 8 * 3600
"""What "overnight" lasts, for a plan's schedule."""
_DURATION = re.compile(r"^(\d+(?:\.\d+)?)?(?: ?(\d+)/(\d+))?(?:-[\d./ ]+)? (s|min|h|d)$")


def duration_seconds(value: str) -> int | None:
    """The seconds a ``duration`` parameter of the reading says (``Instruction.params``): "10 min"
    is 600, "1 1/2 h" 5400, a range "12-14 min" its shorter end (720: then the cook looks), and
    "overnight" :data:`OVERNIGHT_SECONDS`; None for a value the reader does not write."""
    if value == "overnight":
        return OVERNIGHT_SECONDS
    m = _DURATION.match(value)
    if m is None or not (m.group(1) or m.group(2)):
        return None
    whole, numerator, denominator, unit = m.groups()
    amount = float(whole or 0) + (int(numerator) / int(denominator) if denominator and int(denominator) else 0)
    return round(amount * _SECONDS[unit])


_TEMPERATURE_UNITS = {"f": "F", "fahrenheit": "F", "c": "C", "celsius": "C", "centigrade": "C"}
_HEAT_LEVELS = frozenset(
    "low medium high medium-high medium-low moderate med medium-hi hi max maximum full".split()
)
_HEAT_NOUNS = {
    "heat": "heat",
    "flame": "heat",
    "fire": "heat",
    "setting": "heat",
    "power": "power",
    "speed": "speed",
    "temperature": "heat",
}
_SHAPES = frozenset(  # what a food is cut, rolled, shaped or divided into: "into half", "into balls"
    "half halves quarter quarters third thirds piece pieces cube cubes slice slices strip strips wedge "
    "wedges ring rings chunk chunks round rounds matchstick matchsticks dice stick sticks bit bits "
    "square squares triangle triangles segment segments floret florets julienne batons baton "
    "shred shreds crescent crescents coin coins ball balls log logs rectangle rectangles circle circles "
    "disc discs disk disks patty patties rope ropes oval ovals portion portions loaf loaves".split()
)
_PRODUCTS = frozenset("slice piece half chunk cube wedge strip ring round mixture batter".split())
"""Nouns for what a step makes of its food: "the slices" are the sliced tomato (Reader.resolve)."""
_PARTITIVES = frozenset(
    "rest remainder half top bottom side sides piece pieces bit slice slices part portion content "
    "contents juice zest end ends remaining half".split()
)
_QUANTITY_MODIFIERS = frozenset(
    "about approximately around roughly nearly almost ~ additional more extra".split()
)
_SKIP_IN_NP = frozenset("more additional extra another".split())
_APPROXIMATORS = frozenset("about approximately around roughly".split())
"""Words that hedge an amount; right after a preposition they start no phrase of their own."""

# motion word the reader falls back to for verbless steps ("1 cup flour to the bowl", "pepper to taste")
_IMPLIED_ADD = "add"
_IMPLIED_SEASON = "season"


# ---------------------------------------------------------------------------------------------------------
# Tokens and sentences
# ---------------------------------------------------------------------------------------------------------

_FRACTIONS = "½⅓⅔¼¾⅛⅜⅝⅞⅕⅖⅗⅘⅙⅚"
_TOKEN_RE = re.compile(
    rf"(?P<num>\d+(?:[.,]\d+)?(?:\s?[{_FRACTIONS}])?(?:/\d+)?|[{_FRACTIONS}])"
    r"|(?P<word>[^\W\d_](?:[\w'’]*[^\W_])?(?:-[^\W_](?:[\w'’]*[^\W_])?)*'?)"
    r"|(?P<nl>\n)"
    r"|(?P<punct>\S)"
)


@dataclass(frozen=True)
class _Token:
    text: str
    start: int
    end: int
    kind: str  # "num", "word", "punct", "nl"
    norm: str  # normalised lower case text

    @property
    def is_word(self) -> bool:
        return self.kind == "word"


def _tokenize(text: str) -> list[_Token]:
    tokens = []
    for m in _TOKEN_RE.finditer(text):
        kind = m.lastgroup or "punct"
        tokens.append(_Token(m.group(), m.start(), m.end(), kind, normalize_word(m.group())))
    return tokens


_STEP_MARK = re.compile(r"^(?:step\s*)?\d{1,3}\s*[.):]$|^[-*•·]$", re.IGNORECASE)


def _sentences(tokens: list[_Token]) -> list[list[_Token]]:
    """Split into sentences: at newlines, step numbers ("2."), and . ! ? followed by a capital or end."""
    sentences: list[list[_Token]] = []
    current: list[_Token] = []
    line_start = True
    i = 0
    n = len(tokens)
    while i < n:
        tok = tokens[i]
        if tok.kind == "nl":
            if current:
                sentences.append(current)
                current = []
            line_start = True
            i += 1
            continue
        if line_start:
            line_start = False
            # a step marker: "1." "2)" "Step 3:" "-" "*" at the start of a line
            if (
                tok.kind == "num"
                and i + 1 < n
                and tokens[i + 1].text in ".):"
                and (
                    i + 2 >= n
                    or tokens[i + 2].kind in ("word", "nl")
                    or tokens[i + 2].start > tokens[i + 1].end
                )
                and "." not in tok.text
                and "/" not in tok.text
            ):
                if current:
                    sentences.append(current)
                    current = []
                i += 2
                continue
            if tok.norm == "step" and i + 1 < n and tokens[i + 1].kind == "num":
                j = i + 2
                if j < n and tokens[j].text in ".):":
                    j += 1
                if current:
                    sentences.append(current)
                    current = []
                i = j
                continue
            if tok.text in "-*•·" and len(tok.text) == 1:
                i += 1
                continue
        # an inline step number after a sentence end: ". 2. Pour ..."
        if tok.text in ".!?":
            nxt = tokens[i + 1] if i + 1 < n else None
            end_here = (
                nxt is None
                or nxt.kind == "nl"
                or (nxt.kind == "word" and nxt.text[:1].isupper())
                or nxt.kind == "num"
                or nxt.text in "(\"'“"
                or tok.text in "!?"
            )
            if end_here:
                if current:
                    sentences.append(current)
                    current = []
                i += 1
                continue
            current.append(tok)
            i += 1
            continue
        current.append(tok)
        i += 1
    if current:
        sentences.append(current)
    return [s for s in sentences if any(t.kind in ("word", "num") for t in s)]


# ---------------------------------------------------------------------------------------------------------
# The reader
# ---------------------------------------------------------------------------------------------------------


@dataclass
class _Verb:
    """A verb found in a sentence: its token positions, lemma, class and consumed particle tokens."""

    index: int  # token index of the verb in the sentence
    lemma: str
    cls: str
    consumed: set[int] = field(default_factory=set)
    pre: list[int] = field(default_factory=list)  # tokens of a leading phrase ("In a bowl,")
    pending_objects: list[int] = field(default_factory=list)  # "let [the coffee] drain"
    pending_tool: list[int] = field(default_factory=list)  # "use [the knife] to scoop"
    implied: bool = False
    first_index: int = -1
    span: tuple[int, int] = (0, 0)


@dataclass
class _Args:
    objects: list[Mention] = field(default_factory=list)
    tool: Mention | None = None
    target: Mention | None = None
    params: list[tuple[str, str]] = field(default_factory=list)
    target_prep: str | None = None  # the preposition the target came with ("in" it)


class _Reader:
    """Reads one text; keeps the instructions found so far for pronoun resolution (seed 000, 3.2.2)."""

    def __init__(self, text: str, vocabulary: Vocabulary) -> None:
        self.text = text
        self.vocab = vocabulary
        self.instructions: list[Instruction] = []
        self.unrecognized: list[Unrecognized] = []

    # -- word classes ------------------------------------------------------------------------------------

    def verb_lemma(self, tok: _Token) -> str | None:
        """The known motion lemma of ``tok`` as a base form or -ing form, else None."""
        if not tok.is_word:
            return None
        word = tok.norm
        if word.startswith(("re-", "pre-")) and len(word) > 5:
            # "pre-heat" is "preheat" when that is a motion word; "re-fry" is frying again
            prefix, rest = word.split("-", 1)
            for form in (prefix + rest, rest):
                lemma = self.verb_lemma(_Token(word, tok.start, tok.end, "word", form))
                if lemma is not None:
                    return lemma
        for lemma in Lemmatizer.verb(word):
            if not self.vocab.is_verb(lemma):
                continue
            if word == lemma or word.endswith("ing") or word.endswith("s") and word[:-1] == lemma:
                return lemma
        return None

    def is_function_word(self, word: str) -> bool:
        return (
            word in _DETERMINERS
            or word in _PREPOSITIONS
            or word in _CONJUNCTIONS
            or word in _PRONOUNS
            or word in _SUBORDINATORS
        )

    def is_ambiguous(self, lemma: str, tok: _Token) -> bool:
        """A verb that is also an object word ("whisk", "cream", "top")."""
        return (
            self.vocab.lookup_object([self.vocab.object_noun(tok.norm)]) is not None
            or self.vocab.lookup_object([lemma]) is not None
        )

    def looks_like_argument_start(self, sent: list[_Token], i: int) -> bool:
        """Does the token at ``i`` start a verb's argument (a determiner, number, pronoun, preposition)?"""
        if i >= len(sent):
            return False
        tok = sent[i]
        if tok.kind == "num" or tok.text in _FRACTIONS:
            return True
        word = tok.norm
        if word in ("to",) and i + 1 < len(sent) and sent[i + 1].norm == "taste":
            return False
        return (
            word in _DETERMINERS
            or word in _PRONOUNS
            or word in ("with", "into", "onto", "until", "for", "in", "on", "over")
            or (word.endswith("ly") and len(word) > 4)
            or word in _NUMBER_WORDS
        )

    # -- sentence level ----------------------------------------------------------------------------------

    def read(self) -> None:
        tokens = _tokenize(self.text)
        for sent in _sentences(tokens):
            try:
                self.read_sentence(sent)
            except Exception as exc:  # noqa: BLE001 - the reader must never raise; record and go on
                self.unrecognized.append(
                    Unrecognized(
                        self.text[sent[0].start : sent[-1].end],
                        (sent[0].start, sent[-1].end),
                        f"internal error while reading this sentence: {type(exc).__name__}: {exc}",
                    )
                )

    def strip_header(self, sent: list[_Token]) -> list[_Token]:
        """Drop a leading header ("Glaze:", "Prepare dry ingredients:") of at most five words."""
        for j, tok in enumerate(sent[:6]):
            if tok.text == ":":
                if j + 1 < len(sent) and all(t.kind != "num" for t in sent[:j]):
                    return sent[j + 1 :]
                break
        return sent

    def read_sentence(self, sent: list[_Token]) -> None:
        sent = self.strip_header(sent)
        if not sent:
            return
        sentence_span = (sent[0].start, sent[-1].end)
        verbs, skipped = self.find_verbs(sent)
        if not verbs:
            self.read_verbless(sent, sentence_span, skipped)
            return
        # the words between a verb and the next are its arguments; a leading phrase goes to the next verb
        for k, verb in enumerate(verbs):
            start = verb.index + 1
            stop = verbs[k + 1].first_index if k + 1 < len(verbs) else len(sent)
            region = [i for i in range(start, stop) if i not in verb.consumed and i not in skipped]
            # "..., then in a bowl, whisk": a trailing ", prep ... ," chunk belongs to the next verb
            if k + 1 < len(verbs):
                region, moved = self.split_trailing_preamble(sent, region)
                verbs[k + 1].pre = moved + verbs[k + 1].pre
            if verb.cls:
                self.make_instruction(sent, verb, region, sentence_span)
            else:
                self.report_phrase_verb(sent[verb.index], verb.lemma)
        # a verb with no argument of its own shares the next verb's ("Measure and add 2 tbsp flour")

    def split_trailing_preamble(self, sent: list[_Token], region: list[int]) -> tuple[list[int], list[int]]:
        commas = [p for p, i in enumerate(region) if sent[i].text == ","]
        if len(commas) >= 2:
            a, b = commas[-2], commas[-1]
            chunk = region[a + 1 : b]
            if (
                chunk
                and sent[chunk[0]].norm in ("in", "using", "with", "into", "on")
                and b == len(region) - 1
            ):
                return region[: a + 1], chunk
        return region, []

    # -- finding verbs -----------------------------------------------------------------------------------

    def find_verbs(self, sent: list[_Token]) -> tuple[list[_Verb], set[int]]:
        """The verbs in imperative (or participial) position, in order; plus token indices to skip."""
        verbs: list[_Verb] = []
        skipped: set[int] = set()
        n = len(sent)
        slot = True  # the next word is in a position where an imperative verb may stand
        slot_kind = "start"  # start, comma, conj, to, control, ing
        pending_pre: list[int] = []
        pending_objects: list[int] = []
        pending_tool: list[int] = []
        i = 0
        while i < n:
            tok = sent[i]
            word = tok.norm
            if tok.kind == "punct":
                if tok.text in ",;:()":
                    slot, slot_kind = True, "comma"
                i += 1
                continue
            if tok.kind == "num":
                slot = False
                i += 1
                continue
            # subordinate clauses ("When ready to bake,", "once the pan is hot,") carry no instruction
            if word in _SUBORDINATORS and not (word == "as" and verbs):
                j = i + 1
                while j < n and sent[j].text not in ",;":
                    j += 1
                if j >= n and not verbs:
                    j = self.clause_verb_ahead(sent, i + 2, j)
                if j < n or not verbs or i > 0:
                    skipped.update(range(i, j))
                    i = j
                    continue
            if word in ("do", "don't", "dont", "never") or (word == "be" and self.negated_ahead(sent, i)):
                j = i + 1
                while j < n and sent[j].text not in ",;":
                    j += 1
                skipped.update(range(i, j))
                i = j
                continue
            if word in ("be", "make") and i + 2 < n and sent[i + 1].norm in ("sure", "careful", "certain"):
                skipped.update(range(i, i + 2))
                j = i + 2
                if j < n and sent[j].norm == "to":
                    skipped.add(j)
                    j += 1
                slot, slot_kind = True, "control"
                i = j
                continue
            if slot and (
                word in _ADVERBS
                or (word.endswith("ly") and len(word) > 4 and not self.vocab.is_object_word(word))
            ):
                if slot_kind in ("start", "comma", "conj", "control") and word not in ("together", "well"):
                    i += 1
                    continue
            if word in _CONJUNCTIONS:
                slot, slot_kind = True, "conj"
                i += 1
                continue
            if slot and word in _CONTROL and slot_kind in ("start", "comma", "conj"):
                skipped.add(i)
                j = i + 1
                if j < n and sent[j].norm == "to":
                    skipped.add(j)
                    j += 1
                slot, slot_kind = True, "control"
                i = j
                continue
            if slot and word in _LET and slot_kind in ("start", "comma", "conj"):
                skipped.add(i)
                j = i + 1
                np_tokens: list[int] = []
                while (
                    j < n
                    and sent[j].norm != "to"
                    and self.motion_lemma(sent, j) is None
                    and sent[j].text not in ",;"
                ):
                    np_tokens.append(j)
                    j += 1
                if j < n and sent[j].norm == "to":
                    skipped.add(j)
                    j += 1
                skipped.update(np_tokens)
                pending_objects = np_tokens
                slot, slot_kind = True, "control"
                i = j
                continue
            if slot and (word in _USE or word == "using") and slot_kind in ("start", "comma", "conj"):
                # "Use the knife to scoop jelly" / "Using a knife, cut": the phrase is the next verb's tool
                j = i + 1
                np_tokens = []
                while j < n and sent[j].norm != "to" and sent[j].text not in ",;":
                    np_tokens.append(j)
                    j += 1
                if j < n and (sent[j].norm == "to" or (word == "using" and sent[j].text == ",")):
                    skipped.add(i)
                    skipped.add(j)
                    skipped.update(np_tokens)
                    pending_tool = np_tokens
                    slot, slot_kind = True, "control"
                    i = j + 1
                    continue
            lemma = self.verb_lemma(tok) if slot else None
            if lemma is not None and word.endswith("ing") and word != lemma:
                # a participle: ", mixing well", "keep mixing", "before moving them"
                if slot_kind not in ("comma", "control", "conj", "start") and not self.prev_is(
                    sent, i, _ING_INTRO
                ):
                    lemma = None
            elif lemma is None and tok.is_word and word.endswith("ing") and self.prev_is(sent, i, _ING_INTRO):
                lemma = self.verb_lemma(tok)
            if lemma is not None and slot_kind == "to" and not word == lemma:
                lemma = None
            participle = (
                word.endswith("ing")
                and self.vocab.lookup_object([word]) is None
                and not self.starts_compound(sent, i)
            )
            if (
                lemma is not None
                and word.endswith("ing")
                and not participle
                and self.starts_compound(sent, i)
            ):
                lemma = None  # "baking powder", "cooking spray": a noun phrase
            if lemma is not None and not participle and self.is_ambiguous(lemma, tok):
                if not self.ambiguous_is_verb(sent, i, slot_kind, bool(verbs)):
                    lemma = None
            verb = self.match_phrase(sent, i, lemma) if lemma is not None else None
            purpose = slot_kind == "to" or (slot_kind == "comma" and word.endswith("ing") and word != lemma)
            if verb is not None and not verb.cls and purpose and self.phrase_verb_stands(sent, i, slot_kind):
                # "cover to keep them warm", "slice them, keeping them apart": what the instruction
                # before is for or how it is done, no instruction; its words are no arguments
                j = i + 1
                while j < n and sent[j].text not in ",;" and sent[j].norm not in _CONJUNCTIONS:
                    j += 1
                skipped.update(range(i, j))
                slot = False
                i = j
                continue
            if verb is not None and not verb.cls and not self.phrase_verb_stands(sent, i, slot_kind):
                verb = None  # "a large, deep pan": 'deep' names a motion only as "deep fry"
            if verb is not None:
                verb.pre = pending_pre
                verb.pending_objects = pending_objects
                verb.pending_tool = pending_tool
                verb.first_index = min([i, *pending_pre]) if pending_pre else i
                pending_pre, pending_objects, pending_tool = [], [], []
                verbs.append(verb)
                slot, slot_kind = False, "after-verb"
                i += 1
                continue
            # an unknown word where a sentence's imperative verb stands
            if (
                slot
                and slot_kind == "start"
                and not verbs
                and tok.is_word
                and self.unknown_verb_candidate(sent, i)
            ):
                self.report_unknown_verb(tok)
                slot = False
                i += 1
                continue
            # "In a large bowl, whisk ...": a leading phrase before the first verb
            if slot and not verbs and slot_kind in ("start", "comma") and word in _PREPOSITIONS:
                j = i
                while j < n and sent[j].text not in ",;":
                    j += 1
                if j >= n:  # "In a separate bowl beat the cream cheese": no comma before the verb
                    j = self.clause_verb_ahead(sent, i + 2, j)
                if j < n and (sent[j].text == "," or self.motion_lemma(sent, j) is not None):
                    pending_pre = [*pending_pre, *range(i, j)]
                    skipped.update(range(i, j))
                    i = j
                    continue
            if word == "to" and i + 1 < n and sent[i + 1].norm == "taste":
                slot = False
                i += 2
                continue
            if word == "to":
                slot, slot_kind = True, "to"
            elif word in ("before", "after", "by", "while"):
                slot, slot_kind = True, "ing"
            else:
                slot = False
            i += 1
        return verbs, skipped

    def clause_verb_ahead(self, sent: list[_Token], start: int, stop: int) -> int:
        """The first unambiguous imperative verb in ``sent[start:stop]`` after a noun, else ``stop``."""
        for j in range(start, stop):
            tok = sent[j]
            lemma = self.motion_lemma(sent, j)
            prev = sent[j - 1].norm
            if (
                lemma is not None
                and tok.norm == lemma
                and not self.is_ambiguous(lemma, tok)
                and prev not in _NOT_BEFORE_IMPERATIVE
                and sent[j - 1].is_word
            ):
                return j
        return stop

    def starts_compound(self, sent: list[_Token], i: int) -> bool:
        """Does the word at ``i`` begin a multiword object label ("baking powder", "mixing bowl")?"""
        if i + 1 >= len(sent) or not sent[i + 1].is_word:
            return False
        lemmas = [self.vocab.object_noun(t.norm) for t in sent[i : i + 4] if t.is_word]
        match = self.vocab.match_object(lemmas[:2]) if len(lemmas) >= 2 else None
        if match is not None and match[1] == 0 and match[2] == 2:
            return True
        return any(
            (m := self.vocab.match_object(lemmas[:k])) is not None and m[1] == 0 and m[2] == k
            for k in range(3, len(lemmas) + 1)
        )

    def prev_is(self, sent: list[_Token], i: int, words: frozenset[str]) -> bool:
        return i > 0 and sent[i - 1].norm in words

    def negated_ahead(self, sent: list[_Token], i: int) -> bool:
        for tok in sent[i + 1 : i + 4]:
            if tok.norm in _NEGATIONS:
                return True
        return False

    def ambiguous_is_verb(self, sent: list[_Token], i: int, slot_kind: str, have_verb: bool) -> bool:
        """Decide for a verb that is also a noun ("whisk", "cream", "toast") from what follows it."""
        nxt = i + 1
        if nxt >= len(sent):
            return not have_verb
        tok = sent[nxt]
        if tok.norm == "to" and nxt + 1 < len(sent) and sent[nxt + 1].norm == "taste":
            return False
        if slot_kind in ("start", "control") or (slot_kind == "comma" and not have_verb):
            if tok.text in ",;" or tok.norm in ("and", "or"):
                return not have_verb and slot_kind == "control"
            if (
                tok.is_word
                and self.motion_lemma(sent, nxt) is None
                and tok.norm not in _PREPOSITIONS
                and tok.norm not in _DETERMINERS
                and tok.norm not in _PRONOUNS
                and not tok.norm.endswith("ly")
            ):
                # "Toast bread" is a verb and its object; "Cream cheese, softened" is a noun phrase
                compound = self.vocab.match_object(
                    [self.vocab.object_noun(sent[i].norm), self.vocab.object_noun(tok.norm)]
                )
                return compound is None or (compound[1], compound[2]) != (0, 2)
            return True
        return self.looks_like_argument_start(sent, nxt)

    def unknown_verb_candidate(self, sent: list[_Token], i: int) -> bool:
        tok = sent[i]
        word = tok.norm
        if self.is_function_word(word) or word in _ADVERBS or word in _NUMBER_WORDS or word in _UNITS:
            return False
        if self.vocab.is_object_word(self.vocab.object_noun(word)) or self.vocab.is_object_word(word):
            return False
        if not word.replace("-", "").replace("'", "").isalpha() or len(word) < 2:
            return False
        known = _dictionary_pos(word)
        if known is not None and "VERB" not in known:
            return False
        if word.endswith(("ed", "ing")) and known is None:
            return False
        return True

    def report_unknown_verb(self, tok: _Token) -> None:
        lemma = Lemmatizer.verb(tok.norm)[0]
        nearest = self.vocab.nearest(lemma, "motion")
        near = ", ".join(nearest) if nearest else "none"
        self.unrecognized.append(
            Unrecognized(tok.text, (tok.start, tok.end), f"unknown verb '{lemma}' (nearest: {near})")
        )

    def motion_lemma(self, sent: list[_Token], i: int) -> str | None:
        """:meth:`verb_lemma` of ``sent[i]``, unless its motions all need a phrase that does not follow.

        'deep' names a motion only as "deep fry" and 'power' only as "power on"/"power off"; without
        the rest of the phrase the word is no motion here.
        """
        lemma = self.verb_lemma(sent[i])
        if lemma is None or any(not rest for rest, _ in self.vocab.motion_phrases(lemma)):
            return lemma
        return lemma if self.match_phrase(sent, i, lemma).cls else None

    def phrase_verb_stands(self, sent: list[_Token], i: int, slot_kind: str) -> bool:
        """Is a verb without its motion phrase ("Switch the oven to ...", "and keep warm") a clause's verb?

        Such a verb still ends the previous instruction's arguments; it gives no instruction and is
        reported (:meth:`report_phrase_verb`), unless it follows "to" or is a participle after a
        comma: then it says what the instruction before is for or how it is done ("cover to keep
        warm", "slice them, keeping them apart") and its clause is skipped.
        """
        word = sent[i].norm
        known = _dictionary_pos(word)
        return (
            slot_kind in ("start", "comma", "conj", "control", "to")
            and (known is None or "VERB" in known)
            and not self.vocab.is_object_word(self.vocab.object_noun(word))
            and not self.vocab.is_object_word(word)
        )

    def report_phrase_verb(self, tok: _Token, lemma: str) -> None:
        phrases = sorted({" ".join((lemma, *rest)) for rest, _ in self.vocab.motion_phrases(lemma) if rest})
        said = ", ".join(f"'{p}'" for p in phrases)
        self.unrecognized.append(
            Unrecognized(
                tok.text,
                (tok.start, tok.end),
                f"'{lemma}' names a motion only as part of a phrase ({said}); write the whole phrase",
            )
        )

    def match_phrase(self, sent: list[_Token], i: int, lemma: str) -> _Verb:
        """The longest motion label starting at verb ``i``: adjacent ("turn on") or split ("turn it on")."""
        n = len(sent)
        best_cls: str | None = None
        best_consumed: set[int] = set()
        for rest, cls in self.vocab.motion_phrases(lemma):
            if not rest:
                if best_cls is None:
                    best_cls = cls
                continue
            # adjacent: the words follow the verb (determiners skipped)
            j, consumed = i + 1, set()
            ok = True
            for w in rest:
                while j < n and sent[j].norm in _DETERMINERS and sent[j].norm != w:
                    consumed.add(j)
                    j += 1
                if j < n and normalize_word(sent[j].norm) == w:
                    consumed.add(j)
                    j += 1
                else:
                    ok = False
                    break
            if not ok and len(rest) == 1 and rest[0] in _PARTICLES:
                # split particle: "turn the heat down", "set the bowl aside" (within the clause)
                consumed = set()
                for j in range(i + 2, min(n, i + 8)):
                    if sent[j].text in ",;.":
                        break
                    # "take the pan off the heat": the particle also heads the phrase after it (from
                    # the heat), so it stays in the verb's arguments
                    heads = rest[0] in ("off", "out") and j + 1 < n and sent[j + 1].norm in _DETERMINERS
                    if sent[j].norm == rest[0] and (
                        j + 1 >= n
                        or sent[j + 1].text in ",;."
                        or sent[j + 1].norm in ("to", "and", "for", "until")
                        or heads
                    ):
                        consumed = set() if heads else {j}
                        ok = True
                        break
            elif not ok and len(rest) > 1:
                # split multiword: "bring the water to a boil"
                words = [w for w in rest if w not in _DETERMINERS]
                for j in range(i + 2, min(n, i + 10)):
                    if sent[j].text in ",;.":
                        break
                    k, consumed, matched = j, set(), 0
                    for w in words:
                        while k < n and sent[k].norm in _DETERMINERS:
                            consumed.add(k)
                            k += 1
                        if k < n and sent[k].norm == w:
                            consumed.add(k)
                            k += 1
                            matched += 1
                        else:
                            break
                    if matched == len(words):
                        ok = True
                        break
            if ok:
                best_cls = cls
                best_consumed = consumed
                break
        tok = sent[i]
        verb = _Verb(i, lemma, best_cls or "", best_consumed)
        verb.span = (tok.start, tok.end)
        return verb

    # -- arguments -------------------------------------------------------------------------------------

    def make_instruction(
        self, sent: list[_Token], verb: _Verb, region: list[int], sentence_span: tuple[int, int]
    ) -> None:
        args = _Args()
        cls, manners = self.vocab.reported_motion(verb.cls)
        for manner in manners:
            args.params.append(("manner", manner))
        if verb.pending_objects:
            self.parse_objects(sent, verb.pending_objects, args)
        if verb.pending_tool:
            mention = self.mention(sent, verb.pending_tool)
            if mention is not None:
                args.tool = mention
        if verb.pre:
            self.parse_region(sent, verb.pre, args, leading=True)
        self.parse_region(sent, region, args)
        index = len(self.instructions)
        objects = self.resolve(args.objects, index, verb.span[1])
        target = self.resolve_target(args, index, verb)  # before the parameters: it may leave one
        instruction = Instruction(
            index=index,
            motion=cls,
            verb=verb.lemma,
            span=verb.span,
            objects=tuple(objects),
            tool=args.tool,
            target=target,
            params=tuple(sorted(set(args.params))),
            sentence=sentence_span,
        )
        # "Measure and add 2 tbsp flour": a bare verb coordinated with the next shares its arguments
        self.instructions.append(instruction)
        self.share_arguments(frozenset(("manner", manner) for manner in manners))

    def share_arguments(self, lexical: frozenset[tuple[str, str]] = frozenset()) -> None:
        """Give a bare verb the arguments of the verb coordinated after it, but for the parameters
        that verb's own word carries (``lexical``: "dice" is cutting into dice, not peeling so in
        "Peel and dice the onion")."""
        if len(self.instructions) < 2:
            return
        prev, last = self.instructions[-2], self.instructions[-1]
        if prev.sentence != last.sentence:
            return
        gap = self.text[prev.span[1] : last.span[0]]
        bare = not prev.objects or all(m.refers_to is not None and m.text == "" for m in prev.objects)
        if (
            bare
            and prev.tool is None
            and prev.target is None
            and re.fullmatch(r"\s*(and|or|&|,)\s*", gap, re.IGNORECASE)
        ):
            # the objects are shared when the text names them; in "drain and set aside" the second
            # verb's objects are the first one's product, which the first cannot take
            named = any(m.text for m in last.objects) and all(
                m.refers_to is None or m.refers_to < prev.index for m in last.objects
            )
            objects = tuple(last.objects) if named else prev.objects
            self.instructions[-2] = Instruction(
                prev.index,
                prev.motion,
                prev.verb,
                prev.span,
                objects,
                last.tool,
                last.target,
                tuple(sorted(set(prev.params) | (set(last.params) - lexical))),
                prev.sentence,
            )

    def parse_region(self, sent: list[_Token], region: list[int], args: _Args, leading: bool = False) -> None:
        """Read a verb's argument words into objects, tool, target and parameters."""
        # split into phrases: a preposition starts a phrase; a comma or conjunction may end one
        phrases: list[tuple[str | None, list[int]]] = []
        prep: str | None = None
        current: list[int] = []

        def flush() -> None:
            nonlocal current
            if current or prep is not None:
                phrases.append((prep, current))
            current = []

        region = self.take_at_a_time(sent, region, args)
        for i in region:
            tok = sent[i]
            word = tok.norm
            if word in _APPROXIMATORS and prep is not None and not current:
                continue  # "with about an inch of water": the amount is hedged, the phrase goes on
            out_of = word == "out" and i + 1 < len(sent) and sent[i + 1].norm == "of"  # "out of the oven"
            if (
                word in _PREPOSITIONS
                and not (word == "out" and current and not out_of)
                and not (word == "in" and current and sent[current[-1]].kind == "num")
            ):
                # "out of" is one preposition; "over high heat" and friends are handled per phrase
                if word == "of" and current:
                    current.append(i)
                    continue
                flush()
                prep = word
                if word == "out":
                    prep = "from"
                continue
            if word == "of" and prep == "from" and not current:
                continue
            if word == "until":
                flush()
                prep = "until"
                continue
            current.append(i)
        flush()
        for prep, idx in phrases:
            self.read_phrase(sent, prep, idx, args)

    def take_at_a_time(self, sent: list[_Token], region: list[int], args: _Args) -> list[int]:
        """ "one at a time", "a few at a time" -> manner; returns the region without those words."""
        words = [sent[i].norm for i in region]
        for k in range(len(words) - 2):
            if words[k : k + 3] == ["at", "a", "time"]:
                start = k - 1 if k > 0 and words[k - 1] in ("one", "few", "two", "three", "little") else k
                if start > 0 and words[start - 1] in ("a",):
                    start -= 1
                args.params.append(("manner", " ".join(words[start : k + 3])))
                return region[:start] + region[k + 3 :]
        return region

    def read_phrase(self, sent: list[_Token], prep: str | None, idx: list[int], args: _Args) -> None:
        while idx and (sent[idx[-1]].kind == "punct" or sent[idx[-1]].norm in _CONJUNCTIONS):
            idx = idx[:-1]
        while idx and sent[idx[0]].kind == "punct":
            idx = idx[1:]
        text_of = self.span_text
        if prep == "until":
            if idx:
                upto = self.clause_end(sent, idx)
                args.params.append(("until", text_of(sent, upto)))
            return
        # durations and temperatures may come with or without a preposition
        rest = self.take_measures(sent, idx, args, prep)
        if not rest:
            return
        idx = rest
        words = [sent[i].norm for i in idx]
        if prep in ("over", "on", "at", "to", "in", None) and self.take_heat(words, args):
            return
        if prep == "to" and words[:1] == ["taste"]:
            args.params.append(("amount", "to taste"))
            return
        if prep in ("into", "in") and self.take_shape(sent, idx, args):
            return
        if prep is None:
            self.parse_objects(sent, idx, args)
            return
        mentions = self.mentions(sent, idx)
        for mention in mentions:
            self.assign(prep, mention, args)

    def assign(self, prep: str, mention: Mention, args: _Args) -> None:
        kind = self.kind(mention.cls)
        if prep in ("with", "using", "by"):
            if kind in ("Tool", "Appliance") or (
                kind == "Container" and args.tool is None and prep == "using"
            ):
                if args.tool is None:
                    args.tool = mention
                    return
            if kind in ("Food", "Seasoning"):
                args.objects.append(mention)
                return
            if mention.cls is None and mention.refers_to is None and _dictionary_pos(mention.head) is None:
                # "sprinkle with gochugaru": no English word, most likely a food the ontology lacks
                self.report_unknown_object(mention)
            args.params.append((prep, mention.text))
            return
        if prep in _DIRECTIONAL or prep in ("under", "through", "upon", "between", "among", "amongst"):
            directional = prep in ("into", "onto", "to", "inside", "atop")
            pronoun = mention.cls is None and mention.head in _PRONOUNS and prep in _DIRECTIONAL
            if args.target is None and (
                kind in ("Container", "Appliance", "Location", "Tool", "Food", "Seasoning") or directional or pronoun
            ):
                args.target, args.target_prep = mention, prep
                return
            args.params.append((prep, mention.text))
            return
        if prep in ("from", "off"):
            args.params.append(("from", mention.text))
            return
        args.params.append((prep, mention.text))

    def kind(self, cls: str | None) -> str | None:
        if cls is None:
            return None
        for top in ("Food", "Seasoning", "Tool", "Container", "Appliance", "Location"):
            if self.vocab.is_a(cls, top):
                return top
        return "PhysicalObject"

    def clause_end(self, sent: list[_Token], idx: list[int]) -> list[int]:
        out = []
        for i in idx:
            if sent[i].text in ",;":
                break
            out.append(i)
        return out or idx

    def span_text(self, sent: list[_Token], idx: list[int]) -> str:
        if not idx:
            return ""
        return self.text[sent[idx[0]].start : sent[idx[-1]].end]

    # durations "for 12-14 minutes", temperatures "to 350°F"
    def take_measures(self, sent: list[_Token], idx: list[int], args: _Args, prep: str | None) -> list[int]:
        out: list[int] = []
        k = 0
        n = len(idx)
        while k < n:
            j = k
            # quantity: number (range), number word, "a", "an"
            toks = [sent[i] for i in idx]
            m = self.read_number(toks, j)
            if m is not None:
                value, j2 = m
                while j2 < n and toks[j2].norm in _SKIP_IN_NP:
                    j2 += 1
                if j2 < n:
                    unit = toks[j2].norm
                    unit_lemma = Lemmatizer.noun(unit)[0]
                    if unit in _TIME_UNITS or unit_lemma in _TIME_UNITS:
                        short = _TIME_UNITS.get(unit) or _TIME_UNITS[unit_lemma]
                        args.params.append(("duration", f"{value} {short}"))
                        k = j2 + 1
                        continue
                    deg = j2
                    if toks[deg].text in "°º" or toks[deg].norm in ("degree", "degrees", "deg"):
                        deg += 1
                    if deg < n and toks[deg].norm in _TEMPERATURE_UNITS:
                        args.params.append(("temperature", f"{value} {_TEMPERATURE_UNITS[toks[deg].norm]}"))
                        k = deg + 1
                        continue
                    if deg > j2:
                        args.params.append(
                            ("temperature", f"{value} F" if float(_num(value)) > 100 else f"{value} C")
                        )
                        k = deg
                        continue
            if toks[k].norm == "overnight":
                args.params.append(("duration", "overnight"))
                k += 1
                continue
            out.append(idx[k])
            k += 1
        # drop a dangling "about"/"approximately" left behind
        return [i for i in out if sent[i].norm not in _QUANTITY_MODIFIERS or len(out) > 1]

    def read_number(self, toks: list[_Token], j: int) -> tuple[str, int] | None:
        n = len(toks)
        if j >= n:
            return None
        while j < n and toks[j].norm in _QUANTITY_MODIFIERS:
            j += 1
        if j >= n:
            return None
        tok = toks[j]
        if tok.kind == "num":
            value = tok.text
            j += 1
            if j < n and toks[j].kind == "num" and "/" in toks[j].text:  # 1 1/2
                value += " " + toks[j].text
                j += 1
            if j + 1 < n and toks[j].text in "-–" and toks[j + 1].kind == "num":
                value += "-" + toks[j + 1].text
                j += 2
            elif j + 1 < n and toks[j].norm in ("to", "or") and toks[j + 1].kind == "num":
                value += "-" + toks[j + 1].text
                j += 2
            return value, j
        if (
            tok.norm in ("a", "an", "one")
            and j + 1 < n
            and (toks[j + 1].norm in _TIME_UNITS or Lemmatizer.noun(toks[j + 1].norm)[0] in _TIME_UNITS)
        ):
            return "1", j + 1
        if tok.norm in _NUMBER_WORDS and tok.norm not in ("a", "an"):
            value = _NUMBER_WORDS[tok.norm]
            j += 1
            if j < n and toks[j].norm == "to" and j + 1 < n and toks[j + 1].norm in _NUMBER_WORDS:
                value += "-" + _NUMBER_WORDS[toks[j + 1].norm]
                j += 2
            return value, j
        return None

    def take_heat(self, words: list[str], args: _Args) -> bool:
        """ "over high heat", "on medium-high", "to low", "on medium speed" -> (heat|speed|power, level)."""
        ws = [w for w in words if w not in _DETERMINERS]
        if not ws:
            return False
        level_words: list[str] = []
        k = 0
        while k < len(ws) and (ws[k] in _HEAT_LEVELS or ws[k] in ("to", "-", "medium")):
            if ws[k] != "-" and ws[k] != "to":
                level_words.append(ws[k])
            elif level_words:
                level_words.append(ws[k])
            k += 1
        noun = ws[k] if k < len(ws) else None
        if not level_words:
            return False
        if noun is not None and noun not in _HEAT_NOUNS:
            return False
        if k + 1 < len(ws):
            return False
        name = _HEAT_NOUNS.get(noun or "heat", "heat")
        level = " ".join(level_words).replace(" - ", "-").replace(" to ", "-")
        args.params.append((name, level))
        return True

    def take_shape(self, sent: list[_Token], idx: list[int], args: _Args) -> bool:
        """ "into half", "in halves", "into two pieces", "into short, thin strips" -> manner."""
        words = [sent[i].norm for i in idx if sent[i].text != ","]
        content = [w for w in words if w not in _DETERMINERS]
        if not content:
            return False
        last = content[-1]
        if last not in _SHAPES:
            return False
        if last in ("half", "halves") and len(content) <= 2:
            args.params.append(("manner", "half"))
        else:
            args.params.append(("manner", " ".join(w for w in words if w not in ("a", "an", "the"))))
        return True

    # -- noun phrases ----------------------------------------------------------------------------------

    def parse_objects(self, sent: list[_Token], idx: list[int], args: _Args) -> None:
        for mention in self.mentions(sent, idx, args):
            args.objects.append(mention)

    def mentions(self, sent: list[_Token], idx: list[int], args: _Args | None = None) -> list[Mention]:
        """Coordinated noun phrases ("flour, baking powder, and salt") as mentions."""
        groups: list[list[int]] = []
        current: list[int] = []
        for i in idx:
            word = sent[i].norm
            if sent[i].text in ",;()" or word in ("and", "or", "plus", "&", "/", "then"):
                if current:
                    groups.append(current)
                current = []
                continue
            current.append(i)
        if current:
            groups.append(current)
        out = []
        for group in groups:
            mention = self.mention(sent, group, args)
            if mention is not None:
                out.append(mention)
        return out

    def mention(self, sent: list[_Token], idx: list[int], args: _Args | None = None) -> Mention | None:
        """One noun phrase: quantity, words, head lemma and ontology class."""
        while idx and (
            sent[idx[0]].kind == "punct"
            or sent[idx[0]].norm in _ADVERBS
            or sent[idx[0]].norm in ("about", "approximately")
        ):
            word = sent[idx[0]].norm
            if args is not None and word.endswith("ly") and word not in _NOT_MANNER:
                args.params.append(("manner", _manner(word)))
            elif args is not None and word == "well":
                args.params.append(("manner", "well"))
            idx = idx[1:]
        while idx and sent[idx[-1]].kind == "punct":
            idx = idx[:-1]
        if not idx:
            return None
        toks = [sent[i] for i in idx]
        # manner words: "finely", "well", "one at a time"
        keep: list[int] = []
        for i in idx:
            word = sent[i].norm
            if (
                word.endswith("ly")
                and len(word) > 4
                and word not in _NOT_MANNER
                and not self.vocab.is_object_word(word)
            ):
                if args is not None:
                    args.params.append(("manner", _manner(word)))
                continue
            if word in ("well", "together", "again", "aside", "completely", "more"):
                if args is not None and word == "well":
                    args.params.append(("manner", "well"))
                continue
            keep.append(i)
        # trailing particles and adjectives after the noun ("pat them dry", "spread them out"): manners
        while len(keep) > 1 and (
            sent[keep[-1]].norm in _PARTICLES
            or (_is_adjective(sent[keep[-1]].norm) and not self.vocab.is_object_word(sent[keep[-1]].norm))
        ):
            if args is not None:
                args.params.append(("manner", sent[keep[-1]].norm))
            keep = keep[:-1]
        idx = keep
        if not idx:
            return None
        toks = [sent[i] for i in idx]
        words = [t.norm for t in toks]
        # an adjective or adverb on its own ("serve warm", "until smooth"): a manner, not an object
        if (
            len(words) == 1
            and words[0] not in _PRONOUNS
            and _is_adjective(words[0])
            and not self.vocab.is_object_word(self.vocab.object_noun(words[0]))
        ):
            if args is not None:
                args.params.append(("manner", words[0]))
            return None
        if all(w in _PARTICLES or w in _PREPOSITIONS or w in _ADVERBS for w in words):
            return None
        # a pronoun
        if len(words) == 1 and words[0] in _PRONOUNS:
            return Mention(toks[0].text, (toks[0].start, toks[0].end), None, words[0])
        # a lone participle between commas ("covered", "uncovered"): a manner, not an object
        if (
            len(words) == 1
            and words[0].endswith("ed")
            and not self.vocab.is_object_word(self.vocab.object_noun(words[0]))
        ):
            if args is not None:
                args.params.append(("manner", words[0]))
            return None
        # quantity: "2 cups", "1/2 teaspoon", "a pinch of", "the 2 cups"
        k = 0
        while k < len(toks) and toks[k].norm in (
            "the",
            "this",
            "that",
            "these",
            "those",
            "your",
            "each",
            "all",
            "every",
            "some",
            "remaining",
            "of",
        ):
            k += 1
        q_start = k
        quantity: str | None = None
        num = self.read_number(toks, k)
        if num is not None:
            _value, k2 = num
            k = k2
            if k < len(toks) and toks[k].text in "-–" and k + 1 < len(toks):  # 6-oz.
                k += 1
            while (
                k < len(toks)
                and (toks[k].norm in _UNITS or Lemmatizer.noun(toks[k].norm)[0] in _UNITS)
                and not (k + 1 >= len(toks))
                and not self.is_head_unit(toks, k)
            ):
                k += 1
            if k < len(toks) and toks[k].text == ".":
                k += 1
            quantity = self.text[toks[q_start].start : toks[k - 1].end] if k > q_start else None
            if k < len(toks) and toks[k].norm == "of":
                k += 1
        elif k < len(toks) and toks[k].norm in ("a", "an") and k + 1 < len(toks):
            if toks[k + 1].norm in _UNITS or Lemmatizer.noun(toks[k + 1].norm)[0] in _UNITS:
                if k + 2 < len(toks) and toks[k + 2].norm == "of":
                    quantity = self.text[toks[k].start : toks[k + 1].end]
                    k += 3
                else:
                    quantity = toks[k].text
                    k += 1
            else:
                quantity = toks[k].text
                k += 1
        body = [t for t in toks[k:] if t.norm not in _DETERMINERS and t.norm not in _SKIP_IN_NP]
        body = [t for t in body if t.kind != "punct" or t.text in "-'"]
        text = self.text[toks[0].start : toks[-1].end]
        span = (toks[0].start, toks[-1].end)
        if not body:
            if quantity is None:
                return None
            return Mention(text, span, None, words[-1], quantity)
        # "the top of the English muffin": a partitive head takes its complement's class
        of_at = next((p for p, t in enumerate(body) if t.norm == "of"), None)
        head_part, complement = (body, []) if of_at is None else (body[:of_at], body[of_at + 1 :])
        cls, head = self.classify(head_part)
        if cls is None and complement:
            c_cls, c_head = self.classify([t for t in complement if t.norm not in _DETERMINERS])
            if c_cls is not None:  # "a piece of parchment", "the rest of the water"
                cls = c_cls
                if not head_part or head in _PARTITIVES:
                    head = c_head
        if len(body) == 1 and body[0].norm in _PRONOUNS:
            return Mention(text, span, None, body[0].norm, quantity)
        return Mention(text, span, cls, head, quantity)

    def is_head_unit(self, toks: list[_Token], k: int) -> bool:
        """Is a unit-like word the head noun itself ("2 cups" alone, "a can" of nothing)?"""
        rest = [t for t in toks[k + 1 :] if t.kind != "punct"]
        return not rest

    def classify(self, body: list[_Token]) -> tuple[str | None, str]:
        words = [t for t in body if t.kind in ("word", "num")]
        # trailing participles and adjectives after the head ("the ramekin cup uncovered") are not nouns
        while (
            len(words) > 1
            and words[-1].norm.endswith("ed")
            and not self.vocab.is_object_word(self.vocab.object_noun(words[-1].norm))
        ):
            words = words[:-1]
        if not words:
            return None, body[-1].norm if body else ""
        lemmas = [self.vocab.object_noun(t.norm) for t in words]
        match = self.vocab.match_object(lemmas)
        head = lemmas[-1]
        if match is not None:
            cls, _s, end = match
            if end == len(lemmas):
                return cls, head
            # the label ends before the last word ("garlic clove" <- "garlic", "olive oil spray"?)
            return cls, lemmas[end - 1] if end - 1 < len(lemmas) else head
        return None, head

    # -- pronouns and implicit objects -----------------------------------------------------------------

    def product(self, before: int) -> list[tuple[int, Mention]]:
        """The product of the latest instruction before ``before`` that acted on a food (seed 000, 3.2.2):
        what it acted on -- of a seasoning, the food seasoned ("season the pork with pepper, then fry
        it" fries the pork, not the pepper left in its shaker; "sprinkle pepper over the tomato, then
        cut it" cuts the tomato)."""
        for j in range(before - 1, -1, -1):
            ins = self.instructions[j]
            foods = [m for m in ins.objects if self.kind(m.cls) not in ("Tool", "Appliance", "Location")]
            if foods and ins.motion and self.vocab.is_a(ins.motion, "Season"):
                seasoned = [m for m in foods if self.kind(m.cls) != "Seasoning"]
                if not seasoned and ins.target is not None and self.kind(ins.target.cls) == "Food":
                    seasoned = [ins.target]  # "sprinkle pepper over the tomato"
                foods = seasoned or foods
            if foods:
                return [(j, m) for m in foods]
        return []

    def resolve(self, objects: list[Mention], index: int, verb_end: int) -> list[Mention]:
        """Pronouns, and definite names of what a step makes ("the slices", "the mixture"), stand for
        the product of the step before (:meth:`product`); with no object at all, so does the verb's."""
        out: list[Mention] = []
        for mention in objects:
            if mention.refers_to is None and (mention.cls is None and mention.head in _PRONOUNS
                                              or self.names_a_product(mention)):
                antecedents = self.product(index)
                if antecedents:
                    for j, ante in antecedents:
                        out.append(
                            Mention(mention.text, mention.span, ante.cls, ante.head, mention.quantity, j)
                        )
                    continue
            out.append(mention)
            if mention.cls is None and mention.head not in _PRONOUNS:
                self.report_unknown_object(mention)
        if not out:
            for j, ante in self.product(index):
                out.append(Mention("", (verb_end, verb_end), ante.cls, ante.head, None, j))
        return out

    def last_vessel(self, before: int, at: int) -> Mention | None:
        """The container the latest step before ``before`` worked in or on, as an implicit mention."""
        for j in range(before - 1, -1, -1):
            ins = self.instructions[j]
            for m in (ins.target, *ins.objects):
                if m is not None and m.refers_to is None and self.kind(m.cls) == "Container":
                    return Mention("", (at, at), m.cls, m.head, None, j)
        return None

    def names_a_product(self, mention: Mention) -> bool:
        """ "the slices" after cutting, "the mixture" after mixing: what the step made, not a new object."""
        words = mention.text.lower().split()
        return mention.head in _PRODUCTS and len(words) == 2 and words[0] in ("the", "these", "those")

    def resolve_target(self, args: _Args, index: int, verb: _Verb) -> Mention | None:
        """A pronoun target ("fry the onion in it") is the product of the step before, its first
        object; with no such step it is only words ("in it", a parameter).  "Add" with no target adds
        to the vessel of the step before ("Heat the frying pan. Add the oil.")."""
        target = args.target
        if target is None and verb.lemma == "add":
            return self.last_vessel(index, verb.span[1])
        if target is None or target.cls is not None or target.head not in _PRONOUNS or target.refers_to is not None:
            return target
        product = self.product(index)
        if not product:
            args.params.append((args.target_prep or "in", target.text))
            return None
        j, ante = product[0]
        return Mention(target.text, target.span, ante.cls, ante.head, target.quantity, j)

    def report_unknown_object(self, mention: Mention) -> None:
        head = mention.head
        if len(head) < 3 or not head[:1].isalpha() or head in _UNITS or head in _PARTITIVES:
            return
        if self.is_function_word(head) or head in _ADVERBS or head in _PARTICLES or "'" in head:
            return
        nearest = self.vocab.nearest(mention.head, "object")
        near = ", ".join(nearest) if nearest else "none"
        self.unrecognized.append(
            Unrecognized(mention.text, mention.span, f"unknown object '{mention.head}' (nearest: {near})")
        )

    # -- steps without a verb --------------------------------------------------------------------------

    def read_verbless(self, sent: list[_Token], sentence_span: tuple[int, int], skipped: set[int]) -> None:
        """ "1/2 tsp salt to the pan" (add), "salt and pepper to taste" (season): the implied verb."""
        idx = [i for i in range(len(sent)) if i not in skipped]
        if not idx:
            return
        words = [sent[i].norm for i in idx]
        taste = any(
            words[k] == "to" and k + 1 < len(words) and words[k + 1] == "taste" for k in range(len(words))
        )
        starts_with_quantity = (
            sent[idx[0]].kind == "num"
            or sent[idx[0]].text[:1] in _FRACTIONS
            or (words[0] in ("a", "an") and len(words) > 1 and words[1] in _UNITS)
        )
        has_target = any(w in ("to", "into") for w in words) and not taste
        if not (taste or starts_with_quantity and (has_target or len(words) <= 8)):
            return
        lemma = _IMPLIED_SEASON if taste else _IMPLIED_ADD
        cls = self.vocab.lookup_motion(lemma)
        if cls is None:
            return
        at = sent[idx[0]].start
        verb = _Verb(-1, lemma, cls, set())
        verb.span = (at, at)
        verb.implied = True
        args = _Args()
        self.parse_region(sent, idx, args)
        if not args.objects:
            return
        motion, manners = self.vocab.reported_motion(cls)
        index = len(self.instructions)
        self.instructions.append(
            Instruction(
                index,
                motion,
                lemma,
                (at, at),
                tuple(self.resolve(args.objects, index, at)),
                args.tool,
                args.target,
                tuple(sorted(set(args.params) | {("manner", m) for m in manners})),
                sentence_span,
            )
        )


_ING_INTRO = frozenset("before after while by then and".split())
_NOT_BEFORE_IMPERATIVE = frozenset(
    "to is are was were be been will would can could should might must may do does did you we they it i "
    "he she not".split()
    + list(_DETERMINERS)
)


def _num(value: str) -> str:
    m = re.match(r"\d+(?:\.\d+)?", value)
    return m.group() if m else "0"


def _manner(adverb: str) -> str:
    """ "finely" -> "fine", "gently" -> "gentle", "lightly" -> "light", "easily" -> "easy"."""
    base = adverb[:-2]
    if base.endswith("i"):
        return base[:-1] + "y"
    if base.endswith(("bl", "tl", "pl", "gl", "dl")):
        return base + "e"
    if base in ("fin", "coars", "loos", "clos", "wid", "rar", "terse", "ripe"):
        return base + "e"
    return base


def _is_adjective(word: str) -> bool:
    """Is ``word`` an adjective or adverb and never a noun, by lemminflect's dictionary?"""
    pos = _dictionary_pos(word)
    return bool(pos) and "NOUN" not in pos and ("ADJ" in pos or "ADV" in pos)


@functools.lru_cache(maxsize=65536)
def _dictionary_pos(word: str) -> set[str] | None:
    """The parts of speech lemminflect's dictionary knows for ``word`` (None if it is not there)."""
    try:
        import lemminflect
    except ImportError:  # pragma: no cover
        return None
    found = lemminflect.getAllLemmas(word)
    return set(found) if found else None


# ---------------------------------------------------------------------------------------------------------
# Public functions
# ---------------------------------------------------------------------------------------------------------


def read_recipe(text: str, vocabulary: Vocabulary | None = None) -> Reading:
    """Read recipe text into main-motion instructions (seed 000, 3.2.2, Figure 7(1)).

    Never raises on a ``str``: words it cannot map to the ontology are listed in ``unrecognized``.

    >>> r = read_recipe("Cut a potato into half, and pour it into a bowl.")
    >>> [(i.motion, i.objects[0].head, i.params) for i in r.instructions]
    [('Cut', 'potato', (('manner', 'half'),)), ('Pour', 'potato', ())]
    """
    if not isinstance(text, str):
        text = str(text)
    reader = _Reader(text, vocabulary or Vocabulary.default())
    reader.read()
    return Reading(text, tuple(reader.instructions), tuple(reader.unrecognized))


def require_plannable(reading: Reading, vocabulary: Vocabulary | None = None) -> None:
    """Raise :class:`RecipeError` for the first word that blocks planning, or when nothing was read.

    The message names the word, its span, the nearest known words and where to teach the reader.
    """
    vocab = vocabulary or Vocabulary.default()
    for item in reading.unrecognized:
        m = re.match(r"unknown (verb|object) '([^']*)'", item.reason)
        if m is None:
            raise RecipeError(
                f"cannot read {item.text!r} at {item.span[0]}-{item.span[1]}: {item.reason}",
                item.text,
                item.span,
            )
        kind, word = m.group(1), m.group(2)
        nearest = tuple(vocab.nearest(word, "motion" if kind == "verb" else "object"))
        near = ", ".join(nearest) if nearest else "none"
        where = (
            "a skos:altLabel of a MainMotion in ontology/lexicon.ttl or a unit directory"
            if kind == "verb"
            else "a skos:altLabel of a PhysicalObject class in ontology/lexicon.ttl"
        )
        raise RecipeError(
            f"unknown {kind} '{word}' at {item.span[0]}-{item.span[1]}; nearest known: {near}. "
            f"Add it as {where}.",
            word,
            item.span,
            nearest,
        )
    if not reading.instructions:
        snippet = reading.text.strip()[:60]
        raise RecipeError(
            f"no cooking instruction found in {snippet!r}: expected an imperative sentence "
            "starting with a cooking verb such as 'cut', 'pour' or 'heat'.",
            snippet,
            (0, 0),
        )
