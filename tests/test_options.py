"""BuildOptions nested by stage: flat convenience, per-robot resolution, stored form, CLI flags."""

from __future__ import annotations

import dataclasses
import re
from dataclasses import replace

import pytest

from tango_planner.cli import build_parser
from tango_planner.cli.build import options_from_args
from tango_planner.errors import ConfigError, MapFormatError
from tango_planner.mapping.cspace_map import _load_options
from tango_planner.mapping.options import FLAT, OPTION_STAGES, ROBOT_FIELDS, BuildOptions
from tango_planner.mapping.validate import RecomputeCache
from tango_planner.regions.certify import CertificateOptions
from tango_planner.regions.iris import IrisOptions
from tango_planner.robots.defaults import PANDA7_DEFAULTS, PANDA_DEFAULTS, PLANAR_DEFAULTS

#: The ``tango build`` option flags of the release before the nesting (a user contract).
OLD_FLAGS = (
    "metric gamma sigma tau tau-quantile tau-margin bins reshape tt-rtol tt-max-rank "
    "tt-drop-joints tt-max-sweeps sampler n-good n-bad n-seeds n-obstacles obstacle-selection "
    "world-draws tt-world obstacle-safe-samples cluster-k max-hull-safe-fraction hull-form "
    "seeding max-regions coverage-stall max-failed-seeds seed-chunk seed-separation "
    "iris-iterations epsilon delta max-refinements refine-samples refinement-points "
    "prune-covered-fraction min-edge-radius workers").split()


def _walk(obj, prefix=""):
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        yield prefix + f.name, f
        if dataclasses.is_dataclass(value):
            yield from _walk(value, prefix + f.name + ".")


def test_flat_names_set_and_read_the_nested_fields():
    o = BuildOptions(n_good=2000, epsilon=0.02, tt_max_rank=32, seeding="paper", workers=1)
    assert o.draws.n_good == o.n_good == 2000
    assert o.iris.certificate.epsilon == o.epsilon == 0.02
    assert o.tt.cross.max_rank == o.tt_max_rank == 32
    assert o.growth.mode == o.seeding == "paper"
    assert o.iris.n_workers == o.workers == 1  # one worker count
    assert not {"n_good", "tt_max_rank"} & o.robot_defaulted
    assert set(o.to_dict()) == set(FLAT)
    with pytest.raises(ConfigError, match="unknown build options"):
        BuildOptions(n_goods=3)
    with pytest.raises(AttributeError):
        _ = o.n_goods


@pytest.mark.parametrize(("robot", "defaults"), [("planar3", PLANAR_DEFAULTS),
                                                  ("panda4", PANDA_DEFAULTS),
                                                  ("panda7", PANDA7_DEFAULTS)])
def test_resolved_fills_every_per_robot_field_from_the_robot_defaults(robot, defaults):
    r = BuildOptions().resolved(robot)
    want = defaults.build_fields("riemannian")
    assert {k: getattr(r, k) for k in ROBOT_FIELDS} == want
    assert r.robot_defaulted == frozenset()
    assert r.growth.max_failed_seeds == 2 * want["max_regions"]
    assert r.density.gamma == want["gamma"] and r.tt.cross.max_rank == want["tt_max_rank"]
    assert r.resolved(robot) == r  # resolving twice changes nothing


def test_given_values_win_over_the_robot_defaults():
    r = BuildOptions(tt_max_rank=32, max_refinements=2).resolved("panda7")
    assert r.tt.cross.max_rank == 32 and r.iris.certificate.max_refinements == 2
    assert r.iris.certificate.refine_samples == 3000  # not given: panda7's
    # dataclasses.replace with a flat name counts as given too
    r2 = replace(BuildOptions(), gamma=2.0).resolved("planar3")
    assert r2.density.gamma == 2.0
    # a stage struct given is taken as it is (its fields are not the robot's)
    s = BuildOptions(iris=IrisOptions(certificate=CertificateOptions(max_refinements=2)))
    rs = s.resolved("panda7")
    assert rs.iris.certificate.max_refinements == 2 and rs.iris.certificate.refine_samples == 0
    assert rs.draws.n_good == PANDA7_DEFAULTS.n_good  # other stages still per robot


def test_flat_errors_name_the_flat_option():
    with pytest.raises(ConfigError, match="hull_form"):
        BuildOptions(hull_form="facet")
    with pytest.raises(ConfigError, match=r"n_good must be a finite number in \[1, 5000000\]"):
        BuildOptions(n_good=0)
    with pytest.raises(ConfigError, match=r"needs .* uniform samples per region certificate"):
        BuildOptions(epsilon=1e-7)


def test_every_stage_field_has_a_one_line_help():
    base = BuildOptions()
    for stage in OPTION_STAGES:
        for path, f in _walk(getattr(base, stage), stage + "."):
            text = f.metadata.get("help", "")
            assert text and "\n" not in text, path


def test_stored_nested_form_reads_back_equal_and_so_does_the_flat_form():
    r = BuildOptions(n_good=2000, coverage_stall=0.01).resolved("panda4")
    nested = r.to_nested()
    assert set(nested) == set(OPTION_STAGES) | {"workers"}
    assert _load_options(nested) == r
    flat = r.to_dict()  # format version 2 stored the flat view
    assert _load_options(flat) == r
    # a field missing in a stage reads as that struct's default (the rule for added fields)
    del nested["iris"]["certificate"]["bisection_steps"]
    assert _load_options(nested) == r
    # bisection_points was added later: a map without it was built with "all"
    del nested["iris"]["certificate"]["bisection_points"]
    assert _load_options(nested) == r and r.bisection_points == "all"
    del flat["bisection_points"]
    assert _load_options(flat) == r
    nested["prune"]["n_sample"] = 3
    with pytest.raises(MapFormatError, match=r"prune with unknown keys \['n_sample'\]"):
        _load_options(nested)


def _build_args(*extra):
    return build_parser().parse_args(["build", "planar3", "-o", "x.tmap", *extra])


def test_cli_flags_keep_their_names_and_parse_into_the_options():
    parser = build_parser()
    sub = next(a for a in parser._subparsers._group_actions[0].choices.values()
               if a.prog.endswith("build"))
    flags = {s[2:] for a in sub._actions for s in a.option_strings if s.startswith("--")}
    assert set(OLD_FLAGS) <= flags and "build-option" in flags
    assert options_from_args(_build_args()) == BuildOptions()
    o = options_from_args(_build_args("--n-good", "100", "--tau-quantile", "0.3",
                                      "--build-option", "iris.certificate.bisection_steps=4",
                                      "--build-option", "tt.cross.max_evals=none"))
    assert o.draws.n_good == 100 and o.safety.tau_quantile == 0.3
    assert o.iris.certificate.bisection_steps == 4 and o.tt.cross.max_evals is None
    assert "n_good" not in o.robot_defaulted and "max_refinements" in o.robot_defaulted
    with pytest.raises(ConfigError, match=r"no build option 'iris\.certificate\.nope'"):
        options_from_args(_build_args("--build-option", "iris.certificate.nope=1"))
    with pytest.raises(ConfigError, match="expected PATH=VALUE"):
        options_from_args(_build_args("--build-option", "iris.margin"))


def test_cli_help_shows_each_default_once():
    parser = build_parser()
    sub = next(a for a in parser._subparsers._group_actions[0].choices.values()
               if a.prog.endswith("build"))
    for action in sub._actions:
        text = action.help or ""
        name = action.dest
        if name in ROBOT_FIELDS:
            assert text.count("per robot:") == 1 and "(default" not in text, name
        else:
            assert text.count("default") <= 1, (name, text)
    helps = {a.dest: a.help for a in sub._actions}
    assert re.search(r"\(per robot: planar 15000, panda4 50000, panda7 50000\)$",
                     helps["n_good"])
    assert helps["tt_rtol"].endswith("(default: 0.001)")


def test_recompute_cache_is_bounded_and_least_recently_used():
    cache = RecomputeCache(maxsize=2)
    calls = []

    def value(k):
        return lambda: calls.append(k) or float(k)

    assert cache.get(("a",), value(1)) == 1.0
    cache.get(("b",), value(2))
    cache.get(("a",), value(1))  # hit: "a" becomes the most recent
    cache.get(("c",), value(3))  # evicts "b"
    assert len(cache) == 2 and calls == [1, 2, 3]
    cache.get(("b",), value(2))
    assert calls == [1, 2, 3, 2]
    cache.clear()
    assert len(cache) == 0
    with pytest.raises(ValueError, match="maxsize"):
        RecomputeCache(maxsize=0)


def test_query_local_regions_use_the_maps_iris_options(tiny_map):
    from tango_planner.planning.plan import QUERY_MAX_REFINEMENTS, PlanningWorkspace

    ws = PlanningWorkspace(tiny_map)
    iris = tiny_map.options.iris
    cert = iris.certificate
    # the map's options, one worker, and at most QUERY_MAX_REFINEMENTS refinements at the same
    # epsilon and delta
    want = replace(cert, max_refinements=min(cert.max_refinements, QUERY_MAX_REFINEMENTS))
    assert ws.iris_options == replace(iris, n_workers=1, certificate=want)
    got = ws.iris_options.certificate
    assert (got.epsilon, got.delta) == (cert.epsilon, cert.delta)
    assert got.max_refinements <= QUERY_MAX_REFINEMENTS
    assert got.test_delta == pytest.approx(cert.delta / (got.max_refinements + 1), rel=1e-12)


def test_format_2_map_of_the_previous_commit_loads_and_plans_as_its_format_3_copy(tmp_path):
    """tests/data/planar3-v2-d62a269.tmap: ``tango build planar3 --seed 0`` at commit d62a269
    (format 2, flat options). It reads with the options a build now resolves, and a format-3
    copy of it plans the same pairs to the same waypoints and cost."""
    from pathlib import Path

    import numpy as np

    from tango_planner.mapping import load_map, save_map
    from tango_planner.planning import Planner

    m2 = load_map(Path(__file__).resolve().parent / "data" / "planar3-v2-d62a269.tmap")
    assert m2.options == BuildOptions().resolved("planar3")
    save_map(m2, tmp_path / "v3.tmap")
    m3 = load_map(tmp_path / "v3.tmap")
    assert m3.options == m2.options
    for i, j in ((0, -1), (1, len(m2.regions) // 2)):
        a = Planner(m2).plan(m2.regions[i].seed, m2.regions[j].seed)
        b = Planner(m3).plan(m2.regions[i].seed, m2.regions[j].seed)
        assert a.status == b.status and a.cost == b.cost
        assert np.array_equal(a.waypoints, b.waypoints)
