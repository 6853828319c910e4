"""Maximum-volume row selection (Goreinov, Oseledets, Savostyanov, Tyrtyshnikov, Zamarashkin 2010;
rectangular extension: Mikhalev & Oseledets 2018).

For a tall matrix ``A`` of shape ``(m, r)`` of full column rank, :func:`maxvol` returns ``r`` rows
such that every entry of ``B = A A[rows]^{-1}`` satisfies ``|B_ij| ≤ tol`` (a *dominant*
submatrix: a local maximum of the volume ``|det A[rows]|`` under single row swaps, up to the
factor ``tol``; for the exact maximum Goreinov & Tyrtyshnikov bound the skeleton (cross)
approximation error by ``(r + 1) σ_{r+1}`` in the max norm).
:func:`rect_maxvol` adds rows greedily, each time the row with the largest norm of ``A A[rows]^+``,
which maximises the growth of the rectangular volume ``det(A[rows]ᵀ A[rows])``; the
coefficients ``C = A A[rows]^+`` are updated in ``O(m k)`` per added row (Sherman-Morrison).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["maxvol", "rect_maxvol"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def maxvol(a: FloatArray, tol: float = 1.05, max_iters: int = 100) -> tuple[IntArray, FloatArray]:
    """Dominant ``r × r`` submatrix of a tall matrix.

    Parameters
    ----------
    a : ndarray of shape (m, r), m ≥ r
    tol : float
        Stop when ``max |B_ij| ≤ tol`` (≥ 1).
    max_iters : int
        Bound on row swaps.

    Returns
    -------
    rows : ndarray of int64, shape (r,)
        Selected rows, distinct.
    coef : ndarray of shape (m, r)
        ``A A[rows]^{-1}`` (identity on the selected rows).
    """
    m, r = a.shape
    if r == 0:
        return np.zeros(0, dtype=np.int64), np.zeros((m, 0))
    import scipy.linalg  # loads with the first cross, not with the package

    # initial rows: LU with partial pivoting picks a well-conditioned square block
    _, piv = scipy.linalg.lu_factor(a, check_finite=False)
    perm = np.arange(m, dtype=np.int64)
    for t, p in enumerate(piv[:r]):
        perm[t], perm[p] = perm[p], perm[t]
    rows = perm[:r].copy()
    sub = a[rows]
    try:
        coef = scipy.linalg.solve(sub.T, a.T, check_finite=False).T
    except (np.linalg.LinAlgError, ValueError):
        coef = a @ np.linalg.pinv(sub)
    for _ in range(max_iters):
        flat = int(np.argmax(np.abs(coef)))
        i, j = divmod(flat, r)
        piv = coef[i, j]
        if abs(piv) <= tol:
            break
        # swap row rows[j] for row i: rank-one update of B = A A[rows]^{-1}
        ci = coef[i].copy()
        ci[j] -= 1.0
        colj = coef[:, j].copy()
        coef -= np.outer(colj, ci / piv)
        rows[j] = i
    return rows, coef


def rect_maxvol(a: FloatArray, n_rows: int, tol: float = 1.05) -> tuple[IntArray, FloatArray]:
    """Rows ``(≥ r)`` of a tall matrix of large rectangular volume.

    Parameters
    ----------
    a : ndarray of shape (m, r)
    n_rows : int
        Number of rows wanted, ``r ≤ n_rows ≤ m``.
    tol : float
        Tolerance of the initial square :func:`maxvol`.

    Returns
    -------
    rows : ndarray of int64, shape (n_rows,) or fewer
        Distinct rows: the square maxvol rows, then greedily added rows (fewer when all other
        rows are already represented exactly, ``‖(A A[rows]^+)_i‖ = 0``).
    coef : ndarray of shape (m, len(rows))
        ``A A[rows]^+``, the least-squares interpolation coefficients.
    """
    m, r = a.shape
    n_rows = min(max(n_rows, r), m)
    rows, coef = maxvol(a, tol=tol)
    if n_rows == r:
        return rows, coef
    chosen = list(rows)
    c = coef  # C = A A[rows]^+, grown by one column per added row
    norms = np.einsum("ij,ij->i", c, c)
    norms[rows] = -np.inf
    for _ in range(n_rows - r):
        i = int(np.argmax(norms))
        if not np.isfinite(norms[i]) or norms[i] <= 1e-14:
            break
        b = c[i].copy()
        x = (c @ b) / (1.0 + norms[i])
        c = np.hstack([c - np.outer(x, b), x[:, None]])
        norms -= x * x * (1.0 + norms[i])
        chosen.append(i)
        norms[i] = -np.inf
    return np.asarray(chosen, dtype=np.int64), c
