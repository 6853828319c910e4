"""``tango bench plan``: the harness on a tiny planar3 map and 3 pairs.

Checked: every planner's reported PDF score equals an independent recomputation from its
trajectory (and the trajectory really follows the returned polyline within the limits); the pairs
satisfy the protocol's distance rule and are safe; results are identical for the same seed (PRM,
whose roadmap growth is time-based, is compared only on reproducible facts); option and ablation
errors; the CLI entry writes its three outputs.
"""

from __future__ import annotations

import argparse
import itertools
import json
from dataclasses import fields, replace

import numpy as np
import pytest

from tango_planner.baselines import OmplOptions
from tango_planner.bench.plan import (
    LABELS,
    PLANNERS,
    BenchPlanOptions,
    add_arguments,
    build_ablation_map,
    run,
    run_benchmark,
)
from tango_planner.errors import ConfigError
from tango_planner.mapping import BuildOptions, build_map, save_map
from tango_planner.robots import get_robot
from tango_planner.studies.evaluation import evaluate_path
from tango_planner.studies.planners import OmplAdapter, shared_rrt_adapters

TINY = BuildOptions(bins=32, n_good=2000, n_bad=2000, n_seeds=60, n_obstacles=1500,
                    max_regions=20, workers=1)
FAST = dict(n_pairs=3, time_limit=0.5, roadmap_time=0.3, keep_trajectories=True)
REPRODUCIBLE = tuple(k for k in PLANNERS if k != "prm")


@pytest.fixture(scope="module")
def maps():
    robot = get_robot("planar3")
    m = build_map(robot, TINY, rng=0)
    return m, build_ablation_map(m, workers=1)


@pytest.fixture(scope="module")
def result(maps):
    m, ab = maps
    return run_benchmark(m, BenchPlanOptions(**FAST), rng=1, ablation_map=ab)


def _distance_to_polyline(points, W):
    """Distance of each point to the polyline W (exact, per segment)."""
    best = np.full(points.shape[0], np.inf)
    for a, b in itertools.pairwise(W):
        d = b - a
        t = np.clip((points - a) @ d / max(d @ d, 1e-300), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(points - (a + t[:, None] * d), axis=1))
    return best


def test_ablation_map_is_the_uniform_sampler_with_the_same_options(maps):
    m, ab = maps
    a, b = m.options.to_dict(), ab.options.to_dict()
    assert a["sampler"] == "tt" and b["sampler"] == "uniform"
    assert {k: v for k, v in a.items() if k != "sampler"} == \
        {k: v for k, v in b.items() if k != "sampler"}
    assert ab.seed == m.seed == 0
    assert ab.safe_set.tau == m.safe_set.tau


def test_pairs_follow_the_protocol(maps, result):
    m, _ = maps
    P = result.pairs
    assert P.shape == (3, 2, 3)
    dmin = 0.45 * np.linalg.norm(m.robot.upper - m.robot.lower)
    assert result.min_distance == pytest.approx(dmin)
    assert np.all(np.linalg.norm(P[:, 0] - P[:, 1], axis=1) >= dmin)
    assert np.all(m.safe_set(P.reshape(-1, 3)))
    np.testing.assert_allclose(result.endpoint_p,
                               np.min(m.density(P.reshape(-1, 3)).reshape(-1, 2), axis=1))


def test_pdf_scores_equal_an_independent_recomputation(maps, result):
    m, _ = maps
    robot = m.robot
    assert result.planners == PLANNERS
    for k in PLANNERS:
        recs = result.records[k]
        assert len(recs) == 3
        solved = [r for r in recs if r.success]
        assert solved, f"{k} solved no pair: the check below would be vacuous"
        for r in solved:
            s, g = result.pairs[r.pair]
            W = r.waypoints
            np.testing.assert_array_equal(W[0], s)
            np.testing.assert_allclose(W[-1], g, atol=1e-9)
            traj = r.trajectory
            assert traj is not None
            X = np.asarray(traj.positions)
            # the trajectory follows the returned polyline exactly, densely, within limits
            np.testing.assert_allclose(X[0], W[0], atol=1e-12)
            np.testing.assert_allclose(X[-1], W[-1], atol=1e-9)
            assert np.max(_distance_to_polyline(X, W)) < 1e-9
            assert np.max(np.abs(np.diff(X, axis=0))) <= 0.01 + 1e-12
            assert traj.max_vel_ratio <= 1 + 1e-9 and traj.max_acc_ratio <= 1 + 1e-9
            # the score: min of the density recomputed from the trajectory samples
            p = m.safe_set.density(X)
            assert r.pdf_score == pytest.approx(float(p.min()), rel=1e-12, abs=0.0)
            assert r.pdf_score <= result.endpoint_p[r.pair] * (1 + 1e-12)
            assert r.trajectory_safe == bool(np.all(m.safe_set(X)))
            assert r.duration_s == pytest.approx(float(traj.times[-1]))
            assert r.n_waypoints == W.shape[0]
            assert r.path_length == pytest.approx(
                float(np.sum(np.linalg.norm(np.diff(W, axis=0), axis=1))))
            # and the same as the common evaluation applied afresh to the waypoints
            ev = evaluate_path(W, m.safe_set)
            assert ev.pdf_score == r.pdf_score and ev.duration_s == r.duration_s
            assert np.all(robot.within_limits(X))
        for r in recs:
            if not r.success:
                assert np.isnan(r.pdf_score) and r.trajectory_safe is None


def test_same_seed_gives_identical_results(maps, result):
    m, ab = maps
    # a second run without PRM: per-query seeds depend on (seed, pair, planner family) only
    again = run_benchmark(m, BenchPlanOptions(**{**FAST, "planners": REPRODUCIBLE}), rng=1,
                          ablation_map=ab)
    np.testing.assert_array_equal(again.pairs, result.pairs)
    skip = {"plan_time_s", "info", "trajectory", "waypoints"}
    for k in REPRODUCIBLE:
        for a, b in zip(result.records[k], again.records[k], strict=True):
            for f in fields(a):
                if f.name in skip:
                    continue
                va, vb = getattr(a, f.name), getattr(b, f.name)
                assert va == vb or (va != va and vb != vb), (k, a.pair, f.name, va, vb)
            np.testing.assert_array_equal(a.waypoints, b.waypoints)
    # RRT raw and simplified share the OMPL seed: the simplified path shortens the raw one
    for a, b in zip(result.records["rrt"], result.records["rrt-simplify"], strict=True):
        assert a.seed == b.seed
        if a.success and b.success:
            assert b.path_length <= a.path_length + 1e-9
            assert b.n_waypoints <= a.n_waypoints
    other = run_benchmark(m, BenchPlanOptions(**{**FAST, "planners": ("tango",)}), rng=2)
    assert not np.array_equal(other.pairs, result.pairs)


def test_shared_rrt_solve_equals_two_separate_runs(maps, result):
    m, _ = maps
    opts = OmplOptions(planner="rrt", time_limit=FAST["time_limit"], resolution=0.01)
    raw_sep = OmplAdapter(m.safe_set, opts)
    simp_sep = OmplAdapter(m.safe_set, replace(opts, simplify=True))
    raw, simp = shared_rrt_adapters(m.safe_set, opts)
    checked = 0
    for i, (s, g) in enumerate(result.pairs):
        seed = result.records["rrt"][i].seed
        assert seed == result.records["rrt-simplify"][i].seed
        # the simplified view first for odd pairs: the order of the two views does not matter
        views = (simp, raw) if i % 2 else (raw, simp)
        a, b = (v.query(s, g, seed) for v in views)
        a, b = (a, b) if views[0] is raw else (b, a)
        planner = raw.run.planner
        checks = planner.n_state_checks + planner.n_motion_checks
        # a second query of either view for the same pair and seed runs nothing
        assert np.array_equal(simp.query(s, g, seed).waypoints, b.waypoints)
        assert planner.n_state_checks + planner.n_motion_checks == checks
        ra, rb = raw_sep.query(s, g, seed), simp_sep.query(s, g, seed)
        assert (a.success, b.success) == (ra.success, rb.success)
        if not ra.success:
            continue
        checked += 1
        np.testing.assert_array_equal(a.waypoints, ra.waypoints)
        np.testing.assert_array_equal(b.waypoints, rb.waypoints)
        assert a.plan_time_s <= b.plan_time_s
        # the benchmark's records are the shared solve's paths
        np.testing.assert_array_equal(result.records["rrt"][i].waypoints, a.waypoints)
        np.testing.assert_array_equal(result.records["rrt-simplify"][i].waypoints, b.waypoints)
    assert checked, "no pair solved: the comparison above would be vacuous"
    # another seed is a new solve
    s, g = result.pairs[0]
    before = raw.run.planner.n_state_checks
    raw.query(s, g, result.records["rrt"][0].seed + 1)
    assert raw.run.planner.n_state_checks > before


def test_summary_targets_and_reports(maps, result):
    summ = result.summary()
    for k in PLANNERS:
        s = summ[k]
        sr = sum(r.success for r in result.records[k]) / 3
        assert s["success_rate"] == pytest.approx(sr)
        vals = [r.pdf_score for r in result.records[k] if r.success]
        assert s["pdf_score"]["median"] == pytest.approx(float(np.median(vals)))
        assert s["pdf_score"]["n"] == len(vals)
    c = result.compare_pdf("tango", "rrt")
    both = [(a.pdf_score, b.pdf_score, result.endpoint_p[a.pair]) for a, b in
            zip(result.records["tango"], result.records["rrt"], strict=True)
            if a.success and b.success]

    def tie(x, y, e):
        return abs(x - y) <= 1e-12 * max(x, y) or min(x, y) >= e * (1 - 1e-12)

    assert c["n_both"] == len(both)
    assert c["n_higher"] == sum(x > y and not tie(x, y, e) for x, y, e in both)
    assert c["n_equal"] == sum(tie(*t) for t in both)
    assert c["n_both_endpoint_bound"] <= c["n_equal"]
    assert c["n_higher"] + c["n_equal"] + c["n_lower"] == c["n_both"]
    from tango_planner.planning.verify import densify

    for i, (s, g) in enumerate(result.pairs):
        pts = densify(np.stack([s, g]), 0.01)
        assert result.direct_valid[i] == bool(np.all(maps[0].safe_set(pts)))
    names = [t.name for t in result.targets()]
    assert any("waypoints" in n for n in names) and any("RRT+simplify" in n for n in names)
    # OMPL got 0.5 s per query here, so its success target is not applicable
    assert all(t.met is None for t in result.targets()
               if t.name.startswith(("RRT ", "PRM", "RRTConnect")))
    md = result.to_markdown(command="x", machine="machine: test")
    for k in PLANNERS:
        assert LABELS[k] in md
    assert "### Targets" in md and "machine: test" in md
    from tango_planner.cli._common import to_jsonable

    obj = json.loads(json.dumps(to_jsonable(result.to_json(command="x"))))
    assert len(obj["pairs"]) == 3 and set(obj["pairs"][0]["planners"]) == set(PLANNERS)
    assert obj["seed"] == 1 and obj["maps"]["ablation"]["sampler"] == "uniform"


def test_errors(maps):
    m, ab = maps
    with pytest.raises(ConfigError):
        BenchPlanOptions(n_pairs=0)
    with pytest.raises(ConfigError):
        BenchPlanOptions(planners=("tango", "rrt*"))
    with pytest.raises(ConfigError):
        BenchPlanOptions(planners=("tango", "tango"))
    with pytest.raises(ConfigError):
        BenchPlanOptions(time_limit=0.0)
    with pytest.raises(ConfigError, match="ablation"):
        run_benchmark(m, BenchPlanOptions(n_pairs=1, planners=("ablation",)))
    with pytest.raises(ConfigError, match="uniform"):
        build_ablation_map(ab)


def test_cli_run_writes_outputs(maps, tmp_path, capsys):
    m, ab = maps
    mp, ap = tmp_path / "m.tmap", tmp_path / "u.tmap"
    save_map(m, mp)
    save_map(ab, ap)
    parser = argparse.ArgumentParser()
    add_arguments(parser)
    out = tmp_path / "out"
    args = parser.parse_args([str(mp), "--pairs", "2", "--seed", "1", "--time-limit", "0.5",
                              "--planners", "tango", "rrt-simplify", "ablation",
                              "--ablation-map", str(ap), "--out", str(out), "--quiet"])
    assert run(args) == 0
    printed = capsys.readouterr().out
    assert "| TANGO " in printed and "results.json" in printed
    obj = json.loads((out / "results.json").read_text())
    assert obj["protocol"]["n_pairs"] == 2 and set(obj["summary"]) == {
        "tango", "rrt-simplify", "ablation"}
    assert obj["maps"]["main"]["build_time_s"] is None  # saved without timings: offline
    assert (out / "results.md").read_text().startswith("## tango bench plan")
    assert (out / "figure.png").stat().st_size > 1000


def test_tango_runs_the_session_with_its_fallback(maps):
    """TANGO in the benchmark is the `tango plan` session: on a map whose graph has lost its
    edges, the fallback answers, and the report lists those pairs."""
    import dataclasses

    from tango_planner.graph.region_graph import RegionGraph

    m, _ = maps
    g = m.graph
    cut = RegionGraph(regions=g.regions, edges=np.zeros((0, 2), dtype=np.int64),
                      centers=np.zeros((0, m.robot.dof)), radii=np.zeros(0),
                      box_lower=g.lower, box_upper=g.upper, min_radius=g.min_radius)
    bare = dataclasses.replace(m, graph=cut)
    res = run_benchmark(bare, BenchPlanOptions(n_pairs=3, time_limit=0.5,
                                               planners=("tango", "rrtconnect")), rng=1)
    fb = res.fallback_pairs()
    recs = res.records["tango"]
    used = [r for r in recs if r.info["fallback"]]
    assert [f[0] for f in fb] == [r.pair for r in used] and used
    for r in used:
        assert r.info["graph_status"] in ("no_path", "attach_failed")
        assert r.info["fallback"].startswith("rrtconnect")
        if r.success:  # the benchmark's own re-check of the returned path passed
            assert r.trajectory_safe is not False
    assert all(r.info["fallback"] is None for r in recs if r.info["graph_status"] is None)
    md = res.to_markdown()
    assert "answered by a fallback" in md and used[0].info["fallback"] in md
    tgt = [t for t in res.targets() if "every pair a baseline solves" in t.name]
    assert len(tgt) == 1
    assert tgt[0].met == (not res.missed_pairs(["rrtconnect"]))
