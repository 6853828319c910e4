"""Minimum-norm point of the convex hull of a finite point set (Wolfe 1976).

Used by IRIS (the closest point of a vertex-form hull obstacle in the ellipsoid's metric, the
separating hyperplane of Deits & Tedrake for a ``VPolytope``) and by the vertex-form
point-in-hull test of :mod:`tango_planner.regions.obstacles` (``x ∈ conv(V)`` iff the
minimum-norm point of ``conv(V − x)`` is 0; otherwise that point is a separating direction).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import InputError

__all__ = ["min_norm_point"]

FloatArray = NDArray[np.float64]

_ZERO = np.zeros(1)


def _gesv(K: FloatArray, rhs: FloatArray) -> tuple[FloatArray, int]:
    """``K⁻¹ rhs`` by LAPACK ``dgesv`` (LU with partial pivoting); ``info != 0``: singular."""
    from scipy.linalg.lapack import dgesv  # loads with the first IRIS step, not on import

    _, _, sol, info = dgesv(K, rhs)
    return sol, int(info)


def min_norm_point(P: FloatArray, tol: float = 1e-12) -> tuple[FloatArray, FloatArray]:
    """Minimum-norm point of ``conv(P)`` by Wolfe's algorithm (exact up to round-off).

    Solves ``min ‖Pᵀλ‖² s.t. λ ≥ 0, Σλ = 1``.

    Parameters
    ----------
    P : ndarray of shape (k, n)
    tol : float
        Relative optimality tolerance on ``‖x‖² − min_j p_j·x``.

    Returns
    -------
    x : ndarray of shape (n,)
    weights : ndarray of shape (k,)
        Convex weights with ``x = weightsᵀ P``.

    Raises
    ------
    InputError
        Empty ``P``.
    """
    k = P.shape[0]
    if k == 0:
        raise InputError("min_norm_point: empty point set")
    # The loop runs ~10⁵ times per map build on supports of ≤ n + 1 points: every numpy call
    # costs more than its arithmetic, so it uses LAPACK's gesv directly (the routine behind
    # np.linalg.solve: the same numbers) and array methods instead of module functions.
    sq = np.einsum("ij,ij->i", P, P)
    j0 = int(sq.argmin())
    S = [j0]
    lam = np.array([1.0])
    x = P[j0].copy()
    scale = float(sq.max()) + 1e-300
    for _ in range(50 * (k + 5)):
        vals = P @ x
        j = int(vals.argmin())
        if float(x @ x) - float(vals[j]) <= tol * scale or j in S:
            break
        S.append(j)
        lam = np.concatenate((lam, _ZERO))
        while True:
            Q = P[S]
            s = len(S)
            K = np.ones((s + 1, s + 1))
            K[:s, :s] = Q @ Q.T
            K[s, s] = 0.0
            rhs = np.zeros(s + 1)
            rhs[s] = 1.0
            # affinely independent support (Wolfe's invariant): a direct solve
            sol, info = _gesv(K, rhs)
            if info != 0 or not np.isfinite(sol).all():
                sol = np.asarray(np.linalg.lstsq(K, rhs, rcond=None)[0], dtype=np.float64)
            alpha = sol[:s]
            small = alpha <= 1e-14
            if not small.any():
                lam = alpha
                x = alpha @ Q
                break
            denom = lam[small] - alpha[small]
            pos = denom > 0  # no np.errstate: it costs more than the whole step here
            theta = (float(min(1.0, (lam[small][pos] / denom[pos]).min())) if pos.any()
                     else 1.0)
            lam = theta * alpha + (1.0 - theta) * lam
            keep = lam > 1e-14
            if not keep.any():  # pragma: no cover - numerical safety
                keep[int(lam.argmax())] = True
            S = [S[i] for i in range(s) if keep[i]]
            lam = lam[keep]
            lam = lam / lam.sum()
            x = lam @ P[S]
            if len(S) == 1:
                break
    w = np.zeros(k)
    w[S] = lam
    return x, w
