"""``sous kb add PLAN... --store DIR | --endpoint URL`` and ``sous kb list``: keep plans as RDF.

A local store is an Oxigraph database directory; an endpoint is any SPARQL 1.1 server (plans are sent as
one SPARQL Update).  Every plan of one ``add`` is written in a single transaction: if any file is bad or
the write is interrupted, the store is left as it was.
"""

from __future__ import annotations

import argparse

__all__ = ["register", "run_add", "run_list"]


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("kb", help="keep plans in a local RDF store or publish them to an endpoint")
    sub = parser.add_subparsers(dest="kb_command", metavar="ACTION", required=True)
    add = sub.add_parser("add", help="add plan files (plan.json or plan.ttl), all or nothing")
    add.add_argument("plans", metavar="PLAN", nargs="+")
    _where(add)
    add.set_defaults(func=lambda args: run_add(args))
    lst = sub.add_parser("list", help="list the plans of a store or endpoint")
    _where(lst)
    lst.set_defaults(func=lambda args: run_list(args))


def _where(parser: argparse.ArgumentParser) -> None:
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--store", metavar="DIR", help="a local plan store directory (created if missing)")
    where.add_argument("--endpoint", metavar="URL", help="a SPARQL 1.1 query endpoint")
    parser.add_argument(
        "--update-endpoint",
        metavar="URL",
        help="where to send updates (default: the endpoint URL with /query -> /update)",
    )
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds to wait for an endpoint")


def _open(args: argparse.Namespace, create: bool):
    from kb.store import PlanStore, SparqlEndpoint

    if args.store:
        return PlanStore(args.store, create=create, read_only=not create)
    return SparqlEndpoint(args.endpoint, args.update_endpoint, timeout=args.timeout)


def run_add(args: argparse.Namespace) -> int:
    from kb.rdf import read_plan_file

    graphs = [read_plan_file(path)[2] for path in args.plans]  # read every file before writing any
    kb = _open(args, create=True)
    ids = kb.add(graphs)
    plural = "s" if len(ids) != 1 else ""
    print(f"added {len(ids)} plan{plural} to {args.store or args.endpoint}: {', '.join(ids)}")
    return 0


def run_list(args: argparse.Namespace) -> int:
    for pid in _open(args, create=False).plan_ids():
        print(pid)
    return 0
