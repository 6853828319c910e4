"""The :class:`TensorTrain` value: cores, evaluation, arithmetic and TT-SVD rounding.

Notation (paper §II-A): a tensor ``A`` of shape ``(n_1, ..., n_d)`` is stored as cores
``G_k`` of shape ``(r_{k-1}, n_k, r_k)`` with ``r_0 = r_d = 1`` and

    ``A[i_1, ..., i_d] = G_1[:, i_1, :] G_2[:, i_2, :] ... G_d[:, i_d, :]``.

Indices are 0-based here. ``ranks`` is ``(r_0, ..., r_d)``; the number of parameters is
``Σ_k r_{k-1} n_k r_k``.

Rounding follows Oseledets (2011), *Tensor-Train Decomposition*, Alg. 2: orthogonalise the train
from the left by QR, then truncate from the right by SVD with a per-bond threshold
``δ = rtol ‖A‖_F / √(d−1)``. Because the discarded parts are mutually orthogonal, the result ``B``
satisfies ``‖A − B‖_F ≤ rtol ‖A‖_F`` whenever ``max_rank`` does not bind.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import ConfigError, InputError

__all__ = ["MAX_DENSE_ELEMENTS", "TensorTrain", "ones", "tt_svd"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

#: Largest tensor that :meth:`TensorTrain.full` and :func:`tt_svd` accept (elements; 2 GiB f64).
MAX_DENSE_ELEMENTS = 2**28
#: Bound on the temporaries of batched evaluation (elements, per chunk).
_EVAL_CHUNK_ELEMENTS = 2**22


def _readonly(a: FloatArray) -> FloatArray:
    b = np.array(a, dtype=np.float64, copy=True, order="C")
    b.setflags(write=False)
    return b


def _svd(mat: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Thin SVD; falls back to the slower but more robust ``gesvd`` if ``gesdd`` fails."""
    import scipy.linalg  # loads with the first rounding, not with the package

    try:
        return scipy.linalg.svd(mat, full_matrices=False, check_finite=False,
                                lapack_driver="gesdd")
    except np.linalg.LinAlgError:  # pragma: no cover - LAPACK convergence failure is rare
        return scipy.linalg.svd(mat, full_matrices=False, check_finite=False,
                                lapack_driver="gesvd")


def _truncation_rank(s: FloatArray, delta: float, max_rank: int | None) -> int:
    """Smallest rank ``ρ ≥ 1`` with ``‖s[ρ:]‖₂ ≤ delta``, capped at ``max_rank``."""
    if s.size == 0:
        return 1
    tail = np.sqrt(np.cumsum((s * s)[::-1]))[::-1]  # tail[j] = ‖s[j:]‖
    keep = int(np.count_nonzero(tail > delta))
    rank = max(1, keep)
    if max_rank is not None:
        rank = min(rank, max_rank)
    return rank


@dataclass(frozen=True, eq=False)
class TensorTrain:
    """An immutable tensor train (TT, a.k.a. matrix product state).

    Parameters
    ----------
    cores : sequence of ndarray, core ``k`` of shape (r_{k-1}, n_k, r_k)
        ``r_0 = r_d = 1`` and consecutive ranks must chain. The cores are copied and set
        read-only.

    Raises
    ------
    InputError
        No cores, a core that is not 3-D or not finite, ranks that do not chain, or
        ``r_0 ≠ 1`` / ``r_d ≠ 1``.

    Notes
    -----
    Arithmetic (``+``, ``-``, scalar ``*``) is exact and adds ranks (paper eq. 2: block-diagonal
    cores); call :meth:`round` afterwards.
    """

    cores: tuple[FloatArray, ...]

    def __init__(self, cores: Sequence[ArrayLike]) -> None:
        if len(cores) == 0:
            raise InputError("a tensor train needs at least one core, got none")
        checked = []
        for k, c in enumerate(cores):
            arr = np.asarray(c, dtype=np.float64)
            if arr.ndim != 3:
                raise InputError(
                    f"core {k} must be 3-D (r_{{k-1}}, n_k, r_k), got shape {arr.shape}")
            if min(arr.shape) < 1:
                raise InputError(f"core {k} has an empty dimension: shape {arr.shape}")
            if not np.all(np.isfinite(arr)):
                raise InputError(f"core {k} contains NaN or inf")
            checked.append(arr)
        if checked[0].shape[0] != 1 or checked[-1].shape[2] != 1:
            raise InputError(
                f"boundary ranks must be r_0 = r_d = 1, got r_0 = {checked[0].shape[0]}, "
                f"r_d = {checked[-1].shape[2]}")
        for k in range(1, len(checked)):
            if checked[k - 1].shape[2] != checked[k].shape[0]:
                raise InputError(
                    f"ranks do not chain: core {k - 1} ends with rank {checked[k - 1].shape[2]}, "
                    f"core {k} starts with rank {checked[k].shape[0]}")
        object.__setattr__(self, "cores", tuple(_readonly(c) for c in checked))

    # ------------------------------------------------------------------ properties
    @property
    def d(self) -> int:
        """Number of modes (cores)."""
        return len(self.cores)

    @property
    def shape(self) -> tuple[int, ...]:
        """Mode sizes ``(n_1, ..., n_d)``."""
        return tuple(int(c.shape[1]) for c in self.cores)

    @property
    def ranks(self) -> tuple[int, ...]:
        """TT ranks ``(r_0, ..., r_d)`` with ``r_0 = r_d = 1``."""
        return (1, *(int(c.shape[2]) for c in self.cores))

    @property
    def max_rank(self) -> int:
        """Largest TT rank."""
        return max(self.ranks)

    @property
    def n_params(self) -> int:
        """Number of stored numbers, ``Σ_k r_{k-1} n_k r_k``."""
        return int(sum(c.size for c in self.cores))

    @property
    def nbytes(self) -> int:
        """Bytes held by the cores."""
        return int(sum(c.nbytes for c in self.cores))

    @property
    def size(self) -> int:
        """Number of entries of the represented tensor (a Python int; may be huge)."""
        return math.prod(self.shape)

    def __repr__(self) -> str:
        return (f"TensorTrain(shape={self.shape}, ranks={self.ranks}, "
                f"n_params={self.n_params})")

    # ------------------------------------------------------------------ evaluation
    def _check_indices(self, indices: ArrayLike) -> IntArray:
        idx = np.asarray(indices)
        if idx.ndim == 1 and idx.shape[0] == self.d:
            idx = idx[None, :]
        if idx.ndim != 2 or idx.shape[1] != self.d:
            raise InputError(
                f"indices must have shape (n, {self.d}), got {np.shape(indices)}; one row per "
                "multi-index of the tensor")
        if idx.dtype.kind not in "iu":
            if idx.size and not np.all(np.equal(np.mod(idx, 1), 0)):
                raise InputError("indices must be integers")
            idx = idx.astype(np.int64)
        idx = idx.astype(np.int64, copy=False)
        if idx.size:
            lo = idx.min(axis=0)
            hi = idx.max(axis=0)
            shape = np.asarray(self.shape)
            bad = np.flatnonzero((lo < 0) | (hi >= shape))
            if bad.size:
                k = int(bad[0])
                raise InputError(
                    f"index of mode {k} out of range: expected 0 <= i < {shape[k]}, "
                    f"got values in [{lo[k]}, {hi[k]}]")
        return idx

    def evaluate(self, indices: ArrayLike) -> FloatArray:
        """Entries of the tensor at a batch of multi-indices.

        Parameters
        ----------
        indices : array_like of int, shape (n, d)
            Multi-indices; a single multi-index of shape (d,) is accepted too.

        Returns
        -------
        ndarray of shape (n,)

        Raises
        ------
        InputError
            Wrong shape, non-integer or out-of-range indices.

        Notes
        -----
        Cost ``O(n Σ_k r_{k-1} r_k)``; points are grouped by their index in each mode so the
        work is done by matrix products, in chunks that bound the temporaries.
        """
        idx = self._check_indices(indices)
        return _evaluate_unchecked(self.cores, idx)

    __call__ = evaluate

    def full(self) -> FloatArray:
        """The dense tensor, shape ``self.shape``.

        Raises
        ------
        InputError
            The tensor has more than ``MAX_DENSE_ELEMENTS`` entries.
        """
        if self.size > MAX_DENSE_ELEMENTS:
            raise InputError(
                f"full() is for small tensors: expected at most {MAX_DENSE_ELEMENTS} entries, "
                f"got {self.size} (shape {self.shape}); evaluate at indices instead")
        out = self.cores[0].reshape(-1, self.cores[0].shape[2])
        for c in self.cores[1:]:
            out = (out @ c.reshape(c.shape[0], -1)).reshape(-1, c.shape[2])
        return out.reshape(self.shape)

    # ------------------------------------------------------------------ reductions
    def sum(self) -> float:
        """Sum of all entries: contraction with all-ones vectors, ``O(d n r²)``, no dense tensor.

        The rounding error is at most :meth:`sum_error_bound`.
        """
        v = np.ones(1)
        for c in self.cores:
            v = v @ c.sum(axis=1)
        return float(v[0])

    def dot(self, other: TensorTrain) -> float:
        """Frobenius inner product ``⟨self, other⟩``.

        Raises
        ------
        InputError
            Shapes differ.
        """
        self._check_same_shape(other)
        m = np.ones((1, 1))
        for a, b in zip(self.cores, other.cores, strict=True):
            # m[a0, b0] -> m[a1, b1] = Σ_{a0,b0,i} m[a0,b0] A[a0,i,a1] B[b0,i,b1]
            t = np.tensordot(m, a, axes=([0], [0]))  # (b0, i, a1)
            m = np.tensordot(t, b, axes=([0, 1], [0, 1]))  # (a1, b1)
        return float(m[0, 0])

    def norm(self) -> float:
        """Frobenius norm, computed stably through left orthogonalisation."""
        cores = _left_orthogonalize(list(self.cores))
        return float(np.linalg.norm(cores[-1]))

    def sum_error_bound(self) -> float:
        """Bound on the rounding error of :meth:`sum`, and on ``Σ |entries|`` times ``N ε``.

        Returns
        -------
        float
            ``N ε a`` with ``a = 1ᵀ |G_1|_Σ ⋯ |G_d|_Σ 1``, where ``|G_k|_Σ = Σ_i |G_k[:, i, :]|``
            (entrywise absolute values), ``N = Σ_k (n_k + r_{k-1})`` and ``ε`` the float64
            machine epsilon; ``inf`` if ``a`` overflows.

        Notes
        -----
        :meth:`sum` computes ``1ᵀ S_1 ⋯ S_d 1`` with ``S_k = Σ_i G_k[:, i, :]``. Every term of
        the result passes through at most ``n_k`` additions (forming ``S_k``) and ``r_{k-1}``
        multiply-adds (the row-vector product) per core, so by the standard bound for sums and
        products (Higham, *Accuracy and Stability of Numerical Algorithms*, §3.1 and §3.5) the
        computed sum ``ŝ`` satisfies ``|ŝ − s| ≤ γ_N a ≤ N ε a`` (with ``γ_N = N u/(1 − N u)``,
        ``u = ε/2``), **whatever the summation order**, so for every BLAS kernel and CPU.
        ``a`` is also an upper bound of ``Σ |A[i]|`` (triangle inequality on each entry's sum of
        products), the magnitude against which "the sum is zero" is judged.
        """
        w = np.ones(1)
        log2_scale = 0
        for c in self.cores:
            w = w @ np.abs(c).sum(axis=1)
            top = float(w.max())
            if top > 0.0 and np.isfinite(top):
                _, e = math.frexp(top)  # rescale by a power of two: exact
                w = np.ldexp(w, -e)
                log2_scale += e
        n_ops = sum(c.shape[1] + c.shape[0] for c in self.cores)
        bound = n_ops * float(np.finfo(np.float64).eps) * float(w[0])
        try:
            return math.ldexp(bound, log2_scale)
        except OverflowError:
            return math.inf

    def normalized(self) -> TensorTrain:
        """The train divided by :meth:`sum`, so its entries sum to one.

        The sum counts as zero when ``|sum| ≤`` :meth:`sum_error_bound`, i.e. when it is not
        distinguishable from zero at float64 precision given the magnitude of the cores (e.g.
        ``(tt - tt).sum()`` comes out as ±1e-17 rather than 0.0 on some BLAS kernels).

        Raises
        ------
        InputError
            The sum is zero within :meth:`sum_error_bound`, or not finite.
        """
        s = self.sum()
        if not np.isfinite(s):
            raise InputError(f"cannot normalise a tensor train whose entries sum to {s}")
        bound = self.sum_error_bound()
        if abs(s) <= bound:
            raise InputError(
                f"cannot normalise a tensor train whose entries sum to zero: |sum| = {abs(s):.3g} "
                f"is within the rounding bound {bound:.3g} of its cores")
        return self * (1.0 / s)

    # ------------------------------------------------------------------ arithmetic
    def _check_same_shape(self, other: object) -> TensorTrain:
        if not isinstance(other, TensorTrain):
            raise InputError(f"expected a TensorTrain, got {type(other).__name__}")
        if other.shape != self.shape:
            raise InputError(f"shapes differ: {self.shape} vs {other.shape}")
        return other

    def __add__(self, other: TensorTrain) -> TensorTrain:
        """Exact sum by block-diagonal cores (paper eq. 2); ranks add."""
        other = self._check_same_shape(other)
        if self.d == 1:
            return TensorTrain([self.cores[0] + other.cores[0]])
        new = []
        for k, (a, b) in enumerate(zip(self.cores, other.cores, strict=True)):
            ra0, n, ra1 = a.shape
            rb0, _, rb1 = b.shape
            if k == 0:
                c = np.concatenate([a, b], axis=2)
            elif k == self.d - 1:
                c = np.concatenate([a, b], axis=0)
            else:
                c = np.zeros((ra0 + rb0, n, ra1 + rb1))
                c[:ra0, :, :ra1] = a
                c[ra0:, :, ra1:] = b
            new.append(c)
        return TensorTrain(new)

    def __neg__(self) -> TensorTrain:
        return self * -1.0

    def __sub__(self, other: TensorTrain) -> TensorTrain:
        """Exact difference ``self ⊖ other``; ranks add."""
        return self + (-self._check_same_shape(other))

    def __mul__(self, scalar: float) -> TensorTrain:
        """Multiplication by a scalar (scales the first core; ranks unchanged)."""
        if isinstance(scalar, TensorTrain) or not np.isscalar(scalar):
            return NotImplemented
        a = float(scalar)  # type: ignore[arg-type]
        if not np.isfinite(a):
            raise InputError(f"scalar factor must be finite, got {scalar!r}")
        return TensorTrain([self.cores[0] * a, *self.cores[1:]])

    __rmul__ = __mul__

    def __truediv__(self, scalar: float) -> TensorTrain:
        a = float(scalar)
        if a == 0.0 or not np.isfinite(a):
            raise InputError(f"divisor must be finite and non-zero, got {scalar}")
        return self * (1.0 / a)

    # ------------------------------------------------------------------ rounding
    def round(self, rtol: float = 1e-8, max_rank: int | None = None) -> TensorTrain:
        """TT-SVD rounding (recompression) to relative Frobenius accuracy ``rtol``.

        Parameters
        ----------
        rtol : float
            Relative accuracy, ``0 ≤ rtol < 1``.
        max_rank : int, optional
            Upper bound on every rank.

        Returns
        -------
        TensorTrain
            ``B`` with ``‖A − B‖_F ≤ rtol ‖A‖_F`` when ``max_rank`` does not bind (each of the
            ``d − 1`` truncations discards at most ``rtol ‖A‖_F / √(d−1)``, and the discarded
            parts are orthogonal). With a binding ``max_rank`` the error is the root sum of
            squares of the discarded singular values, which is not bounded by ``rtol``.

        Raises
        ------
        ConfigError
            ``rtol`` outside ``[0, 1)`` or ``max_rank < 1``.

        Notes
        -----
        Cost ``O(d n r³)``: left-to-right QR orthogonalisation, then right-to-left SVD truncation.
        """
        _check_rtol(rtol)
        if max_rank is not None and max_rank < 1:
            raise ConfigError(f"max_rank must be >= 1 or None, got {max_rank}")
        if self.d == 1:
            return self
        cores = _left_orthogonalize(list(self.cores))
        norm = float(np.linalg.norm(cores[-1]))
        delta = rtol * norm / math.sqrt(self.d - 1)
        return TensorTrain(_truncate_right_to_left(cores, delta, max_rank))


def _check_rtol(rtol: float) -> None:
    if not (np.isfinite(rtol) and 0.0 <= rtol < 1.0):
        raise ConfigError(f"rtol must be in [0, 1), got {rtol}")


def _left_orthogonalize(cores: list[FloatArray]) -> list[FloatArray]:
    """Make cores 0..d-2 left-orthogonal by QR; the norm ends up in the last core."""
    out = [np.array(c) for c in cores]
    for k in range(len(out) - 1):
        r0, n, r1 = out[k].shape
        q, r = np.linalg.qr(out[k].reshape(r0 * n, r1))
        out[k] = q.reshape(r0, n, q.shape[1])
        nxt = out[k + 1]
        out[k + 1] = np.tensordot(r, nxt, axes=([1], [0]))
    return out


def _truncate_right_to_left(cores: list[FloatArray], delta: float,
                            max_rank: int | None) -> list[FloatArray]:
    """Right-to-left SVD truncation of a left-orthogonal train with absolute threshold delta."""
    out = list(cores)
    for k in range(len(out) - 1, 0, -1):
        r0, n, r1 = out[k].shape
        u, s, vt = _svd(out[k].reshape(r0, n * r1))
        rank = _truncation_rank(s, delta, max_rank)
        out[k] = vt[:rank].reshape(rank, n, r1)
        us = u[:, :rank] * s[:rank]
        out[k - 1] = np.tensordot(out[k - 1], us, axes=([2], [0]))
    return out


def _evaluate_unchecked(cores: Sequence[FloatArray], idx: IntArray) -> FloatArray:
    """Evaluate at valid int64 multi-indices ``idx`` of shape (m, d); chunked, grouped by index."""
    m = idx.shape[0]
    out = np.empty(m)
    if m == 0:
        return out
    rmax = max(max(c.shape[0], c.shape[2]) for c in cores)
    chunk = max(1, _EVAL_CHUNK_ELEMENTS // max(1, rmax))
    for s in range(0, m, chunk):
        part = idx[s : s + chunk]
        v = np.ones((part.shape[0], 1))
        for k, c in enumerate(cores):
            v = _apply_core(v, c, part[:, k])
        out[s : s + chunk] = v[:, 0]
    return out


def _apply_core(v: FloatArray, core: FloatArray, ik: IntArray) -> FloatArray:
    """Row-wise ``v[j] @ core[:, ik[j], :]`` for ``v`` of shape (m, r0); returns (m, r1)."""
    r0, n, r1 = core.shape
    m = v.shape[0]
    if r0 == 1:
        return v[:, 0:1] * core[0][ik]
    if r1 == 1:
        return np.einsum("mr,rm->m", v, core[:, ik, 0])[:, None]
    order = np.argsort(ik, kind="stable")
    sorted_ik = ik[order]
    bounds = np.searchsorted(sorted_ik, np.arange(n + 1))
    out = np.empty((m, r1))
    vs = v[order]
    for i in range(n):
        a, b = bounds[i], bounds[i + 1]
        if b > a:
            out[order[a:b]] = vs[a:b] @ core[:, i, :]
    return out


def ones(shape: Sequence[int]) -> TensorTrain:
    """The all-ones tensor as a rank-1 train.

    Parameters
    ----------
    shape : sequence of int
        Mode sizes, each ≥ 1.

    Returns
    -------
    TensorTrain

    Raises
    ------
    InputError
        Empty shape or a mode size < 1.
    """
    shape = tuple(int(n) for n in shape)
    if len(shape) == 0 or min(shape) < 1:
        raise InputError(f"shape must be non-empty with sizes >= 1, got {shape}")
    return TensorTrain([np.ones((1, n, 1)) for n in shape])


def tt_svd(array: ArrayLike, rtol: float = 1e-8, max_rank: int | None = None,
           shape: Sequence[int] | None = None) -> TensorTrain:
    """TT-SVD of a dense tensor (Oseledets 2011, Alg. 1).

    Parameters
    ----------
    array : array_like
        Dense tensor; reshaped (C order) to ``shape`` if given.
    rtol : float
        Relative Frobenius accuracy, ``0 ≤ rtol < 1``.
    max_rank : int, optional
        Upper bound on every rank.
    shape : sequence of int, optional
        Mode sizes of the train (their product must equal ``array.size``).

    Returns
    -------
    TensorTrain
        ``‖A − TT‖_F ≤ rtol ‖A‖_F`` when ``max_rank`` does not bind (threshold
        ``rtol ‖A‖_F / √(d−1)`` per unfolding; quasi-optimal: within ``√(d−1)`` of the best
        error at these ranks).

    Raises
    ------
    InputError
        Non-finite entries, more than ``MAX_DENSE_ELEMENTS`` entries, or a ``shape`` whose
        product differs from the array size.
    ConfigError
        ``rtol`` outside ``[0, 1)``.
    """
    _check_rtol(rtol)
    a = np.asarray(array, dtype=np.float64)
    if a.size > MAX_DENSE_ELEMENTS:
        raise InputError(
            f"tt_svd is for tensors of at most {MAX_DENSE_ELEMENTS} entries, got {a.size}")
    if shape is not None:
        shape = tuple(int(n) for n in shape)
        if math.prod(shape) != a.size:
            raise InputError(f"shape {shape} has {math.prod(shape)} entries, array has {a.size}")
        a = a.reshape(shape)
    if a.ndim == 0 or a.size == 0:
        raise InputError(f"need a non-empty tensor with at least one mode, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise InputError("array contains NaN or inf")
    dims = a.shape
    d = len(dims)
    norm = float(np.linalg.norm(a))
    delta = rtol * norm / math.sqrt(max(d - 1, 1))
    cores: list[FloatArray] = []
    rest = a.reshape(1, -1)
    r = 1
    for k in range(d - 1):
        mat = rest.reshape(r * dims[k], -1)
        u, s, vt = _svd(mat)
        rank = _truncation_rank(s, delta, max_rank)
        cores.append(u[:, :rank].reshape(r, dims[k], rank))
        rest = s[:rank, None] * vt[:rank]
        r = rank
    cores.append(rest.reshape(r, dims[-1], 1))
    return TensorTrain(cores)
