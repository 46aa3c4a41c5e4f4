"""``sous check PLAN... | --store DIR``: plans against the ontology (HermiT) and the plan shapes (SHACL).

Reports, in domain words, a hand holding two objects at once, an object in two places at once, a unit
without a motion node or a hand, a hand doing two steps at once.  Exit code 0 when every plan passes,
1 when a problem was found, 2 for unusable input.
"""

from __future__ import annotations

import argparse

__all__ = ["register", "run_check"]


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("check", help="check plans with the OWL reasoner and the SHACL plan shapes")
    parser.add_argument("plans", metavar="PLAN", nargs="*", help="plan.json or plan.ttl files")
    parser.add_argument("--store", metavar="DIR", help="check every plan of a local plan store")
    parser.add_argument("--no-reasoner", action="store_true", help="skip HermiT (SHACL shapes only)")
    parser.add_argument("--no-shapes", action="store_true", help="skip the SHACL shapes (HermiT only)")
    parser.set_defaults(func=lambda args: run_check(args))


def run_check(args: argparse.Namespace) -> int:
    from kb.checks import check_plan_graphs
    from kb.rdf import read_plan_file
    from kb.store import PlanStore, StoreError

    if bool(args.plans) == bool(args.store):
        raise StoreError("give PLAN files or --store DIR (one of them)")
    if args.store:
        with PlanStore(args.store, read_only=True) as kb:
            graphs = {pid: kb.plan_graph(pid) for pid in kb.plan_ids()}
    else:
        graphs = {}
        for path in args.plans:
            pid, _plan, graph = read_plan_file(path)
            graphs[pid] = graph
    report = check_plan_graphs(graphs, reasoner=not args.no_reasoner, shapes=not args.no_shapes)
    for finding in report.findings:
        print(f"{finding.check}: {finding}")
    checks = [
        name
        for name, on in (
            ("the ontology (HermiT)", not args.no_reasoner),
            ("the plan shapes (SHACL)", not args.no_shapes),
        )
        if on
    ]
    n = len(report.plans)
    if report.ok:
        print(f"ok: {n} plan{'s' if n != 1 else ''} agree with {' and '.join(checks) or 'nothing checked'}")
        return 0
    print(
        f"{len(report.findings)} problem{'s' if len(report.findings) != 1 else ''} in {n} plan{'s' if n != 1 else ''}"
    )
    return 1
