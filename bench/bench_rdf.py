"""Named queries over many stored plans: Oxigraph store on disk vs rdflib in memory.

    python bench/bench_rdf.py [--plans 1000] [--units 20] [--rdflib-plans N]

Generates plans (tests/fixtures/generated_plans.py), stores them in a fresh Oxigraph directory with
``kb.store.PlanStore.add`` (transactional, 100 plans per add), loads the same quads into an rdflib
``Dataset``, then times each query (best of 3 for Oxigraph, one run for rdflib) and prints a table with
the row counts, which must agree.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from rdflib import Dataset  # noqa: E402

from kb.queries import bind_parameters, parse_spec  # noqa: E402
from kb.rdf import plan_to_graph  # noqa: E402
from kb.store import PlanFiles, PlanStore, _nquads, _ontology_graph  # noqa: E402
from queries import load_query  # noqa: E402
from tests.fixtures.generated_plans import generated_plan  # noqa: E402

QUERIES = [
    ("recipes_needing_tool", {"tool": "Knife"}),
    ("common_units", {}),
    ("makespan_hands", {}),
    ("fetch_from_storage", {"plan": "gen-7"}),
    ("plans", {}),
]


def timed(fn):
    start = time.perf_counter()
    value = fn()
    return time.perf_counter() - start, value


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plans", type=int, default=1000)
    parser.add_argument("--units", type=int, default=20)
    parser.add_argument("--rdflib-plans", type=int, default=None, help="plans for rdflib (default: all)")
    args = parser.parse_args()
    n_rdflib = args.plans if args.rdflib_plans is None else min(args.rdflib_plans, args.plans)

    t_gen, graphs = timed(lambda: [plan_to_graph(generated_plan(args.units, s), f"gen-{s}") for s in range(args.plans)])
    quads = sum(len(g) for g in graphs)
    print(f"{args.plans} plans of {args.units} units: {quads} quads, built in {t_gen:.1f} s")

    with tempfile.TemporaryDirectory(prefix="sous-bench-") as tmp:
        store = PlanStore(Path(tmp) / "kb", create=True)
        t_ox_load, _ = timed(lambda: [store.add(graphs[i : i + 100]) for i in range(0, len(graphs), 100)])
        files = PlanFiles()
        ds: Dataset = files.dataset

        def load_rdflib():
            ds.parse(data=_nquads([_ontology_graph()]), format="nquads")
            ds.parse(data=_nquads(graphs[:n_rdflib]), format="nquads")

        t_rdf_load, _ = timed(load_rdflib)
        print(
            f"load: oxigraph (on disk, transactional) {t_ox_load:.1f} s; "
            f"rdflib (in memory, {n_rdflib} plans) {t_rdf_load:.1f} s\n"
        )

        header = f"{'query':<34} {'rows':>6} {'oxigraph s':>11} {'rdflib s':>10} {'rdflib rows':>12} {'speed-up':>9}"
        print(header)
        print("-" * len(header))
        for name, params in QUERIES:
            text = bind_parameters(parse_spec(load_query(name), name), params)
            best = min(timed(lambda text=text: store.query(text))[0] for _ in range(3))
            rows = len(store.query(text).rows)
            t_rdf, result = timed(lambda text=text: files.query(text))
            label = name + "".join(f" {k}={v}" for k, v in params.items())
            print(f"{label:<34} {rows:>6} {best:>11.3f} {t_rdf:>10.3f} {len(result.rows):>12} {t_rdf / best:>8.0f}x")
        store.close()


if __name__ == "__main__":
    main()
