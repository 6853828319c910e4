"""Coverage seeding caps the seeds that give no certified region and reports them; the build
report splits colliding draws into self- and world-collision."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from tango_planner.errors import ConfigError, MapFormatError
from tango_planner.mapping import BuildOptions, build_map, load_map, save_map
from tango_planner.mapping.report import BuildReport
from tango_planner.metrics.density import DensityOptions, make_density
from tango_planner.metrics.safety import make_safe_set
from tango_planner.robots import get_robot
from tango_planner.sampling.draws import DrawOptions, add_uniform_draws, classify_draws
from tango_planner.scenes import Box, Pose, Scene

#: planar3 build whose seeds cannot certify: ε = 0.002 needs ≈ 1500 clean samples per region,
#: one IRIS iteration against 200 obstacle points leaves more unsafe volume, and no refinement.
FAILING = BuildOptions(bins=32, n_good=300, n_bad=300, n_seeds=20, n_obstacles=200,
                       max_regions=10, workers=1, tt_max_sweeps=3, iris_iterations=1,
                       max_refinements=0, epsilon=0.002)
OLD_MAP = Path(__file__).resolve().parent / "data" / "planar3-7ee575b.tmap"


@pytest.fixture(scope="module")
def planar3():
    return get_robot("planar3")


@pytest.mark.filterwarnings("ignore::tango_planner.errors.ConvergenceWarning")
def test_cap_on_failed_seeds_is_exact_and_reported(planar3):
    capped = build_map(planar3, replace(FAILING, max_failed_seeds=3), rng=3)
    r = capped.report.regions
    assert (r.n_dropped, r.stop_reason, r.max_failed_seeds) == (3, "max_failed_seeds", 3)
    assert sum(r.dropped_reasons.values()) == 3 and set(r.dropped_reasons) <= {
        "uncertified", "unsafe_seed", "failed"}
    text = capped.summary()
    assert "3 seeds failed" in text and "cap on failed seeds reached (3)" in text
    # the default cap is 2 × max_regions: a build that only fails stops there
    default = build_map(planar3, FAILING, rng=3)
    assert default.options.max_failed_seeds == 2 * FAILING.max_regions
    assert default.report.regions.n_dropped == 2 * FAILING.max_regions
    assert default.report.regions.stop_reason == "max_failed_seeds"
    assert default.report.timings_s["failed_seeds_worker_s"] > 0
    # without a cap the same build tries every candidate (the waste the cap removes)
    uncapped = build_map(planar3, replace(FAILING, max_failed_seeds=0), rng=3)
    ru = uncapped.report.regions
    assert ru.stop_reason == "candidates" and ru.max_failed_seeds == 0
    assert ru.n_dropped > 10 * FAILING.max_regions
    # the report survives its JSON form (the file round trip of a map without regions is
    # test_map_without_regions_round_trips)
    back = BuildReport.from_dict(capped.report.to_dict()).regions
    assert (back.stop_reason, back.max_failed_seeds, back.n_dropped) == (
        "max_failed_seeds", 3, 3)


@pytest.mark.filterwarnings("ignore::tango_planner.errors.ConvergenceWarning")
def test_a_build_that_certifies_stops_on_max_regions(planar3, tmp_path):
    ok = build_map(planar3, BuildOptions(bins=32, n_good=2000, n_bad=2000, n_seeds=50,
                                         n_obstacles=1000, max_regions=6, workers=1,
                                         tt_max_sweeps=3, max_failed_seeds=40), rng=3)
    r = ok.report.regions
    assert r.stop_reason == "max_regions" and r.n_grown == 6
    assert 0 < r.n_dropped < r.max_failed_seeds == 40
    path = tmp_path / "ok.tmap"
    save_map(ok, path)
    back = load_map(path)
    assert back.report.regions == r and back.options.max_failed_seeds == 40
    assert back.report.samples.n_self_colliding == 0 == back.report.samples.n_world_colliding


def test_max_failed_seeds_checked():
    with pytest.raises(ConfigError, match="max_failed_seeds"):
        BuildOptions(max_failed_seeds=-1)
    assert BuildOptions(max_failed_seeds=0).max_failed_seeds == 0
    assert BuildOptions(max_regions=7, n_good=1, n_bad=1, n_seeds=1, n_obstacles=1,
                        gamma=1.0).resolved("planar3").max_failed_seeds == 14


def test_maps_written_before_read_with_unknown_counts():
    m = load_map(OLD_MAP)
    assert m.options.max_failed_seeds == 0  # the old loop had no cap
    assert m.report.samples.n_self_colliding is None
    assert m.report.samples.n_world_colliding is None
    assert m.report.regions.stop_reason == "" and m.report.regions.max_failed_seeds is None
    assert "stopped" not in m.summary()


def test_report_still_refuses_unknown_and_missing_keys(tiny_map):
    data = tiny_map.report.to_dict()
    assert BuildReport.from_dict(data) == tiny_map.report.without_timings()
    bad = {**data, "samples": {**data["samples"], "n_sky_colliding": 1}}
    with pytest.raises(MapFormatError, match="n_sky_colliding"):
        BuildReport.from_dict(bad)
    gone = {**data, "samples": {k: v for k, v in data["samples"].items() if k != "n_colliding"}}
    with pytest.raises(MapFormatError, match="n_colliding"):
        BuildReport.from_dict(gone)


def test_colliding_draws_split_into_self_and_world():
    robot = get_robot("panda4")
    scene = Scene((Box("slab", pose=Pose([0.45, 0.0, 0.35]), size=[0.3, 1.2, 0.4]),),
                  name="slab")
    world = robot.with_scene(scene)
    density = make_density(robot, DensityOptions(metric="riemannian", gamma=0.1))
    safe = make_safe_set(density, n_samples=4000)
    safe_w = make_safe_set(make_density(world, DensityOptions(metric="riemannian", gamma=0.1)),
                           tau=safe.tau)
    rng = np.random.default_rng(5)
    good = rng.uniform(robot.lower, robot.upper, size=(1500, 4))
    bad = rng.uniform(robot.lower, robot.upper, size=(500, 4))
    opts = DrawOptions(n_good=1500, n_bad=500, n_seeds=20, n_obstacles=300)
    d = classify_draws(good, bad, safe_w, opts, rng=1)
    rep = safe_w.classify(np.vstack([good, bad]))
    # ground truth: self-collision from the robot alone, world collision among the others
    q = np.vstack([good, bad])
    checked = rep.in_limits & (rep.p >= safe.tau)
    self_coll = checked & robot.in_collision(q)
    world_only = checked & ~self_coll & world.world_collision(q)
    assert d.n_self_colliding == int(self_coll.sum()) > 0
    assert d.n_world_colliding == int(world_only.sum()) > 0
    assert d.n_self_colliding + d.n_world_colliding == d.n_colliding
    # without the scene every colliding draw is a self-collision
    d0 = classify_draws(good, bad, safe, opts, rng=1)
    assert (d0.n_world_colliding, d0.n_self_colliding) == (0, d0.n_colliding)
    extra = rng.uniform(robot.lower, robot.upper, size=(800, 4))
    more = add_uniform_draws(d, extra, safe_w)
    er = safe_w.classify(extra)
    assert more.n_world_colliding - d.n_world_colliding == int(
        (er.collides & er.world_collides).sum())
    assert more.n_self_colliding + more.n_world_colliding == more.n_colliding
    s = d.stats()
    assert (s["n_self_colliding"], s["n_world_colliding"]) == (d.n_self_colliding,
                                                               d.n_world_colliding)


@pytest.mark.filterwarnings("ignore::tango_planner.errors.ConvergenceWarning")
def test_map_without_regions_round_trips(planar3, tmp_path):
    """A build whose every seed failed still writes a map that loads (same dimension, no
    regions); a query on it is a status, not an exception."""
    from tango_planner.planning.session import plan

    m = build_map(planar3, replace(FAILING, max_failed_seeds=3), rng=3)
    assert len(m.regions) == 0
    save_map(m, tmp_path / "empty.tmap")
    back = load_map(tmp_path / "empty.tmap")
    assert len(back.regions) == 0 and back.graph.n_regions == 0
    assert back.graph.lower.shape == (0, planar3.dof)
    res = plan(back, [0.5, 1.2, 1.0], [-1.0, -1.4, -0.9])
    # the graph has nothing to offer: its status, or the RRT-Connect fallback's answer
    assert res.status in ("attach_failed", "start_unsafe", "goal_unsafe") or (
        res.fallback == "rrtconnect" and res.graph_status == "attach_failed")
