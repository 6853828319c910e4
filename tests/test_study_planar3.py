"""Planar 3-DoF study: singularity fractions vs brute force, TT vs dense, query rule, errors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tango_planner.errors import ConfigError, InputError
from tango_planner.metrics import DensityOptions, make_density, make_safe_set
from tango_planner.robots import get_robot
from tango_planner.studies.planar3 import (
    StudyOptions,
    choose_query,
    density_study,
    prepare_out_dir,
    singularity_stats,
    wilson_interval,
)
from tango_planner.tt import JointGrid
from tango_planner.viz.report import Section, html_image, html_table, write_html_report


@pytest.fixture(scope="module")
def robot():
    return get_robot("planar3")


@pytest.fixture(scope="module")
def safe_sets(robot):
    r = make_safe_set(make_density(robot, DensityOptions(metric="riemannian", gamma=1.0)))
    y = make_safe_set(make_density(robot, DensityOptions(metric="yoshikawa", gamma=0.1)))
    return r, y


def _brute_force(robot, q, safe_r, safe_y, threshold):
    """Per-configuration loop with numpy's SVD and the closed-form densities (README)."""
    n_near = n_r = n_y = 0
    smins = []
    dr, dy = safe_r.density, safe_y.density
    for qi in q:
        jac = robot.kinematics.jacobian(qi[None])[0]  # (2, 3)
        s = np.linalg.svd(jac, compute_uv=False)  # descending
        smin = float(s[-1])
        smins.append(smin)
        n_near += smin < threshold
        xi = sum((2.0 * math.log(max(si, 1e-150) / dr.sigma)) ** 2 for si in s)
        n_r += math.exp(-dr.gamma * xi) < safe_r.tau
        w = float(np.prod(s))
        p_y = min(1.0, w / dy.w_max) ** dy.gamma
        n_y += p_y < safe_y.tau
    return n_near, n_r, n_y, np.array(smins)


def test_singularity_fractions_match_brute_force(robot, safe_sets):
    rng = np.random.default_rng(3)
    uniform = rng.uniform(robot.lower, robot.upper, size=(1500, 3))
    # near the stretched-arm singularity q2 = q3 = 0 (σ_min → 0) and exactly on it
    near = np.column_stack([rng.uniform(-2, 2, 300), rng.normal(0, 0.05, 300),
                            rng.normal(0, 0.05, 300)])
    exact = np.array([[0.3, 0.0, 0.0]])
    q = np.vstack([uniform, near, exact])
    safe_r, safe_y = safe_sets
    thr = 0.25
    stats, smin = singularity_stats("mix", q, safe_r, safe_y, thr)
    n_near, n_r, n_y, smin_bf = _brute_force(robot, q, safe_r, safe_y, thr)
    # σ from the eigenvalues of J Jᵀ: ~1e-8 absolute round-off at an exact singularity
    np.testing.assert_allclose(smin, smin_bf, atol=1e-7)
    assert stats.n == q.shape[0]
    assert stats.n_near_singular == n_near
    assert stats.n_near_singular >= 250  # the constructed near-singular block is counted
    assert stats.frac_near_singular == pytest.approx(n_near / q.shape[0])
    assert stats.frac_below_tau_riemannian == pytest.approx(n_r / q.shape[0])
    assert stats.frac_below_tau_yoshikawa == pytest.approx(n_y / q.shape[0])
    assert stats.median_sigma_min == pytest.approx(float(np.median(smin_bf)))
    lo, hi = stats.near_singular_ci
    assert lo <= stats.frac_near_singular <= hi


def test_wilson_interval_known_values():
    z = 1.959963984540054
    lo, hi = wilson_interval(0, 10_000)
    assert lo == 0.0 and hi == pytest.approx(z * z / (10_000 + z * z))
    lo, hi = wilson_interval(50, 100)
    assert lo == pytest.approx(1 - hi) and 0.40 < lo < 0.41
    lo, hi = wilson_interval(100, 100)
    assert hi == 1.0 and lo == pytest.approx(100 / (100 + z * z))


def test_singularity_stats_errors(robot, safe_sets):
    safe_r, safe_y = safe_sets
    with pytest.raises(InputError, match="shape"):
        singularity_stats("x", np.zeros((0, 3)), safe_r, safe_y, 0.25)
    with pytest.raises(InputError, match="shape"):
        singularity_stats("x", np.zeros((4, 2)), safe_r, safe_y, 0.25)
    with pytest.raises(ConfigError, match="smin_threshold"):
        singularity_stats("x", np.zeros((4, 3)), safe_r, safe_y, 0.0)


@pytest.mark.parametrize("metric, gamma", [("riemannian", 1.0), ("yoshikawa", 0.1)])
def test_density_study_errors_against_dense(robot, metric, gamma):
    opts = StudyOptions(bins=16, n_draws=400, tt_rtol=1e-3)
    d = density_study(robot, metric, gamma, opts, rng=5)
    dens = make_density(robot, DensityOptions(metric=metric, gamma=gamma))
    grid = JointGrid.for_robot(robot, bins=16, reshape="paper")
    b = np.stack(np.meshgrid(*[np.arange(16)] * 3, indexing="ij"), -1).reshape(-1, 3)
    exact = dens(grid.bins_to_configs(b)).reshape(16, 16, 16)
    approx = d.tt.evaluate(grid.bins_to_multi(b)).reshape(16, 16, 16)
    ref = np.linalg.norm(approx - exact) / np.linalg.norm(exact)
    assert d.full_rel_error == pytest.approx(ref, rel=1e-9)
    assert d.full_max_abs_error == pytest.approx(np.abs(approx - exact).max(), rel=1e-9)
    np.testing.assert_allclose(d.exact_slice, exact[8], rtol=1e-12)
    np.testing.assert_allclose(d.tt_slice, approx[8], rtol=1e-12)
    assert d.slice_rel_error == pytest.approx(
        np.linalg.norm(approx[8] - exact[8]) / np.linalg.norm(exact[8]), rel=1e-9)
    assert d.q1_variation == pytest.approx(np.abs(exact - exact[8]).max(), abs=1e-15)
    assert d.q1_variation < 1e-9  # p does not depend on q1
    assert d.full_rel_error < 1e-2
    assert d.draws.shape == (400, 3)
    assert np.all(robot.within_limits(d.draws))
    # q1_slice is the centre of the middle bin; axes are bin centres
    np.testing.assert_allclose(d.q2_axis, grid.bins_to_configs(
        np.column_stack([np.zeros(16, int), np.arange(16), np.zeros(16, int)]))[:, 1])


def test_density_study_deterministic_and_rejects_wrong_robot(robot):
    opts = StudyOptions(bins=8, n_draws=50, full_grid_error=False)
    a = density_study(robot, "riemannian", 1.0, opts, rng=11)
    b = density_study(robot, "riemannian", 1.0, opts, rng=11)
    np.testing.assert_array_equal(a.draws, b.draws)
    assert a.full_rel_error is None and a.q1_variation is None
    with pytest.raises(InputError, match="3-DoF"):
        density_study(get_robot("panda4"), "riemannian", 1.0, opts, rng=0)


def test_riemannian_draws_avoid_singularities_more_than_yoshikawa(robot, safe_sets):
    """The paper's observation, at a coarse grid: fewer near-singular Riemannian TT draws."""
    opts = StudyOptions(bins=32, n_draws=3000, full_grid_error=False)
    safe_r, safe_y = safe_sets
    fr = singularity_stats("R", density_study(robot, "riemannian", 1.0, opts, rng=1).draws,
                           safe_r, safe_y, 0.25)[0]
    fy = singularity_stats("Y", density_study(robot, "yoshikawa", 0.1, opts, rng=1).draws,
                           safe_r, safe_y, 0.25)[0]
    assert fr.near_singular_ci[1] < fy.near_singular_ci[0]
    assert fr.frac_below_tau_riemannian < fy.frac_below_tau_riemannian


def test_choose_query_follows_its_rule(tiny_map):
    choice = choose_query(tiny_map, n_candidates=4, min_waypoints=3, rng=2)
    assert len(choice.candidates) == 4
    chosen = choice.candidates[choice.index]
    ok = [c for c in choice.candidates if c["status"] == "solved"]
    rich = [c for c in ok if c["n_waypoints"] >= 3]
    pool = rich or ok
    if pool:
        assert choice.result.success
        assert chosen["distance"] == max(c["distance"] for c in pool)
        if rich:
            assert choice.result.waypoints.shape[0] >= 3
    else:
        assert choice.index == 0 and not choice.result.success
    np.testing.assert_allclose(choice.result.start, chosen["start"])
    with pytest.raises(ConfigError):
        choose_query(tiny_map, n_candidates=0)


@pytest.mark.parametrize("kwargs, needle", [
    ({"bins": 2}, "bins"), ({"tt_rtol": 0.0}, "tt_rtol"), ({"n_draws": 0}, "n_draws"),
    ({"smin_threshold": -1.0}, "smin_threshold"), ({"n_timing_runs": 0}, "n_timing_runs"),
    ({"min_waypoints": 1}, "min_waypoints"), ({"tau_quantile": 1.0}, "tau_quantile"),
    ({"build": {}}, "BuildOptions"),
])
def test_study_option_errors(kwargs, needle):
    with pytest.raises(ConfigError, match=needle):
        StudyOptions(**kwargs)


def test_prepare_out_dir(tmp_path):
    nested = prepare_out_dir(tmp_path / "a" / "b")
    assert nested.is_dir() and not any(nested.iterdir())
    f = tmp_path / "file.txt"
    f.write_text("x")
    with pytest.raises(ConfigError, match="not a folder"):
        prepare_out_dir(f)
    with pytest.raises(ConfigError, match="cannot create"):
        prepare_out_dir(f / "sub")


def test_report_helpers_escape_and_validate(tmp_path):
    t = html_table(["a", "b"], [["<script>", 1.234567]])
    assert "&lt;script&gt;" in t and "<script>" not in t and "1.235" in t
    with pytest.raises(InputError, match="row 0"):
        html_table(["a", "b"], [[1]])
    bad = tmp_path / "x.png"
    bad.write_bytes(b"not a png")
    with pytest.raises(InputError, match="not a PNG"):
        html_image(bad)
    with pytest.raises(InputError, match="cannot be read"):
        html_image(tmp_path / "missing.png")
    with pytest.raises(InputError, match="does not exist"):
        write_html_report(tmp_path / "nope" / "r.html", "t", [])
    out = write_html_report(tmp_path / "r.html", "T & <b>", [Section("S", t, "s")])
    text = (tmp_path / "r.html").read_text()
    assert out.endswith("r.html") and "T &amp; &lt;b&gt;" in text and 'id="s"' in text
