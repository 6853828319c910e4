"""TT-cross: dense planar3 reproduction, exact ranks of low-rank functions, cache, errors."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from tango_planner.errors import ConfigError, ConvergenceWarning, InputError
from tango_planner.metrics import DensityOptions, make_density
from tango_planner.robots import get_robot
from tango_planner.tt import CrossOptions, CrossReport, JointGrid, cross_approximate, cross_tensor


@pytest.fixture(scope="module")
def planar3_density():
    return make_density(get_robot("planar3"), DensityOptions(gamma=1.0))


def dense_on_grid(f, grid):
    cells = np.arange(grid.n_cells)
    bins = np.stack(np.unravel_index(cells, (grid.bins,) * grid.dof), axis=1)
    multi = grid.bins_to_multi(bins)
    return multi, f(grid.bins_to_configs(bins))


@pytest.mark.parametrize("reshape", ["none", "paper", "binary"])
def test_reproduces_dense_planar3(planar3_density, reshape):
    grid = JointGrid.for_robot(get_robot("planar3"), bins=32, reshape=reshape)
    tt, rep = cross_approximate(planar3_density, grid, CrossOptions(rtol=1e-3), rng=0)
    assert isinstance(rep, CrossReport)
    multi, exact = dense_on_grid(planar3_density, grid)
    err = np.linalg.norm(tt.evaluate(multi) - exact) / np.linalg.norm(exact)
    assert err <= 1e-3
    assert rep.converged and rep.validation_error <= 1e-3
    assert rep.n_evals < grid.n_cells  # a cross, not a dense evaluation
    assert rep.ranks == tt.ranks and rep.n_params == tt.n_params
    assert rep.n_params <= rep.n_params_cross
    assert rep.time_eval_s <= rep.time_s
    assert len(rep.history) == rep.n_sweeps
    # p does not depend on q1: the first bond of the 'none' train has rank 1
    if reshape == "none":
        assert tt.ranks[1] == 1
    assert "evals" in rep.summary()


def test_low_rank_functions_recover_exact_ranks():
    rng = np.random.default_rng(3)
    n = 24
    x = np.linspace(-1, 1, n)
    funcs = [np.exp(-x), np.cos(2 * x) + 1.5, x**2 + 0.5]
    coef = rng.uniform(1, 2, size=(3, 4, 3))  # rank-3 sum of products of 4 factors

    def rank3(idx):
        return sum(np.prod([funcs[(t + j) % 3][idx[:, j]] * coef[t, j, 0] for j in range(4)],
                           axis=0) for t in range(3))

    tt, _rep = cross_tensor(rank3, (n,) * 4, CrossOptions(rtol=1e-6), rng=1)
    assert tt.ranks == (1, 3, 3, 3, 1)
    idx = rng.integers(0, n, (2000, 4))
    np.testing.assert_allclose(tt.evaluate(idx), rank3(idx), rtol=1e-6)

    def rank1(idx):
        return np.prod(np.exp(0.3 * idx), axis=1)

    tt1, _ = cross_tensor(rank1, (6,) * 5, CrossOptions(rtol=1e-8), rng=2)
    assert tt1.ranks == (1,) * 6
    np.testing.assert_allclose(tt1.full(), np.exp(0.3 * np.indices((6,) * 5).sum(axis=0)),
                               rtol=1e-8)


def test_cache_never_evaluates_a_point_twice(planar3_density):
    grid = JointGrid.for_robot(get_robot("planar3"), bins=16, reshape="paper")
    seen: list[np.ndarray] = []

    def f(q):
        seen.append(grid.flat_index(grid.configs_to_bins(q)))
        return planar3_density(q)

    _, rep = cross_approximate(f, grid, CrossOptions(rtol=1e-4, n_validation=500), rng=5)
    flat = np.concatenate(seen)
    assert flat.size == rep.n_evals
    assert np.unique(flat).size == flat.size
    assert rep.n_requested > rep.n_evals  # the sweeps did ask for some points again


def test_budget_warns_and_reports(planar3_density):
    grid = JointGrid.for_robot(get_robot("planar3"), bins=64, reshape="none")
    with pytest.warns(ConvergenceWarning, match="max_sweeps"):
        _, rep = cross_approximate(planar3_density, grid, CrossOptions(rtol=1e-6, max_sweeps=1),
                                   rng=0)
    assert rep.stop_reason == "max_sweeps" and not rep.converged and rep.n_sweeps == 1
    with pytest.warns(ConvergenceWarning, match="max_evals"):
        _, rep = cross_approximate(planar3_density, grid,
                                   CrossOptions(rtol=1e-6, max_evals=100), rng=0)
    assert rep.stop_reason == "max_evals"


def test_start_configuration_and_determinism(planar3_density):
    grid = JointGrid.for_robot(get_robot("planar3"), bins=16, reshape="none")
    a, ra = cross_approximate(planar3_density, grid, rng=7, start=[[0.1, 0.5, -0.5]])
    b, rb = cross_approximate(planar3_density, grid, rng=7, start=[[0.1, 0.5, -0.5]])
    assert ra.n_evals == rb.n_evals
    np.testing.assert_array_equal(a.full(), b.full())


def test_errors(planar3_density):
    grid = JointGrid.for_robot(get_robot("planar3"), bins=8, reshape="none")
    for kwargs in (dict(rtol=0.0), dict(rtol=1.0), dict(max_rank=0), dict(max_sweeps=0),
                   dict(n_validation=0), dict(kick=-1), dict(init_rank=0), dict(batch_size=0),
                   dict(cross_rtol=2.0), dict(inner_rtol=0.0), dict(max_evals=0),
                   dict(max_rank=2.5)):
        with pytest.raises(ConfigError):
            CrossOptions(**kwargs)
    with pytest.raises(ConfigError, match="CrossOptions"):
        cross_approximate(planar3_density, grid, {"rtol": 1e-3})  # type: ignore[arg-type]
    with pytest.raises(ConfigError, match="JointGrid"):
        cross_approximate(planar3_density, "grid")  # type: ignore[arg-type]
    with pytest.raises(ConfigError, match="shape"):
        cross_tensor(lambda i: np.ones(len(i)), ())
    with pytest.raises(InputError, match="one value per point"):
        cross_approximate(lambda q: np.ones((len(q), 2)), grid)
    with pytest.raises(InputError, match="finite"):
        cross_approximate(lambda q: np.full(len(q), np.nan), grid)
    with pytest.raises(InputError, match="outside its limits"):
        cross_approximate(planar3_density, grid, start=[[0.0, 0.0, 9.0]])
    with pytest.raises(InputError, match="start"):
        cross_tensor(lambda i: np.ones(len(i)), (3, 3), start=[[0, 5]])


def test_constant_and_one_mode():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tt, _rep = cross_tensor(lambda i: np.full(len(i), 2.0), (5, 6, 7), rng=0)
    assert tt.ranks == (1, 1, 1, 1)
    np.testing.assert_allclose(tt.full(), 2.0)
    tt1, rep1 = cross_tensor(lambda i: i[:, 0] + 1.0, (9,), rng=0)
    np.testing.assert_allclose(tt1.full(), np.arange(1.0, 10.0))
    assert rep1.converged


@pytest.mark.parametrize("rtol", [3e-3, 1e-3, 3e-4])
def test_sweep_callback_and_stopping_rule(planar3_density, rtol):
    grid = JointGrid.for_robot(get_robot("planar3"), bins=32, reshape="none")
    seen = []
    _tt, rep = cross_approximate(planar3_density, grid, CrossOptions(rtol=rtol), rng=3,
                                on_sweep=seen.append)
    assert tuple(seen) == rep.history  # every sweep reported, in order
    _, rep2 = cross_approximate(planar3_density, grid, CrossOptions(rtol=rtol), rng=3)
    assert rep2.n_evals == rep.n_evals  # the callback changes nothing
    assert rep.stop_reason == "converged" and rep.validation_error <= rtol
    last = rep.history[-1].validation_error
    # converged: at rtol / 2, or within the rounding target 0.9 rtol without a 10 % gain
    early = (len(rep.history) >= 2 and last <= 0.9 * rtol
             and last > rep.history[-2].validation_error / 1.1)
    assert last <= rtol / 2 or early
    # no earlier sweep met either rule
    for prev, h in zip(rep.history[:-1], rep.history[1:-1], strict=False):
        assert h.validation_error > rtol / 2
        assert not (h.validation_error <= 0.9 * rtol
                    and h.validation_error > prev.validation_error / 1.1)
