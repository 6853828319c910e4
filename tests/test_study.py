"""``tango bench study`` (issue 16): density objectives, intervals, equal budgets, the report."""

from __future__ import annotations

import itertools
import math
import os

import numpy as np
import pytest
from scipy import integrate

from tango_planner.baselines.ompl_objectives import (
    DensityObjectivePlanner,
    OptimalOptions,
    path_min_p,
    path_neglogp,
)
from tango_planner.bench.study import (
    bootstrap_ci,
    equal_budget,
    merge_q1,
    parse_budgets,
    parse_option,
    q1_summary,
    q2_summary,
    render_markdown,
    run_q1,
    t_interval,
)
from tango_planner.errors import ConfigError, InputError
from tango_planner.mapping import BuildOptions
from tango_planner.metrics import DensityOptions, make_density, make_safe_set
from tango_planner.robots import get_robot

TINY = BuildOptions(bins=32, n_seeds=40, n_obstacles=800, max_regions=10, workers=1)
# a planar3 path through the interior, three segments
PATH = np.array([[-1.0, 0.5, 0.8], [-0.4, 1.2, 0.3], [0.3, 0.9, -0.5], [0.9, 0.4, -1.0]])


@pytest.fixture(scope="module")
def safe_set():
    density = make_density(get_robot("planar3"), DensityOptions(gamma=1.0))
    return make_safe_set(density, None, quantile=0.05)


def _independent_neglogp(density, W):
    """∫ −ln p ds by adaptive quadrature, segment by segment (not the module's trapezoid)."""
    total = 0.0
    for a, b in itertools.pairwise(W):
        L = float(np.linalg.norm(b - a))
        val, _ = integrate.quad(lambda t, a=a, b=b: -math.log(density((a + t * (b - a))[None])[0]),
                                0.0, 1.0, limit=200)
        total += L * val
    return total


def test_neglogp_cost_matches_an_independent_integral(safe_set):
    d = safe_set.density
    ref = _independent_neglogp(d, PATH)
    assert ref > 0
    assert path_neglogp(d, PATH, 0.01) == pytest.approx(ref, rel=1e-3)
    # the OMPL objective (Python subclass, combined by OMPL) gives the same number
    pl = DensityObjectivePlanner(safe_set, OptimalOptions(objective="neglogp"))
    assert pl.path_cost(PATH) == pytest.approx(ref, rel=1e-3)


def test_minp_cost_is_minus_the_minimum_p(safe_set):
    d = safe_set.density
    fine = np.concatenate([a + np.linspace(0, 1, 4001)[:, None] * (b - a)
                           for a, b in itertools.pairwise(PATH)])
    ref = float(np.min(d(fine)))
    assert path_min_p(d, PATH, 0.01) == pytest.approx(ref, rel=2e-3)
    pl = DensityObjectivePlanner(safe_set, OptimalOptions(objective="minp"))
    assert pl.path_cost(PATH) == pytest.approx(-ref, rel=2e-3)
    assert path_min_p(d, PATH[:1]) == pytest.approx(float(d(PATH[:1])[0]))
    # never "satisfied" (OMPL's default threshold 0 would stop RRT* at its first solution)
    from ompl import base as ob

    assert not pl.objective.isSatisfied(ob.Cost(-1.0))


def test_planner_optimises_the_python_cost(safe_set):
    """The cost OMPL reports for its own solution is the module's cost of those waypoints."""
    pl = DensityObjectivePlanner(safe_set, OptimalOptions(planner="bitstar", objective="neglogp",
                                                          time_limit=0.5))
    s, g = PATH[1], PATH[2]
    res = pl.plan(s, g, rng=3)
    assert res.success, res.status
    np.testing.assert_allclose(res.waypoints[0], s)
    np.testing.assert_allclose(res.waypoints[-1], g)
    assert res.cost == pytest.approx(path_neglogp(safe_set.density, res.waypoints), rel=1e-9)
    assert pl.n_cost_calls > 0
    # the CPU the wall-clock budget bought: positive, and not more than the wall time allows
    assert 0.0 < res.cpu_time_s <= 2.0 * res.plan_time_s + 0.1


def test_cpu_clock_budget_is_spent_in_cpu_seconds(safe_set):
    """With ``clock="cpu"`` the planner stops once it used the budget in CPU seconds."""
    pl = DensityObjectivePlanner(safe_set, OptimalOptions(planner="rrtstar", objective="minp",
                                                          time_limit=0.3, clock="cpu"))
    res = pl.plan(PATH[1], PATH[2], rng=5)
    assert res.success, res.status
    assert 0.3 <= res.cpu_time_s <= 0.3 + 0.25  # stops within one planner iteration or so
    assert res.plan_time_s >= 0.95 * res.cpu_time_s  # a single-threaded planner


def test_objective_errors(safe_set):
    with pytest.raises(ConfigError):
        OptimalOptions(planner="rrt")  # type: ignore[arg-type]
    with pytest.raises(ConfigError):
        OptimalOptions(objective="length")  # type: ignore[arg-type]
    with pytest.raises(ConfigError):
        OptimalOptions(time_limit=0.0)
    with pytest.raises(ConfigError, match="clock"):
        OptimalOptions(clock="gpu")  # type: ignore[arg-type]
    with pytest.raises(InputError):
        path_neglogp(safe_set.density, np.array([[np.nan, 0.0, 0.0]]))
    pl = DensityObjectivePlanner(safe_set, OptimalOptions())
    with pytest.raises(InputError):
        pl.path_cost(PATH[:1])
    out = pl.plan(np.array([9.0, 0.0, 0.0]), PATH[0])
    assert not out.success and out.status == "invalid_endpoint"


def test_t_interval_known_case():
    m, lo, hi = t_interval([1.0, 2.0, 3.0, 4.0, 5.0])
    # t_{0.975, 4} = 2.776445; s = sqrt(2.5); half-width = 2.776445 * sqrt(2.5) / sqrt(5)
    h = 2.776445 * math.sqrt(2.5) / math.sqrt(5.0)
    assert m == pytest.approx(3.0)
    assert lo == pytest.approx(3.0 - h, rel=1e-5)
    assert hi == pytest.approx(3.0 + h, rel=1e-5)
    assert math.isnan(t_interval([2.0])[1]) and t_interval([2.0])[0] == 2.0
    assert all(math.isnan(v) for v in t_interval([]))
    with pytest.raises(ConfigError):
        t_interval([1.0, 2.0], level=1.0)


def test_bootstrap_ci_agrees_with_the_t_interval_for_a_large_normal_sample():
    x = np.random.default_rng(0).normal(10.0, 2.0, size=400)
    m, lo, hi = bootstrap_ci(x, stat="mean", n_boot=4000, rng=1)
    _, tlo, thi = t_interval(x)
    assert m == pytest.approx(float(np.mean(x)))
    assert (hi - lo) == pytest.approx(thi - tlo, rel=0.1)
    assert lo < m < hi
    c = bootstrap_ci([0.5] * 7)
    assert c == pytest.approx((0.5, 0.5, 0.5))
    with pytest.raises(ConfigError):
        bootstrap_ci(x, stat="mode")
    with pytest.raises(ConfigError):
        bootstrap_ci(x, n_boot=10)


def test_equal_budget_accounting_in_q1():
    res = run_q1("planar3", [1.0], [0], [800], n_pairs=2, base_options=TINY, workers=1)
    (run,) = res["runs"]
    tt, un = run["tt"], run["uniform"]
    assert tt["sampler"] == "tt" and un["sampler"] == "uniform"
    # TT arm: its draws plus the TT-cross evaluations; uniform arm: its draws alone
    assert tt["n_draws"] == 1600
    assert tt["n_metric_evals"] == tt["n_draws"] + tt["n_tt_evals"]
    assert un["n_draws"] == tt["n_draws"] + tt["n_tt_evals"]
    assert un["n_metric_evals"] == un["n_draws"] == tt["n_metric_evals"]
    assert run["equal_budget"] and equal_budget(tt, un)
    assert not equal_budget(tt, {**un, "n_metric_evals": un["n_metric_evals"] - 1})
    assert len(tt["queries"]) == len(un["queries"]) == 2
    with pytest.raises(ConfigError):
        run_q1("planar3", [], [0], [800])
    with pytest.raises(ConfigError):
        run_q1("planar3", [-1.0], [0], [800])


def _q(pdfs):
    return [{"success": math.isfinite(p), "pdf_score": p, "plan_time_s": 0.01} for p in pdfs]


def _arm(cov, regions, pdfs):
    ok = [p for p in pdfs if math.isfinite(p)]
    return {"coverage": cov, "n_regions": regions, "n_metric_evals": 100, "build_time_s": 1.0,
            "success_rate": len(ok) / len(pdfs), "pdf_median": float(np.median(ok)),
            "queries": _q(pdfs)}


def test_markdown_report_from_synthetic_results():
    q1 = {"question": "q1", "robot": "planar3", "seeds": [0, 1], "n_pairs": 3, "runs": [
        {"gamma": 1.0, "draws": 50, "seed": 0, "equal_budget": True, "tau": 0.2,
         "tt": _arm(0.9, 10, [0.5, 0.4, 0.3]), "uniform": _arm(0.8, 12, [0.4, 0.4, 0.2])},
        {"gamma": 1.0, "draws": 50, "seed": 1, "equal_budget": True, "tau": 0.3,
         "tt": _arm(0.7, 20, [0.2, 0.2, math.nan]), "uniform": _arm(0.8, 14, [0.1, 0.2, 0.6])},
    ]}
    (row,) = q1_summary(q1)
    assert row["coverage"]["tt"][0] == pytest.approx(0.8)
    assert row["coverage"]["diff"][0] == pytest.approx(-0.05 + 0.05)
    # paired PDF: seed 0 mean(0.1, 0, 0.1) = 0.0667, seed 1 mean(0.1, 0) = 0.05
    assert row["pdf_paired_diff"][0] == pytest.approx((0.2 / 3 + 0.05) / 2)
    lr0 = np.mean(np.log([0.5 / 0.4, 0.4 / 0.4, 0.3 / 0.2]))
    lr1 = np.mean(np.log([0.2 / 0.1, 0.2 / 0.2]))
    assert row["pdf_paired_logratio"][0] == pytest.approx((lr0 + lr1) / 2)
    assert row["pdf_pairs"] == {"n_both": 5, "tt_higher": 3, "equal": 2, "uniform_higher": 0}
    q2 = {"question": "q2", "robot": "planar3", "map": "/x/m.tmap",
          "map_facts": {"build_time_s": 10.0},
          "tango": {"queries": [{**r, "cost": {"neglogp": 1.0}} for r in _q([0.5, 0.4])]},
          "runs": [{"planner": "rrtstar", "objective": "neglogp", "label": "RRT*[-ln p]",
                    "time_limit": 1.0, "n_pairs": 2,
                    "queries": [{**r, "cost": 2.0, "n_waypoints": 5, "cpu_time_s": c}
                                for r, c in zip(_q([0.3, 0.4]), [0.25, 0.75], strict=True)]}]}
    md = render_markdown([q1, q2])
    # the CPU column is the median over the pairs; TANGO's records carry none (older JSON): nan
    assert q2_summary(q2)["rows"][0]["cpu_time_s"] == pytest.approx(0.5)
    assert "| 5 | 0.01 | 0.50 |" in md and "(nan ms CPU)" in md
    assert "Q1 — planar3" in md and "| 1 | 0.25 | 50 | 100 | 2 |" in md
    assert "3/2/0" in md and "yes" in md
    assert "Q2 — planar3" in md and "`m.tmap`" in md
    # amortised: 10 s / N + 10 ms
    assert "| TANGO time per query (build/N + query) [s] | 10 | 1.01 | 0.11 | 0.02 |" in md
    assert "| RRT*[-ln p] | 1 | 2 | 100% |" in md and "1/1/0" in md
    with pytest.raises(InputError):
        render_markdown([{"question": "q3"}])


def test_budget_parsing():
    assert parse_budgets(["0.1:20", "5:10"]) == [(0.1, 20), (5.0, 10)]
    with pytest.raises(InputError):
        parse_budgets(["5"])


def test_cli_report_and_errors(tmp_path, capsys):
    import json

    from tango_planner.cli import main

    q1 = {"question": "q1", "robot": "planar3", "seeds": [0], "n_pairs": 2, "runs": [
        {"gamma": 0.3, "draws": 40, "seed": 0, "equal_budget": True, "tau": 0.2,
         "tt": _arm(0.5, 3, [0.3, 0.2]), "uniform": _arm(0.4, 4, [0.3, 0.1])}]}
    f = tmp_path / "q1_planar3.json"
    f.write_text(json.dumps(q1))
    out = tmp_path / "rep"
    assert main(["bench", "study", "report", str(f), "--out", str(out)]) == 0
    md = (out / "study.md").read_text()
    assert "Q1 — planar3" in md and "| 0.3 | 0.2 | 40 |" in md
    assert (out / "study_q1.png").stat().st_size > 0
    capsys.readouterr()
    assert main(["bench", "study", "report", str(tmp_path / "none.json"), "--out",
                 str(out)]) == 2
    assert main(["bench", "study"]) == 2
    assert main(["bench", "study", "q2", str(f), "--budgets", "5", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "SECONDS:PAIRS" in err and "Traceback" not in err


def test_parse_option_and_its_errors():
    assert parse_option("max_regions=30") == ("max_regions", 30)
    assert parse_option("tt-max-rank=64") == ("tt_max_rank", 64)
    assert parse_option("tau_margin=1.1") == ("tau_margin", pytest.approx(1.1))
    assert parse_option("reshape=paper") == ("reshape", "paper")
    for bad, needle in (("max_regions", "NAME=VALUE"), ("nosuch=1", "NAME=VALUE"),
                        ("gamma=0.3", "--gammas"), ("n_good=5", "--draws")):
        with pytest.raises(InputError, match=needle):
            parse_option(bad)


def test_cli_q1_option_errors_exit_2(tmp_path, capsys):
    from tango_planner.cli import main

    for opt, needle in (("nosuch=1", "NAME=VALUE"), ("max_regions=abc", "max_regions")):
        assert main(["bench", "study", "q1", "--robot", "planar3", "--gammas", "1", "--seeds",
                     "1", "--option", opt, "--out", str(tmp_path), "--quiet"]) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and needle in err and "Traceback" not in err


def test_cli_q1_scene_on_a_robot_without_collision_geometry_exit_2(tmp_path, capsys):
    from tango_planner.cli import main

    scene = tmp_path / "s.yaml"
    scene.write_text("name: s\nobjects:\n  - {name: b, type: box, size: [0.1, 0.1, 0.1], "
                     "position: [0.5, 0, 0.5]}\n")
    assert main(["bench", "study", "q1", "--robot", "planar3", "--gammas", "1", "--seeds", "1",
                 "--scene", str(scene), "--out", str(tmp_path), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert main(["bench", "study", "q1", "--robot", "panda4", "--seeds", "1", "--scene",
                 str(tmp_path / "missing.yaml"), "--out", str(tmp_path), "--quiet"]) == 2
    assert "not found" in capsys.readouterr().err


def test_merge_q1_over_disjoint_seeds():
    def res(seeds, margin=1.5):
        return {"question": "q1", "robot": "planar3", "tau_margin": margin, "gammas": [1.0],
                "draws": [50], "n_pairs": 3, "pair_seed": 0, "seeds": seeds,
                "runs": [{"gamma": 1.0, "draws": 50, "seed": s, "equal_budget": True,
                          "tau": 0.2, "tt": _arm(0.9, 10, [0.5, 0.4, 0.3]),
                          "uniform": _arm(0.8 + 0.01 * s, 12, [0.4, 0.4, 0.2])}
                         for s in seeds]}
    q2 = {"question": "q2"}
    merged = merge_q1([res([2, 3]), q2, res([0, 1]), res([0], margin=1.1)])
    assert len(merged) == 3 and merged[1] is q2
    assert merged[0]["seeds"] == [0, 1, 2, 3]
    assert [r["seed"] for r in merged[0]["runs"]] == [0, 1, 2, 3]
    (row,) = q1_summary(merged[0])
    assert row["n_seeds"] == 4
    assert row["coverage"]["uniform"][0] == pytest.approx(0.8 + 0.01 * 1.5)
    with pytest.raises(InputError, match="share seeds"):
        merge_q1([res([0, 1]), res([1])])
    # a stopped run's checkpoint asked for seeds 0-4 but finished 0-1: only those count
    stopped = {**res([0, 1]), "seeds": [0, 1, 2, 3, 4]}
    assert merge_q1([stopped, res([2])])[0]["seeds"] == [0, 1, 2]


def test_cli_seed_list_writes_its_own_file(tmp_path, monkeypatch):
    """Processes splitting one configuration over seeds must not overwrite each other."""
    from tango_planner.bench import study
    from tango_planner.cli import main

    calls = []

    def fake_run_q1(robot, gammas, seeds, draws, **kw):
        calls.append((kw["checkpoint"], list(seeds)))
        return {"question": "q1", "robot": robot, "gammas": list(gammas), "seeds": list(seeds),
                "draws": list(draws), "n_pairs": 1, "runs": []}

    monkeypatch.setattr(study, "run_q1", fake_run_q1)
    monkeypatch.setattr(study, "render_markdown", lambda results: "")
    for extra in (["--seed-list", "3", "4"], ["--seed-list", "2"], ["--seeds", "2"]):
        assert main(["bench", "study", "q1", "--robot", "panda4", "--out", str(tmp_path),
                     "--quiet", *extra]) == 0
    paths = [os.path.basename(p) for p, _ in calls]
    assert paths == ["q1_panda4_seeds3-4.json", "q1_panda4_seeds2.json", "q1_panda4.json"]
    assert [s for _, s in calls] == [[3, 4], [2], [0, 1]]
    assert all((tmp_path / p).is_file() for p in paths)
