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
def test_reuse_tt_gives_the_same_map() -> None:
    from tango_planner.mapping.build import _TT_MEMO, build_map

    robot = get_robot("planar3")
    opts = BuildOptions(n_good=2000, n_bad=2000, n_seeds=50, n_obstacles=500, max_regions=8,
                        workers=1, bins=32, tt_max_sweeps=4)
    a = build_map(robot, opts, rng=3)
    _TT_MEMO.clear()
    b = build_map(robot, opts, rng=3, reuse_tt=True)
    assert len(_TT_MEMO) == 1
    c = build_map(robot, opts, rng=3, reuse_tt=True)  # from the memo
    for m in (b, c):
        assert len(m.tt_cores) == len(a.tt_cores)
        assert all(np.array_equal(x, y) for x, y in zip(m.tt_cores, a.tt_cores, strict=True))
        assert m.graph.n_regions == a.graph.n_regions
        assert all(np.array_equal(r.polytope.A, s.polytope.A)
                   for r, s in zip(m.regions, a.regions, strict=True))
    d = build_map(robot, opts, rng=4, reuse_tt=True)  # another seed: not reused
    assert not all(np.array_equal(x, y) for x, y in zip(d.tt_cores, a.tt_cores, strict=True))
