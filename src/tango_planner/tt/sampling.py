"""Exact sampling from a tensor train and TANGO's inverse density ``1 ⊖ p_TT``.

Sampling (Dolgov, Anaya-Izquierdo, Fox, Scheichl 2020, *Approximation and sampling of
multivariate probability distributions in the tensor train decomposition*, §3): with the right
partial sums ``ρ_{d+1} = 1``, ``ρ_k = Σ_{i_k} G_k[:, i_k, :] ρ_{k+1}`` (vectors of length
``r_{k-1}``), the marginal of ``(i_1, ..., i_k)`` is ``G_1[i_1] ⋯ G_k[i_k] ρ_{k+1}``. Each draw
picks ``i_1``, then ``i_2 | i_1``, ... from these conditional masses, so a train with non-negative
entries is sampled **exactly** from ``P(i) = A[i] / Σ A``. All draws advance together (vectorized
over samples); the left products are rescaled at every step, so there is no under- or overflow.

Negative entries. A train from TT-cross or rounding may have small negative entries
(approximation error). Conditional masses below zero are set to zero before normalising (and a
row whose masses are all ≤ 0 falls back to the uniform choice). Where every partial sum is
non-negative this changes nothing; otherwise the draws follow a slightly different, still valid,
distribution ``Q``. ``return_log_prob=True`` gives ``log Q(i)`` of each draw, so importance
weights ``max(A[i], 0) / (Z Q(i))`` can correct the difference.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from tango_planner._rng import RngLike, as_generator
from tango_planner.errors import ConfigError, InputError
from tango_planner.tt._blas import one_blas_thread
from tango_planner.tt.grid import JointGrid
from tango_planner.tt.tensor_train import TensorTrain, ones

__all__ = ["inverse_density", "sample", "sample_configs"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def _check_n(n: int) -> int:
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 0:
        raise ConfigError(f"number of samples must be an integer >= 0, got {n!r}")
    return int(n)


#: Samples per block when drawing from the conditional masses (keeps the (block, n_k) masses in
#: cache).
_DRAW_BLOCK = 8192
#: Mode sizes up to which rows are re-sorted by their prefix after each step: for small modes the
#: sort pays for itself through contiguous slices; for wide modes (128 bins) a gather/scatter per
#: slice is cheaper (timings in docs/results.md, "Design measurements").
_RESORT_MAX_MODE = 16


def _draw(left: FloatArray, w: FloatArray, u: FloatArray
          ) -> tuple[IntArray, FloatArray, FloatArray]:
    """Inverse-CDF draw of one index per row from masses ``max(left @ w, 0)``.

    Returns the picks, their masses and the row totals (uniform fallback for all-zero rows).
    """
    n = left.shape[0]
    nk = w.shape[1]
    pick = np.empty(n, dtype=np.int64)
    chosen = np.empty(n)
    total = np.empty(n)
    for s in range(0, n, _DRAW_BLOCK):
        mass = left[s : s + _DRAW_BLOCK] @ w
        np.maximum(mass, 0.0, out=mass)
        cdf = np.cumsum(mass, axis=1)
        tot = cdf[:, -1].copy()
        dead = ~(tot > 0)
        if np.any(dead):
            mass[dead] = 1.0
            cdf[dead] = np.arange(1, nk + 1, dtype=np.float64)
            tot[dead] = float(nk)
        p = np.minimum(np.count_nonzero(cdf < (u[s : s + _DRAW_BLOCK] * tot)[:, None], axis=1),
                       nk - 1)
        rows = np.arange(p.size)
        c = mass[rows, p]
        zero = c <= 0  # never pick a zero-mass index through round-off at a cdf step
        if np.any(zero):
            p[zero] = np.argmax(mass[zero], axis=1)
            c = mass[rows, p]
        pick[s : s + _DRAW_BLOCK] = p
        chosen[s : s + _DRAW_BLOCK] = c
        total[s : s + _DRAW_BLOCK] = tot
    return pick, chosen, total


def _sample_indices(tt: TensorTrain, n: int, gen: np.random.Generator
                    ) -> tuple[IntArray, FloatArray]:
    d = tt.d
    cores = tt.cores
    # right partial sums rho[k] (length r_{k-1}), rho[d] = [1]; rescaled for range safety
    rho: list[FloatArray] = [np.ones(1)] * (d + 1)
    for k in range(d - 1, -1, -1):
        v = cores[k].sum(axis=1) @ rho[k + 1]
        scale = float(np.max(np.abs(v))) or 1.0
        rho[k] = v / scale
    out = np.empty((n, d), dtype=np.int64)
    logq = np.zeros(n)  # in the current row order
    left = np.ones((n, 1))
    u = gen.random((d, n))  # u[k, j]: uniform of the j-th row at step k (rows exchangeable)
    # rows are kept sorted by their prefix (stable re-sort after each step), so samples that
    # share the next core slice are contiguous: one gather of `left` per step and contiguous
    # matrix products instead of a gather + scatter per slice; perm maps rows to samples
    perm = np.arange(n)
    for k in range(d):
        core = cores[k]
        _, nk, r1 = core.shape
        w = core @ rho[k + 1]  # (r0, nk): mass of each next index given a left state
        pick, chosen, total = _draw(left, w, u[k])
        out[perm, k] = pick
        logq += np.log(chosen / total)
        if k < d - 1:
            # small non-negative keys: numpy's stable sort is a radix sort for 16-bit ints
            key = pick.astype(np.int16) if nk <= np.iinfo(np.int16).max else pick
            order = np.argsort(key, kind="stable")
            new_left = np.empty((n, r1))
            if nk <= _RESORT_MAX_MODE:
                pick = pick[order]
                perm = perm[order]
                logq = logq[order]
                left = left[order]
                bounds = np.searchsorted(pick, np.arange(nk + 1))
                for i in range(nk):
                    a, b = bounds[i], bounds[i + 1]
                    if b > a:
                        np.matmul(left[a:b], core[:, i, :], out=new_left[a:b])
            else:  # many slices: gather/scatter per slice beats re-sorting every row
                bounds = np.searchsorted(pick[order], np.arange(nk + 1))
                for i in range(nk):
                    a, b = bounds[i], bounds[i + 1]
                    if b > a:
                        sl = order[a:b]
                        new_left[sl] = left[sl] @ core[:, i, :]
            scale = np.max(np.abs(new_left), axis=1, keepdims=True)
            scale[scale == 0] = 1.0
            left = new_left / scale
    logq_out = np.empty(n)
    logq_out[perm] = logq
    return out, logq_out


def sample(tt: TensorTrain, n: int, rng: RngLike = None, *, grid: JointGrid | None = None,
           jitter: bool = False, return_log_prob: bool = False
           ) -> IntArray | FloatArray | tuple[IntArray | FloatArray, FloatArray]:
    """Draw ``n`` multi-indices from the distribution proportional to the train's entries.

    Parameters
    ----------
    tt : TensorTrain
        Unnormalised density on the tensor grid (any positive scale).
    n : int
        Number of draws, ``≥ 0``.
    rng : Generator, int or None
    grid : JointGrid, optional
        If given, return configurations (bin centres, or jittered points) instead of indices.
    jitter : bool
        With ``grid``: draw each configuration uniformly inside its bin (a continuous density
        that is piecewise constant on the bins).
    return_log_prob : bool
        Also return ``log Q(i)``, the log probability of each drawn cell under the distribution
        actually sampled (equal to ``log(A[i] / Σ A)`` where the train is non-negative).

    Returns
    -------
    samples : ndarray of int64, shape (n, d), or ndarray of shape (n, dof) with ``grid``
    log_prob : ndarray of shape (n,)
        Only with ``return_log_prob``.

    Raises
    ------
    ConfigError
        ``n`` negative, or ``jitter`` without ``grid``.
    InputError
        ``grid.shape`` differs from ``tt.shape``.

    Notes
    -----
    Exact for non-negative trains; negative masses are clipped to zero (module docstring).
    Cost ``O(d r² (n_k + n))`` after ``O(d n_k r²)`` for the partial sums.
    """
    n = _check_n(n)
    if not isinstance(tt, TensorTrain):
        raise InputError(f"expected a TensorTrain, got {type(tt).__name__}")
    if jitter and grid is None:
        raise ConfigError("jitter=True needs a grid to map cells to configurations")
    if grid is not None and grid.shape != tt.shape:
        raise InputError(
            f"grid shape {grid.shape} does not match the tensor train shape {tt.shape}")
    gen = as_generator(rng)
    with one_blas_thread():
        idx, logq = _sample_indices(tt, n, gen)
    result: IntArray | FloatArray = idx
    if grid is not None:
        result = grid.bins_to_configs(grid._multi_to_bins(idx), jitter=jitter, rng=gen)
    if return_log_prob:
        return result, logq
    return result


def sample_configs(tt: TensorTrain, grid: JointGrid, n: int, rng: RngLike = None, *,
                   jitter: bool = True) -> FloatArray:
    """Draw ``n`` configurations from ``tt`` on ``grid`` (jittered inside bins by default).

    Parameters
    ----------
    tt : TensorTrain
    grid : JointGrid
        Must have ``grid.shape == tt.shape``.
    n : int
    rng : Generator, int or None
    jitter : bool
        Uniform inside each bin (default) or bin centres.

    Returns
    -------
    ndarray of shape (n, dof)

    Raises
    ------
    ConfigError, InputError
        As :func:`sample`.
    """
    out = sample(tt, n, rng, grid=grid, jitter=jitter)
    return np.asarray(out, dtype=np.float64)


def inverse_density(tt: TensorTrain, rtol: float = 1e-6, max_rank: int | None = None
                    ) -> TensorTrain:
    """TANGO's inverse density ``1 ⊖ p_TT``, rounded (paper eq. 2 and §IV-A).

    Parameters
    ----------
    tt : TensorTrain
        ``p_TT`` with entries in ``[0, 1]`` (up to approximation error).
    rtol : float
        Relative Frobenius accuracy of the rounding, relative to ``‖1 − p_TT‖_F``.
    max_rank : int, optional
        Rank cap of the rounding.

    Returns
    -------
    TensorTrain
        ``round(ones(shape) − tt)``, ranks at most ``ranks(tt) + 1``. Entries where
        ``p_TT > 1`` come out slightly negative; :func:`sample` clips them.

    Raises
    ------
    ConfigError
        ``rtol`` outside ``[0, 1)``.
    InputError
        ``tt`` is not a TensorTrain.
    """
    if not isinstance(tt, TensorTrain):
        raise InputError(f"expected a TensorTrain, got {type(tt).__name__}")
    with one_blas_thread():
        return (ones(tt.shape) - tt).round(rtol, max_rank)
