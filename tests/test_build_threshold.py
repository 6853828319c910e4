"""The build refuses ``tau_margin·τ ≥ 1`` (regions would have to certify at p ≥ 1) up front."""

from __future__ import annotations

import time

import pytest

from tango_planner.cli import main
from tango_planner.errors import ConfigError
from tango_planner.mapping import build_map
from tango_planner.mapping.build import check_build_threshold
from tango_planner.mapping.options import BuildOptions
from tango_planner.robots import get_robot


def test_threshold_above_one_names_values_and_fix():
    with pytest.raises(ConfigError) as exc:
        check_build_threshold(0.849, 1.5, 0.03)
    msg = str(exc.value)
    for needle in ("1.5·0.849", "1.27", "γ = 0.03", "p >= 1", "1.18", "--tau-margin", "--gamma"):
        assert needle in msg, (needle, msg)


def test_threshold_exactly_one_and_tau_one():
    with pytest.raises(ConfigError, match="= 1 >= 1"):
        check_build_threshold(0.5, 2.0, 1.0)
    with pytest.raises(ConfigError) as exc:  # τ = 1: no margin helps, the message says so
        check_build_threshold(1.0, 1.0, 1.0)
    assert "--tau-margin in" not in str(exc.value) and "--tau" in str(exc.value)


@pytest.mark.parametrize("tau, margin", [(0.849, 1.1), (0.58, 1.5), (0.0, 1.5), (0.999, 1.0)])
def test_admissible_thresholds_pass(tau, margin):
    check_build_threshold(tau, margin, 0.1)


def test_build_map_refuses_before_the_tt_cross():
    # planar3 at γ = 0.03: the 0.2 quantile of p is ≈ 0.85, so 1.5·τ ≈ 1.27 > 1
    t0 = time.perf_counter()
    with pytest.raises(ConfigError, match=r"tau_margin·τ = 1\.5·0\.8\d+ = 1\.2\d+ >= 1"):
        build_map(get_robot("planar3"), BuildOptions(gamma=0.03), rng=0)
    assert time.perf_counter() - t0 < 20.0  # refused at the start, not after growing regions
    with pytest.raises(ConfigError, match=r"1\.5·0\.7 = 1\.05"):
        build_map(get_robot("planar3"), BuildOptions(tau=0.7), rng=0)


def test_cli_build_exit_2_one_line(capsys, tmp_path):
    code = main(["build", "planar3", "--gamma", "0.03", "-o", str(tmp_path / "m.tmap"),
                 "--quiet"])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1 and "tau_margin" in err and "Traceback" not in err
    assert not (tmp_path / "m.tmap").exists()
