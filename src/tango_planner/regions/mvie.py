"""Maximum-volume inscribed ellipsoid (MVIE) of an H-polytope.

Notation: the polytope is ``P = {x | A x ≤ b}`` with ``A`` of shape ``(m, n)`` (rows of unit length)
and the ellipsoid ``E = {C u + d | ‖u‖ ≤ 1}`` with ``C`` symmetric positive definite. ``E ⊆ P``
exactly when ``‖C aᵢ‖ + aᵢᵀ d ≤ bᵢ`` for every row, so the MVIE is the convex program (Boyd &
Vandenberghe, *Convex Optimization*, §8.4.2)::

    maximise log det C   subject to   ‖C aᵢ‖₂ + aᵢᵀ d ≤ bᵢ,  i = 1..m.

Two solvers:

* ``"newton"`` (:func:`mvie_newton`, ours): a log-barrier interior-point method. The unknowns are
  the ``n(n+1)/2`` free entries of ``C`` and the ``n`` entries of ``d`` (14 in 4-D), so each
  Newton step assembles an explicit Hessian with a few vectorised numpy calls and solves a tiny
  dense system.
  Barrier ``F_t = −t log det C − Σ log(bᵢ − aᵢᵀd − ‖C aᵢ‖)``; ``t`` grows by ``mu`` until
  ``m / t ≤ tol``, so on return ``log det C`` is within ``tol`` (absolute, in nats) of the optimum
  (the classical barrier duality-gap bound, stated for the scalar log barriers used here).
* ``"drake"`` (:func:`mvie_drake`): pydrake's
  ``HPolyhedron(A, b).MaximumVolumeInscribedEllipsoid()`` (an SDP solved by Clarabel here).

Both return an :class:`~tango_planner.regions.polytope.Ellipsoid`. The benchmark
``python -m tango_planner.bench.iris`` times them side by side; the default of
:class:`~tango_planner.regions.iris.IrisOptions` follows that measurement.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import ConfigError, InputError, SolverError
from tango_planner.regions.polytope import Ellipsoid, chebyshev_ball, drake_hpolyhedron

__all__ = ["MvieMethod", "mvie", "mvie_drake", "mvie_newton"]

FloatArray = NDArray[np.float64]
MvieMethod = Literal["newton", "drake"]


@lru_cache(maxsize=16)
def _duplication(n: int) -> FloatArray:
    """Duplication matrix ``D``, shape ``(n², n(n+1)/2)``: ``vec(C) = D c`` for symmetric ``C``."""
    p = n * (n + 1) // 2
    D = np.zeros((n * n, p))
    k = 0
    for j in range(n):
        for i in range(j, n):
            D[i + j * n, k] = 1.0
            D[j + i * n, k] = 1.0
            k += 1
    D.setflags(write=False)
    return D


def _sym_from_vec(c: FloatArray, n: int) -> FloatArray:
    return (_duplication(n) @ c).reshape(n, n, order="F")


def _vec_from_sym(C: FloatArray) -> FloatArray:
    n = C.shape[0]
    out = []
    for j in range(n):
        for i in range(j, n):
            out.append(C[i, j])
    return np.asarray(out)


def _check(A: FloatArray, b: FloatArray) -> tuple[FloatArray, FloatArray]:
    A = np.asarray(A, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if A.ndim != 2 or b.shape != (A.shape[0],) or A.shape[0] <= A.shape[1]:
        raise InputError(f"MVIE: expected A of shape (m, n) with m > n and b of shape (m,), "
                         f"got {A.shape} and {b.shape}; hint: the polytope must be bounded")
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(b))):
        raise InputError("MVIE: A and b must be finite")
    norms = np.linalg.norm(A, axis=1)
    if np.any(norms <= 1e-300):
        raise InputError("MVIE: A has a zero row")
    return A / norms[:, None], b / norms


def _start_ball(A: FloatArray, b: FloatArray,
                interior_point: FloatArray | None) -> tuple[FloatArray, float]:
    """Centre and radius of the start ball: the Chebyshev ball (one LP), or the largest ball
    around ``interior_point`` (rows of ``A`` of unit length).

    Raises
    ------
    SolverError
        No interior point given and the polytope has an empty interior.
    InputError
        ``interior_point`` of the wrong shape or not strictly inside.
    """
    n = A.shape[1]
    if interior_point is None:
        x0, r0 = chebyshev_ball(A, b)
        if not r0 > 0:
            raise SolverError("MVIE: the polytope has an empty interior (Chebyshev radius "
                              f"{r0:.3g}); hint: check the constraints")
        return x0, r0
    x0 = np.asarray(interior_point, dtype=np.float64)
    if x0.shape != (n,):
        raise InputError(f"MVIE: interior_point must have shape ({n},), got {x0.shape}")
    r0 = float(np.min(b - A @ x0))
    if not r0 > 0:
        raise InputError(f"MVIE: interior_point is not strictly inside (slack {r0:.3g})")
    return x0, r0


class _Barrier:
    """The log barrier ``F_t(c, d) = −t log det C − Σ log(bᵢ − aᵢᵀd − ‖C aᵢ‖)`` of the MVIE.

    ``c`` holds the ``p = n(n+1)/2`` free entries of the symmetric ``C`` (:func:`_duplication`).

    Attributes
    ----------
    A : ndarray of shape (m, n)
        Rows of unit length.
    b : ndarray of shape (m,)
    D : ndarray of shape (n², p)
        Duplication matrix.
    M : ndarray of shape (m, n, p)
        ``M[i] c = C aᵢ``: ``vec(C a) = (aᵀ ⊗ I) D c``.
    MtM : ndarray of shape (m, p, p)
        ``M[i]ᵀ M[i]``.
    """

    def __init__(self, A: FloatArray, b: FloatArray) -> None:
        n = A.shape[1]
        self.A, self.b, self.n = A, b, n
        self.D = _duplication(n)
        p = self.D.shape[1]
        self.p = p
        self.M = np.einsum("ij,jkq->ikq", A, self.D.reshape(n, n, p).transpose(1, 0, 2))
        self.MtM = np.einsum("ikp,ikq->ipq", self.M, self.M)

    def value(self, cv: FloatArray, dv: FloatArray, t: float) -> float:
        """``F_t(cv, dv)``, ``inf`` outside the domain (``C`` not positive definite, or some
        slack ``≤ 0``)."""
        C = _sym_from_vec(cv, self.n)
        try:
            L = np.linalg.cholesky(C)
        except np.linalg.LinAlgError:
            return np.inf
        w = np.einsum("ikp,p->ik", self.M, cv)
        s = self.b - self.A @ dv - np.sqrt(np.sum(w * w, axis=1))
        if np.any(s <= 0):
            return np.inf
        return float(-t * 2.0 * np.sum(np.log(np.diag(L))) - np.sum(np.log(s)))

    def newton_step(self, c: FloatArray, d: FloatArray, t: float
                    ) -> tuple[FloatArray, FloatArray]:
        """Gradient and Newton step ``−H⁻¹ ∇F_t`` at ``(c, d)`` (inside the domain).

        Returns
        -------
        grad, step : ndarray of shape (p + n,)
            Entries ``[:p]`` for ``c``, ``[p:]`` for ``d``.

        Raises
        ------
        SolverError
            A singular Hessian (not expected: it is positive definite inside the domain).
        """
        A, b, D, M, n, p = self.A, self.b, self.D, self.M, self.n, self.p
        C = _sym_from_vec(c, n)
        Ci = np.linalg.inv(C)
        w = np.einsum("ikp,p->ik", M, c)
        r = np.sqrt(np.sum(w * w, axis=1))
        s = b - A @ d - r
        what = w / r[:, None]
        Mtw = np.einsum("ikp,ik->ip", M, what)  # (m, p)
        inv_s = 1.0 / s
        grad = np.concatenate([-t * (D.T @ Ci.reshape(-1, order="F")) + Mtw.T @ inv_s,
                               A.T @ inv_s])
        G = np.hstack([Mtw, A])
        H = (G.T * (inv_s * inv_s)) @ G
        alpha = inv_s / r
        kron = (Ci[:, None, :, None] * Ci[None, :, None, :]).reshape(n * n, n * n)
        H[:p, :p] += (t * (D.T @ kron @ D)
                      + np.einsum("i,ipq->pq", alpha, self.MtM) - (Mtw.T * alpha) @ Mtw)
        try:
            step = -np.linalg.solve(H, grad)
        except np.linalg.LinAlgError as exc:  # pragma: no cover - H is positive definite
            raise SolverError(f"MVIE: singular Newton system ({exc})") from exc
        return grad, step


def _line_search(bar: _Barrier, c: FloatArray, d: FloatArray, step: FloatArray, dec: float,
                 f: float, t: float) -> tuple[float, float]:
    """Backtracking (halving) until the Armijo condition ``F(x + h·step) ≤ F(x) − h·dec/4``.

    Returns
    -------
    h : float
        Accepted step length (the last tried, below ``1e-12``, when none was accepted).
    f_new : float
        ``F_t`` at ``x + h·step``.
    """
    p = bar.p
    h = 1.0
    while True:
        f_new = bar.value(c + h * step[:p], d + h * step[p:], t)
        if f_new <= f - 0.25 * h * dec:
            break
        h *= 0.5
        if h < 1e-12:
            break
    return h, f_new


def _centre(bar: _Barrier, c: FloatArray, d: FloatArray, f: float, t: float, steps: int,
            max_newton: int) -> tuple[FloatArray, FloatArray, float, int]:
    """Damped Newton on ``F_t`` (at most 100 steps) until the decrement is small.

    Returns
    -------
    c, d : ndarray
        The approximate minimiser of ``F_t``.
    f : float
        ``F_t`` there.
    steps : int
        Newton steps counted so far over all stages.

    Raises
    ------
    SolverError
        ``max_newton`` steps reached.
    """
    p = bar.p
    for _ in range(100):
        grad, step = bar.newton_step(c, d, t)
        dec = float(-grad @ step)
        steps += 1
        if dec < 1e-10:
            break
        h, f_new = _line_search(bar, c, d, step, dec, f, t)
        c = c + h * step[:p]
        d = d + h * step[p:]
        f = f_new
        if steps >= max_newton:
            raise SolverError(f"MVIE: Newton budget of {max_newton} steps exhausted "
                              f"(barrier weight t={t:.3g}); hint: raise max_newton or tol")
        if dec < 1e-7 or h < 1e-12:
            break
    return c, d, f, steps


def mvie_newton(A: FloatArray, b: FloatArray, *, interior_point: FloatArray | None = None,
                tol: float = 1e-7, mu: float = 40.0, max_newton: int = 400) -> Ellipsoid:
    """Maximum-volume inscribed ellipsoid by a log-barrier Newton method (numpy only).

    Parameters
    ----------
    A : ndarray of shape (m, n)
    b : ndarray of shape (m,)
        The bounded polytope ``{x | A x ≤ b}`` with a non-empty interior.
    interior_point : ndarray of shape (n,), optional
        A point strictly inside; the start is the largest ball around it. Without it, the
        Chebyshev centre is computed by one LP.
    tol : float
        Absolute accuracy of ``log det C`` at exit (nats; barrier gap ``m/t``).
    mu : float
        Growth factor of the barrier weight ``t`` (> 1).
    max_newton : int
        Budget of Newton steps over all barrier stages.

    Returns
    -------
    Ellipsoid
        ``{C u + d | ‖u‖ ≤ 1} ⊆ P``; ``log det C`` within ``tol`` of the maximum.

    Raises
    ------
    InputError
        Malformed ``A, b``, or ``interior_point`` not strictly inside.
    SolverError
        The polytope has an empty interior, or the Newton budget is exhausted.
    """
    A, b = _check(A, b)
    m, n = A.shape
    x0, r0 = _start_ball(A, b, interior_point)
    bar = _Barrier(A, b)
    c = _vec_from_sym(np.eye(n) * (0.5 * r0))
    d = x0.copy()
    t = 1.0
    steps = 0
    f = bar.value(c, d, t)
    while True:
        c, d, f, steps = _centre(bar, c, d, f, t, steps, max_newton)
        if m / t <= tol:
            break
        t *= mu
        f = bar.value(c, d, t)
    return Ellipsoid(_sym_from_vec(c, n), d)


def mvie_drake(A: FloatArray, b: FloatArray) -> Ellipsoid:
    """Maximum-volume inscribed ellipsoid with Drake's ``HPolyhedron`` (Clarabel SDP).

    Drake returns ``{x | (x−c)ᵀ Qᵀ Q (x−c) ≤ 1}``; we convert to ``C = (QᵀQ)^{-1/2}``.

    Parameters
    ----------
    A : ndarray of shape (m, n)
    b : ndarray of shape (m,)

    Returns
    -------
    Ellipsoid

    Raises
    ------
    InputError
        Malformed ``A, b``.
    SolverError
        Drake's solve failed.
    """
    A, b = _check(A, b)
    try:
        E = drake_hpolyhedron(A, b).MaximumVolumeInscribedEllipsoid()
    except RuntimeError as exc:
        raise SolverError(f"MVIE (drake) failed: {exc}") from exc
    Q = np.asarray(E.A())
    w, V = np.linalg.eigh(Q.T @ Q)
    # eigh's eigenvalues carry an absolute error ~ n ε ‖QᵀQ‖: judge degeneracy relative to that
    if np.any(w <= Q.shape[0] * np.finfo(np.float64).eps * max(float(w.max()), 0.0)):
        raise SolverError("MVIE (drake): degenerate ellipsoid")
    C = (V / np.sqrt(w)) @ V.T
    return Ellipsoid(0.5 * (C + C.T), np.asarray(E.center()))


def mvie(A: FloatArray, b: FloatArray, method: MvieMethod = "newton", *,
         interior_point: FloatArray | None = None) -> Ellipsoid:
    """Maximum-volume inscribed ellipsoid of ``{x | A x ≤ b}`` by ``method``.

    Parameters
    ----------
    A : ndarray of shape (m, n)
    b : ndarray of shape (m,)
    method : {"newton", "drake"}
    interior_point : ndarray of shape (n,), optional
        Strictly interior start for ``"newton"`` (ignored by ``"drake"``).

    Returns
    -------
    Ellipsoid

    Raises
    ------
    ConfigError
        Unknown method.
    InputError, SolverError
        See :func:`mvie_newton` and :func:`mvie_drake`.
    """
    if method == "newton":
        return mvie_newton(A, b, interior_point=interior_point)
    if method == "drake":
        return mvie_drake(A, b)
    raise ConfigError(f"MVIE method must be 'newton' or 'drake', got {method!r}")
