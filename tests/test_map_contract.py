"""The typed map contract: round trip of every typed field, invariants, format version 2."""

from __future__ import annotations

import dataclasses
import json
import zipfile

import numpy as np
import pytest

from tango_planner.cli import main
from tango_planner.errors import MapFormatError
from tango_planner.io.mapfile import manifest_checksum
from tango_planner.mapping import BuildReport, load_map, save_map
from tango_planner.mapping.options import BuildOptions
from tango_planner.regions.iris import Region
from tango_planner.regions.polytope import Polytope


def _assert_regions_equal(a: tuple[Region, ...], b: tuple[Region, ...], timings: bool) -> None:
    assert len(a) == len(b)
    for ra, rb in zip(a, b, strict=True):
        for name in ("seed", "box_lower", "box_upper"):
            np.testing.assert_array_equal(getattr(ra, name), getattr(rb, name))
        np.testing.assert_array_equal(ra.polytope.A, rb.polytope.A)
        np.testing.assert_array_equal(ra.polytope.b, rb.polytope.b)
        np.testing.assert_array_equal(ra.ellipsoid.C, rb.ellipsoid.C)
        np.testing.assert_array_equal(ra.ellipsoid.d, rb.ellipsoid.d)
        assert (ra.seed_index, ra.n_iterations) == (rb.seed_index, rb.n_iterations)
        assert ra.certificate == rb.certificate
        if timings:
            assert (ra.iris_time_s, ra.certify_time_s) == (rb.iris_time_s, rb.certify_time_s)


def test_typed_fields_survive_save_and_load(tiny_map, tmp_path):
    m = tiny_map
    path = tmp_path / "again.tmap"
    save_map(m, path)
    m2 = load_map(path)
    assert m2.options == m.options and isinstance(m2.options, BuildOptions)
    assert m2.tau_build == m.tau_build and m.tau_build >= m.safe_set.tau
    assert m2.report == m.report and isinstance(m2.report, BuildReport)
    assert m2.report.timings_s == {}  # timings are volatile: not stored by default
    _assert_regions_equal(m.regions, m2.regions, timings=False)
    np.testing.assert_array_equal(m2.graph.edges, m.graph.edges)
    np.testing.assert_array_equal(m2.graph.centers, m.graph.centers)
    assert m2.graph.min_radius == m.options.min_edge_radius
    assert all(P is r.polytope for P, r in zip(m2.graph.regions, m2.regions, strict=True))


def test_fresh_build_round_trip_with_timings(tmp_path):
    from conftest import TINY_OPTIONS
    from tango_planner.mapping import build_map
    from tango_planner.robots import get_robot

    opts = dataclasses.replace(TINY_OPTIONS, max_regions=6, n_seeds=30, workers=1)
    m = build_map(get_robot("planar3"), opts, rng=2)
    assert m.report.timings_s["total"] > 0
    path = tmp_path / "t.tmap"
    save_map(m, path, include_timings=True)
    m2 = load_map(path)
    assert m2.report == m.report and m2.options == m.options  # workers kept with timings
    _assert_regions_equal(m.regions, m2.regions, timings=True)
    save_map(m, path)
    m3 = load_map(path)
    assert m3.report == m.report.without_timings()
    assert m3.options == dataclasses.replace(m.options, workers=BuildOptions().workers)


def test_info_keeps_design_keys(tiny_map):
    info = tiny_map.info()
    for key in ("robot", "dof", "joint_names", "lower", "upper", "locked", "tcp_frame", "metric",
                "gamma", "sigma", "tau", "bins", "reshape", "tt_params", "n_regions", "n_edges",
                "seed", "versions", "tau_build", "certificate", "provenance"):
        assert key in info, key
    prov = info["provenance"]
    assert prov["options"] == {k: v for k, v in tiny_map.options.to_dict().items()
                               if k != "workers"}  # not stored without timings
    assert prov["coverage"]["coverage"] == tiny_map.report.coverage.coverage
    assert info["certificate"]["max_upper_bound"] <= info["certificate"]["epsilon"]
    json.dumps(info, allow_nan=False)


@pytest.mark.parametrize("change, needle", [
    (lambda m: {"tau_build": 0.5 * m.safe_set.tau}, "tau_build"),
    (lambda m: {"options": dataclasses.replace(m.options, epsilon=0.2)}, "certified at"),
    (lambda m: {"options": dataclasses.replace(m.options, min_edge_radius=0.5)}, "min_radius"),
    (lambda m: {"options": dataclasses.replace(m.options, gamma=None)}, "not resolved"),
    (lambda m: {"options": dataclasses.replace(m.options, metric="yoshikawa")}, "metric"),
    (lambda m: {"regions": m.regions[:-1]}, "regions are not"),
    (lambda m: {"regions": (dataclasses.replace(
        m.regions[0], polytope=Polytope.from_box([0, 0], [1, 1])), *m.regions[1:])},
     "dimensions"),
    (lambda m: {"regions": (dataclasses.replace(m.regions[0], certificate=None),
                            *m.regions[1:])}, "not certified"),
    (lambda m: {"obstacle_points": np.zeros((2, 2))}, "obstacle points"),
    (lambda m: {"graph": m.graph.drop_region(0)}, "dropped"),
])
def test_invariants_checked_on_construction(tiny_map, change, needle):
    with pytest.raises(MapFormatError, match=needle):
        dataclasses.replace(tiny_map, **change(tiny_map))


def _with_manifest(src, dst, edit) -> None:
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for info in zin.infolist():
            data = zin.read(info.filename)
            if info.filename == "manifest.json":
                man = json.loads(data)
                edit(man)
                # a deliberate edit: recompute the manifest checksum so that validation is tested
                man["manifest_sha256"] = manifest_checksum(man)
                data = json.dumps(man).encode()
            zout.writestr(info, data)


def test_version_1_map_is_refused_with_rebuild_hint(tiny_map_path, tmp_path, capsys):
    old = tmp_path / "v1.tmap"
    _with_manifest(tiny_map_path, old, lambda man: man.update(version=1))
    with pytest.raises(MapFormatError, match=r"version 1.*rebuild the map with 'tango build'"):
        load_map(old)
    assert main(["info", str(old)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "tango build" in err and "Traceback" not in err


def test_inconsistent_report_is_a_map_format_error(tiny_map_path, tmp_path):
    bad = tmp_path / "bad.tmap"
    _with_manifest(tiny_map_path, bad, lambda man: man["meta"]["report"]["coverage"].pop(
        "coverage"))
    with pytest.raises(MapFormatError, match="coverage"):
        load_map(bad)
    good = load_map(tiny_map_path).report.to_dict()
    with pytest.raises(MapFormatError, match="extra"):
        BuildReport.from_dict({**good, "extra": 1})
    with pytest.raises(MapFormatError, match="unknown keys"):
        BuildReport.from_dict({**good, "tt": {**good["tt"], "rank": 3}})
    assert BuildReport.from_dict(good) == load_map(tiny_map_path).report


def test_unknown_build_option_is_a_map_format_error(tiny_map_path, tmp_path):
    bad = tmp_path / "opt.tmap"
    _with_manifest(tiny_map_path, bad, lambda man: man["meta"]["options"].update(colour=1))
    with pytest.raises(MapFormatError, match="colour"):
        load_map(bad)
