"""`tango bench mbm` / `iriszo`: options, error paths, re-check, PDF comparison, report."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.bench.mbm import (
    BenchMbmOptions,
    parse_build_options,
    pdf_comparison,
    recheck_path,
    to_markdown,
)
from tango_planner.cli import main
from tango_planner.errors import ConfigError, InputError


@pytest.mark.parametrize("kw", [{"planners": ("tango", "fmt")}, {"planners": ()},
                                {"protocols": ("batch",)}, {"problems": 0},
                                {"recheck": 0.01}, {"tau_quantile": 1.0},
                                {"time_limit": float("nan")}])
def test_options_checked(kw: dict[str, object]) -> None:
    with pytest.raises(ConfigError):
        BenchMbmOptions(**kw)  # type: ignore[arg-type]


def testparse_build_options() -> None:
    assert parse_build_options(["world-draws=2000", "tt_world=indicator"], 40) == {
        "world_draws": 2000, "tt_world": "indicator", "max_regions": 40}
    with pytest.raises(InputError):
        parse_build_options(["world_draws"], None)


@pytest.mark.parametrize("argv", [["bench", "mbm", "/nonexistent/mbm", "--quiet"],
                                  ["bench", "mbm", "/nonexistent/mbm", "--recheck", "0.02"],
                                  ["bench", "iriszo", "/nonexistent/scene.yaml", "--regions",
                                   "0"]])
def test_cli_bad_input_is_one_line(argv: list[str], tmp_path, capsys) -> None:
    capsys.readouterr()
    code = main([*argv, "--out", str(tmp_path / "o")])
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err


def test_recheck_finds_a_collision_between_coarse_samples() -> None:
    from tango_planner.metrics.density import DensityOptions, make_density
    from tango_planner.metrics.safety import make_safe_set
    from tango_planner.robots import get_robot

    robot = get_robot("panda4")
    safe = make_safe_set(make_density(robot, DensityOptions(metric="riemannian", gamma=0.1)),
                         tau=1e-6)
    rng = np.random.default_rng(5)
    q = rng.uniform(robot.lower, robot.upper, size=(4000, 4))
    bad = q[robot.in_collision(q)][0]
    good = q[~robot.in_collision(q) & safe(q)][:1]
    free, ok = recheck_path(np.stack([good[0], bad]), robot, safe, 0.005)
    assert not free and not ok
    free, ok = recheck_path(good, robot, safe, 0.005)
    assert free and ok


def _rec(problem: str, planner: str, pdf: float, success: bool = True) -> dict[str, object]:
    return {"protocol": "multi", "scenario": "s", "problem": problem, "planner": planner,
            "success": success, "status": "solved", "plan_time_s": 0.1, "path_length": 1.0,
            "duration_s": 2.0, "pdf_score": pdf, "n_waypoints": 3, "collision_free": True,
            "safe": True, "endpoint_p": 0.5, "build_time_s": None, "warm": True}


def test_pdf_comparison_and_report() -> None:
    recs = [_rec("a", "tango", 0.5), _rec("a", "rrtconnect", 0.3),
            _rec("b", "tango", 0.4), _rec("b", "rrtconnect", 0.4),
            _rec("c", "tango", 0.2), _rec("c", "rrtconnect", 0.3),
            _rec("d", "tango", 0.9), _rec("d", "rrtconnect", 0.1, success=False)]
    c = pdf_comparison(recs, "tango", "rrtconnect", "multi")
    assert c == {"wins": 1, "losses": 1, "ties": 1, "non_tied": 2}
    res = {"setup": {"fingers_m": 0.04, "tau": 0.15, "tau_quantile": 0.05,
                     "tau_at_quantile_0.2": 0.39},
           "usability": {"s": {"own_scene": {"usable": 4, "outside_limits": 1,
                                             "self_collision": 0, "world_collision": 2,
                                             "low_density": 1, "low_density_any": 1},
                               "own_scene_usable_at_tau_0.2": 2}},
           "maps": {"multi/s": {"n_regions": 5, "n_edges": 4, "coverage": 0.5,
                                "safe_fraction": 0.6, "tau": 0.15, "build_time_s": 12.0,
                                "cached": False},
                    "single/s/0002": {"n_regions": 6, "n_edges": 5, "coverage": 0.4,
                                      "safe_fraction": 0.6, "tau": 0.15, "build_time_s": 20.0,
                                      "build_cpu_s": 31.5, "failed_seeds": 3,
                                      "failed_seed_reasons": {"uncertified": 2, "failed": 1},
                                      "region_stop_reason": "max_regions", "cached": False}},
           "records": recs, "wall_time_s": 3.0}
    md = to_markdown(res)
    assert "| s | 8 | 4 | 1 | 0 | 2 | 1 | 2 |" in md
    assert "| s | TANGO | 4/4 |" in md and "| s | RRTConnect | 3/4 |" in md
    assert "TANGO higher on 1 of 2 non-tied (50 %), 1 ties" in md
    # maps of an older result (no CPU time, no failed seeds) and of this one
    assert "| multi/s | 5 | 4 | 50.0 % | 60.0 % | 0.15 | 12 | – | – | – | False |" in md
    assert ("| single/s/0002 | 6 | 5 | 40.0 % | 60.0 % | 0.15 | 20 | 31.5 | "
            "3 (2 uncertified, 1 failed) | max_regions | False |") in md


@pytest.mark.filterwarnings("ignore::tango_planner.errors.ConvergenceWarning")
def test_maps_of_several_scenes_share_one_tt_cross() -> None:
    """The scene benchmark runs the TT-cross once per robot, options and seed: same maps."""
    from tango_planner.bench.mbm import cached_map
    from tango_planner.mapping.build import build_map
    from tango_planner.mapping.options import BuildOptions
    from tango_planner.robots import get_robot
    from tango_planner.scenes import Box, Pose, Scene

    panda = get_robot("panda4")
    opts = BuildOptions(bins=32, n_good=6000, n_bad=6000, n_seeds=4, n_obstacles=6000,
                        seeding="paper", epsilon=0.05, max_refinements=1, workers=1)
    a = panda.with_scene(Scene((Box("a", pose=Pose([0.5, 0.0, 0.3]), size=[0.1, 0.1, 0.1]),)))
    b = panda.with_scene(Scene((Box("b", pose=Pose([1.5, 1.5, 1.5]), size=[0.2, 0.1, 0.1]),)))
    slot: list = []
    ma, _, cached, cpu = cached_map(a, opts, 2, None, "a", False, slot)
    assert not cached and cpu is not None and cpu > 0
    assert len(slot) == 1 and ma.report.timings_s["TT-cross"] > 0
    first = slot[0]
    mb, _, _, _ = cached_map(b, opts, 2, None, "b", False, slot)
    assert slot[0] is first  # reused, not run again
    ref = build_map(b, opts, rng=2)
    assert all(np.array_equal(x, y) for x, y in zip(mb.tt_cores, ref.tt_cores, strict=True))
    assert mb.report.tt == ref.report.tt and len(mb.regions) == len(ref.regions) >= 1
    assert all(np.allclose(r.polytope.A, s.polytope.A)
               for r, s in zip(mb.regions, ref.regions, strict=True))
    assert not first.fits(b, opts, rng=5)  # another seed: cached_map runs a new TT-cross


def test_run_and_report_writes_partial_and_final_results(tmp_path, capsys):
    """The one run-and-write wrapper of the MBM protocols: results.json / results.md after each
    partial result and at the end, the report printed, the map cache under --out."""
    import argparse
    import json

    from tango_planner.bench.mbm_common import run_and_report

    seen = {}

    def runner(root, *, cache_dir, on_partial):
        seen.update(root=root, cache_dir=cache_dir)
        on_partial({"rows": [1]})
        assert json.loads((tmp_path / "results.json").read_text())["rows"] == [1]
        return {"rows": [1, 2]}

    args = argparse.Namespace(out=str(tmp_path), no_cache=False, json=False, dir="DIR")
    assert run_and_report(args, "unused", runner, lambda obj, **kw: f"rows {obj['rows']}") == 0
    assert seen == {"root": "DIR", "cache_dir": str(tmp_path / "maps")}
    assert json.loads((tmp_path / "results.json").read_text())["rows"] == [1, 2]
    assert (tmp_path / "results.md").read_text() == "rows [1, 2]\n"
    assert "rows [1, 2]" in capsys.readouterr().out
