"""Plan stores: a persistent Oxigraph directory and a real SPARQL 1.1 server on 127.0.0.1.

Writes are atomic (DESIGN.md, "Plans"): a failed or killed ``sous kb add`` leaves the store as it was.
"""

from __future__ import annotations

import json
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from executor.cli import main
from kb.model import Plan
from kb.rdf import plan_id, plan_to_graph, write_plan_ttl
from kb.store import EndpointError, PlanStore, SparqlEndpoint, StoreError
from tests.fixtures.generated_plans import generated_plan
from tests.fixtures.paper_plans import paper_plans, potato_plan

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def plan_files(tmp_path):
    out = []
    for name, plan in paper_plans().items():
        out.append(str(write_plan_ttl(plan, tmp_path / f"{name}.ttl", name)))
    return out


def test_store_keeps_plans_across_processes(tmp_path, plan_files, capsys):
    store = tmp_path / "kb"
    assert main(["kb", "add", *plan_files, "--store", str(store)]) == 0
    assert capsys.readouterr().out == f"added 2 plans to {store}: paper-potato, paper-fry\n"
    # a new process sees them
    out = subprocess.run(
        [sys.executable, "-m", "executor.cli", "kb", "list", "--store", str(store)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=True,
    ).stdout
    assert out.splitlines() == ["paper-fry", "paper-potato"]
    with PlanStore(store) as kb:
        assert kb.plan("paper-potato") == potato_plan()


def test_adding_a_plan_again_replaces_it(tmp_path):
    with PlanStore(tmp_path / "kb", create=True) as kb:
        kb.add([plan_to_graph(potato_plan(), "dinner")])
        quads = kb.query("SELECT (COUNT(*) AS ?n) WHERE { GRAPH ?g { ?s ?p ?o } }").values()
        other = generated_plan(10, 3)
        kb.add([plan_to_graph(other, "dinner")])
        assert kb.plan_ids() == ["dinner"] and kb.plan("dinner") == other
        kb.add([plan_to_graph(potato_plan(), "dinner")])
        assert kb.plan("dinner") == potato_plan()
        assert kb.query("SELECT (COUNT(*) AS ?n) WHERE { GRAPH ?g { ?s ?p ?o } }").values() == quads


def test_a_bad_file_among_good_ones_writes_nothing(tmp_path, plan_files, capsys):
    store = tmp_path / "kb"
    assert main(["kb", "add", plan_files[0], "--store", str(store)]) == 0
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"schema": "sous.plan/1", "units": []}), encoding="utf-8")
    capsys.readouterr()
    assert main(["kb", "add", plan_files[1], str(bad), "--store", str(store)]) == 2
    assert str(bad) in capsys.readouterr().err
    with PlanStore(store) as kb:
        assert kb.plan_ids() == ["paper-potato"]


def test_missing_store_is_a_clear_error(tmp_path, capsys):
    assert main(["query", "plans", "--store", str(tmp_path / "nowhere")]) == 2
    assert "no plan store here" in capsys.readouterr().err


_FILLER = """
import json, sys
from kb.rdf import plan_to_graph
from kb.store import PlanStore
from tests.fixtures.paper_plans import paper_plans
with PlanStore(sys.argv[1], create=True) as kb:
    kb.add([plan_to_graph(p, n) for n, p in paper_plans().items()])
    rows = kb.query("SELECT ?g (COUNT(*) AS ?n) WHERE { GRAPH ?g { ?s ?p ?o } } GROUP BY ?g ORDER BY ?g").values()
print(json.dumps([list(r) for r in rows]))
"""

_WRITER = """
import sys
from kb.rdf import plan_to_graph
from kb.store import PlanStore
from tests.fixtures.generated_plans import generated_plan
graphs = [plan_to_graph(generated_plan(40, seed), f"gen-{seed}") for seed in range(int(sys.argv[2]))]
store = PlanStore(sys.argv[1])
print("writing", flush=True)
store.add(graphs)
print("done", flush=True)
"""


def test_killed_writer_leaves_the_store_as_it_was(tmp_path):
    store_dir = tmp_path / "kb"
    # the store is filled in a process of its own, so that nothing in this one holds its lock
    filled = subprocess.run([sys.executable, "-c", _FILLER, str(store_dir)], cwd=ROOT, capture_output=True,
                            text=True, timeout=120)
    assert filled.returncode == 0, filled.stderr
    before = [tuple(row) for row in json.loads(filled.stdout)]
    writer = subprocess.Popen(
        [sys.executable, "-c", _WRITER, str(store_dir), "60"], cwd=ROOT, stdout=subprocess.PIPE, text=True
    )
    try:
        assert writer.stdout.readline().strip() == "writing"
        time.sleep(0.3)  # inside the one transaction (about 2 s for 60 plans of 40 units)
        writer.send_signal(signal.SIGKILL)
        writer.wait(timeout=30)
        leftover = writer.stdout.read()
    finally:
        if writer.poll() is None:
            writer.kill()
            writer.wait()
    assert writer.returncode == -signal.SIGKILL and "done" not in leftover
    with PlanStore(store_dir) as kb:
        assert kb.plan_ids() == ["paper-fry", "paper-potato"]
        assert (
            kb.query("SELECT ?g (COUNT(*) AS ?n) WHERE { GRAPH ?g { ?s ?p ?o } } GROUP BY ?g ORDER BY ?g").values()
            == before
        )
        assert kb.plan("paper-potato") == potato_plan()


# ---------------------------------------------------------------------------------------------- server


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def oxigraph_server(tmp_path_factory):
    exe = shutil.which("oxigraph") or shutil.which("oxigraph", path=str(Path(sys.executable).parent))
    if exe is None:
        pytest.skip("the oxigraph server is not installed (pip install oxigraph)")
    port = _free_port()
    location = tmp_path_factory.mktemp("oxigraph-server")
    proc = subprocess.Popen(
        [exe, "serve", "--location", str(location), "--bind", f"127.0.0.1:{port}"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    url = f"http://127.0.0.1:{port}/query"
    try:
        deadline = time.monotonic() + 20
        while True:
            try:
                with urllib.request.urlopen(f"{url}?query=ASK%7B%7D", timeout=1):
                    break
            except OSError:
                if proc.poll() is not None or time.monotonic() > deadline:
                    pytest.fail(f"oxigraph server did not start: {proc.stderr.read().decode()[:500]}")
                time.sleep(0.1)
        yield url
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def test_publish_and_query_a_real_endpoint(oxigraph_server, plan_files, capsys):
    assert main(["kb", "add", *plan_files, "--endpoint", oxigraph_server]) == 0
    assert "added 2 plans" in capsys.readouterr().out
    assert main(["kb", "list", "--endpoint", oxigraph_server]) == 0
    assert capsys.readouterr().out.splitlines() == ["paper-fry", "paper-potato"]
    assert (
        main(
            [
                "query",
                "parallel_units",
                "--endpoint",
                oxigraph_server,
                "--param",
                "plan=paper-potato",
                "--format",
                "csv",
            ]
        )
        == 0
    )
    assert capsys.readouterr().out.splitlines()[1:] == [
        f"https://w3id.org/sous/plan/paper-potato,{a},https://w3id.org/sous/ontology#{ha},{b},"
        f"https://w3id.org/sous/ontology#{hb},{f},{t}"
        for a, ha, b, hb, f, t in (
            ("u1", "left", "u2", "right", 0, 4),
            ("u3", "left", "u4", "right", 4, 6),
            ("u6", "left", "u7", "right", 14, 16),
        )
    ]
    # every named query answers the same rows from the server as from the local files
    from kb.queries import parse_spec
    from kb.store import PlanFiles
    from queries import load_query, named_queries

    remote, local = SparqlEndpoint(oxigraph_server), PlanFiles(plan_files)
    for name in named_queries():
        text = parse_spec(load_query(name)).text
        assert remote.query(text).values() == local.query(text).values(), name
    assert Plan.from_json(potato_plan().to_json()) == __import__("kb.rdf", fromlist=["graph_to_plan"]).graph_to_plan(
        remote.plan_graph("paper-potato")
    )


def test_update_through_sous_query_is_refused(oxigraph_server, tmp_path, plan_files, capsys):
    main(["kb", "add", *plan_files, "--endpoint", oxigraph_server])
    drop = tmp_path / "drop.rq"
    drop.write_text("# try to empty the server\nDROP ALL\n", encoding="utf-8")
    assert main(["query", str(drop), "--endpoint", oxigraph_server]) == 2
    assert "is a SPARQL UPDATE" in capsys.readouterr().err
    assert SparqlEndpoint(oxigraph_server).plan_ids() == ["paper-fry", "paper-potato"]


def test_unreachable_endpoint_is_named_with_exit_2(capsys):
    url = f"http://127.0.0.1:{_free_port()}/query"
    assert main(["query", "plans", "--endpoint", url, "--timeout", "2"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"sous: cannot reach the SPARQL endpoint {url}"), err
    with pytest.raises(EndpointError):
        SparqlEndpoint("ftp://example.org/sparql")
    with pytest.raises(StoreError):
        PlanStore(Path("/nonexistent/store"))
    assert plan_id(potato_plan())  # the fixtures stay importable without a server
