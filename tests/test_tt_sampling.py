"""Sampling from p_TT and 1 ⊖ p_TT: chi-square goodness of fit against the dense TT, errors."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from tango_planner.errors import ConfigError, InputError
from tango_planner.metrics import DensityOptions, make_density
from tango_planner.robots import get_robot
from tango_planner.tt import (
    CrossOptions,
    JointGrid,
    TensorTrain,
    cross_approximate,
    inverse_density,
    sample,
    sample_configs,
)

N_DRAWS = 200_000


@pytest.fixture(scope="module")
def p_tt():
    robot = get_robot("planar3")
    grid = JointGrid.for_robot(robot, bins=8, reshape="binary")  # 2^9 = 512 cells
    f = make_density(robot, DensityOptions(gamma=1.0))
    tt, _ = cross_approximate(f, grid, CrossOptions(rtol=1e-4), rng=0)
    return tt, grid


def chi_square_p(draws, tt, probs=None):
    dense = np.maximum(tt.full().reshape(-1), 0.0) if probs is None else probs
    probs = dense / dense.sum()
    flat = np.ravel_multi_index(tuple(draws.T), tt.shape)
    counts = np.bincount(flat, minlength=probs.size)
    expected = probs * draws.shape[0]
    keep = expected >= 5  # pool the sparse cells into one bin
    obs = np.append(counts[keep], counts[~keep].sum())
    exp = np.append(expected[keep], expected[~keep].sum())
    if exp[-1] == 0:
        obs, exp = obs[:-1], exp[:-1]
    return float(stats.chisquare(obs, exp).pvalue)


def test_chi_square_p_tt(p_tt):
    tt, _ = p_tt
    draws = sample(tt, N_DRAWS, rng=11)
    assert draws.shape == (N_DRAWS, tt.d) and draws.dtype == np.int64
    p = chi_square_p(draws, tt)
    print(f"chi-square p-value, p_TT: {p:.3f}")
    assert p > 1e-3
    # the test has power: the same draws reject a slightly different distribution
    perturbed = np.maximum(tt.full().reshape(-1), 0) * np.linspace(0.9, 1.1, 2**9)
    assert chi_square_p(draws, tt, perturbed) < 1e-6


def test_chi_square_inverse_density(p_tt):
    tt, _ = p_tt
    inv = inverse_density(tt, rtol=1e-10)
    np.testing.assert_allclose(inv.full(), 1.0 - tt.full(), atol=1e-9)
    draws = sample(inv, N_DRAWS, rng=12)
    p = chi_square_p(draws, inv)
    print(f"chi-square p-value, 1 - p_TT: {p:.3f}")
    assert p > 1e-3


def test_log_prob_exact_for_nonnegative(p_tt):
    tt, _ = p_tt
    draws, logq = sample(tt, 1000, rng=3, return_log_prob=True)
    dense = tt.full()
    assert np.all(dense >= 0)
    np.testing.assert_allclose(logq, np.log(dense[tuple(draws.T)] / dense.sum()), rtol=1e-8)


def test_configs_and_jitter(p_tt):
    tt, grid = p_tt
    idx = sample(tt, 500, rng=4)
    q = sample(tt, 500, rng=4, grid=grid)
    np.testing.assert_allclose(q, grid.multi_to_configs(idx))
    qj = sample_configs(tt, grid, 500, rng=4, jitter=True)
    assert qj.shape == (500, 3)
    np.testing.assert_array_equal(grid.configs_to_multi(qj), idx)  # same cells, inside the bins
    assert not np.allclose(qj, q)


def test_negative_entries_are_clipped():
    # A = a - b with some negative entries; cells with A < 0 must never be drawn when every
    # partial sum is a single cell (d = 1), and draws stay valid for d > 1
    one = TensorTrain([np.array([1.0, -0.5, 2.0, 0.0]).reshape(1, 4, 1)])
    draws, _logq = sample(one, 20_000, rng=0, return_log_prob=True)
    counts = np.bincount(draws[:, 0], minlength=4)
    assert counts[1] == 0 and counts[3] == 0
    assert abs(counts[2] / counts[0] - 2.0) < 0.1
    rng = np.random.default_rng(1)
    signed = TensorTrain([rng.standard_normal((1, 3, 2)), rng.standard_normal((2, 3, 1))])
    d2, lq2 = sample(signed, 5000, rng=2, return_log_prob=True)
    assert np.all(np.isfinite(lq2)) and d2.max() < 3
    zero = TensorTrain([np.zeros((1, 3, 1)), np.ones((1, 2, 1))])
    dz = sample(zero, 3000, rng=3)  # all-zero masses: uniform fallback
    assert set(np.unique(dz[:, 0])) == {0, 1, 2}


def test_errors(p_tt):
    tt, grid = p_tt
    with pytest.raises(ConfigError):
        sample(tt, -1)
    with pytest.raises(ConfigError, match="grid"):
        sample(tt, 5, jitter=True)
    with pytest.raises(InputError, match="does not match"):
        sample(tt, 5, grid=JointGrid(grid.lower, grid.upper, 8, "none"))
    with pytest.raises(InputError):
        sample(np.ones(3), 5)  # type: ignore[arg-type]
    with pytest.raises(InputError):
        inverse_density(np.ones(3))  # type: ignore[arg-type]
    with pytest.raises(ConfigError):
        inverse_density(tt, rtol=2.0)
    assert sample(tt, 0).shape == (0, tt.d)
