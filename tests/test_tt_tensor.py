"""TensorTrain: construction checks, evaluation, arithmetic and rounding against dense arrays."""

from __future__ import annotations

import numpy as np
import pytest

from tango_planner.errors import ConfigError, InputError
from tango_planner.tt import TensorTrain, ones, tt_svd


def random_tt(shape, ranks, seed=0):
    rng = np.random.default_rng(seed)
    r = [1, *ranks, 1]
    return TensorTrain([rng.standard_normal((r[k], n, r[k + 1])) for k, n in enumerate(shape)])


def test_properties_and_full():
    tt = random_tt((3, 4, 5), (2, 3))
    assert tt.shape == (3, 4, 5)
    assert tt.ranks == (1, 2, 3, 1)
    assert tt.n_params == 3 * 2 + 2 * 4 * 3 + 3 * 5
    assert tt.nbytes == 8 * tt.n_params
    dense = np.einsum("aib,bjc,ckd->ijk", *tt.cores)
    np.testing.assert_allclose(tt.full(), dense, atol=1e-12)
    assert tt.cores[0].flags.writeable is False


def test_evaluate_matches_dense_all_layouts():
    for shape, ranks in (((3, 4, 5), (2, 3)), ((130, 3), (5,)), ((2,) * 6, (2, 4, 3, 4, 2))):
        tt = random_tt(shape, ranks, seed=1)
        dense = tt.full()
        idx = np.stack(np.unravel_index(np.arange(dense.size), shape), axis=1)
        np.testing.assert_allclose(tt.evaluate(idx), dense.reshape(-1), atol=1e-10)
        np.testing.assert_allclose(tt(idx[5]), dense.reshape(-1)[5:6], atol=1e-10)


def test_sum_dot_norm_normalized():
    tt = random_tt((3, 4, 5), (2, 3), seed=2)
    dense = tt.full()
    other = random_tt((3, 4, 5), (3, 2), seed=3)
    assert tt.sum() == pytest.approx(dense.sum())
    assert tt.dot(other) == pytest.approx(np.sum(dense * other.full()))
    assert tt.norm() == pytest.approx(np.linalg.norm(dense))
    assert tt.normalized().sum() == pytest.approx(1.0)


def test_arithmetic_against_dense():
    a = random_tt((3, 4, 5), (2, 3), seed=4)
    b = random_tt((3, 4, 5), (3, 1), seed=5)
    np.testing.assert_allclose((a + b).full(), a.full() + b.full(), atol=1e-12)
    np.testing.assert_allclose((a - b).full(), a.full() - b.full(), atol=1e-12)
    np.testing.assert_allclose((2.5 * a).full(), 2.5 * a.full(), atol=1e-12)
    np.testing.assert_allclose((a * 2.5).full(), 2.5 * a.full(), atol=1e-12)
    np.testing.assert_allclose((a / 4).full(), a.full() / 4, atol=1e-12)
    np.testing.assert_allclose((-a).full(), -a.full(), atol=1e-12)
    assert (a + b).ranks == (1, 5, 4, 1)  # paper eq. 2: ranks add
    one = ones((3, 4, 5))
    np.testing.assert_array_equal(one.full(), np.ones((3, 4, 5)))
    np.testing.assert_allclose((one - a).full(), 1.0 - a.full(), atol=1e-12)
    single = TensorTrain([np.arange(4.0).reshape(1, 4, 1)])
    np.testing.assert_allclose((single + single).full(), 2 * np.arange(4.0))


def test_round_error_bound_and_exact_rank():
    a = random_tt((4, 5, 6, 3), (3, 4, 2), seed=6)
    doubled = a + a  # rank 6, 8, 4 representing a rank (3, 4, 2) tensor
    r = doubled.round(1e-10)
    assert r.ranks == (1, 3, 4, 2, 1)
    np.testing.assert_allclose(r.full(), 2 * a.full(), atol=1e-9)
    # a generic tensor: the bound ||A - B|| <= rtol ||A|| holds and ranks shrink
    rng = np.random.default_rng(7)
    x = np.linspace(0, 1, 12)
    dense = 1.0 / (1.0 + x[:, None, None, None] + x[None, :, None, None]
                   + x[None, None, :, None] + x[None, None, None, :])
    dense = dense + 1e-3 * rng.standard_normal(dense.shape)
    full_tt = tt_svd(dense, rtol=0.0)
    for rtol in (1e-1, 1e-2, 1e-3):
        rounded = full_tt.round(rtol)
        err = np.linalg.norm(rounded.full() - dense) / np.linalg.norm(dense)
        assert err <= rtol
        assert rounded.n_params <= full_tt.n_params
    capped = full_tt.round(1e-12, max_rank=2)
    assert max(capped.ranks) == 2


def test_tt_svd_exact_and_reshaped():
    a = random_tt((4, 4, 4), (2, 3), seed=8)
    dense = a.full()
    b = tt_svd(dense, rtol=1e-12)
    assert b.ranks == (1, 2, 3, 1)
    np.testing.assert_allclose(b.full(), dense, atol=1e-10)
    c = tt_svd(dense, rtol=1e-12, shape=(2,) * 6)
    np.testing.assert_allclose(c.full().reshape(4, 4, 4), dense, atol=1e-10)


def test_construction_errors():
    with pytest.raises(InputError, match="at least one core"):
        TensorTrain([])
    with pytest.raises(InputError, match="3-D"):
        TensorTrain([np.ones((1, 3))])
    with pytest.raises(InputError, match="boundary ranks"):
        TensorTrain([np.ones((2, 3, 1))])
    with pytest.raises(InputError, match="chain"):
        TensorTrain([np.ones((1, 3, 2)), np.ones((3, 3, 1))])
    with pytest.raises(InputError, match="NaN"):
        TensorTrain([np.full((1, 3, 1), np.nan)])
    with pytest.raises(InputError, match="empty"):
        TensorTrain([np.ones((1, 0, 1))])
    with pytest.raises(InputError):
        ones(())
    with pytest.raises(InputError):
        ones((3, 0))


def test_input_and_config_errors():
    tt = random_tt((3, 4), (2,))
    with pytest.raises(InputError, match="shape"):
        tt.evaluate(np.zeros((2, 3), dtype=int))
    with pytest.raises(InputError, match="out of range"):
        tt.evaluate(np.array([[0, 4]]))
    with pytest.raises(InputError, match="integers"):
        tt.evaluate(np.array([[0.5, 1.0]]))
    with pytest.raises(InputError, match="shapes differ"):
        tt + random_tt((3, 5), (2,))
    with pytest.raises(InputError):
        tt.dot(random_tt((3, 5), (2,)))
    with pytest.raises(InputError, match="finite"):
        tt * np.inf
    with pytest.raises(InputError, match="non-zero"):
        tt / 0.0
    with pytest.raises(ConfigError, match="rtol"):
        tt.round(1.5)
    with pytest.raises(ConfigError, match="max_rank"):
        tt.round(1e-3, max_rank=0)
    with pytest.raises(ConfigError):
        tt_svd(np.ones((3, 3)), rtol=-1.0)
    with pytest.raises(InputError, match="entries"):
        tt_svd(np.ones((3, 3)), shape=(2, 5))
    with pytest.raises(InputError, match="NaN"):
        tt_svd(np.full((3, 3), np.nan))
    with pytest.raises(InputError, match="sum"):
        (tt - tt).normalized()
    with pytest.raises(InputError, match="small tensors"):
        ones((2,) * 30).full()


def test_sum_error_bound_holds_and_decides_zero():
    """The bound covers the true rounding error and scales with the cores, not absolutely."""
    from fractions import Fraction

    for seed, (shape, ranks) in enumerate((((3, 4, 5), (2, 3)), ((7, 2, 6, 3), (4, 5, 2)))):
        tt = random_tt(shape, ranks, seed=10 + seed)
        v = [Fraction(1)]  # exact rational contraction of the (exactly representable) cores
        for c in tt.cores:
            sk = [[sum(Fraction(float(x)) for x in c[a, :, b]) for b in range(c.shape[2])]
                  for a in range(c.shape[0])]
            v = [sum(v[a] * sk[a][b] for a in range(c.shape[0])) for b in range(c.shape[2])]
        err = abs(float(Fraction(tt.sum()) - v[0]))
        assert err <= tt.sum_error_bound()
        assert tt.sum_error_bound() >= 0.0
        abs_total = float(np.abs(tt.full()).sum())
        n_ops = sum(n + r for n, r in zip(shape, (1, *ranks), strict=True))
        assert tt.sum_error_bound() >= n_ops * np.finfo(float).eps * abs_total * (1 - 1e-12)
        # relative, not absolute: a tiny train normalises, its difference with itself does not
        tiny = tt * 1e-280
        assert tiny.normalized().sum() == pytest.approx(1.0, rel=1e-12)
        with pytest.raises(InputError, match="rounding bound"):
            (tiny - tiny).normalized()
        with pytest.raises(InputError, match="sum to zero"):
            (tt - tt).normalized()
    # an all-zero core sums to exactly zero with a zero bound
    zero = TensorTrain([np.zeros((1, 3, 1)), np.ones((1, 2, 1))])
    assert zero.sum_error_bound() == 0.0
    with pytest.raises(InputError, match="sum to zero"):
        zero.normalized()
