"""Verification of a path before it is reported as a success.

A piecewise-linear path is sampled densely (:func:`densify`) and every sample is checked with the
true metric, the self-collision model and the joint limits (:func:`verify_path`, through
:meth:`SafeSet.classify <tango_planner.metrics.safety.SafeSet.classify>`).

Spacing convention: consecutive samples are at most ``max_step`` apart in the **∞-norm** (no
joint moves by more than ``max_step`` radians between samples), which is the joint-wise reading
of "≤ 0.01 rad spacing"; the 2-norm spacing is then at most ``√n · max_step``. Pass
``norm="2"`` for the stricter Euclidean spacing.

Guarantee: a failure at any sample is found; between samples the path is not checked (the
regions' certificates and the sampling density are what cover the gaps).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tango_planner.errors import ConfigError, InputError
from tango_planner.metrics.safety import SafeSet

__all__ = ["PathCheck", "densify", "verify_path"]

FloatArray = NDArray[np.float64]


def densify(waypoints: ArrayLike, max_step: float = 0.01,
            norm: Literal["inf", "2"] = "inf") -> FloatArray:
    """Sample a polyline so that consecutive samples are at most ``max_step`` apart.

    Parameters
    ----------
    waypoints : array_like of shape (k, n)
        Polyline vertices, ``k ≥ 1``.
    max_step : float
        Largest spacing (rad), > 0.
    norm : {"inf", "2"}
        Norm in which the spacing is measured (see the module docstring).

    Returns
    -------
    ndarray of shape (m, n)
        Contains every waypoint (in order) and evenly spaced points on each segment.

    Raises
    ------
    InputError
        Not a finite 2-D array with at least one row.
    ConfigError
        ``max_step ≤ 0`` or unknown norm.
    """
    W = np.asarray(waypoints, dtype=np.float64)
    if W.ndim != 2 or W.shape[0] < 1 or not np.all(np.isfinite(W)):
        raise InputError(f"densify: expected a finite (k, n) array with k >= 1, got shape "
                         f"{W.shape}")
    if not max_step > 0:
        raise ConfigError(f"densify: max_step must be > 0, got {max_step}")
    if norm not in ("inf", "2"):
        raise ConfigError(f"densify: norm must be 'inf' or '2', got {norm!r}")
    if W.shape[0] == 1:
        return W.copy()
    D = np.diff(W, axis=0)
    lens = np.max(np.abs(D), axis=1) if norm == "inf" else np.linalg.norm(D, axis=1)
    counts = np.maximum(np.ceil(lens / max_step - 1e-12).astype(np.int64), 1)
    # all segments at once: sample j of segment k is W[k] + (j / counts[k]) · D[k]
    seg = np.repeat(np.arange(D.shape[0]), counts)
    j = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
    u = j / counts[seg]
    return np.vstack([W[seg] + u[:, None] * D[seg], W[-1:]])


@dataclass(frozen=True, eq=False)
class PathCheck:
    """Outcome of :func:`verify_path`.

    Attributes
    ----------
    ok : bool
        Every sample is safe.
    n_checked : int
        Number of samples checked.
    index : int or None
        Index of the first unsafe sample.
    point : ndarray of shape (n,) or None
        The first unsafe sample.
    reason : str or None
        ``"limits"``, ``"collision"`` (self-collision), ``"world_collision"`` (collision with
        the robot's scene) or ``"density"`` (p < τ) for the first unsafe sample.
    p : float or None
        True density at the first unsafe sample.
    min_p : float
        Minimum true p over all samples (the PDF score of the sampled path).
    n_unsafe : int
        Number of unsafe samples.
    """

    ok: bool
    n_checked: int
    index: int | None
    point: FloatArray | None
    reason: str | None
    p: float | None
    min_p: float
    n_unsafe: int

    @property
    def message(self) -> str:
        """One readable line."""
        if self.ok:
            return f"all {self.n_checked} samples safe (min p = {self.min_p:.4g})"
        assert self.point is not None
        return (f"sample {self.index}/{self.n_checked} unsafe ({self.reason}, p = {self.p:.4g}) "
                f"at q = {np.array2string(self.point, precision=4)}; {self.n_unsafe} unsafe")


def verify_path(points: ArrayLike, safe_set: SafeSet, *, check_collision: bool = True) -> PathCheck:
    """Check densely sampled path points with the true safe set.

    Parameters
    ----------
    points : array_like of shape (m, n)
        Samples of the path (e.g. from :func:`densify`), in path order.
    safe_set : SafeSet
        Limits, self-collision, collision with the robot's scene and ``p ≥ τ``.
    check_collision : bool
        Check collisions (the robot's self-collision model and its scene, if it has them).

    Returns
    -------
    PathCheck
        With the first violation (index, point, reason, p) when one exists. The reason is
        ``"limits"`` before ``"density"`` before ``"collision"`` / ``"world_collision"`` for a
        sample failing several.

    Raises
    ------
    InputError
        Not a finite ``(m, dof)`` array matching the robot.
    """
    P = np.asarray(points, dtype=np.float64)
    dof = safe_set.density.robot.dof
    if P.ndim != 2 or P.shape[1] != dof or P.shape[0] < 1 or not np.all(np.isfinite(P)):
        raise InputError(f"verify_path: expected a finite (m, {dof}) array, got shape {P.shape}")
    rep = safe_set.classify(P, check_collision=check_collision)
    bad = np.flatnonzero(~rep.safe)
    min_p = float(np.min(rep.p))
    if bad.size == 0:
        return PathCheck(True, P.shape[0], None, None, None, None, min_p, 0)
    i = int(bad[0])
    if not rep.in_limits[i]:
        reason = "limits"
    elif rep.p[i] < safe_set.tau:
        reason = "density"
    else:
        reason = "world_collision" if rep.world_collides[i] else "collision"
    return PathCheck(False, P.shape[0], i, P[i].copy(), reason, float(rep.p[i]), min_p,
                     int(bad.size))
