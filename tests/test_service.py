"""Batch mode (``tango plan --queries``) and the HTTP service (``tango serve``), on the tiny map.

The server tests start the real ``tango serve`` in a subprocess on a free loopback port (port 0,
read back from its stderr line), talk to it with httpx, and stop it with SIGTERM / SIGINT.
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import httpx
import numpy as np
import pytest

from tango_planner.cli import main
from tango_planner.cli._batch import parse_query
from tango_planner.errors import ConfigError, InputError
from tango_planner.planning import Planner
from tango_planner.service.app import create_app, is_loopback
from tango_planner.studies.pairs import random_pairs

SRC = str(Path(__file__).resolve().parents[1] / "src")


@pytest.fixture(scope="module")
def pairs(tiny_map):
    return random_pairs(tiny_map.safe_set, 3, rng=4)


@pytest.fixture(scope="module")
def unsafe(tiny_map):
    m = tiny_map
    q = np.random.default_rng(0).uniform(m.robot.lower, m.robot.upper, size=(2000, m.robot.dof))
    return q[~m.safe_set(q)][0]


# --------------------------------------------------------------------------------------- batch
def test_batch_one_result_per_line(tmp_path, tiny_map, tiny_map_path, pairs, unsafe, capsys):
    lines = [json.dumps({"id": "first", "start": pairs[0][0].tolist(),
                         "goal": pairs[0][1].tolist()}),
             json.dumps({"start": ",".join(map(str, pairs[1][0])), "goal": pairs[1][1].tolist()}),
             "",
             "this is not json",
             json.dumps({"id": 3, "start": [0.1, 0.2], "goal": pairs[0][1].tolist()}),
             json.dumps({"id": 4, "start": [9.0, 0.0, 0.0], "goal": pairs[0][1].tolist()}),
             json.dumps({"id": 5, "start": unsafe.tolist(), "goal": pairs[0][1].tolist()}),
             json.dumps([1, 2, 3]),
             json.dumps({"id": 8, "start": [1, 2, 3]}),
             json.dumps({"id": 9, "start": [1, 2, "x"], "goal": [1, 2, 3]}),
             json.dumps({"id": 10, "start": [1, 2, 3], "goal": [1, 2, 3], "speed": 2})]
    qfile = tmp_path / "q.jsonl"
    qfile.write_text("\n".join(lines) + "\n")
    out = tmp_path / "out.jsonl"
    code = main(["plan", str(tiny_map_path), "--queries", str(qfile), "--out", str(out)])
    assert code == 1  # some not solved
    res = [json.loads(x) for x in out.read_text().splitlines()]
    assert [r["line"] for r in res] == [1, 2, 4, 5, 6, 7, 8, 9, 10, 11]  # blank line skipped
    assert res[0]["id"] == "first" and res[1]["id"] is None
    # the first two are the planner's answers, exactly as a session gives them
    p = Planner(tiny_map)
    for r, (s, g) in zip(res[:2], pairs[:2], strict=True):
        ref = p.plan(s, g)
        assert r["status"] == ref.status and r["success"] == ref.success
        np.testing.assert_allclose(np.array(r["waypoints"]), ref.waypoints, rtol=1e-9)
        for key in ("trajectory", "pdf_score", "cost", "lower_bound", "regions", "fallback"):
            assert key in r
    assert [r["status"] for r in res[2:5]] == ["invalid_input"] * 3
    assert "not valid JSON" in res[2]["message"]
    assert "expected shape (3,)" in res[3]["message"] and res[3]["id"] == 3
    assert "outside its limits" in res[4]["message"]
    assert res[5]["status"] == "start_unsafe" and res[5]["success"] is False
    assert "JSON object" in res[6]["message"]
    assert "missing 'goal'" in res[7]["message"]
    assert "only numbers" in res[8]["message"]
    assert "unknown keys ['speed']" in res[9]["message"]
    for r in res[2:]:
        assert r["waypoints"] == [] or r["status"] == "start_unsafe"
    assert "10 queries" in capsys.readouterr().err


def test_batch_exit_codes_and_stdout(tmp_path, tiny_map_path, pairs, capsys):
    qfile = tmp_path / "ok.jsonl"
    qfile.write_text("".join(json.dumps({"id": i, "start": s.tolist(), "goal": g.tolist()})
                             + "\n" for i, (s, g) in enumerate(pairs)))
    code = main(["plan", str(tiny_map_path), "--queries", str(qfile)])
    out = capsys.readouterr().out.splitlines()
    assert len(out) == len(pairs)
    statuses = [json.loads(x)["status"] for x in out]
    assert code == (0 if all(s == "solved" for s in statuses) else 1)
    assert [json.loads(x)["id"] for x in out] == list(range(len(pairs)))


@pytest.mark.parametrize("argv, needle", [
    (["--queries", "MISSING"], "does not exist"),
    (["--queries", "Q", "--start", "0,1,0"], "either --start and --goal"),
    (["--start", "0,1,0"], "either --start and --goal"),
    ([], "either --start and --goal"),
    (["--start", "0,1,0", "--goal", "0,1,0", "--out", "x.jsonl"], "--out goes with --queries"),
    (["--queries", "Q", "--trajectory", "t.csv"], "not with --queries"),
    (["--queries", "Q", "--out", "/nonexistent-dir/out.jsonl"], "does not exist"),
    (["--queries", "Q", "--out", "Q"], "is the input file"),
    (["--queries", "Q", "--out", "results.csv"], "results"),
])
def test_batch_bad_arguments_exit_2(tmp_path, tiny_map_path, capsys, argv, needle):
    q = tmp_path / "q.jsonl"
    q.write_text('{"start": [0, 1, 0], "goal": [0, 1, 0]}\n')
    argv = [str(q) if a == "Q" else str(tmp_path / a) if a == "MISSING" else a for a in argv]
    assert main(["plan", str(tiny_map_path), *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0] and "Traceback" not in err[0]


def test_parse_query_errors():
    assert parse_query('{"start": "1,2", "goal": [3, 4], "id": 7}')[0] == 7
    for bad in ('{"start": [], "goal": [1]}', '{"start": [true], "goal": [1]}',
                '{"start": [1], "goal": [1], "id": [1]}', '{"start": [1e999], "goal": [1]}'):
        with pytest.raises(InputError):
            parse_query(bad)


# ------------------------------------------------------------------------------------- service
def _start_server(map_path: Path, *extra: str) -> tuple[subprocess.Popen[str], str]:
    env = dict(os.environ, PYTHONPATH=SRC + os.pathsep + os.environ.get("PYTHONPATH", ""),
               OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
    proc = subprocess.Popen([sys.executable, "-m", "tango_planner.cli", "serve", str(map_path),
                             "--port", "0", *extra], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    assert proc.stderr is not None
    while time.monotonic() < deadline:
        line = proc.stderr.readline()
        m = re.search(r"listening on (http://127\.0\.0\.1:\d+)", line)
        if m:
            return proc, m.group(1)
        if not line and proc.poll() is not None:
            break
    proc.kill()
    raise AssertionError("server did not start")


def _stop(proc: subprocess.Popen[str], sig: int = signal.SIGTERM) -> str:
    proc.send_signal(sig)
    try:
        _, err = proc.communicate(timeout=20)
    except subprocess.TimeoutExpired:  # pragma: no cover - reported as a failure
        proc.kill()
        raise
    return err


@pytest.fixture(scope="module")
def server(tiny_map_path):
    proc, url = _start_server(tiny_map_path, "--max-body", "4096")
    try:
        with httpx.Client(base_url=url, timeout=30.0) as client:
            yield proc, client
    finally:
        if proc.poll() is None:
            _stop(proc)


def test_server_plan_map_health(server, tiny_map, pairs, unsafe):
    _, client = server
    r = client.get("/health")
    assert r.status_code == 200 and r.json()["status"] == "ok"
    assert r.json()["robot"] == "planar3"
    info = client.get("/map").json()
    assert info == json.loads(json.dumps(tiny_map.info(), default=float, allow_nan=True)) or \
        info["n_regions"] == tiny_map.graph.n_regions
    for key in ("robot", "dof", "joint_names", "lower", "upper", "tau", "n_regions", "n_edges"):
        assert key in info
    p = Planner(tiny_map)
    for i, (s, g) in enumerate(pairs):
        r = client.post("/plan", json={"start": s.tolist(), "goal": g.tolist(), "id": i})
        assert r.status_code == 200
        body = r.json()
        ref = p.plan(s, g)
        assert body["id"] == i and body["status"] == ref.status
        assert body["fallback"] == ref.fallback
        np.testing.assert_allclose(np.array(body["waypoints"]), ref.waypoints, rtol=1e-9)
        if ref.trajectory is not None:
            assert len(body["trajectory"]["positions"]) == len(ref.trajectory.times)
    r = client.post("/plan", params={"trajectory_samples": "false"},
                    json={"start": pairs[0][0].tolist(), "goal": pairs[0][1].tolist()})
    assert r.status_code == 200 and "positions" not in (r.json()["trajectory"] or {})
    # an unsafe start is a normal result
    r = client.post("/plan", json={"start": unsafe.tolist(), "goal": pairs[0][1].tolist()})
    assert r.status_code == 200 and r.json()["status"] == "start_unsafe"
    assert r.json()["success"] is False
    assert client.get("/health").json()["n_queries"] == len(pairs) + 2


@pytest.mark.parametrize("content, needle", [
    ('{"start": [0.1, 0.2], "goal": [0.1, 0.2, 0.3]}', "expected shape (3,)"),
    ('{"start": [9, 0, 0], "goal": [0.1, 0.2, 0.3]}', "outside its limits"),
    ('{"start": [0.1, 0.2, 0.3', "JSON decode error"),
    ('{"start": [NaN, 0.2, 0.3], "goal": [0.1, 0.2, 0.3]}', "non-finite"),
    ('{"start": [0.1, 0.2, 0.3]}', "exactly one of 'goal', 'goal_pose' and 'goals'"),
    ('{"start": ["a", 0.2, 0.3], "goal": [0.1, 0.2, 0.3]}', "only numbers"),
    ('{"start": [0.1, 0.2, 0.3], "goal": [0.1, 0.2, 0.3], "x": 1}', "Extra inputs"),
    ('[1, 2, 3]', "valid dictionary"),
    ('', "Field required"),
])
def test_server_bad_input_is_422(server, content, needle):
    proc, client = server
    r = client.post("/plan", content=content, headers={"content-type": "application/json"})
    assert r.status_code == 422, r.text
    assert needle in r.text and "Traceback" not in r.text
    assert proc.poll() is None


def test_server_body_limit_and_docs(server):
    proc, client = server
    big = json.dumps({"start": [0.1] * 2000, "goal": [0.1, 0.2, 0.3]})
    assert len(big) > 4096
    r = client.post("/plan", content=big, headers={"content-type": "application/json"})
    assert r.status_code == 413 and "larger than 4096 bytes" in r.json()["detail"]

    def chunks():
        for i in range(0, len(big), 1000):
            yield big[i : i + 1000].encode()

    r = client.post("/plan", content=chunks(), headers={"content-type": "application/json"})
    assert r.status_code == 413
    spec = client.get("/openapi.json").json()
    assert {"/plan", "/map", "/health"} <= set(spec["paths"])
    assert "PlanRequest" in json.dumps(spec["components"])
    docs = client.get("/docs")
    assert docs.status_code == 200
    # offline docs: the page loads nothing from another host, and every asset it names is served
    assert "http://" not in docs.text and "https://" not in docs.text and "//cdn" not in docs.text
    assets = re.findall(r'(?:src|href)="([^"]+)"', docs.text)
    assert {a.rsplit("/", 1)[-1] for a in assets} == {"swagger-ui.css", "favicon-32x32.png",
                                                      "swagger-ui-bundle.js"}
    for a in assets:
        assert a.startswith("/static/swagger-ui/")
        r = client.get(a)
        assert r.status_code == 200 and len(r.content) > 100, a
    assert "javascript" in client.get(assets[-1]).headers["content-type"] or \
        any("javascript" in client.get(a).headers["content-type"] for a in assets)
    assert "SwaggerUIBundle" in client.get("/static/swagger-ui/swagger-ui-bundle.js").text
    assert client.get("/docs/oauth2-redirect").status_code == 200
    assert client.get("/static/swagger-ui/nope.js").status_code == 404
    assert "/static/swagger-ui/swagger-ui.css" not in spec["paths"]
    assert client.get("/nope").status_code == 404
    assert client.get("/plan").status_code == 405
    assert proc.poll() is None


def test_server_stops_cleanly_on_sigint(tiny_map_path):
    proc, url = _start_server(tiny_map_path)
    assert httpx.get(url + "/health", timeout=30).status_code == 200
    err = _stop(proc, signal.SIGINT)
    assert proc.returncode == 0, err
    assert "stopped" in err and "Traceback" not in err


def test_server_stops_cleanly_on_sigterm(server):
    proc, client = server
    assert client.get("/health").status_code == 200
    err = _stop(proc, signal.SIGTERM)
    assert proc.returncode == 0, err
    assert "stopped" in err and "Traceback" not in err


def test_serve_bad_arguments(tiny_map_path, capsys):
    assert main(["serve", str(tiny_map_path), "--port", "70000"]) == 2
    assert "--port" in capsys.readouterr().err
    assert main(["serve", str(tiny_map_path), "--threads", "0"]) == 2
    assert main(["serve", str(tiny_map_path), "--host", "203.0.113.7", "--port", "0"]) == 2
    assert "cannot listen" in capsys.readouterr().err


def test_app_factory_errors_and_loopback(tiny_map):
    p = Planner(tiny_map, warm=False)
    with pytest.raises(ConfigError):
        create_app(p, max_body_bytes=0)
    with pytest.raises(ConfigError):
        create_app(p, max_threads=0)
    assert is_loopback("127.0.0.1") and is_loopback("::1") and is_loopback("localhost")
    assert not is_loopback("0.0.0.0") and not is_loopback("example.org")


def test_bench_serve_smoke(tiny_map_path, capsys):
    """The load test runs end to end on loopback (a few queries; no timing asserted)."""
    assert main(["bench", "serve", str(tiny_map_path), "--clients", "2", "--queries", "6",
                 "--no-samples", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["sent"] == 6 and out["http_errors"] == 0 and out["server_exit_code"] == 0
    assert sum(out["statuses"].values()) == 6
    assert out["latency_ms"]["p50"] > 0 and out["rss_mib_after"] > 0


def test_internal_errors_are_reported_not_raised(tmp_path, tiny_map, pairs):
    """A solver failure inside one query: the batch reports it and goes on; the service (real
    uvicorn in a thread, real HTTP) answers 500 with a one-line detail, no traceback."""
    import io
    import socket
    import threading

    import uvicorn

    from tango_planner.cli._batch import run_batch
    from tango_planner.errors import SolverError

    class Flaky:
        """A planner whose first call fails with a library error, the second with a bug."""

        map = tiny_map

        def __init__(self) -> None:
            self.inner = Planner(tiny_map)
            self.calls = 0

        def plan(self, s, g, options=None):
            self.calls += 1
            if self.calls == 1:
                raise SolverError("LP failed (test)")
            if self.calls == 2:
                raise RuntimeError("boom")
            return self.inner.plan(s, g, options)

    src = tmp_path / "q.jsonl"
    src.write_text("".join(json.dumps({"start": s.tolist(), "goal": g.tolist()}) + "\n"
                           for s, g in pairs[:3]))
    out = io.StringIO()
    with pytest.raises(RuntimeError):  # not a library error: a bug, raised
        run_batch(Flaky(), str(src), out)
    first = json.loads(out.getvalue().splitlines()[0])
    assert first["status"] == "error" and "SolverError: LP failed" in first["message"]

    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    sock.listen(16)
    port = sock.getsockname()[1]
    server = uvicorn.Server(uvicorn.Config(create_app(Flaky()), log_level="critical"))
    th = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    th.start()
    try:
        deadline = time.monotonic() + 30
        while not server.started and time.monotonic() < deadline:
            time.sleep(0.02)
        body = {"start": pairs[0][0].tolist(), "goal": pairs[0][1].tolist()}
        with httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=30) as client:
            r = client.post("/plan", json=body)
            assert r.status_code == 500 and "SolverError: LP failed (test)" in r.json()["detail"]
            r = client.post("/plan", json=body)
            assert r.status_code == 500
            assert r.json()["detail"].startswith("internal error (RuntimeError)")
            assert "Traceback" not in r.text and "boom" not in r.text
            assert client.post("/plan", json=body).status_code == 200
    finally:
        server.should_exit = True
        th.join(timeout=20)
        sock.close()
    assert not th.is_alive()


def test_plan_cli_reports_the_fallback(tmp_path, tiny_map, pairs, capsys):
    """`tango plan --json` on a map whose graph misses the pair: the fallback answers and says
    so; with --no-fallback the graph's own status comes back (exit 1)."""
    import dataclasses

    from tango_planner.graph.region_graph import RegionGraph
    from tango_planner.mapping import save_map

    m = tiny_map
    for s, g in random_pairs(m.safe_set, 20, rng=9):
        S, T = m.graph.containing(s), m.graph.containing(g)
        if S.size and T.size and not set(S.tolist()) & set(T.tolist()):
            break
    keep = [int(S[0]), int(T[0])]
    sub = RegionGraph(regions=tuple(m.graph.regions[k] for k in keep),
                      edges=np.zeros((0, 2), dtype=np.int64),
                      centers=np.zeros((0, m.robot.dof)), radii=np.zeros(0))
    small = dataclasses.replace(
        m, graph=sub, regions=tuple(m.regions[k] for k in keep))
    path = tmp_path / "two_regions.tmap"
    save_map(small, path)
    argv = ["plan", str(path), "--start", ",".join(repr(float(v)) for v in s), "--goal",
            ",".join(repr(float(v)) for v in g), "--json"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["fallback"] == "rrtconnect-bridge" and out["graph_status"] == "no_path"
    assert out["success"] and out["status"] == "solved"
    assert set(out["regions"]) <= {0, 1}
    assert main([*argv, "--no-fallback"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["fallback"] is None and out["status"] == "no_path" and not out["success"]
