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
    sq = np.einsum("ij,ij->i", P, P)
    j0 = int(np.argmin(sq))
    S = [j0]
    lam = np.array([1.0])
    x = P[j0].copy()
    scale = float(sq.max()) + 1e-300
    for _ in range(50 * (k + 5)):
        vals = P @ x
        j = int(np.argmin(vals))
        if float(x @ x) - float(vals[j]) <= tol * scale or j in S:
            break
        S.append(j)
        lam = np.append(lam, 0.0)
        while True:
            Q = P[S]
            G = Q @ Q.T
            s = len(S)
            K = np.ones((s + 1, s + 1))
            K[:s, :s] = G
            K[s, s] = 0.0
            rhs = np.zeros(s + 1)
            rhs[s] = 1.0
            try:  # affinely independent support (Wolfe's invariant): a direct solve
                sol = np.linalg.solve(K, rhs)
                if not np.all(np.isfinite(sol)):
                    raise np.linalg.LinAlgError
            except np.linalg.LinAlgError:
                sol = np.linalg.lstsq(K, rhs, rcond=None)[0]
            alpha = sol[:s]
            if np.all(alpha > 1e-14):
                lam = alpha
                x = alpha @ Q
                break
            mask = alpha <= 1e-14
            denom = lam[mask] - alpha[mask]
            pos = denom > 0  # no np.errstate: it costs more than the whole step here
            theta = float(min(1.0, (lam[mask][pos] / denom[pos]).min())) if pos.any() else 1.0
            lam = theta * alpha + (1.0 - theta) * lam
            keep = lam > 1e-14
            if not np.any(keep):  # pragma: no cover - numerical safety
                keep[int(np.argmax(lam))] = True
            S = [S[i] for i in range(s) if keep[i]]
            lam = lam[keep]
            lam = lam / lam.sum()
            x = lam @ P[S]
            if len(S) == 1:
                break
    w = np.zeros(k)
    w[S] = lam
    return x, w
