"""``sous query NAME|FILE [PLAN ...] [--store DIR | --endpoint URL]``: ask plans with SPARQL.

Runs a named query of the ``queries`` package (or any ``.rq`` file) over plan files (``plan.json`` or
``plan.ttl``), a local plan store, or a remote SPARQL 1.1 endpoint, read-only (an UPDATE is refused).
Parameters (``--param tool=Knife``) are bound as RDF terms, never pasted into the query text.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

__all__ = ["register", "run_query"]


def register(subparsers: argparse._SubParsersAction) -> None:
    from queries import named_queries

    names = ", ".join(named_queries())
    parser = subparsers.add_parser(
        "query",
        help="ask plans a named SPARQL query or a .rq file (read-only)",
        description=f"Run a named query ({names}) or a SPARQL file over plan files, a store or an endpoint.",
    )
    parser.add_argument("query", metavar="NAME|FILE", help="a named query or a .rq file")
    parser.add_argument("plans", metavar="PLAN", nargs="*", help="plan.json or plan.ttl files")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--store", metavar="DIR", help="a local plan store (see 'sous kb add')")
    where.add_argument("--endpoint", metavar="URL", help="a SPARQL 1.1 query endpoint")
    parser.add_argument(
        "--param",
        metavar="K=V",
        action="append",
        default=[],
        help="bind the query parameter K (declared in the query's comment) to V",
    )
    parser.add_argument("--format", choices=("table", "csv", "json"), default="table")
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds to wait for an endpoint")
    parser.set_defaults(func=lambda args: run_query(args))


def _spec(name_or_file: str):
    from kb.queries import parse_spec, read_query_file
    from queries import load_query

    path = Path(name_or_file)
    if name_or_file.endswith(".rq") or path.is_file():
        return read_query_file(path)
    return parse_spec(load_query(name_or_file), name_or_file)


def _params(pairs: list[str]) -> dict[str, str]:
    from kb.queries import QueryError

    out: dict[str, str] = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key:
            raise QueryError(f"--param {pair!r}: expected NAME=VALUE, e.g. --param tool=Knife")
        out[key] = value
    return out


def run_query(args: argparse.Namespace) -> int:
    from kb.queries import bind_parameters, check_read_only, format_result
    from kb.store import PlanFiles, PlanStore, SparqlEndpoint, StoreError

    spec = _spec(args.query)
    check_read_only(spec.text, spec.name)
    text = bind_parameters(spec, _params(args.param))
    if args.store and args.plans or args.endpoint and args.plans:
        raise StoreError("give plan files or --store/--endpoint, not both")
    if args.store:
        kb = PlanStore(args.store, read_only=True)
    elif args.endpoint:
        kb = SparqlEndpoint(args.endpoint, timeout=args.timeout)
    elif args.plans:
        kb = PlanFiles(args.plans)
    else:
        raise StoreError("no plans to ask: give PLAN files, --store DIR or --endpoint URL")
    result = kb.query(text)
    sys.stdout.write(format_result(result, args.format))
    return 0
