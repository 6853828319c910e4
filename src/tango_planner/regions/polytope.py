"""Convex sets used by the region stages: H-polytopes and ellipsoids.

* :class:`Polytope` ``P = {x ∈ ℝⁿ | A x ≤ b}`` with ``A`` of shape ``(m, n)`` and ``b`` of shape
  ``(m,)``; rows are normalised to unit length on construction.
* :class:`Ellipsoid` ``E = {C u + d | ‖u‖₂ ≤ 1}`` with ``C`` of shape ``(n, n)`` (symmetric positive
  definite) and centre ``d`` of shape ``(n,)``. Its volume is ``|det C| · V_n`` (unit-ball volume).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import InputError, SolverError

__all__ = [
    "Ellipsoid",
    "Polytope",
    "bounding_box",
    "chebyshev_ball",
    "drake_hpolyhedron",
    "unit_ball_volume",
]

FloatArray = NDArray[np.float64]


def _ro(a: ArrayLike) -> FloatArray:
    arr = np.array(a, dtype=np.float64)
    arr.setflags(write=False)
    return arr


def unit_ball_volume(n: int) -> float:
    """Volume of the unit ball in ℝⁿ."""
    return math.pi ** (n / 2) / math.gamma(n / 2 + 1)


@dataclass(frozen=True, eq=False)
class Polytope:
    """An H-polytope ``{x | A x ≤ b}`` (immutable, rows normalised).

    Attributes
    ----------
    A : ndarray of shape (m, n)
    b : ndarray of shape (m,)

    Raises
    ------
    InputError
        Shapes that do not chain, non-finite entries, or a zero row.
    """

    A: FloatArray
    b: FloatArray

    def __post_init__(self) -> None:
        A = np.asarray(self.A, dtype=np.float64)
        b = np.asarray(self.b, dtype=np.float64)
        if A.ndim != 2 or b.shape != (A.shape[0],):
            raise InputError(f"polytope: A must be (m, n) and b (m,), got {A.shape} and {b.shape}")
        if not (np.all(np.isfinite(A)) and np.all(np.isfinite(b))):
            raise InputError("polytope: A and b must be finite")
        norms = np.linalg.norm(A, axis=1)
        if np.any(norms <= 1e-300):
            raise InputError("polytope: A has a zero row")
        # rows already of unit length (to rounding) are kept bit for bit, so normalisation is
        # idempotent and a polytope saved and loaded again is exactly the same
        norms = np.where(np.abs(norms - 1.0) <= 1e-12, 1.0, norms)
        object.__setattr__(self, "A", _ro(A / norms[:, None]))
        object.__setattr__(self, "b", _ro(b / norms))

    @classmethod
    def from_box(cls, lower: ArrayLike, upper: ArrayLike) -> Polytope:
        """The axis-aligned box ``lower ≤ x ≤ upper``."""
        lo = np.asarray(lower, dtype=np.float64)
        hi = np.asarray(upper, dtype=np.float64)
        n = lo.shape[0]
        eye = np.eye(n)
        return cls(np.vstack([eye, -eye]), np.concatenate([hi, -lo]))

    @property
    def n_dim(self) -> int:
        """Dimension n of the ambient space."""
        return int(self.A.shape[1])

    @property
    def n_faces(self) -> int:
        """Number of inequalities m."""
        return int(self.A.shape[0])

    def contains(self, x: ArrayLike, tol: float = 1e-9) -> NDArray[np.bool_]:
        """Membership flags, shape ``(k,)`` for points ``x`` of shape ``(k, n)`` (or ``(n,)``)."""
        pts = np.atleast_2d(np.asarray(x, dtype=np.float64))
        return np.all(pts @ self.A.T <= self.b + tol, axis=1)

    def intersect(self, other: Polytope) -> Polytope:
        """The intersection (rows stacked, no redundancy removal)."""
        return Polytope(np.vstack([self.A, other.A]), np.concatenate([self.b, other.b]))

    def chebyshev(self) -> tuple[FloatArray, float]:
        """Chebyshev centre and radius (largest inscribed ball), by one LP
        (:func:`chebyshev_ball`, Drake's solver, which is faster here than
        ``scipy.optimize.linprog``).

        Returns
        -------
        centre : ndarray of shape (n,)
            NaN if the polytope is empty.
        radius : float
            ``-inf`` if the polytope is empty, ``≤ 0`` if it is flat.

        Raises
        ------
        SolverError
            The LP failed for a reason other than infeasibility.
        """
        return chebyshev_ball(self.A, self.b)

    def bounding_box(self) -> tuple[FloatArray, FloatArray]:
        """Exact axis-aligned bounding box (:func:`bounding_box`). Returns ``(lower, upper)``.

        Raises
        ------
        SolverError
            Unbounded or empty polytope.
        """
        return bounding_box(self.A, self.b)


@dataclass(frozen=True, eq=False)
class Ellipsoid:
    """An ellipsoid ``{C u + d | ‖u‖ ≤ 1}`` (immutable).

    Attributes
    ----------
    C : ndarray of shape (n, n)
        Symmetric positive (semi)definite shape matrix.
    d : ndarray of shape (n,)
        Centre.
    """

    C: FloatArray
    d: FloatArray

    def __post_init__(self) -> None:
        C = np.asarray(self.C, dtype=np.float64)
        d = np.asarray(self.d, dtype=np.float64)
        if C.ndim != 2 or C.shape[0] != C.shape[1] or d.shape != (C.shape[0],):
            raise InputError(f"ellipsoid: C must be (n, n) and d (n,), got {C.shape}, {d.shape}")
        object.__setattr__(self, "C", _ro(C))
        object.__setattr__(self, "d", _ro(d))

    @property
    def n_dim(self) -> int:
        """Dimension n."""
        return int(self.d.shape[0])

    def volume(self) -> float:
        """Volume ``|det C| · V_n``."""
        return float(abs(np.linalg.det(self.C)) * unit_ball_volume(self.n_dim))

    def contains(self, x: ArrayLike, tol: float = 1e-9) -> NDArray[np.bool_]:
        """Membership flags, shape ``(k,)`` for points of shape ``(k, n)``."""
        pts = np.atleast_2d(np.asarray(x, dtype=np.float64))
        u = np.linalg.solve(self.C, (pts - self.d).T).T
        return np.sum(u * u, axis=1) <= 1.0 + tol


def chebyshev_ball(A: ArrayLike, b: ArrayLike) -> tuple[FloatArray, float]:
    """Chebyshev centre and radius of ``{x | A x ≤ b}`` (rows need not be normalised).

    Uses Drake's ``HPolyhedron.ChebyshevCenter`` (one LP; cheaper per call than
    ``scipy.optimize.linprog``, which matters in the region loops); the radius is
    ``min_i (b_i − a_i·c) / ‖a_i‖``.

    Parameters
    ----------
    A : ndarray of shape (m, n)
    b : ndarray of shape (m,)

    Returns
    -------
    centre : ndarray of shape (n,)
        NaN if the polytope is empty.
    radius : float
        ``-inf`` if empty, ``≤ 0`` if flat.

    Raises
    ------
    SolverError
        The LP failed for another reason than infeasibility (for example an unbounded set).
    """
    Aa = np.asarray(A, dtype=np.float64)
    ba = np.asarray(b, dtype=np.float64)
    norms = np.linalg.norm(Aa, axis=1)
    An, bn = Aa / norms[:, None], ba / norms
    H = drake_hpolyhedron(An, bn)
    try:
        centre = np.asarray(H.ChebyshevCenter())
    except RuntimeError as exc:
        if H.IsEmpty():
            return np.full(Aa.shape[1], np.nan), -np.inf
        raise SolverError(f"Chebyshev LP failed: {exc}") from exc
    return centre, float(np.min(bn - An @ centre))


def bounding_box(A: ArrayLike, b: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Exact axis-aligned bounding box of the bounded polytope ``{x | A x ≤ b}`` (2n LPs).

    Uses Drake's ``Hyperrectangle.MaybeCalcAxisAlignedBoundingBox`` (one solver set-up for all
    ``2n`` LPs, instead of ``2n`` separate ``scipy.optimize.linprog`` calls).

    Parameters
    ----------
    A : ndarray of shape (m, n)
    b : ndarray of shape (m,)

    Returns
    -------
    lower, upper : ndarray of shape (n,)

    Raises
    ------
    SolverError
        Empty or unbounded polytope.
    """
    from pydrake.geometry.optimization import Hyperrectangle

    H = drake_hpolyhedron(A, b)
    try:
        box = Hyperrectangle.MaybeCalcAxisAlignedBoundingBox(H)
    except RuntimeError as exc:
        raise SolverError(f"bounding-box LP failed: {exc}") from exc
    if box is None:
        raise SolverError("bounding-box LP failed: the polytope is empty or unbounded")
    return np.asarray(box.lb(), dtype=np.float64), np.asarray(box.ub(), dtype=np.float64)


def drake_hpolyhedron(A: ArrayLike, b: ArrayLike) -> Any:
    """Drake ``HPolyhedron(A, b)`` (pydrake imported lazily; its stubs mistype ndarrays)."""
    from pydrake.geometry.optimization import HPolyhedron

    return HPolyhedron(np.asarray(A, dtype=np.float64),  # type: ignore[arg-type]
                       np.asarray(b, dtype=np.float64))  # type: ignore[arg-type]
