"""``tango demo``: the whole pipeline end to end (quick budget) into a folder, and its errors."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from tango_planner.cli import main
from tango_planner.mapping import load_map
from tango_planner.studies.planar3 import FIGURES

SECTIONS = ("run", "plan", "map", "density", "singularity", "reproduce")


@pytest.fixture(scope="module")
def demo_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo") / "nested" / "tango-demo"
    import io
    from contextlib import redirect_stderr, redirect_stdout

    buf_out, buf_err = io.StringIO(), io.StringIO()
    with redirect_stdout(buf_out), redirect_stderr(buf_err):
        code = main(["demo", "--quick", "--draws", "600", "--seed", "3", "--out", str(out)])
    return code, buf_out.getvalue(), buf_err.getvalue(), out


def test_demo_writes_report_and_prints_its_path(demo_run):
    code, stdout, stderr, out = demo_run
    assert code == 0, stderr
    last = stdout.strip().splitlines()[-1]
    assert Path(last) == out / "report.html" and Path(last).is_file()
    assert "[demo]" in stderr  # stage lines on stderr, not stdout
    for name in FIGURES.values():
        data = (out / name).read_bytes()
        assert data.startswith(b"\x89PNG")


def test_report_is_self_contained_with_key_sections(demo_run):
    _, _, _, out = demo_run
    text = (out / "report.html").read_text(encoding="utf-8")
    for anchor in SECTIONS:
        assert f'id="{anchor}"' in text
    # every figure embedded (plus the execution section's limit plot), no external references
    # except the demo's own Meshcat pages beside the report
    assert text.count("data:image/png;base64,") == len(FIGURES) + 1
    assert not re.search(r'(src|href)="(?!data:|#|view-[a-z0-9]+\.html")', text)
    assert 'id="execution"' in text and 'href="view-planar3.html"' in text
    assert (out / "view-planar3.html").is_file() and (out / "trajectory-planar3.csv").is_file()
    summary = json.loads((out / "summary.json").read_text())
    tau = summary["map"]["tau"]
    plan = summary["query"]["plan"]
    for needle in ("Samples near singularities", "PDF score", "path length", "plan time",
                   "trajectory duration", "C-space map of planar3", "TT params",
                   "tango demo --out", "--seed 3", "machine", f"{tau:.4g}",
                   f"{plan['path_length']:.4f}", "σ_min(J) &lt; 0.25 m"):
        assert needle in text, needle


def test_summary_numbers_are_consistent(demo_run):
    _, _, _, out = demo_run
    s = json.loads((out / "summary.json").read_text())
    assert [d["metric"] for d in s["densities"]] == ["yoshikawa", "riemannian"]
    for d in s["densities"]:
        assert 0 < d["full_rel_error"] < 1e-2 and d["q1_variation"] < 1e-9
        assert d["tt_params"] > 0
    sing = s["singularity"]
    assert [x["sampler"].split()[0] for x in sing] == ["uniform", "TT", "TT"]
    for x in sing:
        assert x["n"] == 600
        assert x["n_near_singular"] == round(x["frac_near_singular"] * 600)
        lo, hi = x["near_singular_ci95"]
        assert 0 <= lo <= x["frac_near_singular"] <= hi <= 1
    q = s["query"]
    assert q["plan"]["success"] and q["plan"]["n_waypoints"] >= 2
    assert q["plan"]["pdf_score"] >= s["map"]["tau"]
    # the chosen candidate is one of the planned ones
    assert q["candidates"][q["index"]]["status"] == "solved"


def test_outputs_reload_and_agree(demo_run):
    _, _, _, out = demo_run
    m = load_map(out / "planar3.tmap")
    assert m.robot.name == "planar3" and m.seed == 3
    plan = json.loads((out / "plan.json").read_text())
    s = json.loads((out / "summary.json").read_text())
    assert m.graph.n_regions == s["map"]["n_regions"]
    wp = np.array(plan["waypoints"])
    assert wp.shape[1] == 3 and plan["success"]
    np.testing.assert_allclose(wp[0], plan["start"])
    assert np.all(m.safe_set(np.array(plan["trajectory"]["positions"])))


def test_demo_out_is_a_file_exit_2(tmp_path, capsys):
    f = tmp_path / "report.txt"
    f.write_text("x")
    assert main(["demo", "--quick", "--out", str(f)]) == 2
    err = capsys.readouterr().err
    assert "not a folder" in err and len(err.strip().splitlines()) == 1
    assert "Traceback" not in err
    assert f.read_text() == "x"


def test_demo_bad_draws_exit_2_without_creating_out(tmp_path, capsys):
    out = tmp_path / "never"
    assert main(["demo", "--quick", "--draws", "0", "--out", str(out)]) == 2
    assert "n_draws" in capsys.readouterr().err
    assert not out.exists()


def test_bench_planar3_bad_out_exit_2(tmp_path, capsys):
    f = tmp_path / "f"
    f.write_text("")
    assert main(["bench", "planar3", "--out", str(f)]) == 2
    assert "not a folder" in capsys.readouterr().err


def test_demo_samples_mode_prints_density_statistics(capsys):
    assert main(["demo", "--samples", "500"]) == 0
    out = capsys.readouterr().out
    assert "planar3" in out and "riemannian" in out and "yoshikawa" in out
