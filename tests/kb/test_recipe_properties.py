"""Properties of the recipe reader on any text (seed 000, 3.2.2): it reads, never raises, spans hold."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from kb.recipe import Reading, read_recipe
from ontology.vocabulary import Lemmatizer, Vocabulary

WORDS = [
    "cut",
    "Pour",
    "it",
    "into",
    "a",
    "bowl",
    "and",
    "the",
    "potato",
    "1/2",
    "cup",
    "flour",
    ",",
    ".",
    "In",
    "whisk",
    "together",
    "salt",
    "pepper",
    "to",
    "taste",
    "with",
    "knife",
    "over",
    "high",
    "heat",
    "for",
    "10",
    "minutes",
    "until",
    "golden",
    "Using",
    "let",
    "them",
    "\n",
    "2.",
    "blorp",
    "°F",
    "350",
    "continue",
    "mixing",
    "well",
    "then",
    "turn",
    "on",
    "off",
    "stove",
    "½",
    "-",
    "(",
    ")",
    ":",
    "'",
]

texts = st.one_of(st.text(max_size=200), st.lists(st.sampled_from(WORDS), max_size=40).map(" ".join))


def check(text: str, reading: Reading) -> None:
    assert isinstance(reading, Reading) and reading.text == text
    vocab = Vocabulary.default()
    for k, ins in enumerate(reading.instructions):
        assert ins.index == k
        assert ins.motion in vocab.motion_classes
        s, e = ins.span
        assert 0 <= s <= e <= len(text)
        if s < e:
            word = text[s:e]
            forms = {*Lemmatizer.verb(word)}
            prefix, _, rest = word.lower().partition("-")
            if prefix in ("re", "pre") and rest:  # "Pre-heat" is preheating, "Re-fry" frying again
                forms |= {*Lemmatizer.verb(prefix + rest), *Lemmatizer.verb(rest)}
            assert ins.verb in forms or ins.verb.split()[0] in forms
        assert 0 <= ins.sentence[0] <= ins.sentence[1] <= len(text)
        assert list(ins.params) == sorted(ins.params)
        for m in [*ins.objects, ins.tool, ins.target]:
            if m is None:
                continue
            assert 0 <= m.span[0] <= m.span[1] <= len(text)
            assert text[m.span[0] : m.span[1]] == m.text
            assert m.refers_to is None or 0 <= m.refers_to < k
    for item in reading.unrecognized:
        assert text[item.span[0] : item.span[1]] == item.text
        assert not item.reason.startswith("internal error"), item.reason


@settings(deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(texts)
@example("POWER")  # a verb that is a motion only in a phrase ('power on'), found by this test
@example("cut cut then cut and cut")  # a bare verb took its own product as object, found by this test
@example("Pre-heat the oven. Re-fry the potato.")  # prefixed verbs of the web recipes
def test_any_text_gives_a_reading_and_never_raises(text: str) -> None:
    check(text, read_recipe(text))


def test_every_real_recipe_reads_with_the_same_guarantees() -> None:
    """The web recipes and CaptainCook4D steps, one by one and each recipe whole, keep every
    guarantee of :func:`check`: real text has forms the generated one lacks ("Pre-heat", "drain
    and set aside")."""
    data = Path(__file__).resolve().parents[2] / ".." / "shared" / "data" / "recipes"
    tsv, jsonl = data / "captaincook4d_steps.tsv", data / "recipe_scrapers_dev.jsonl"
    if not (tsv.is_file() and jsonl.is_file()):
        pytest.skip(f"recipe data not found under {data}")
    texts = [row["text"] for row in csv.DictReader(tsv.open(encoding="utf-8"), delimiter="\t")]
    for line in jsonl.open(encoding="utf-8"):
        if line.strip():
            steps = json.loads(line)["steps"]
            texts += [*steps, "\n".join(steps)]
    assert len(texts) > 1000
    for text in texts:
        check(text, read_recipe(text))
