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
    rtol, max_rank, max_sweeps = opts.rtol, opts.max_rank, opts.max_sweeps
    n_validation, max_evals, kick, init_rank = (opts.n_validation, opts.max_evals, opts.kick,
                                                opts.init_rank)
    cross_rtol, inner_rtol = opts.cross_rtol, opts.inner_rtol
    batch_size, round_result = opts.batch_size, opts.round_result
    shape = tuple(int(n) for n in shape)
    if len(shape) == 0 or min(shape) < 1:
        raise ConfigError(f"shape must be non-empty with sizes >= 1, got {shape}")
    if math.prod(shape) > 2**62:
        raise ConfigError(f"tensor of shape {shape} has more than 2^62 entries")
    gen = as_generator(rng)
    cross_rtol = 0.5 * rtol if cross_rtol is None else cross_rtol
    inner_rtol = 0.1 * cross_rtol if inner_rtol is None else inner_rtol
    t_start = time.perf_counter()
    d = len(shape)
    cache = _Cache(fun, shape, batch_size)

    with one_blas_thread():
        # held-out validation set, evaluated exactly first
        n_val = int(min(n_validation, math.prod(shape)))
        if n_val == math.prod(shape):
            val_idx = np.stack(np.unravel_index(np.arange(n_val), shape), axis=1).astype(np.int64)
        else:
            val_idx = gen.integers(0, np.asarray(shape), size=(n_val, d), dtype=np.int64)
        val_y = cache(val_idx)
        val_norm = float(np.linalg.norm(val_y))
        if val_norm == 0.0:
            val_norm = 1.0  # an all-zero sample: report absolute errors

        def val_error(cores: list[FloatArray] | tuple[FloatArray, ...]) -> float:
            return float(np.linalg.norm(_evaluate_unchecked(cores, val_idx) - val_y) / val_norm)

        # a quick look at a subset first: far from the target, skip the full validation
        n_quick = max(1, n_val // 8)
        quick_norm = float(np.linalg.norm(val_y[:n_quick])) or 1.0

        def sweep_error(cores: list[FloatArray]) -> float:
            yq = _evaluate_unchecked(cores, val_idx[:n_quick])
            quick = float(np.linalg.norm(yq - val_y[:n_quick]) / quick_norm)
            if quick > _QUICK_FACTOR * cross_rtol:
                return quick
            return val_error(cores)

        # initial nested right index sets J[k], k = 1..d-1, over modes k..d-1
        start_idx = None
        if start is not None:
            start_idx = np.asarray(start)
            if start_idx.ndim == 1:
                start_idx = start_idx[None, :]
            if (start_idx.ndim != 2 or start_idx.shape[1] != d or start_idx.dtype.kind not in "iu"
                    or np.any(start_idx < 0) or np.any(start_idx >= np.asarray(shape))):
                raise InputError(
                    f"start must be integer multi-indices of shape (m, {d}) inside {shape}, got "
                    f"array of shape {np.shape(start)}")
            start_idx = start_idx.astype(np.int64)
        left: list[IntArray] = [np.zeros((1, k), dtype=np.int64) for k in range(d + 1)]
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

        cores: list[FloatArray] = [np.zeros((1, n, 1)) for n in shape]
        history: list[SweepRecord] = []
        rho_hist: list[int] = []
        stop_reason: StopReason = "max_sweeps"
        err = math.inf
        sweep = 0
        converged = False

        kick_now = kick
        rho_sum = 0

        def select(u: FloatArray, s: FloatArray, n_cols: int) -> tuple[IntArray, FloatArray]:
            """Pivot rows of ``u`` (fibre rows) and interpolation coefficients."""
            nonlocal rho_sum
            n_avail = u.shape[0]
            rho = _truncation_rank(s, inner_rtol * float(np.linalg.norm(s)), max_rank)
            rho_sum += rho
            if rho >= min(n_cols, s.size):  # nothing discarded: bond limited by the other side
                target = max(2 * rho, rho + kick_now)
            else:
                target = rho + kick_now
            n_rows = int(min(target, max_rank, n_avail))
            n_rand = min((n_rows - rho) // 2, n_avail - n_rows)
            sel, coef = rect_maxvol(u[:, :rho], n_rows - max(n_rand, 0))
            if n_rand > 0:  # exploration: random rows besides the maxvol ones
                free = np.setdiff1d(np.arange(n_avail), sel)
                extra = gen.choice(free, size=min(n_rand, free.size), replace=False)
                sel = np.concatenate([sel, extra])
                coef = u[:, :rho] @ np.linalg.pinv(u[sel, :rho])
            return sel, coef

        if d == 1:
            f0 = cache(_fiber_indices(left[0], 0, shape[0], right[1]))
            cores[0] = f0.reshape(1, shape[0], 1)
            err = val_error(cores)
            history.append(SweepRecord(1, "lr", cache.n_evals, 1, shape[0], err,
                                       time.perf_counter() - t_start))
            sweep = 1
            converged = True
            stop_reason = "converged"
        while not converged and sweep < max_sweeps:
            direction = "lr" if sweep % 2 == 0 else "rl"
            if direction == "lr":
                for k in range(d - 1):
                    n = shape[k]
                    fib = cache(_fiber_indices(left[k], k, n, right[k + 1]))
                    rl, rr = left[k].shape[0], right[k + 1].shape[0]
                    mat = fib.reshape(rl * n, rr)
                    u, s, _ = _svd(mat)
                    sel, coef = select(u, s, rr)
                    a, i = np.divmod(sel, n)
                    left[k + 1] = np.concatenate([left[k][a], i[:, None]], axis=1)
                    cores[k] = coef.reshape(rl, n, sel.size)
                k = d - 1
                fib = cache(_fiber_indices(left[k], k, shape[k], right[k + 1]))
                cores[k] = fib.reshape(left[k].shape[0], shape[k], 1)
            else:
                for k in range(d - 1, 0, -1):
                    n = shape[k]
                    fib = cache(_fiber_indices(left[k], k, n, right[k + 1]))
                    rl, rr = left[k].shape[0], right[k + 1].shape[0]
                    mat_t = fib.reshape(rl, n * rr).T
                    u, s, _ = _svd(mat_t)
                    sel, coef = select(u, s, rl)
                    i, b = np.divmod(sel, rr)
                    right[k] = np.concatenate([i[:, None], right[k + 1][b]], axis=1)
                    cores[k] = coef.T.reshape(sel.size, n, rr)
                fib = cache(_fiber_indices(left[0], 0, shape[0], right[1]))
                cores[0] = fib.reshape(1, shape[0], right[1].shape[0])
            sweep += 1
            err = sweep_error(cores)
            ranks = [1, *(c.shape[2] for c in cores)]
            history.append(SweepRecord(sweep, direction, cache.n_evals, max(ranks),
                                       int(sum(c.size for c in cores)), err,
                                       time.perf_counter() - t_start))
            if on_sweep is not None:
                on_sweep(history[-1])
            if err <= cross_rtol:
                converged = True
                stop_reason = "converged"
                break
            if max_evals is not None and cache.n_evals >= max_evals:
                stop_reason = "max_evals"
                break
            if (err <= _ROUND_TARGET * rtol and len(history) >= 2
                    and err > history[-2].validation_error / _STAGNATION_GAIN):
                # already within the rounding target and no longer improving: more sweeps
                # would only buy rounding headroom (measured on panda7: 5 M evaluations for
                # nothing), so the returned train meets rtol now
                converged = True
                stop_reason = "converged"
                break
            rho_hist.append(rho_sum)
            rho_sum = 0
            if len(history) > _STAGNATION_SWEEPS + 1:
                best_before = min(h.validation_error for h in history[-_STAGNATION_SWEEPS - 1 : -1])
                old_rho = rho_hist[-_STAGNATION_SWEEPS - 1]
                if best_before <= _STAGNATION_GAIN * err and rho_hist[-1] <= 1.1 * old_rho:
                    stop_reason = "stagnated"
                    break
            # slow progress: explore more (double the kick); good progress: back to the base kick
            if len(history) >= 2 and err > _SLOW_PROGRESS * history[-2].validation_error:
                kick_now = min(2 * kick_now, max(kick, max_rank // 4))
            else:
                kick_now = kick

        tt_cross = TensorTrain(cores)
        err_cross = err
        round_rtol = 0.0
        tt = tt_cross
        err_final = err_cross
        if round_result and d > 1:
            tt, round_rtol, err_final = _round_to_validation(
                cores, val_error, target=max(_ROUND_TARGET * rtol, err_cross * 1.05), rtol=rtol)

    converged = err_final <= rtol
    if not converged:
        warnings.warn(
            f"TT-cross stopped on {stop_reason} after {sweep} sweeps and {cache.n_evals} "
            f"evaluations with validation error {err_final:.3g} > rtol {rtol:.3g}; "
            "hint: raise max_sweeps, max_evals or max_rank, or loosen rtol",
            ConvergenceWarning, stacklevel=3)
    report = CrossReport(
        n_evals=cache.n_evals,
        n_requested=cache.n_requested,
        n_validation=n_val,
        n_sweeps=sweep,
        time_s=time.perf_counter() - t_start,
        time_eval_s=cache.time_eval,
        ranks=tt.ranks,
        n_params=tt.n_params,
        ranks_cross=tt_cross.ranks,
        n_params_cross=tt_cross.n_params,
        validation_error=err_final,
        validation_error_cross=err_cross,
        round_rtol=round_rtol,
        converged=converged,
        stop_reason=stop_reason,
        rtol=rtol,
        max_rank=max_rank,
        history=tuple(history),
    )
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
