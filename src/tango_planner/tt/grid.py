"""The :class:`JointGrid`: bins over the joint box and the reshape into a tensor's modes.

Each joint ``j`` of a robot with limits ``[lo_j, hi_j]`` is split into ``B`` equal bins of width
``w_j = (hi_j − lo_j) / B``; bin ``b`` has centre ``lo_j + (b + ½) w_j``. Three index spaces:

* **configurations** ``q`` of shape ``(n, dof)`` (floats inside the limits);
* **bin indices** ``b`` of shape ``(n, dof)`` (ints in ``[0, B)``);
* **tensor multi-indices** ``m`` of shape ``(n, d_tt)`` of the reshaped tensor of shape
  :attr:`JointGrid.shape`.

Reshapes (all digits are **most-significant first**):

``"none"``
    ``d_tt = dof`` modes of size ``B``; ``m = b``.
``"paper"``
    The paper's: the C-ordered ``B^dof`` array (joint 1 slowest) is reshaped in C order into
    ``k`` modes of size ``M`` with ``M^k = B^dof``. Equivalently ``m`` holds the base-``M``
    digits of the flat index ``F = Σ_j b_j B^{dof−1−j}``. By default ``M`` is the smallest
    size ``≥ 4`` with an integer ``k``, which reproduces the paper's choices
    (``128³ → 8⁷``, ``128⁴ → 4¹⁴``). When that rule gives no refinement (``M = B``, e.g.
    ``128⁷ = 2⁴⁹``) or an explicit ``mode_size`` does not divide evenly, the digits are
    *mixed radix*: ``k`` modes of size ``M`` then one last mode of size ``r < M`` with
    ``M^k·r = B^dof`` (``128⁷ → 4²⁴·2``, 25 modes); ``m`` is still the C-order reshape.
``"binary"``
    Per-joint base-``M`` digits (``M = 2`` by default: bits), **joint-major**:
    ``m = (digits of b_1, digits of b_2, ...)``; needs ``B = M^L``. For ``B = 2^L`` and
    ``M = 2`` this equals ``"paper"`` with ``mode_size=2``.
``"interleaved"``
    The same digits, **level-major** (bit-interleaved, Z-order):
    ``m = (d_1(b_1), ..., d_1(b_dof), d_2(b_1), ...)`` with ``d_1`` the most significant digit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner._rng import RngLike, as_generator
from tango_planner.errors import ConfigError, InputError

if TYPE_CHECKING:
    from tango_planner.robots.robot import Robot

__all__ = ["RESHAPES", "JointGrid", "ReshapeName", "paper_mode_size"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
ReshapeName = Literal["paper", "none", "binary", "interleaved"]
#: Accepted reshape names.
RESHAPES: tuple[str, ...] = ("paper", "none", "binary", "interleaved")
#: Flat grid indices are int64; the grid may have at most this many cells.
MAX_CELLS = 2**62


def _integer_log(n: int, base: int) -> int | None:
    """``k`` with ``base**k == n`` (k ≥ 1), or None."""
    if base < 2 or n < base:
        return None
    k = 0
    x = n
    while x % base == 0:
        x //= base
        k += 1
    return k if x == 1 else None


def _mixed_radix(n: int, m: int) -> tuple[int, int] | None:
    """``(k, r)`` with ``m**k * r == n``, ``k ≥ 1`` and ``1 ≤ r < m`` an integer, or None."""
    if m < 2 or n < m:
        return None
    k = 0
    x = n
    while x % m == 0:
        x //= m
        k += 1
    return (k, x) if k >= 1 and x < m else None


def paper_mode_size(bins: int, dof: int) -> int:
    """Smallest mode size ``M ≥ 4`` with ``M^k = bins^dof`` for an integer ``k ≥ 1``.

    Falls back to ``bins^dof`` itself (one mode) when the grid has fewer than 4 cells.
    Gives 8 for ``128³`` and 4 for ``128⁴``, the paper's reshapes.
    """
    n = bins**dof
    if n < 4:
        return n
    kmax = math.floor(math.log(n) / math.log(4)) + 1
    for k in range(kmax, 0, -1):
        m = round(n ** (1.0 / k))
        for cand in (m - 1, m, m + 1):
            if cand >= 4 and cand**k == n:
                return cand
    return n  # pragma: no cover - k = 1 always matches


@dataclass(frozen=True, eq=False)
class JointGrid:
    """Bins over a joint box and a reshape of the binned grid into tensor modes.

    Parameters
    ----------
    lower, upper : array_like of shape (dof,)
        Joint limits, ``lower < upper``, finite.
    bins : int
        Bins per joint, ``≥ 2`` (default 128, the paper's).
    reshape : {"paper", "none", "binary", "interleaved"}
        How bin indices become tensor multi-indices (see the module docstring).
    mode_size : int, optional
        Mode size ``M`` of the ``paper``, ``binary`` and ``interleaved`` reshapes (default:
        paper rule for ``paper``, 2 for the others). Must be ``None`` or ``bins`` for ``none``.

    Raises
    ------
    InputError
        Limits of the wrong shape, not finite, or not increasing.
    ConfigError
        Unknown reshape, ``bins < 2``, a mode size that does not factor the grid
        (``bins^dof`` not a power of ``M`` for ``paper``; ``bins`` not a power of ``M`` for
        ``binary``/``interleaved``), or a grid of more than ``2^62`` cells.
    """

    lower: FloatArray
    upper: FloatArray
    bins: int = 128
    reshape: ReshapeName = "paper"
    mode_size: int | None = None
    _digits: int = field(init=False, repr=False)
    _shape: tuple[int, ...] = field(init=False, repr=False)

    def __init__(self, lower: ArrayLike, upper: ArrayLike, bins: int = 128,
                 reshape: ReshapeName = "paper", mode_size: int | None = None) -> None:
        lo = np.array(lower, dtype=np.float64, ndmin=1)
        hi = np.array(upper, dtype=np.float64, ndmin=1)
        if lo.ndim != 1 or hi.shape != lo.shape or lo.size == 0:
            raise InputError(
                f"lower and upper must be 1-D arrays of equal length dof >= 1, got shapes "
                f"{np.shape(lower)} and {np.shape(upper)}")
        if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
            raise InputError("joint limits must be finite")
        if not np.all(lo < hi):
            j = int(np.flatnonzero(lo >= hi)[0])
            raise InputError(
                f"every lower limit must be below its upper limit: joint {j} has "
                f"[{lo[j]}, {hi[j]}]")
        if isinstance(bins, bool) or not isinstance(bins, (int, np.integer)) or bins < 2:
            raise ConfigError(f"bins must be an integer >= 2, got {bins!r}")
        bins = int(bins)
        if reshape not in RESHAPES:
            raise ConfigError(f"unknown reshape {reshape!r}; expected one of {', '.join(RESHAPES)}")
        dof = lo.size
        n_cells = bins**dof
        if n_cells > MAX_CELLS:
            raise ConfigError(
                f"grid too large: {bins}^{dof} = {n_cells} cells exceeds 2^62 (int64 flat "
                "indices); use fewer bins")
        if mode_size is not None and (isinstance(mode_size, bool) or mode_size < 2):
            raise ConfigError(f"mode_size must be an integer >= 2 or None, got {mode_size!r}")
        if reshape == "none":
            if mode_size not in (None, bins):
                raise ConfigError(
                    f"reshape 'none' has modes of size bins = {bins}; got mode_size={mode_size}")
            m = bins
            digits = 1
            shape = (bins,) * dof
        elif reshape == "paper":
            m = paper_mode_size(bins, dof) if mode_size is None else int(mode_size)
            if mode_size is None and m == bins and dof > 1 and _mixed_radix(n_cells, 4):
                m = 4  # 128^7 = 2^49: no uniform M ≥ 4 refines the grid; 4^24 · 2
            mixed = _mixed_radix(n_cells, m)
            if mixed is None:
                raise ConfigError(
                    f"reshape 'paper' needs bins^dof = {bins}^{dof} = {n_cells} to be a power of "
                    f"mode_size {m} (times a last factor < {m}); hint: use bins that are a power "
                    f"of {m}, or another mode_size")
            digits, r = mixed
            shape = (m,) * digits + ((r,) if r > 1 else ())
        else:
            m = 2 if mode_size is None else int(mode_size)
            kb = _integer_log(bins, m)
            if kb is None:
                raise ConfigError(
                    f"reshape {reshape!r} needs bins = {bins} to be a power of mode_size {m}; "
                    f"hint: bins = {m ** max(1, round(math.log(bins, m)))} or reshape 'none'")
            digits = kb
            shape = (m,) * (kb * dof)
        lo.setflags(write=False)
        hi.setflags(write=False)
        object.__setattr__(self, "lower", lo)
        object.__setattr__(self, "upper", hi)
        object.__setattr__(self, "bins", bins)
        object.__setattr__(self, "reshape", reshape)
        object.__setattr__(self, "mode_size", m)
        object.__setattr__(self, "_digits", digits)
        object.__setattr__(self, "_shape", shape)

    @classmethod
    def for_robot(cls, robot: Robot, bins: int = 128, reshape: ReshapeName = "paper",
                  mode_size: int | None = None) -> JointGrid:
        """Grid over ``robot.lower``/``robot.upper`` (same parameters as the constructor)."""
        return cls(robot.lower, robot.upper, bins=bins, reshape=reshape, mode_size=mode_size)

    # ------------------------------------------------------------------ properties
    @property
    def dof(self) -> int:
        """Number of joints."""
        return int(self.lower.size)

    @property
    def shape(self) -> tuple[int, ...]:
        """Mode sizes of the reshaped tensor."""
        return self._shape

    @property
    def ndim(self) -> int:
        """Number of tensor modes ``d_tt``."""
        return len(self._shape)

    @property
    def n_cells(self) -> int:
        """Number of grid cells, ``bins^dof``."""
        return int(self.bins**self.dof)

    @property
    def widths(self) -> FloatArray:
        """Bin widths per joint, shape ``(dof,)``."""
        return (self.upper - self.lower) / self.bins

    def describe(self) -> dict[str, object]:
        """JSON-serialisable parameters."""
        return {"lower": self.lower.tolist(), "upper": self.upper.tolist(), "bins": self.bins,
                "reshape": self.reshape, "mode_size": self.mode_size, "shape": list(self.shape)}

    def __repr__(self) -> str:
        return (f"JointGrid(dof={self.dof}, bins={self.bins}, reshape={self.reshape!r}, "
                f"shape={self.shape})")

    # ------------------------------------------------------------------ checks
    def _check_bins(self, b: ArrayLike, name: str = "bin indices") -> IntArray:
        arr = np.asarray(b)
        if arr.ndim == 1 and arr.shape[0] == self.dof:
            arr = arr[None, :]
        if arr.ndim != 2 or arr.shape[1] != self.dof:
            raise InputError(f"{name} must have shape (n, {self.dof}), got {np.shape(b)}")
        if arr.dtype.kind not in "iu":
            raise InputError(f"{name} must be integers, got dtype {arr.dtype}")
        arr = arr.astype(np.int64, copy=False)
        if arr.size and (arr.min() < 0 or arr.max() >= self.bins):
            raise InputError(
                f"{name} out of range: expected 0 <= b < {self.bins}, got values in "
                f"[{arr.min()}, {arr.max()}]")
        return arr

    def _check_multi(self, m: ArrayLike) -> IntArray:
        arr = np.asarray(m)
        if arr.ndim == 1 and arr.shape[0] == self.ndim:
            arr = arr[None, :]
        if arr.ndim != 2 or arr.shape[1] != self.ndim:
            raise InputError(
                f"multi-indices must have shape (n, {self.ndim}), got {np.shape(m)}")
        if arr.dtype.kind not in "iu":
            raise InputError(f"multi-indices must be integers, got dtype {arr.dtype}")
        arr = arr.astype(np.int64, copy=False)
        if arr.size and (arr.min() < 0 or np.any(arr.max(axis=0) >= np.asarray(self.shape))):
            raise InputError(f"multi-indices out of range for tensor shape {self.shape}")
        return arr

    # ------------------------------------------------------------------ maps
    def configs_to_bins(self, q: ArrayLike, atol: float = 1e-9) -> IntArray:
        """Bin of each joint value (a value on a bin edge goes to the upper bin).

        Parameters
        ----------
        q : array_like of shape (n, dof)
        atol : float
            Values up to ``atol`` outside the limits are clamped to the boundary bin.

        Returns
        -------
        ndarray of int64, shape (n, dof)

        Raises
        ------
        InputError
            Wrong shape, non-finite values, or values outside the limits by more than ``atol``.
        """
        qa = np.asarray(q, dtype=np.float64)
        if qa.ndim == 1 and qa.shape[0] == self.dof:
            qa = qa[None, :]
        if qa.ndim != 2 or qa.shape[1] != self.dof:
            raise InputError(f"configurations must have shape (n, {self.dof}), got {np.shape(q)}")
        if not np.all(np.isfinite(qa)):
            raise InputError("configurations contain NaN or inf")
        out = (qa < self.lower - atol) | (qa > self.upper + atol)
        if np.any(out):
            i, j = (int(x[0]) for x in np.nonzero(out))
            raise InputError(
                f"configuration {i}: joint {j} = {qa[i, j]:.6g} is outside its limits "
                f"[{self.lower[j]:.6g}, {self.upper[j]:.6g}]")
        b = np.floor((qa - self.lower) / self.widths).astype(np.int64)
        return np.clip(b, 0, self.bins - 1)

    def bins_to_configs(self, b: ArrayLike, *, jitter: bool = False,
                        rng: RngLike = None) -> FloatArray:
        """Bin centres (or uniform points inside the bins when ``jitter``).

        Parameters
        ----------
        b : array_like of int, shape (n, dof)
        jitter : bool
            Draw each coordinate uniformly inside its bin instead of returning the centre.
        rng : Generator, int or None
            Randomness for ``jitter``.

        Returns
        -------
        ndarray of shape (n, dof)

        Raises
        ------
        InputError
            Wrong shape, non-integer or out-of-range bins.
        """
        ba = self._check_bins(b)
        offset = np.full(ba.shape, 0.5)
        if jitter:
            offset = as_generator(rng).random(ba.shape)
        q = self.lower + (ba + offset) * self.widths
        return np.minimum(np.maximum(q, self.lower), self.upper)

    def bins_to_multi(self, b: ArrayLike) -> IntArray:
        """Tensor multi-indices of bin indices.

        Parameters
        ----------
        b : array_like of int, shape (n, dof)

        Returns
        -------
        ndarray of int64, shape (n, d_tt)

        Raises
        ------
        InputError
            Wrong shape, non-integer or out-of-range bins.
        """
        return self._bins_to_multi(self._check_bins(b))

    def _bins_to_multi(self, b: IntArray) -> IntArray:
        n = b.shape[0]
        m = int(self.mode_size)  # type: ignore[arg-type]
        k = self._digits
        if self.reshape == "none":
            return b.copy()
        if self.reshape == "paper":
            flat = self._ravel_bins(b)
            sizes = np.asarray(self._shape, dtype=np.int64)
            return (flat[:, None] // self._paper_powers()) % sizes
        powers = m ** np.arange(k - 1, -1, -1, dtype=np.int64)
        dig = (b[:, :, None] // powers) % m  # (n, dof, k), MSB first
        if self.reshape == "interleaved":
            dig = dig.transpose(0, 2, 1)  # (n, k, dof): level-major
        return np.ascontiguousarray(dig).reshape(n, -1)

    def multi_to_bins(self, multi: ArrayLike) -> IntArray:
        """Bin indices of tensor multi-indices (inverse of :meth:`bins_to_multi`).

        Parameters
        ----------
        multi : array_like of int, shape (n, d_tt)

        Returns
        -------
        ndarray of int64, shape (n, dof)

        Raises
        ------
        InputError
            Wrong shape, non-integer or out-of-range multi-indices.
        """
        return self._multi_to_bins(self._check_multi(multi))

    def _multi_to_bins(self, mi: IntArray) -> IntArray:
        n = mi.shape[0]
        m = int(self.mode_size)  # type: ignore[arg-type]
        k = self._digits
        if self.reshape == "none":
            return mi.copy()
        if self.reshape == "paper":
            flat = mi @ self._paper_powers()
            return self._unravel_flat(flat)
        powers = m ** np.arange(k - 1, -1, -1, dtype=np.int64)
        if self.reshape == "interleaved":
            dig = mi.reshape(n, k, self.dof).transpose(0, 2, 1)
        else:
            dig = mi.reshape(n, self.dof, k)
        return dig @ powers

    def _paper_powers(self) -> IntArray:
        """Place values of the (mixed-radix) paper digits, most significant first."""
        sizes = np.asarray(self._shape, dtype=np.int64)
        return np.concatenate([np.cumprod(sizes[::-1])[::-1][1:], [1]]).astype(np.int64)

    @property
    def mode_joints(self) -> tuple[int, ...]:
        """The joint each tensor mode depends on, or −1 for a mode whose digit mixes two joints
        (``paper`` reshapes whose mode boundaries do not fall on joint boundaries)."""
        if self.reshape == "none":
            return tuple(range(self.dof))
        k = self._digits
        if self.reshape == "binary":
            return tuple(j for j in range(self.dof) for _ in range(k))
        if self.reshape == "interleaved":
            return tuple(j for _ in range(k) for j in range(self.dof))
        # paper: mode i covers the place values [p_i, p_i · M_i) of the flat index; joint j
        # covers [B^{dof-1-j}, B^{dof-j}); a mode belongs to j when its range lies inside
        # to joint j when B^{dof-1-j} divides p_i and p_i·M_i divides B^{dof-j} (then the digit
        # (F // p_i) mod M_i is a digit of b_j alone)
        out = []
        for p, size in zip(self._paper_powers().tolist(), self._shape, strict=True):
            owner = -1
            for j in range(self.dof):
                low, high = self.bins ** (self.dof - 1 - j), self.bins ** (self.dof - j)
                if p % low == 0 and high % (p * size) == 0:
                    owner = j
                    break
            out.append(owner)
        return tuple(out)

    def _ravel_bins(self, b: IntArray) -> IntArray:
        powers = self.bins ** np.arange(self.dof - 1, -1, -1, dtype=np.int64)
        return b @ powers

    def _unravel_flat(self, flat: IntArray) -> IntArray:
        powers = self.bins ** np.arange(self.dof - 1, -1, -1, dtype=np.int64)
        return (flat[:, None] // powers) % self.bins

    def configs_to_multi(self, q: ArrayLike, atol: float = 1e-9) -> IntArray:
        """Tensor multi-indices of the bins containing ``q`` (shape ``(n, d_tt)``).

        Raises
        ------
        InputError
            As :meth:`configs_to_bins`.
        """
        return self._bins_to_multi(self.configs_to_bins(q, atol=atol))

    def multi_to_configs(self, multi: ArrayLike, *, jitter: bool = False,
                         rng: RngLike = None) -> FloatArray:
        """Bin centres (or jittered points) of tensor multi-indices (shape ``(n, dof)``).

        Raises
        ------
        InputError
            As :meth:`multi_to_bins`.
        """
        return self.bins_to_configs(self.multi_to_bins(multi), jitter=jitter, rng=rng)

    def flat_index(self, b: ArrayLike) -> IntArray:
        """C-ordered flat cell index ``Σ_j b_j B^{dof−1−j}`` of bin indices, shape ``(n,)``.

        Raises
        ------
        InputError
            As :meth:`bins_to_multi`.
        """
        return self._ravel_bins(self._check_bins(b))

    def random_multi(self, n: int, rng: RngLike = None) -> IntArray:
        """``n`` uniformly random tensor multi-indices (uniform over grid cells), ``(n, d_tt)``.

        Raises
        ------
        ConfigError
            ``n < 0``.
        """
        if n < 0:
            raise ConfigError(f"n must be >= 0, got {n}")
        gen = as_generator(rng)
        return gen.integers(0, np.asarray(self.shape), size=(n, self.ndim), dtype=np.int64)
