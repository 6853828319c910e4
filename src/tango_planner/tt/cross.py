"""Rank-adaptive TT-cross: a tensor train from a batched black box (paper §II-B).

Algorithm (one-site alternating cross with maxvol pivots; Oseledets & Tyrtyshnikov 2010,
Savostyanov & Oseledets 2011, rank growth as in Dolgov & Savostyanov's "kick")
------------------------------------------------------------------------------------------------
The train is determined by nested index sets: ``I_k`` (``R_k`` left multi-indices over modes
``< k``) and ``J_{k+1}`` (``R_{k+1}`` right multi-indices over modes ``> k``). A *sweep* visits the
cores in one direction (sweeps alternate left-to-right and right-to-left). At core ``k`` of a
left-to-right sweep it

1. evaluates the fibre ``F[a, i, b] = f(I_k[a], i, J_{k+1}[b])`` (one batch, through the cache),
2. takes the SVD of the unfolding ``F`` of shape ``(R_k n_k, R_{k+1})`` and keeps the numerical
   rank ``ρ`` at relative tolerance ``inner_rtol`` (SVD truncation lets ranks *shrink* where the
   function is simpler than the current index sets),
3. picks ``R'_{k+1}`` rows of the left singular vectors by rectangular maxvol, where
   ``R'_{k+1} = ρ + kick`` if some singular value was discarded (the bond looks resolved) and
   ``max(2ρ, ρ + kick)`` if none was (the bond is limited by ``R_{k+1}``: grow geometrically),
   capped at ``max_rank``; these rows become ``I_{k+1}``, and the core is the interpolation
   ``U_ρ U_ρ[rows]^+`` (exact on the selected rows).

The last core of the sweep is the fibre itself, so the train interpolates ``f`` on the final
cross. Right-to-left sweeps mirror this and update the ``J``'s.

Why one-site and not DMRG (two-site): a two-site fibre costs ``R² n²`` evaluations per bond
against ``R² n`` here, i.e. 128× more for the ``none`` reshape, and evaluations dominate the cost
for robot densities; the geometric growth recovers the rank profile in ``log₂ r`` sweeps instead
of DMRG's one or two (``tango bench tt`` compares both peers' approaches).

Stopping
--------
After every sweep the train is evaluated on ``n_validation`` uniformly random grid points that
were evaluated exactly beforehand (drawn independently of the pivots). The cross stops when the
relative RMS error there is ``≤ cross_rtol`` (default ``rtol / 2``), or ``≤ 0.9 rtol`` (the
rounding target) on a sweep that gained less than 10 % over the previous one (both reported as
``converged``: the returned train meets ``rtol``; the second case spares the sweeps that would
only buy rounding headroom, 44 % of the evaluations on panda7), when ``max_sweeps`` or
``max_evals`` is reached, or when the error stagnates (no 10 % gain over 4 sweeps while the
revealed ranks stop growing). A sweep that gains less than 30 % doubles the kick (exploration
with random extra pivots besides the maxvol ones). :class:`ConvergenceWarning` is raised when
the returned train's validation error is above ``rtol``. Finally the train is *rounded*: TT-SVD
truncation (:meth:`TensorTrain.round`) at the largest tolerance whose validation error stays
``≤ 0.9 rtol`` (bisection), which removes the rank overshoot of the cross.

Guarantee: none in the worst case (a cross only sees the points it evaluates); the reported
validation error is an unbiased estimate of the relative RMS error over the grid for the
unrounded train and slightly optimistic (one tuned scalar) for the rounded one.

Cache
-----
Every grid point is evaluated at most once: requests are keyed by their C-ordered flat tensor
index (int64) and looked up with ``searchsorted`` in sorted arrays (no per-point Python work).
"""

from __future__ import annotations

import math
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner._rng import RngLike, as_generator
from tango_planner.errors import ConfigError, ConvergenceWarning, InputError
from tango_planner.tt._blas import one_blas_thread
from tango_planner.tt.grid import JointGrid
from tango_planner.tt.maxvol import rect_maxvol
from tango_planner.tt.tensor_train import (
    TensorTrain,
    _evaluate_unchecked,
    _left_orthogonalize,
    _svd,
    _truncate_right_to_left,
    _truncation_rank,
)

__all__ = ["CrossOptions", "CrossReport", "SweepRecord", "cross_approximate", "cross_tensor"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
#: Sweeps whose error on an eighth of the validation set exceeds this many times the target skip
#: the full validation (the subset error is then recorded).
_QUICK_FACTOR = 3.0
#: Stop when the last ``_STAGNATION_SWEEPS`` sweeps did not lower the best validation error below
#: ``err / _STAGNATION_GAIN``.
_STAGNATION_SWEEPS = 4
_STAGNATION_GAIN = 1.1
#: A sweep that does not lower the validation error below this fraction of the previous one
#: doubles the kick (up to ``max_rank / 4``).
_SLOW_PROGRESS = 0.7
#: The final rounding aims at this fraction of ``rtol``; a sweep that reaches it without a 10 %
#: gain over the previous sweep ends the cross (``converged``, see the module docstring).
_ROUND_TARGET = 0.9
StopReason = Literal["converged", "max_sweeps", "max_evals", "stagnated"]


@dataclass(frozen=True)
class SweepRecord:
    """State after one sweep.

    Attributes
    ----------
    sweep : int
        1-based sweep number.
    direction : {"lr", "rl"}
        Left-to-right or right-to-left.
    n_evals : int
        Cumulative distinct evaluations of ``f`` (including the validation set).
    max_rank : int
        Largest rank of the (unrounded) train.
    n_params : int
        Parameters of the (unrounded) train.
    validation_error : float
        Relative RMS error on the validation set.
    time_s : float
        Wall time since the start, s.
    """

    sweep: int
    direction: str
    n_evals: int
    max_rank: int
    n_params: int
    validation_error: float
    time_s: float


@dataclass(frozen=True)
class CrossOptions:
    """Options of TT-cross (:func:`cross_approximate`, :func:`cross_tensor`).

    Attributes
    ----------
    rtol : float
        Target relative RMS error of the returned (rounded) train, in ``(0, 1)``.
    max_rank : int
        Cap on every rank during the cross (≥ 1).
    max_sweeps : int
        Budget of sweeps, one sweep = one pass over the cores in one direction (≥ 1).
    n_validation : int
        Held-out uniformly random grid points for the stopping test (≥ 1).
    max_evals : int or None
        Budget of distinct evaluations, checked after each sweep (≥ 1; ``None``: no budget).
    kick : int
        Extra pivots per bond and sweep on bonds that look resolved (≥ 0).
    init_rank : int
        Size of the random initial right index sets (≥ 1).
    cross_rtol : float or None
        Validation error at which the sweeps stop, in ``(0, 1)`` (``None``: ``rtol / 2``,
        leaving room for the final rounding).
    inner_rtol : float or None
        Relative SVD truncation of each fibre, in ``(0, 1)`` (``None``: ``cross_rtol / 10``).
    batch_size : int
        Largest batch passed to the black box (≥ 1).
    round_result : bool
        Round the result to the validation target (default) or return the raw cross.

    Raises
    ------
    ConfigError
        A field out of its range (on construction).
    """

    rtol: float = field(default=1e-3, metadata={
        "help": "TT-cross relative validation error target, in (0, 1)"})
    max_rank: int = field(default=128, metadata={"help": "TT-cross maximum rank (≥ 1)"})
    max_sweeps: int = field(default=30, metadata={
        "help": "TT-cross maximum sweeps (≥ 1; paper n_nswp = 30)"})
    n_validation: int = field(default=10_000, metadata={
        "help": "held-out random grid points for the stopping test (≥ 1)"})
    max_evals: int | None = field(default=None, metadata={
        "help": "budget of distinct evaluations, checked after each sweep (≥ 1; None: none)"})
    kick: int = field(default=2, metadata={
        "help": "extra pivots per bond and sweep on bonds that look resolved (≥ 0)"})
    init_rank: int = field(default=2, metadata={
        "help": "size of the random initial right index sets (≥ 1)"})
    cross_rtol: float | None = field(default=None, metadata={
        "help": "validation error at which the sweeps stop, in (0, 1) (None: rtol / 2)"})
    inner_rtol: float | None = field(default=None, metadata={
        "help": "relative SVD truncation of each fibre, in (0, 1) (None: cross_rtol / 10)"})
    batch_size: int = field(default=1 << 16, metadata={
        "help": "largest batch passed to the black box (≥ 1)"})
    round_result: bool = field(default=True, metadata={
        "help": "round the result to the validation target (else the raw cross)"})

    def __post_init__(self) -> None:
        _check_options(self.rtol, self.max_rank, self.max_sweeps, self.n_validation, self.kick,
                       self.init_rank, self.cross_rtol, self.inner_rtol, self.max_evals,
                       self.batch_size)


@dataclass(frozen=True)
class CrossReport:
    """What a TT-cross run did.

    Attributes
    ----------
    n_evals : int
        Distinct grid points at which ``f`` was evaluated (pivots + validation set).
    n_requested : int
        Entries requested by the algorithm, including cache hits.
    n_validation : int
        Size of the held-out validation set (part of ``n_evals``).
    n_sweeps : int
        Sweeps done (one sweep = one pass over the cores in one direction).
    time_s : float
        Total wall time, s.
    time_eval_s : float
        Part of ``time_s`` spent inside ``f``, s.
    ranks : tuple of int
        Ranks of the returned (rounded) train.
    n_params : int
        Parameters of the returned train.
    ranks_cross : tuple of int
        Ranks before the final rounding.
    n_params_cross : int
        Parameters before the final rounding.
    validation_error : float
        Relative RMS error of the returned train on the validation set.
    validation_error_cross : float
        The same before rounding.
    round_rtol : float
        Tolerance used by the final rounding (0 if none was applied).
    converged : bool
        Whether the returned train's validation error is ``≤ rtol``.
    stop_reason : {"converged", "max_sweeps", "max_evals", "stagnated"}
        Why the sweeps stopped.
    rtol : float
        Requested relative accuracy.
    max_rank : int
        Rank cap.
    history : tuple of SweepRecord
        One record per sweep.
    """

    n_evals: int
    n_requested: int
    n_validation: int
    n_sweeps: int
    time_s: float
    time_eval_s: float
    ranks: tuple[int, ...]
    n_params: int
    ranks_cross: tuple[int, ...]
    n_params_cross: int
    validation_error: float
    validation_error_cross: float
    round_rtol: float
    converged: bool
    stop_reason: StopReason
    rtol: float
    max_rank: int
    history: tuple[SweepRecord, ...]

    def summary(self) -> str:
        """One line: evaluations, sweeps, time, ranks, error, stop reason."""
        return (f"{self.n_evals} evals ({self.n_requested} requested), {self.n_sweeps} sweeps, "
                f"{self.time_s:.3g} s ({self.time_eval_s:.3g} s in f), max rank "
                f"{max(self.ranks)} ({max(self.ranks_cross)} before rounding), "
                f"{self.n_params} params, validation error {self.validation_error:.3g}, "
                f"stopped: {self.stop_reason}")


class _Cache:
    """Values of ``fun`` at multi-indices, each grid point evaluated once.

    Keys are C-ordered flat tensor indices kept in a large sorted array plus a small sorted
    buffer that is merged in when it grows past an eighth of the large one.
    """

    def __init__(self, fun: Callable[[IntArray], FloatArray], shape: tuple[int, ...],
                 batch_size: int) -> None:
        self.fun = fun
        self.shape = shape
        strides = np.ones(len(shape), dtype=np.int64)
        for k in range(len(shape) - 2, -1, -1):
            strides[k] = strides[k + 1] * shape[k + 1]
        self.strides = strides
        self.batch_size = batch_size
        self.keys = np.zeros(0, dtype=np.int64)
        self.vals = np.zeros(0)
        self.buf_keys = np.zeros(0, dtype=np.int64)
        self.buf_vals = np.zeros(0)
        self.n_evals = 0
        self.n_requested = 0
        self.time_eval = 0.0

    def _lookup(self, keys: IntArray, table: IntArray, vals: FloatArray,
                out: FloatArray, found: NDArray[np.bool_]) -> None:
        if table.size == 0:
            return
        pos = np.searchsorted(table, keys)
        pos_c = np.minimum(pos, table.size - 1)
        hit = (table[pos_c] == keys) & ~found
        out[hit] = vals[pos_c[hit]]
        found |= hit

    def _evaluate(self, idx: IntArray) -> FloatArray:
        out = np.empty(idx.shape[0])
        t0 = time.perf_counter()
        for s in range(0, idx.shape[0], self.batch_size):
            part = idx[s : s + self.batch_size]
            y = np.asarray(self.fun(part), dtype=np.float64)
            if y.shape != (part.shape[0],):
                raise InputError(
                    f"the black box must return one value per point: expected shape "
                    f"({part.shape[0]},), got {y.shape}")
            if not np.all(np.isfinite(y)):
                bad = int(np.flatnonzero(~np.isfinite(y))[0])
                raise InputError(
                    f"the black box returned {y[bad]} at tensor index {part[bad].tolist()}; "
                    "it must be finite everywhere on the grid (hint: clip or floor the density)")
            out[s : s + self.batch_size] = y
        self.time_eval += time.perf_counter() - t0
        self.n_evals += idx.shape[0]
        return out

    def __call__(self, idx: IntArray) -> FloatArray:
        m = idx.shape[0]
        self.n_requested += m
        flat = idx @ self.strides
        uniq, first, inv = np.unique(flat, return_index=True, return_inverse=True)
        vals = np.empty(uniq.size)
        found = np.zeros(uniq.size, dtype=bool)
        self._lookup(uniq, self.keys, self.vals, vals, found)
        self._lookup(uniq, self.buf_keys, self.buf_vals, vals, found)
        miss = np.flatnonzero(~found)
        if miss.size:
            new_vals = self._evaluate(idx[first[miss]])
            vals[miss] = new_vals
            new_keys = uniq[miss]  # sorted, as uniq is
            pos = np.searchsorted(self.buf_keys, new_keys)
            self.buf_keys = np.insert(self.buf_keys, pos, new_keys)
            self.buf_vals = np.insert(self.buf_vals, pos, new_vals)
            if self.buf_keys.size > max(1 << 15, self.keys.size // 8):
                pos = np.searchsorted(self.keys, self.buf_keys)
                self.keys = np.insert(self.keys, pos, self.buf_keys)
                self.vals = np.insert(self.vals, pos, self.buf_vals)
                self.buf_keys = np.zeros(0, dtype=np.int64)
                self.buf_vals = np.zeros(0)
        return vals[inv.reshape(-1)]


def _fiber_indices(left: IntArray, k: int, n: int, right: IntArray) -> IntArray:
    """Multi-indices ``(left[a], i, right[b])`` of shape (R_left * n * R_right, d)."""
    rl, rr = left.shape[0], right.shape[0]
    d = left.shape[1] + 1 + right.shape[1]
    out = np.empty((rl, n, rr, d), dtype=np.int64)
    out[:, :, :, :k] = left[:, None, None, :]
    out[:, :, :, k] = np.arange(n)[None, :, None]
    out[:, :, :, k + 1 :] = right[None, None, :, :]
    return out.reshape(-1, d)


def _check_options(rtol: float, max_rank: int, max_sweeps: int, n_validation: int,
                   kick: int, init_rank: int, cross_rtol: float | None,
                   inner_rtol: float | None, max_evals: int | None, batch_size: int) -> None:
    if not (np.isfinite(rtol) and 0 < rtol < 1):
        raise ConfigError(f"rtol must be in (0, 1), got {rtol}")
    for name, value, low in (("max_rank", max_rank, 1), ("max_sweeps", max_sweeps, 1),
                             ("n_validation", n_validation, 1), ("kick", kick, 0),
                             ("init_rank", init_rank, 1), ("batch_size", batch_size, 1)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < low:
            raise ConfigError(f"{name} must be an integer >= {low}, got {value!r}")
    for name, tol in (("cross_rtol", cross_rtol), ("inner_rtol", inner_rtol)):
        if tol is not None and not (np.isfinite(tol) and 0 < tol < 1):
            raise ConfigError(f"{name} must be in (0, 1) or None, got {tol}")
    if max_evals is not None and (isinstance(max_evals, bool) or max_evals < 1):
        raise ConfigError(f"max_evals must be an integer >= 1 or None, got {max_evals!r}")


@dataclass(frozen=True)
class _Validation:
    """The held-out validation set of a cross and the errors of trains on it.

    Attributes
    ----------
    idx : ndarray of int64, shape (n_val, d)
        Grid multi-indices, drawn independently of the pivots (the whole grid if it is small).
    y : ndarray of shape (n_val,)
        Exact values of the black box there.
    norm : float
        ``‖y‖`` (1 for an all-zero sample: errors are then absolute).
    n_quick : int
        Size of the leading subset used for the quick look (an eighth, at least 1).
    quick_norm : float
        ``‖y[:n_quick]‖`` (1 if zero).
    """

    idx: IntArray
    y: FloatArray
    norm: float
    n_quick: int
    quick_norm: float

    @classmethod
    def draw(cls, cache: _Cache, shape: tuple[int, ...], n_validation: int,
             gen: np.random.Generator) -> _Validation:
        """Draw ``min(n_validation, prod(shape))`` points and evaluate them through ``cache``.

        Draws ``n_val × d`` integers from ``gen`` unless the set is the whole grid.
        """
        n_val = int(min(n_validation, math.prod(shape)))
        if n_val == math.prod(shape):
            idx = np.stack(np.unravel_index(np.arange(n_val), shape), axis=1).astype(np.int64)
        else:
            idx = gen.integers(0, np.asarray(shape), size=(n_val, len(shape)), dtype=np.int64)
        y = cache(idx)
        norm = float(np.linalg.norm(y))
        if norm == 0.0:
            norm = 1.0  # an all-zero sample: report absolute errors
        n_quick = max(1, n_val // 8)
        return cls(idx, y, norm, n_quick, float(np.linalg.norm(y[:n_quick])) or 1.0)

    def error(self, cores: list[FloatArray] | tuple[FloatArray, ...]) -> float:
        """Relative RMS error ``‖tt(idx) − y‖ / ‖y‖`` of the train with these cores."""
        return float(np.linalg.norm(_evaluate_unchecked(cores, self.idx) - self.y) / self.norm)

    def sweep_error(self, cores: list[FloatArray], cross_rtol: float) -> float:
        """:meth:`error`, or the error on the quick subset alone when that one is above
        ``_QUICK_FACTOR · cross_rtol`` (far from the target: the full set is not needed)."""
        yq = _evaluate_unchecked(cores, self.idx[: self.n_quick])
        quick = float(np.linalg.norm(yq - self.y[: self.n_quick]) / self.quick_norm)
        if quick > _QUICK_FACTOR * cross_rtol:
            return quick
        return self.error(cores)


def _check_shape(shape: tuple[int, ...]) -> tuple[int, ...]:
    """``shape`` as a tuple of ints, checked non-empty, positive and below 2^62 entries.

    Raises
    ------
    ConfigError
        An empty shape, a size < 1, or more than 2^62 entries.
    """
    shape = tuple(int(n) for n in shape)
    if len(shape) == 0 or min(shape) < 1:
        raise ConfigError(f"shape must be non-empty with sizes >= 1, got {shape}")
    if math.prod(shape) > 2**62:
        raise ConfigError(f"tensor of shape {shape} has more than 2^62 entries")
    return shape


def _start_indices(start: ArrayLike | None, shape: tuple[int, ...]) -> IntArray | None:
    """``start`` as int64 multi-indices of shape ``(m, d)`` (one row may be given flat).

    Raises
    ------
    InputError
        Not integer, not ``d`` columns, or outside ``shape``.
    """
    if start is None:
        return None
    d = len(shape)
    start_idx = np.asarray(start)
    if start_idx.ndim == 1:
        start_idx = start_idx[None, :]
    if (start_idx.ndim != 2 or start_idx.shape[1] != d or start_idx.dtype.kind not in "iu"
            or np.any(start_idx < 0) or np.any(start_idx >= np.asarray(shape))):
        raise InputError(
            f"start must be integer multi-indices of shape (m, {d}) inside {shape}, got "
            f"array of shape {np.shape(start)}")
    return start_idx.astype(np.int64)


def _initial_right_sets(shape: tuple[int, ...], init_rank: int, max_rank: int,
                        start_idx: IntArray | None, gen: np.random.Generator) -> list[IntArray]:
    """Nested right index sets ``J[k]`` over modes ``k..d-1`` for ``k = d-1, …, 1``.

    ``J[k]`` is ``min(init_rank, n_k R_{k+1}, max_rank)`` random extensions of ``J[k+1]``
    (drawn from ``gen``, ``k`` descending) joined with the distinct tails of ``start_idx``,
    deduplicated (sorted) and capped at ``max_rank`` rows. ``J[0]`` and ``J[d]`` are the
    trivial one-row sets.

    Returns
    -------
    list of ndarray of int64, length d + 1
        ``right[k]`` of shape ``(R_k, d - k)``.
    """
    d = len(shape)
    right: list[IntArray] = [np.zeros((1, d - k), dtype=np.int64) for k in range(d + 1)]
    for k in range(d - 1, 0, -1):
        nxt = right[k + 1]
        cand = nxt.shape[0] * shape[k]
        r = min(init_rank, cand, max_rank)
        rows: list[IntArray] = []
        if start_idx is not None:
            rows.append(np.unique(start_idx[:, k:], axis=0)[:max_rank])
        pick = gen.choice(cand, size=r, replace=False)
        i, b = np.divmod(pick, nxt.shape[0])
        rows.append(np.concatenate([i[:, None], nxt[b]], axis=1))
        right[k] = np.unique(np.concatenate(rows, axis=0), axis=0)[:max_rank]
    return right


@dataclass
class _CrossState:
    """What the alternating cross carries from sweep to sweep.

    Attributes
    ----------
    shape : tuple of int
        Mode sizes ``(n_0, …, n_{d-1})``.
    left, right : list of ndarray of int64, length d + 1
        Nested index sets: ``left[k]`` of shape ``(R_k, k)``, ``right[k]`` of shape
        ``(R_k, d - k)``.
    cores : list of ndarray
        Current cores, ``cores[k]`` of shape ``(R_k, n_k, R_{k+1})``.
    inner_rtol : float
        Relative SVD truncation of each fibre.
    max_rank : int
        Cap on every rank.
    kick, kick_now : int
        Base and current number of extra pivots per bond (doubled on slow progress).
    rho_sum : int
        Sum of the revealed SVD ranks in the running sweep.
    rho_hist : list of int
        ``rho_sum`` of every finished sweep that did not stop the cross.
    history : list of SweepRecord
        One record per finished sweep.
    """

    shape: tuple[int, ...]
    left: list[IntArray]
    right: list[IntArray]
    cores: list[FloatArray]
    inner_rtol: float
    max_rank: int
    kick: int
    kick_now: int
    rho_sum: int = 0
    rho_hist: list[int] = field(default_factory=list)
    history: list[SweepRecord] = field(default_factory=list)

    def select(self, u: FloatArray, s: FloatArray, n_cols: int,
               gen: np.random.Generator) -> tuple[IntArray, FloatArray]:
        """Pivot rows of a fibre unfolding and the interpolation coefficients.

        Parameters
        ----------
        u : ndarray of shape (n_rows_fibre, n_sv)
            Left singular vectors of the unfolding.
        s : ndarray of shape (n_sv,)
            Its singular values.
        n_cols : int
            Columns of the unfolding (the size of the index set on the other side).
        gen : Generator
            Draws the exploration rows (only when some are due).

        Returns
        -------
        sel : ndarray of int64, shape (n_sel,)
            Selected rows: rectangular-maxvol rows of the numerical-rank part ``u[:, :ρ]``,
            plus random exploration rows when the target exceeds ρ by more than 1.
        coef : ndarray of shape (n_rows_fibre, n_sel)
            ``u_ρ u_ρ[sel]^+``, exact on the selected rows.

        Notes
        -----
        The target size is ``ρ + kick_now``, or ``max(2ρ, ρ + kick_now)`` when nothing was
        discarded (the bond is limited by the other side), capped at ``max_rank`` and the
        number of rows. Adds ρ to :attr:`rho_sum`.
        """
        n_avail = u.shape[0]
        rho = _truncation_rank(s, self.inner_rtol * float(np.linalg.norm(s)), self.max_rank)
        self.rho_sum += rho
        if rho >= min(n_cols, s.size):  # nothing discarded: bond limited by the other side
            target = max(2 * rho, rho + self.kick_now)
        else:
            target = rho + self.kick_now
        n_rows = int(min(target, self.max_rank, n_avail))
        n_rand = min((n_rows - rho) // 2, n_avail - n_rows)
        sel, coef = rect_maxvol(u[:, :rho], n_rows - max(n_rand, 0))
        if n_rand > 0:  # exploration: random rows besides the maxvol ones
            free = np.setdiff1d(np.arange(n_avail), sel)
            extra = gen.choice(free, size=min(n_rand, free.size), replace=False)
            sel = np.concatenate([sel, extra])
            coef = u[:, :rho] @ np.linalg.pinv(u[sel, :rho])
        return sel, coef

    def fibre(self, cache: _Cache, k: int) -> FloatArray:
        """``F[a, i, b] = f(left[k][a], i, right[k+1][b])`` flattened C-order (one batch)."""
        return cache(_fiber_indices(self.left[k], k, self.shape[k], self.right[k + 1]))

    def sweep_left_to_right(self, cache: _Cache, gen: np.random.Generator) -> None:
        """Update ``left[1..d-1]`` and every core, cores ``0..d-2`` as interpolations and the
        last core as its fibre (module docstring, steps 1-3)."""
        d = len(self.shape)
        for k in range(d - 1):
            n = self.shape[k]
            fib = self.fibre(cache, k)
            rl, rr = self.left[k].shape[0], self.right[k + 1].shape[0]
            u, s, _ = _svd(fib.reshape(rl * n, rr))
            sel, coef = self.select(u, s, rr, gen)
            a, i = np.divmod(sel, n)
            self.left[k + 1] = np.concatenate([self.left[k][a], i[:, None]], axis=1)
            self.cores[k] = coef.reshape(rl, n, sel.size)
        k = d - 1
        self.cores[k] = self.fibre(cache, k).reshape(self.left[k].shape[0], self.shape[k], 1)

    def sweep_right_to_left(self, cache: _Cache, gen: np.random.Generator) -> None:
        """Mirror of :meth:`sweep_left_to_right`: update ``right[d-1..1]``, cores ``d-1..1``
        as interpolations (of the transposed unfolding) and core 0 as its fibre."""
        d = len(self.shape)
        for k in range(d - 1, 0, -1):
            n = self.shape[k]
            fib = self.fibre(cache, k)
            rl, rr = self.left[k].shape[0], self.right[k + 1].shape[0]
            u, s, _ = _svd(fib.reshape(rl, n * rr).T)
            sel, coef = self.select(u, s, rl, gen)
            i, b = np.divmod(sel, rr)
            self.right[k] = np.concatenate([i[:, None], self.right[k + 1][b]], axis=1)
            self.cores[k] = coef.T.reshape(sel.size, n, rr)
        self.cores[0] = self.fibre(cache, 0).reshape(1, self.shape[0], self.right[1].shape[0])

    def record(self, sweep: int, direction: str, n_evals: int, err: float,
               t_start: float) -> SweepRecord:
        """Append (and return) the :class:`SweepRecord` of the sweep just finished."""
        ranks = [1, *(c.shape[2] for c in self.cores)]
        self.history.append(SweepRecord(sweep, direction, n_evals, max(ranks),
                                        int(sum(c.size for c in self.cores)), err,
                                        time.perf_counter() - t_start))
        return self.history[-1]

    def stop_reason(self, err: float, n_evals: int, rtol: float, cross_rtol: float,
                    max_evals: int | None) -> StopReason | None:
        """Why the cross stops after the sweep just recorded, or ``None`` to go on.

        In this order: ``converged`` at ``err ≤ cross_rtol``; ``max_evals`` on the budget;
        ``converged`` within the rounding target ``_ROUND_TARGET · rtol`` without a 10 % gain;
        ``stagnated`` without a 10 % gain over ``_STAGNATION_SWEEPS`` sweeps while the revealed
        ranks stopped growing. When it goes on, it files the sweep's revealed ranks in
        :attr:`rho_hist` and sets :attr:`kick_now` (doubled on slow progress, else the base).
        """
        history = self.history
        if err <= cross_rtol:
            return "converged"
        if max_evals is not None and n_evals >= max_evals:
            return "max_evals"
        if (err <= _ROUND_TARGET * rtol and len(history) >= 2
                and err > history[-2].validation_error / _STAGNATION_GAIN):
            # already within the rounding target and no longer improving: more sweeps
            # would only buy rounding headroom (measured on panda7: 5 M evaluations for
            # nothing), so the returned train meets rtol now
            return "converged"
        self.rho_hist.append(self.rho_sum)
        self.rho_sum = 0
        if len(history) > _STAGNATION_SWEEPS + 1:
            best_before = min(h.validation_error for h in history[-_STAGNATION_SWEEPS - 1 : -1])
            old_rho = self.rho_hist[-_STAGNATION_SWEEPS - 1]
            if best_before <= _STAGNATION_GAIN * err and self.rho_hist[-1] <= 1.1 * old_rho:
                return "stagnated"
        # slow progress: explore more (double the kick); good progress: back to the base kick
        if len(history) >= 2 and err > _SLOW_PROGRESS * history[-2].validation_error:
            self.kick_now = min(2 * self.kick_now, max(self.kick, self.max_rank // 4))
        else:
            self.kick_now = self.kick
        return None


def _run_sweeps(state: _CrossState, cache: _Cache, val: _Validation, opts: CrossOptions,
                cross_rtol: float, gen: np.random.Generator, t_start: float,
                on_sweep: Callable[[SweepRecord], None] | None) -> tuple[float, int, StopReason]:
    """Alternate sweeps (left-to-right first) until a stop reason or ``opts.max_sweeps``.

    Returns
    -------
    err : float
        Validation error after the last sweep (``inf`` if none ran).
    n_sweeps : int
    stop_reason : {"converged", "max_sweeps", "max_evals", "stagnated"}
    """
    err = math.inf
    sweep = 0
    while sweep < opts.max_sweeps:
        direction = "lr" if sweep % 2 == 0 else "rl"
        if direction == "lr":
            state.sweep_left_to_right(cache, gen)
        else:
            state.sweep_right_to_left(cache, gen)
        sweep += 1
        err = val.sweep_error(state.cores, cross_rtol)
        rec = state.record(sweep, direction, cache.n_evals, err, t_start)
        if on_sweep is not None:
            on_sweep(rec)
        reason = state.stop_reason(err, cache.n_evals, opts.rtol, cross_rtol, opts.max_evals)
        if reason is not None:
            return err, sweep, reason
    return err, sweep, "max_sweeps"


def _one_mode(state: _CrossState, cache: _Cache, val: _Validation,
              t_start: float) -> tuple[float, int, StopReason]:
    """A one-mode tensor: its one core is the whole fibre (exact; one sweep, converged)."""
    n = state.shape[0]
    f0 = cache(_fiber_indices(state.left[0], 0, n, state.right[1]))
    state.cores[0] = f0.reshape(1, n, 1)
    err = val.error(state.cores)
    state.history.append(SweepRecord(1, "lr", cache.n_evals, 1, n, err,
                                     time.perf_counter() - t_start))
    return err, 1, "converged"


def cross_tensor(
    fun: Callable[[IntArray], FloatArray],
    shape: tuple[int, ...],
    options: CrossOptions | None = None,
    *,
    rng: RngLike = None,
    start: ArrayLike | None = None,
    on_sweep: Callable[[SweepRecord], None] | None = None,
) -> tuple[TensorTrain, CrossReport]:
    """TT-cross of a black box defined on tensor multi-indices.

    Same algorithm and parameters as :func:`cross_approximate` (see the module docstring), but
    ``fun`` receives int64 multi-indices of shape ``(m, d)``, ``shape`` gives the modes and
    ``start`` is given as multi-indices of shape ``(m, d)``; ``on_sweep`` is called with the
    :class:`SweepRecord` of every finished sweep (progress; it cannot change the result).

    Returns
    -------
    tt : TensorTrain
    report : CrossReport

    Raises
    ------
    ConfigError
        An option out of range, or an empty / invalid ``shape``.
    InputError
        ``fun`` returned the wrong shape or non-finite values; ``start`` has the wrong shape.

    Warns
    -----
    ConvergenceWarning
        The budget (``max_sweeps``, ``max_evals``) or the rank cap stopped the sweeps before the
        validation error reached ``cross_rtol``.
    """
    opts = CrossOptions() if options is None else options
    if not isinstance(opts, CrossOptions):
        raise ConfigError(f"options must be a CrossOptions, got {type(opts).__name__}")
    rtol, shape, gen = opts.rtol, _check_shape(shape), as_generator(rng)
    t_start = time.perf_counter()
    cross_rtol = 0.5 * rtol if opts.cross_rtol is None else opts.cross_rtol
    inner_rtol = 0.1 * cross_rtol if opts.inner_rtol is None else opts.inner_rtol
    d = len(shape)
    cache = _Cache(fun, shape, opts.batch_size)

    with one_blas_thread():
        val = _Validation.draw(cache, shape, opts.n_validation, gen)
        start_idx = _start_indices(start, shape)
        state = _CrossState(
            shape=shape, left=[np.zeros((1, k), dtype=np.int64) for k in range(d + 1)],
            right=_initial_right_sets(shape, opts.init_rank, opts.max_rank, start_idx, gen),
            cores=[np.zeros((1, n, 1)) for n in shape], inner_rtol=inner_rtol,
            max_rank=opts.max_rank, kick=opts.kick, kick_now=opts.kick)
        if d == 1:
            err_cross, sweep, stop_reason = _one_mode(state, cache, val, t_start)
        else:
            err_cross, sweep, stop_reason = _run_sweeps(state, cache, val, opts, cross_rtol,
                                                        gen, t_start, on_sweep)
        tt_cross = TensorTrain(state.cores)
        tt, round_rtol, err_final = tt_cross, 0.0, err_cross
        if opts.round_result and d > 1:
            tt, round_rtol, err_final = _round_to_validation(
                state.cores, val.error, target=max(_ROUND_TARGET * rtol, err_cross * 1.05),
                rtol=rtol)

    if not err_final <= rtol:
        warnings.warn(
            f"TT-cross stopped on {stop_reason} after {sweep} sweeps and {cache.n_evals} "
            f"evaluations with validation error {err_final:.3g} > rtol {rtol:.3g}; "
            "hint: raise max_sweeps, max_evals or max_rank, or loosen rtol",
            ConvergenceWarning, stacklevel=3)
    report = CrossReport(
        n_evals=cache.n_evals, n_requested=cache.n_requested, n_validation=val.idx.shape[0],
        n_sweeps=sweep, time_s=time.perf_counter() - t_start, time_eval_s=cache.time_eval,
        ranks=tt.ranks, n_params=tt.n_params, ranks_cross=tt_cross.ranks,
        n_params_cross=tt_cross.n_params, validation_error=err_final,
        validation_error_cross=err_cross, round_rtol=round_rtol, converged=err_final <= rtol,
        stop_reason=stop_reason, rtol=rtol, max_rank=opts.max_rank, history=tuple(state.history))
    return tt, report


def _round_to_validation(
    cores: list[FloatArray],
    val_error: Callable[[list[FloatArray]], float],
    target: float,
    rtol: float,
) -> tuple[TensorTrain, float, float]:
    """Round at the largest tolerance (bisection in log scale) whose validation error ≤ target."""
    orth = _left_orthogonalize(cores)
    norm = float(np.linalg.norm(orth[-1]))
    scale = norm / math.sqrt(len(cores) - 1)

    def attempt(eps: float) -> tuple[list[FloatArray], float]:
        c = _truncate_right_to_left(list(orth), eps * scale, None)
        return c, val_error(c)

    lo, hi = rtol * 1e-3, min(0.99, rtol * 4.0)
    best_c, best_err = attempt(lo)
    best_eps = lo
    if best_err > target:  # even a tiny truncation is not good enough: keep it anyway
        return TensorTrain(best_c), best_eps, best_err
    c_hi, e_hi = attempt(hi)
    if e_hi <= target:
        return TensorTrain(c_hi), hi, e_hi
    for _ in range(10):
        mid = math.sqrt(lo * hi)
        c_mid, e_mid = attempt(mid)
        if e_mid <= target:
            lo, best_c, best_err, best_eps = mid, c_mid, e_mid, mid
        else:
            hi = mid
        if hi / lo < 1.15:
            break
    return TensorTrain(best_c), best_eps, best_err


def cross_approximate(
    f: Callable[[FloatArray], ArrayLike],
    grid: JointGrid,
    options: CrossOptions | None = None,
    *,
    rng: RngLike = None,
    start: ArrayLike | None = None,
    on_sweep: Callable[[SweepRecord], None] | None = None,
) -> tuple[TensorTrain, CrossReport]:
    """Tensor train of ``f`` on the bin centres of ``grid`` by rank-adaptive TT-cross.

    Parameters
    ----------
    f : callable
        Batched black box: configurations of shape ``(m, dof)`` (bin centres) → values of
        shape ``(m,)``, finite. Called with batches of at most ``batch_size`` points.
    grid : JointGrid
        Bins and reshape; the train has shape ``grid.shape``.
    options : CrossOptions, optional
        Tolerances, budgets and rank controls (default ``CrossOptions()``).
    rng : Generator, int or None
        Randomness of the initial index sets and the validation set.
    start : array_like of float, shape (m, dof), optional
        Configurations to seed the index sets with (e.g. a known high-density pose, useful when
        ``f`` is nearly zero almost everywhere).
    on_sweep : callable, optional
        Called with the :class:`SweepRecord` of every finished sweep (progress reporting).

    Returns
    -------
    tt : TensorTrain
        Shape ``grid.shape``.
    report : CrossReport
        Evaluations, sweeps, time, ranks, validation errors and why it stopped.

    Raises
    ------
    ConfigError
        ``grid`` is not a :class:`JointGrid` or ``options`` not a :class:`CrossOptions`.
    InputError
        ``f`` returned the wrong shape or non-finite values; ``start`` outside the limits.

    Warns
    -----
    ConvergenceWarning
        A budget or the rank cap stopped the sweeps before the validation target was met.

    Notes
    -----
    Algorithm, stopping rule, cache and the (absence of a worst-case) guarantee are described
    in the module docstring. Linear algebra runs with one BLAS thread, and so does ``f``; a
    costly ``f`` may parallelise internally over processes.
    """
    if not isinstance(grid, JointGrid):
        raise ConfigError(f"grid must be a JointGrid, got {type(grid).__name__}")
    start_multi = None if start is None else grid.configs_to_multi(start)

    def fun(idx: IntArray) -> FloatArray:
        q = grid.bins_to_configs(grid._multi_to_bins(idx))
        return np.asarray(f(q), dtype=np.float64)

    return cross_tensor(fun, grid.shape, options, rng=rng, start=start_multi, on_sweep=on_sweep)
