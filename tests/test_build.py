"""The map build end to end on a tiny planar3 map: invariants, determinism, round trip, checks."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import TINY_OPTIONS
from tango_planner.errors import ConfigError
from tango_planner.mapping import BuildOptions, build_map, load_map, save_map
from tango_planner.mapping.cspace_map import map_payload
from tango_planner.robots import get_robot


def test_regions_inside_box_and_free_of_obstacle_points(tiny_map):
    m = tiny_map
    r = m.robot
    assert m.graph.n_regions >= 3
    for reg in m.regions:
        P, lo, hi = reg.polytope, reg.box_lower, reg.box_upper
        assert np.all(lo >= r.lower - 1e-9) and np.all(hi <= r.upper + 1e-9)
        assert not np.any(P.contains(m.obstacle_points, tol=0.0))
        for H in m.obstacle_hulls:  # no hull vertex inside a region
            assert not np.any(P.contains(H, tol=0.0))


def test_regions_contain_their_seeds_and_ellipsoids(tiny_map):
    for reg in tiny_map.regions:
        assert reg.polytope.contains(reg.seed)[0]
        assert reg.polytope.contains(reg.ellipsoid.d)[0]


def test_edges_only_between_intersecting_regions(tiny_map):
    g = tiny_map.graph
    assert g.n_edges >= 1
    for (i, j), c, rad in zip(g.edges, g.centers, g.radii, strict=True):
        assert rad > 0
        assert g.regions[i].contains(c)[0] and g.regions[j].contains(c)[0]
    # and no missed edge: pairs without an edge have (almost) no common interior
    have = {tuple(e) for e in g.edges.tolist()}
    for i in range(g.n_regions):
        for j in range(i + 1, g.n_regions):
            if (i, j) not in have:
                _, rad = g.regions[i].intersect(g.regions[j]).chebyshev()
                assert rad <= 1e-3 + 1e-9


def test_independent_brute_force_safety_check(tiny_map):
    """10⁴ uniform points per region, re-checked with the true metric: unsafe fraction small."""
    from tango_planner.regions.certify import sample_uniform

    rng = np.random.default_rng(11)
    worst = 0.0
    strict = tiny_map.build_safe_set
    for reg in tiny_map.regions:
        x = sample_uniform(reg.polytope, 10_000, rng, box=(reg.box_lower, reg.box_upper))
        worst = max(worst, 1.0 - float(np.mean(strict(x))))
        assert np.all(tiny_map.safe_set.density.robot.within_limits(x))
    # certified: unsafe fraction <= 1 % at 95 % confidence per region; allow sampling slack
    assert worst <= 0.03, f"worst measured unsafe fraction {worst:.4f}"


def test_coverage_recorded(tiny_map):
    cov = tiny_map.report.coverage
    assert 0.5 < cov.coverage <= 1.0
    assert cov.coverage_best_half >= cov.coverage - 0.05


@pytest.mark.parametrize("points", ["own", "shared"])
def test_byte_identical_for_any_worker_count(tmp_path, points):
    # with shared refinement points too: they are handed on in seed order, per round
    robot = get_robot("planar3")
    opts = BuildOptions(bins=32, n_good=2000, n_bad=2000, n_seeds=50, n_obstacles=1000,
                        max_regions=12, refinement_points=points)
    paths = []
    for workers in (1, 2):
        from dataclasses import replace

        m = build_map(robot, replace(opts, workers=workers), rng=3)
        assert m.options.refinement_points == points
        paths.append(tmp_path / f"w{workers}.tmap")
        save_map(m, paths[-1])
    assert paths[0].read_bytes() == paths[1].read_bytes()


def test_round_trip_equal(tiny_map, tiny_map_path, tmp_path):
    again = tmp_path / "again.tmap"
    save_map(tiny_map, again)
    assert again.read_bytes() == tiny_map_path.read_bytes()
    m2 = load_map(again)
    meta1, arr1 = map_payload(tiny_map)
    meta2, arr2 = map_payload(m2)
    assert meta1 == meta2
    assert arr1.keys() == arr2.keys()
    for k in arr1:
        np.testing.assert_array_equal(arr1[k], arr2[k])
    assert m2.info()["n_regions"] == tiny_map.graph.n_regions


def test_info_has_contract_fields(tiny_map):
    info = tiny_map.info()
    for key in ("robot", "dof", "joint_names", "lower", "upper", "locked", "tcp_frame", "metric",
                "gamma", "sigma", "tau", "bins", "reshape", "tt_params", "n_regions", "n_edges",
                "seed", "versions"):
        assert key in info, key
    assert info["seed"] == 7 and info["bins"] == TINY_OPTIONS.bins


@pytest.mark.parametrize("kwargs, needle", [
    ({"bins": 1}, "bins"), ({"tau": 2.0}, "tau"), ({"tau_quantile": 0.0}, "tau_quantile"),
    ({"epsilon": 0.0}, "epsilon"), ({"workers": 0}, "workers"), ({"n_seeds": 0}, "n_seeds"),
    ({"tau_margin": 0.5}, "tau_margin"), ({"seeding": "random"}, "seeding"),
    ({"sampler": "sobol"}, "sampler"),
])
def test_option_errors(kwargs, needle):
    with pytest.raises(ConfigError, match=needle):
        BuildOptions(**kwargs)


def test_bins_that_do_not_factor_raise_config_error():
    with pytest.raises(ConfigError):
        build_map(get_robot("planar3"), BuildOptions(bins=33, reshape="binary"), rng=0)
