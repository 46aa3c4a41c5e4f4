"""Benchmark of the recipe reader (seed 000, 3.2.2) on real recipe steps.

Prints, in one table: main-verb accuracy on CaptainCook4D steps (the first instruction's verb lemma
against the annotated verb), the share of recipe-scrapers steps with at least one recognised action,
throughput (steps/s), and the 20 unknown words that cost the most (word, count).

    python bench/bench_reader.py
"""

from __future__ import annotations

import csv
import json
import sys
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kb.recipe import read_recipe  # noqa: E402
from ontology.vocabulary import Lemmatizer, Vocabulary  # noqa: E402

DATA = ROOT / ".." / "shared" / "data" / "recipes"


def gold_lemmas(gold: str) -> set[str]:
    """The verbs an annotation names: "measure and add" -> {measure, add}; "slicing" -> {slice}."""
    words = [w for w in gold.lower().replace("/", " ").split() if w not in ("and", "or")]
    out = {gold.lower()}
    vocab = Vocabulary.default()
    for w in words:
        lemmas = Lemmatizer.verb(w)
        out.add(next((lem for lem in lemmas if vocab.is_verb(lem)), lemmas[0]))
    return out


def verb_accuracy(path: Path) -> tuple[float, int, list[tuple[str, str, str]]]:
    rows = list(csv.DictReader(path.open(encoding="utf-8"), delimiter="\t"))
    hits, misses = 0, []
    for row in rows:
        reading = read_recipe(row["text"])
        got = reading.instructions[0].verb if reading.instructions else ""
        if got in gold_lemmas(row["gold_verb"]):
            hits += 1
        else:
            misses.append((row["gold_verb"], got, row["text"]))
    return hits / max(1, len(rows)), len(rows), misses


def action_coverage(path: Path) -> tuple[float, int, Counter[str], list[str]]:
    steps = [s for line in path.open(encoding="utf-8") if line.strip() for s in json.loads(line)["steps"]]
    covered, unknown, missed = 0, Counter(), []
    for step in steps:
        reading = read_recipe(step)
        if reading.instructions:
            covered += 1
        else:
            missed.append(step)
        for item in reading.unrecognized:
            word = item.reason.split("'")[1] if "'" in item.reason else item.text
            unknown[word] += 1
    return covered / max(1, len(steps)), len(steps), unknown, missed


def main(argv: list[str]) -> int:
    if not DATA.is_dir():
        print(f"no data at {DATA}; nothing to measure")
        return 0
    Vocabulary.default()
    t0 = time.perf_counter()
    acc, n_cc, misses = verb_accuracy(DATA / "captaincook4d_steps.tsv")
    cov, n_rs, unknown, missed = action_coverage(DATA / "recipe_scrapers_dev.jsonl")
    seconds = time.perf_counter() - t0
    print(f"lemmatiser: {'lemminflect' if Lemmatizer.available else 'suffix rules'}")
    print(f"{'measure':<44}{'value':>10}{'target':>10}{'steps':>8}")
    print(f"{'main-verb accuracy (captaincook4d_steps)':<44}{acc:>10.1%}{'>= 90%':>10}{n_cc:>8}")
    print(f"{'steps with an action (recipe_scrapers_dev)':<44}{cov:>10.1%}{'>= 85%':>10}{n_rs:>8}")
    print(f"{'throughput (steps/s)':<44}{(n_cc + n_rs) / seconds:>10.0f}{'':>10}{n_cc + n_rs:>8}")
    print("\ntop 20 unknown words (word, count)")
    for word, count in unknown.most_common(20):
        print(f"  {word:<30}{count:>6}")
    if "-v" in argv:
        print("\nverb misses (gold, read, text)")
        for gold, got, text in misses:
            print(f"  {gold!r:<18}{got!r:<14}{text}")
        print("\nsteps without an action")
        for step in missed:
            print("  ", step[:160])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
