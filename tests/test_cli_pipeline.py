"""CLI end to end on a tiny map: build, info, plan (exit codes 0 / 1 / 2, JSON contracts)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tango_planner.cli import main

TINY = ["--bins", "32", "--n-good", "2000", "--n-bad", "2000", "--n-seeds", "60",
        "--n-obstacles", "1000", "--max-regions", "20", "--workers", "1", "--quiet"]


@pytest.fixture(scope="module")
def cli_map(tmp_path_factory):
    path = tmp_path_factory.mktemp("cli") / "p3.tmap"
    assert main(["build", "planar3", "-o", str(path), "--seed", "4", *TINY]) == 0
    return path


def test_info_json_contract(cli_map, capsys):
    capsys.readouterr()
    assert main(["info", str(cli_map), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    for key in ("robot", "dof", "joint_names", "lower", "upper", "locked", "tcp_frame", "metric",
                "gamma", "sigma", "tau", "bins", "reshape", "tt_params", "n_regions", "n_edges",
                "seed", "versions"):
        assert key in d, key
    assert d["robot"] == "planar3" and d["seed"] == 4 and d["bins"] == 32
    assert main(["info", str(cli_map)]) == 0
    assert "C-space map of planar3" in capsys.readouterr().out


def test_plan_json_contract_and_exit_codes(cli_map, capsys, tmp_path):
    from tango_planner.mapping import load_map

    m = load_map(cli_map)
    s, g = m.regions[0].seed, m.regions[-1].seed
    fmt = ",".join
    csv = tmp_path / "traj.csv"
    png = tmp_path / "traj.png"
    capsys.readouterr()
    code = main(["plan", str(cli_map), "--start", fmt(map(str, s)), "--goal", fmt(map(str, g)),
                 "--json", "--trajectory", str(csv), "--plot", str(png)])
    d = json.loads(capsys.readouterr().out)
    for key in ("success", "status", "message", "waypoints", "trajectory", "pdf_score",
                "path_length", "cost", "lower_bound", "plan_time_s", "regions"):
        assert key in d, key
    assert code == (0 if d["success"] else 1)
    if d["success"]:
        np.testing.assert_allclose(d["waypoints"][0], s)
        np.testing.assert_allclose(d["waypoints"][-1], g)
        t = d["trajectory"]
        assert t["duration_s"] > 0 and len(t["times"]) == len(t["positions"])
        pos = np.array(t["positions"])
        assert np.max(np.abs(np.diff(pos, axis=0))) <= 0.01 + 1e-9
        data = np.loadtxt(csv, delimiter=",", skiprows=1)
        assert data.shape[1] == 1 + 3 * 3 and png.stat().st_size > 1000  # t, q, q̇, q̈
    # unsafe start: exit 1 with a status
    assert main(["plan", str(cli_map), "--start", "0,0,0", "--goal", fmt(map(str, g))]) == 1
    assert "start_unsafe" in capsys.readouterr().out


@pytest.mark.parametrize("argv_tail, needle", [
    (["--start", "0.1,0.2", "--goal", "0.1,0.2,0.3"], "expected shape (3,)"),
    (["--start", "0.1,nan,0.2", "--goal", "0.1,0.2,0.3"], "NaN"),
    (["--start", "0.1,5,0.2", "--goal", "0.1,0.2,0.3"], "outside its limits"),
    (["--start", "-0.1,-1.2,-0.2", "--goal", "x,y,z"], "not a list of numbers"),
])
def test_plan_bad_input_exit_2(cli_map, capsys, argv_tail, needle):
    capsys.readouterr()
    assert main(["plan", str(cli_map), *argv_tail]) == 2
    err = capsys.readouterr().err
    assert needle in err and len(err.strip().splitlines()) == 1


def test_corrupted_map_exit_2(tmp_path, capsys, cli_map):
    bad = tmp_path / "bad.tmap"
    bad.write_bytes(cli_map.read_bytes()[:1000])
    capsys.readouterr()
    assert main(["info", str(bad)]) == 2
    assert "MapFormatError" in capsys.readouterr().err
    assert main(["plan", str(tmp_path / "missing.tmap"), "--start", "0,1,1", "--goal",
                 "0,1,1"]) == 2


def test_build_bad_options_exit_2(tmp_path, capsys):
    capsys.readouterr()
    out = tmp_path / "x.tmap"
    assert main(["build", "planar3", "-o", str(out), "--tau", "3"]) == 2
    assert "tau" in capsys.readouterr().err
    assert not out.exists()
    assert main(["build", "nobot", "-o", str(out)]) == 2


def test_plan_attach_option(cli_map, capsys):
    """--attach grow / connector: an uncovered safe start is attached as asked (a start where
    a region can be grown gets one with --attach grow, and a segment by default); the answer's
    waypoints start at the start; a bad value is exit 2 with one line."""
    from tango_planner.mapping import load_map

    m = load_map(cli_map)
    q = np.random.default_rng(3).uniform(m.robot.lower, m.robot.upper, size=(20_000, 3))
    inside = np.zeros(len(q), dtype=bool)
    for P in m.polytopes:
        inside |= P.contains(q)
    g = m.regions[0].seed
    fmt = ",".join
    seen = []
    for s in q[m.safe_set(q) & ~inside][:5]:
        got = {}
        for order in ("connector", "grow"):
            capsys.readouterr()
            code = main(["plan", str(cli_map), "--start", fmt(map(str, s)), "--goal",
                         fmt(map(str, g)), "--json", "--no-fallback", "--attach", order])
            d = json.loads(capsys.readouterr().out)
            assert code == (0 if d["success"] else 1)
            got[order] = d["attached"].get("start")
            if d["success"]:
                np.testing.assert_allclose(d["waypoints"][0], s)
        seen.append(got)
        if got["grow"] == "grown":
            break
    assert seen[-1] == {"connector": "connector", "grow": "grown"}, seen
    capsys.readouterr()
    with pytest.raises(SystemExit) as exc:
        main(["plan", str(cli_map), "--start", "0,0,0", "--goal", "0,0,0", "--attach", "near"])
    assert exc.value.code == 2
    assert "invalid choice" in capsys.readouterr().err
