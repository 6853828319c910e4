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


# --------------------------------------------------------------------------------------------
# The steps of cross_tensor, one by one
# --------------------------------------------------------------------------------------------
def _rank2_dense(shape):
    """A dense tensor of TT rank 2 (sum of two products) and its black box."""
    grids = np.meshgrid(*[np.arange(n, dtype=float) for n in shape], indexing="ij")
    dense = np.exp(-0.3 * sum(grids)) + np.prod([np.cos(0.7 * g) + 1.5 for g in grids], axis=0)

    def fun(idx):
        return dense[tuple(idx.T)]

    return dense, fun


def _state(shape, fun, *, init_rank=3, max_rank=8, kick=2, rng=0):
    from tango_planner.tt.cross import _Cache, _CrossState, _initial_right_sets

    gen = np.random.default_rng(rng)
    d = len(shape)
    state = _CrossState(
        shape=shape, left=[np.zeros((1, k), dtype=np.int64) for k in range(d + 1)],
        right=_initial_right_sets(shape, init_rank, max_rank, None, gen),
        cores=[np.zeros((1, n, 1)) for n in shape], inner_rtol=1e-12, max_rank=max_rank,
        kick=kick, kick_now=kick)
    return state, _Cache(fun, shape, 1 << 16), gen


def _full(cores):
    from tango_planner.tt import TensorTrain

    return TensorTrain(cores).full()


def _rows_in(rows, table):
    """Whether every row of ``rows`` is a row of ``table``."""
    return all(any(np.array_equal(r, t) for t in table) for r in rows)


def test_initial_right_sets_are_nested_capped_and_hold_the_start():
    from tango_planner.tt.cross import _initial_right_sets

    shape = (4, 3, 5, 2)
    start = np.array([[0, 2, 4, 1], [3, 1, 0, 0]])
    right = _initial_right_sets(shape, 2, 3, start, np.random.default_rng(5))
    assert right[0].shape == (1, 4) and right[4].shape == (1, 0)
    for k in range(1, 4):
        assert right[k].shape[1] == 4 - k and 1 <= right[k].shape[0] <= 3
        assert np.all(right[k] < np.asarray(shape[k:]))
        assert _rows_in(right[k][:, 1:], right[k + 1])  # nested: tails are in the next set
        assert len(np.unique(right[k], axis=0)) == right[k].shape[0]
    assert _rows_in(start[:, 3:], right[3])  # the start's tails seed the sets


def test_one_sweep_each_way_is_exact_on_a_rank2_tensor():
    shape = (4, 5, 3, 4)
    dense, fun = _rank2_dense(shape)
    state, cache, gen = _state(shape, fun)
    state.sweep_left_to_right(cache, gen)
    np.testing.assert_allclose(_full(state.cores), dense, rtol=1e-10, atol=1e-12)
    for k in range(1, len(shape)):  # left sets nested: prefixes are in the previous set
        assert _rows_in(state.left[k][:, :-1], state.left[k - 1])
    state.sweep_right_to_left(cache, gen)
    np.testing.assert_allclose(_full(state.cores), dense, rtol=1e-10, atol=1e-12)
    for k in range(1, len(shape)):
        assert _rows_in(state.right[k][:, 1:], state.right[k + 1])
    assert max(c.shape[2] for c in state.cores) <= state.max_rank


def test_select_interpolates_on_the_selected_rows():
    rng = np.random.default_rng(2)
    left = rng.standard_normal((30, 3))
    for n_cols, kick, want in ((6, 0, 3), (6, 4, 7), (3, 0, 6), (3, 4, 7)):
        # 6 columns: 3 singular values discarded (resolved bond: ρ + kick rows); 3 columns:
        # none discarded (the bond is limited by the other side: max(2ρ, ρ + kick) rows)
        mat = left @ rng.standard_normal((3, n_cols))
        u, s, _ = np.linalg.svd(mat, full_matrices=False)
        state, _, gen = _state((2, 2), lambda i: np.zeros(i.shape[0]), max_rank=10, kick=kick)
        sel, coef = state.select(u, s, n_cols, gen)
        assert sel.size == want and len(set(sel.tolist())) == sel.size
        np.testing.assert_allclose(coef @ mat[sel], mat, atol=1e-9)  # exact cross of rank 3
        assert state.rho_sum == 3


def test_validation_set_is_the_whole_grid_when_small():
    from tango_planner.tt.cross import _Cache, _Validation

    shape = (3, 4, 2)
    dense, fun = _rank2_dense(shape)
    val = _Validation.draw(_Cache(fun, shape, 7), shape, 1000, np.random.default_rng(0))
    np.testing.assert_array_equal(val.idx, np.stack(np.unravel_index(np.arange(24), shape), 1))
    np.testing.assert_array_equal(val.y, dense.reshape(-1))
    exact = [dense.reshape(1, 3, 8), np.eye(8).reshape(8, 4, 2), np.eye(2)[:, :, None]]
    assert val.error(exact) < 1e-15 and val.sweep_error(exact, 1e-3) < 1e-15
    zero = _Validation.draw(_Cache(lambda i: np.zeros(i.shape[0]), shape, 7), shape, 5,
                            np.random.default_rng(0))
    assert zero.norm == 1.0 and zero.quick_norm == 1.0 and zero.n_quick == 1  # absolute errors


def test_stop_rule_order_and_kick_adaptation():
    from tango_planner.tt.cross import SweepRecord

    state, _, _ = _state((3, 3), lambda i: np.zeros(i.shape[0]), max_rank=32, kick=2)

    def after(errs, *, rtol=1e-3, n_evals=10, max_evals=None, rho=5):
        state.history.clear()
        state.rho_hist.clear()
        reason = None
        for i, e in enumerate(errs):
            state.history.append(SweepRecord(i + 1, "lr", n_evals, 2, 10, e, 0.0))
            state.rho_sum = rho
            reason = state.stop_reason(e, n_evals, rtol, rtol / 2, max_evals)
        return reason

    assert after([0.4e-3]) == "converged"  # ≤ cross_rtol
    assert after([0.1], n_evals=50, max_evals=50) == "max_evals"
    assert after([0.1, 0.8e-3]) is None  # within 0.9 rtol but a 10x gain: go on
    assert after([0.85e-3, 0.8e-3]) == "converged"  # within 0.9 rtol, no 10 % gain
    assert after([0.1] * 6) == "stagnated"
    state.kick_now = 2
    assert after([0.1, 0.09]) is None and state.kick_now == 4  # slow progress doubles
    assert after([0.1, 0.01]) is None and state.kick_now == 2  # good progress: base kick
    assert state.rho_hist == [5, 5] and state.rho_sum == 0
