"""Every entry point gives the same answer (issue 22): ``plan()``, ``Planner.plan()``,
``tango plan --json``, ``tango plan --queries`` and ``POST /plan``, on a planar3 and a panda4 map.

The same pairs (random safe pairs, one endpoint that needs an attach or the fallback, one unsafe
endpoint) go through all five; the JSON objects are compared field by field, the timings
(``plan_time_s``, ``timings_s``) and each entry point's own envelope (``written``; ``id`` and
``line``; ``id``) aside, floats to a relative 1e-12 of their magnitude. The five run in this
process (the CLI through :func:`tango_planner.cli.main`, the server through FastAPI's
``TestClient``), on the same map file, each with its own session.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from answers import assert_same, strip_timings
from tango_planner.cli import main
from tango_planner.mapping import load_map
from tango_planner.planning import Planner
from tango_planner.planning.session import plan
from tango_planner.studies.pairs import random_pairs

#: Fields that are wall times (they differ between runs of the same query).
#: A small panda4 build (a few regions, seconds): enough for solved, attached and fallback
#: queries.
PANDA4_BUILD = ["--seed", "0", "--quiet", "--n-good", "4000", "--n-bad", "4000", "--n-seeds",
                "150", "--n-obstacles", "1000", "--max-regions", "15", "--epsilon", "0.05",
                "--max-failed-seeds", "15", "--workers", "1"]


def _pairs(m: Any, seed: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Random safe pairs, one with a safe start in no map region (an attach or the fallback
    answers it) and one with an unsafe start."""
    out = [(s, g) for s, g in random_pairs(m.safe_set, 3, rng=seed)]
    q = np.random.default_rng(seed).uniform(m.robot.lower, m.robot.upper,
                                            size=(4000, m.robot.dof))
    safe = m.safe_set(q)
    outside = [x for x in q[safe] if m.graph.containing(x).size == 0]
    assert outside, "every safe sample lies in a region: no attach case on this map"
    goal = np.array(m.regions[0].seed, dtype=np.float64)
    out.append((outside[0], goal))
    out.append((q[~safe][0], goal))
    return out


@pytest.fixture(scope="module", params=["planar3", "panda4"])
def case(request, tiny_map_path, tmp_path_factory):
    """(map path, map, pairs) of a small planar3 map (the session's tiny map) and a small
    panda4 map built here with fixed seeds."""
    if request.param == "planar3":
        path = Path(tiny_map_path)
    else:
        path = tmp_path_factory.mktemp("entry") / "panda4.tmap"
        assert main(["build", "panda4", "-o", str(path), *PANDA4_BUILD]) == 0
    m = load_map(path)
    return path, m, _pairs(m, seed=5)


def _text(x: np.ndarray) -> str:
    return ",".join(repr(float(v)) for v in x)  # repr: the float round-trips exactly






def _answers(path: Path, m: Any, pairs: list, tmp_path: Path, capsys) -> dict[str, list[dict]]:
    """The JSON answer of every pair from each of the five entry points."""
    from fastapi.testclient import TestClient

    from tango_planner.service.app import create_app

    out: dict[str, list[dict]] = {}
    out["plan()"] = [plan(m, s, g).to_json() for s, g in pairs]
    session = Planner(m)
    out["Planner.plan()"] = [session.plan(s, g).to_json() for s, g in pairs]
    cli = []
    for s, g in pairs:
        capsys.readouterr()
        code = main(["plan", str(path), "--start", _text(s), "--goal", _text(g), "--json"])
        obj = json.loads(capsys.readouterr().out)
        assert code == (0 if obj["success"] else 1) and obj["written"] == {}
        cli.append(obj)
    out["tango plan --json"] = cli
    queries, results = tmp_path / "q.jsonl", tmp_path / "r.jsonl"
    queries.write_text("".join(json.dumps({"id": i, "start": s.tolist(), "goal": g.tolist()})
                               + "\n" for i, (s, g) in enumerate(pairs)))
    main(["plan", str(path), "--queries", str(queries), "--out", str(results), "--force"])
    lines = [json.loads(x) for x in results.read_text().splitlines()]
    assert [(d["id"], d["line"]) for d in lines] == [(i, i + 1) for i in range(len(pairs))]
    out["tango plan --queries"] = lines
    with TestClient(create_app(Planner.from_file(path))) as client:
        served = []
        for i, (s, g) in enumerate(pairs):
            r = client.post("/plan", json={"start": s.tolist(), "goal": g.tolist(), "id": i})
            assert r.status_code == 200 and r.json()["id"] == i
            served.append(r.json())
        short = client.post("/plan", params={"trajectory_samples": "false"},
                            json={"start": pairs[0][0].tolist(), "goal": pairs[0][1].tolist()})
        out["POST /plan?trajectory_samples=false"] = [short.json()]
    out["POST /plan"] = served
    return out


def test_five_entry_points_give_the_same_answer(case, tmp_path, capsys):
    path, m, pairs = case
    answers = _answers(path, m, pairs, tmp_path, capsys)
    ref = [strip_timings(a) for a in answers["plan()"]]
    statuses = [a["status"] for a in ref]
    # the cases the pairs are there for
    assert statuses[0] == "solved" and statuses[-1] == "start_unsafe"
    attach = ref[-2]
    assert attach["attached"].get("start") in ("connector", "escape", "grown") or \
        attach["fallback"] is not None, attach["message"]
    assert any(a["trajectory"] is not None and a["trajectory"]["method"] == "jerk"
               and a["trajectory"]["max_jerk_ratio"] is not None for a in ref)
    for a in ref:
        assert a["robot"] == m.robot.name
        if a["trajectory"] is not None:
            assert a["trajectory"]["speed"] == 0.5  # the library's DEFAULT_SPEED
    envelopes = {"Planner.plan()": (), "tango plan --json": ("written",),
                 "tango plan --queries": ("id", "line"), "POST /plan": ("id",)}
    for name, envelope in envelopes.items():
        got = [strip_timings(a, *envelope) for a in answers[name]]
        for i, (x, y) in enumerate(zip(ref, got, strict=True)):
            assert_same(x, y, f"{name} pair {i}")
    # the server's option leaves the samples out, nothing else
    short = strip_timings(answers["POST /plan?trajectory_samples=false"][0], "id")
    full = dict(ref[0])
    full["trajectory"] = {k: v for k, v in full["trajectory"].items()
                          if k not in ("times", "positions")}
    assert_same(full, short, "trajectory_samples=false")


def test_an_invalid_batch_line_has_the_fields_of_an_answer(tiny_map, tiny_map_path, tmp_path):
    """The batch's ``invalid_input`` object has exactly the keys of a real answer."""
    s, g = tiny_map.regions[0].seed, tiny_map.regions[-1].seed
    queries, results = tmp_path / "q.jsonl", tmp_path / "r.jsonl"
    queries.write_text(json.dumps({"start": s.tolist(), "goal": g.tolist()}) + "\n"
                       + json.dumps({"start": [0.1], "goal": g.tolist()}) + "\n")
    assert main(["plan", str(tiny_map_path), "--queries", str(queries), "--out",
                 str(results)]) == 1
    good, bad = (json.loads(x) for x in results.read_text().splitlines())
    assert good["status"] == "solved" and bad["status"] == "invalid_input"
    assert set(bad) == set(good) and bad["robot"] == good["robot"] == tiny_map.robot.name
    assert bad["trajectory"] is None and "start" in bad["message"]
