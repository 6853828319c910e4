"""7-D reshapes (mixed-radix ``paper``, ``binary``) against a dense C-order ground truth on
tiny grids, ``mode_joints``, and TT-cross over the joints a function depends on, extended by
identity cores (exact against the dense tensor; the invariance check rejects a function that
depends on a dropped joint; reshapes that mix joints are rejected)."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.errors import ConfigError
from tango_planner.tt import CrossOptions, JointGrid, cross_approximate
from tango_planner.tt.structure import (
    cross_approximate_invariant,
    extend_with_identity,
    find_invariant_joints,
    reduced_grid,
)
from tango_planner.tt.tensor_train import TensorTrain

LO, HI = -np.ones(7), np.ones(7)


def _all_bins(bins: int, dof: int) -> np.ndarray:
    return np.indices((bins,) * dof).reshape(dof, -1).T


@pytest.mark.parametrize(("bins", "reshape", "shape"), [
    (8, "paper", (4,) * 10 + (2,)),   # 8^7 = 2^21 = 4^10 · 2 (mixed radix)
    (4, "paper", (4,) * 7),
    (4, "binary", (2,) * 14),
    (4, "interleaved", (2,) * 14),
])
def test_7d_reshapes_match_dense_c_order(bins: int, reshape: str, shape: tuple[int, ...]) -> None:
    g = JointGrid(LO, HI, bins, reshape)  # type: ignore[arg-type]
    assert g.shape == shape
    b = _all_bins(bins, 7)
    if b.shape[0] > 20_000:  # 8^7 = 2M cells: a fixed random subset keeps the test fast
        b = b[np.random.default_rng(0).choice(b.shape[0], 20_000, replace=False)]
    mi = g.bins_to_multi(b)
    np.testing.assert_array_equal(g.multi_to_bins(mi), b)
    if reshape == "paper":  # the paper's reshape is the C-order reshape of the B^7 array
        A = np.arange(bins**7).reshape((bins,) * 7)
        np.testing.assert_array_equal(A.reshape(shape)[tuple(mi.T)], A[tuple(b.T)])
    # every mode that mode_joints assigns to joint j is a function of b_j alone: the pairs
    # (b_j, digit) take exactly as many values as b_j does
    for i, j in enumerate(g.mode_joints):
        if j >= 0:
            assert np.unique(b[:, j] * 1024 + mi[:, i]).size == np.unique(b[:, j]).size
        else:  # a mixing mode is not a function of any single joint
            assert all(np.unique(b[:, k] * 1024 + mi[:, i]).size > np.unique(b[:, k]).size
                       for k in range(7))


def test_128_to_the_7_paper_is_4_to_the_24_times_2() -> None:
    g = JointGrid(LO, HI, 128, "paper")
    assert g.shape == (4,) * 24 + (2,)
    assert -1 in g.mode_joints  # some digits mix two joints
    assert JointGrid(LO[:4], HI[:4], 128, "paper").shape == (4,) * 14  # panda4 unchanged
    assert JointGrid(LO[:3], HI[:3], 128, "paper").shape == (8,) * 7  # planar3 unchanged
    rng = np.random.default_rng(0)
    b = rng.integers(0, 128, (2000, 7))
    np.testing.assert_array_equal(g.multi_to_bins(g.bins_to_multi(b)), b)
    with pytest.raises(ConfigError, match="power of mode_size"):
        JointGrid(LO, HI, 128, "paper", mode_size=3)


def _f(q: np.ndarray) -> np.ndarray:
    """Smooth, positive, depends on q2..q6 only (0-based 1..5)."""
    x = q[:, 1:6]
    return np.exp(-0.5 * np.sum(x**2, axis=1)) * (1.2 + 0.5 * np.sin(x[:, 0] * x[:, 2]))


def test_invariant_cross_is_exact_on_the_full_grid() -> None:
    g = JointGrid(LO, HI, 4, "binary")
    drop, n_probe = find_invariant_joints(_f, g, rng=0)
    assert drop == (0, 6) and n_probe == 2 * 256 * 7
    tt, rep = cross_approximate_invariant(
        _f, g, drop, CrossOptions(rtol=1e-8, max_rank=32, n_validation=500), rng=1)
    assert tt.shape == g.shape
    b = _all_bins(4, 7)
    truth = _f(g.bins_to_configs(b))
    approx = tt.evaluate(g.bins_to_multi(b))
    err = np.linalg.norm(approx - truth) / np.linalg.norm(truth)
    assert err < 1e-6
    assert rep.validation_error < 1e-6 and rep.converged
    # cheaper than the full 7-D cross of the same function at the same target
    _, full = cross_approximate(_f, g, CrossOptions(rtol=1e-8, max_rank=32, n_validation=500),
                                rng=1)
    assert rep.n_evals - 2 * 256 - 500 < full.n_evals - 500


def test_invariant_cross_with_paper_and_interleaved_reshapes() -> None:
    for g in (JointGrid(LO, HI, 4, "paper", mode_size=2), JointGrid(LO, HI, 4, "interleaved")):
        tt, _ = cross_approximate_invariant(
            _f, g, (0, 6), CrossOptions(rtol=1e-8, max_rank=32, n_validation=500), rng=2)
        b = _all_bins(4, 7)
        truth = _f(g.bins_to_configs(b))
        approx = tt.evaluate(g.bins_to_multi(b))
        assert np.linalg.norm(approx - truth) / np.linalg.norm(truth) < 1e-6


def test_invariant_cross_error_paths() -> None:
    g = JointGrid(LO, HI, 4, "binary")
    with pytest.raises(ConfigError, match="cannot be dropped"):
        cross_approximate_invariant(_f, g, (0, 1), CrossOptions(rtol=1e-6), rng=0)
    with pytest.raises(ConfigError, match="mix"):
        reduced_grid(JointGrid(LO, HI, 8, "paper"), (0, 6))
    with pytest.raises(ConfigError, match="drop"):
        reduced_grid(g, (7,))
    with pytest.raises(ConfigError, match="drop"):
        reduced_grid(g, tuple(range(7)))
    with pytest.raises(ConfigError, match="n_probe"):
        find_invariant_joints(_f, g, n_probe=0)
    # a constant function: one joint is kept
    drop, _ = find_invariant_joints(lambda q: np.ones(q.shape[0]), g, n_probe=8, rng=0)
    assert drop == tuple(range(1, 7))


def test_build_with_dropped_joints_on_planar3() -> None:
    """planar3's density does not depend on q1: the build detects it, the TT is the full grid's
    shape and matches the density, and the provenance says which joints were dropped."""
    from dataclasses import replace

    from conftest import TINY_OPTIONS
    from tango_planner.mapping import BuildOptions, build_map
    from tango_planner.robots import get_robot

    opts = replace(TINY_OPTIONS, reshape="binary", tt_drop_joints="auto", max_regions=5,
                   n_good=1000, n_bad=1000, n_seeds=30, n_obstacles=500)
    m = build_map(get_robot("planar3"), opts, rng=3)
    assert m.report.tt.validation_error < 1e-2
    # the train is constant along joint 1: moving only q1 does not change p_TT
    from tango_planner.tt import JointGrid, TensorTrain

    g = JointGrid(m.robot.lower, m.robot.upper, m.bins, "binary")
    tt = TensorTrain(m.tt_cores)
    rng = np.random.default_rng(0)
    b = rng.integers(0, m.bins, (200, 3))
    b2 = b.copy()
    b2[:, 0] = rng.integers(0, m.bins, 200)
    np.testing.assert_allclose(tt.evaluate(g.bins_to_multi(b)), tt.evaluate(g.bins_to_multi(b2)),
                               rtol=1e-12, atol=1e-15)
    with pytest.raises(ConfigError, match="tt_drop_joints"):
        BuildOptions(tt_drop_joints="0")
    with pytest.raises(ConfigError, match="tt_drop_joints"):
        BuildOptions(tt_drop_joints="q1")
    with pytest.raises(ConfigError, match="does not exist"):
        build_map(get_robot("planar3"), replace(opts, tt_drop_joints="4"), rng=3)


@pytest.mark.parametrize("reshape", ["binary", "interleaved", "none"])
def test_extend_with_identity_is_constant_along_the_dropped_joints(reshape: str) -> None:
    g = JointGrid(-np.ones(3), np.ones(3), 4, reshape)
    kept = [0, 2]
    sub = reduced_grid(g, [1])
    rng = np.random.default_rng(4)
    ranks = [1, *rng.integers(1, 4, size=len(sub.shape) - 1), 1]
    tt_sub = TensorTrain([rng.standard_normal((ranks[i], n, ranks[i + 1]))
                          for i, n in enumerate(sub.shape)])
    full = extend_with_identity(tt_sub, g, kept)
    assert full.shape == g.shape
    b = _all_bins(4, 3)  # every cell of the full grid against the dense reduced train
    np.testing.assert_allclose(full.evaluate(g.bins_to_multi(b)),
                               tt_sub.evaluate(sub.bins_to_multi(b[:, kept])), rtol=1e-12)
    assert full.n_params >= tt_sub.n_params
