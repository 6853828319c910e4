"""Extra uniform draws for scenes (BuildOptions.world_draws) and the world-masked TT density."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.errors import ConfigError
from tango_planner.mapping.options import BuildOptions
from tango_planner.metrics.density import DensityOptions, make_density
from tango_planner.metrics.safety import make_safe_set
from tango_planner.robots import get_robot
from tango_planner.sampling.draws import DrawOptions, add_uniform_draws, classify_draws


def test_add_uniform_draws_adds_colliding_and_safe() -> None:
    robot = get_robot("panda4")
    safe = make_safe_set(make_density(robot, DensityOptions(metric="riemannian", gamma=0.1)),
                         n_samples=5000)
    rng = np.random.default_rng(0)
    good = rng.uniform(robot.lower, robot.upper, size=(400, 4))
    bad = rng.uniform(robot.lower, robot.upper, size=(400, 4))
    draws = classify_draws(good, bad, safe, DrawOptions(n_good=400, n_bad=400, n_seeds=20,
                                                       n_obstacles=50), rng=1)
    extra = rng.uniform(robot.lower, robot.upper, size=(1500, 4))
    rep = safe.classify(extra)
    assert rep.collides.sum() > 0  # ≈ 5 % of uniform panda4 samples self-collide
    out = add_uniform_draws(draws, extra, safe)
    n_coll = int(rep.collides.sum())
    assert out.obstacle_points.shape[0] == draws.obstacle_points.shape[0] + n_coll
    assert np.array_equal(out.obstacle_points[-n_coll:], extra[rep.collides])
    assert out.n_colliding == draws.n_colliding + n_coll
    assert out.safe_points.shape[0] == draws.safe_points.shape[0] + int(rep.safe.sum())
    assert np.all(np.diff(out.safe_p) <= 0)  # still best first
    assert np.array_equal(out.seeds, draws.seeds)
    assert np.all(safe(out.safe_points))


def test_world_options_checked() -> None:
    with pytest.raises(ConfigError, match="tt_world"):
        BuildOptions(tt_world="smooth")  # type: ignore[arg-type]
    with pytest.raises(ConfigError, match="world_draws"):
        BuildOptions(world_draws=-1)
    assert BuildOptions(world_draws=1000).world_draws == 1000


@pytest.mark.filterwarnings("ignore::tango_planner.errors.ConvergenceWarning")
def test_prebuilt_tt_gives_the_same_map() -> None:
    from dataclasses import replace

    from tango_planner.mapping.build import PrebuiltTT, build_map, build_tt
    from tango_planner.scenes import Box, Pose, Scene

    robot = get_robot("planar3")
    opts = BuildOptions(n_good=2000, n_bad=2000, n_seeds=50, n_obstacles=500, max_regions=8,
                        workers=1, bins=32, tt_max_sweeps=4)
    a = build_map(robot, opts, rng=3)
    pre = build_tt(robot, opts, rng=3)
    assert pre.fits(robot, opts, rng=3) and pre.time_s > 0
    from_map = PrebuiltTT.from_map(a)
    assert from_map.inputs == pre.inputs
    b = build_map(robot, opts, rng=3, tt=pre)
    c = build_map(robot, opts, rng=3, tt=from_map)
    for m in (b, c):
        assert len(m.tt_cores) == len(a.tt_cores)
        assert all(np.array_equal(x, y) for x, y in zip(m.tt_cores, a.tt_cores, strict=True))
        assert m.report.tt == a.report.tt
        assert m.graph.n_regions == a.graph.n_regions
        assert all(np.array_equal(r.polytope.A, s.polytope.A)
                   for r, s in zip(m.regions, a.regions, strict=True))
    # another seed, density or TT option: refused, the message names what differs
    assert pre.mismatch(robot, opts, rng=4) == ["seed"]
    with pytest.raises(ConfigError, match=r"\(seed differ\)"):
        build_map(robot, opts, rng=4, tt=pre)
    with pytest.raises(ConfigError, match=r"density differ"):
        build_map(robot, replace(opts, gamma=2.0), rng=3, tt=pre)
    with pytest.raises(ConfigError, match=r"tt options differ"):
        build_map(robot, replace(opts, tt_rtol=1e-2), rng=3, tt=pre)
    with pytest.raises(ConfigError, match=r"robot, density, grid"):
        build_map(get_robot("panda4"), opts, rng=3, tt=pre)
    # the scene is not an input of p, except when it is compressed with it
    panda = get_robot("panda4")
    popts = BuildOptions(n_good=500, n_bad=500, n_seeds=20, n_obstacles=200, max_regions=2,
                         workers=1, bins=16, tt_max_sweeps=2)
    shelf = panda.with_scene(Scene((Box("b", pose=Pose([0.5, 0.0, 0.3]),
                                        size=[0.1, 0.1, 0.1]),)))
    assert build_tt(panda, popts, rng=1).fits(shelf, popts, rng=1)
    masked = replace(popts, tt_world="indicator")
    assert build_tt(shelf, masked, rng=1).mismatch(panda.with_scene(Scene()), masked,
                                                   rng=1) == ["robot"]
    with pytest.raises(ConfigError, match="no integer build seed"):
        PrebuiltTT.from_map(build_map(robot, opts, rng=np.random.default_rng(0)))
