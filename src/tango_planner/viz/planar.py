"""Figures of the planar 3-DoF study (matplotlib imported lazily with the Agg backend).

* :func:`density_comparison`: per metric, the exact density on the (q2, q3) plane, its TT
  approximation with TT draws overlaid in red, and the absolute error (paper Figs. 5, 7, 8);
* :func:`region_projections`: safe regions (blue outlines), obstacle hulls (red) and the path
  (white) projected on the three joint-space coordinate planes (the 3-D view of
  :func:`~tango_planner.viz.figures.regions_3d` hides the path behind overlapping regions);
* :func:`singularity_histogram`: distribution of the smallest singular value σ_min(J) of the
  draws of several samplers, with the near-singularity threshold.

The planar arm's density does not depend on joint 1 (it rotates the whole arm), so the
(q2, q3) plane at any q1 shows the whole density.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import InputError
from tango_planner.regions.polytope import Polytope
from tango_planner.viz.figures import _plt, _save_figure, polytope_vertices

__all__ = ["DensityPanel", "density_comparison", "region_projections", "singularity_histogram"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class DensityPanel:
    """One row of :func:`density_comparison`.

    Attributes
    ----------
    label : str
        Row title (e.g. ``"Yoshikawa, γ = 0.1"``).
    exact : ndarray of shape (n2, n3)
        Exact density on the plane; ``exact[i, j]`` at ``(q2_axis[i], q3_axis[j])``.
    approx : ndarray of shape (n2, n3)
        TT approximation on the same points.
    draws : ndarray of shape (k, 2)
        Draws projected on (q2, q3).
    """

    label: str
    exact: FloatArray
    approx: FloatArray
    draws: FloatArray


def density_comparison(q2_axis: FloatArray, q3_axis: FloatArray, panels: Sequence[DensityPanel],
                       path: str | os.PathLike[str], *, title: str = "") -> str:
    """Exact density | TT approximation with draws | absolute error, one row per metric.

    Parameters
    ----------
    q2_axis : ndarray of shape (n2,)
        Bin centres of joint 2 (rad).
    q3_axis : ndarray of shape (n3,)
        Bin centres of joint 3 (rad).
    panels : sequence of DensityPanel
        One per row; each row has its own colour scale (0 to the row's exact maximum).
    path : path-like
        Output PNG.
    title : str

    Returns
    -------
    str
        ``path``.

    Raises
    ------
    InputError
        No panels, or arrays whose shapes do not match the axes.
    """
    if not panels:
        raise InputError("density_comparison needs at least one panel")
    shape = (q2_axis.size, q3_axis.size)
    for pnl in panels:
        if pnl.exact.shape != shape or pnl.approx.shape != shape:
            raise InputError(f"panel {pnl.label!r}: expected exact and approx of shape {shape}, "
                             f"got {pnl.exact.shape} and {pnl.approx.shape}")
        if pnl.draws.ndim != 2 or pnl.draws.shape[1] != 2:
            raise InputError(f"panel {pnl.label!r}: draws must have shape (k, 2), got "
                             f"{pnl.draws.shape}")
    plt = _plt()
    rows = len(panels)
    fig, axes = plt.subplots(rows, 3, figsize=(13.5, 3.9 * rows), squeeze=False)
    # image extent at the bin edges (the axes hold bin centres), so jittered draws fit
    h2 = 0.5 * float(q2_axis[1] - q2_axis[0]) if q2_axis.size > 1 else 0.5
    h3 = 0.5 * float(q3_axis[1] - q3_axis[0]) if q3_axis.size > 1 else 0.5
    ext = (float(q2_axis[0]) - h2, float(q2_axis[-1]) + h2, float(q3_axis[0]) - h3,
           float(q3_axis[-1]) + h3)
    for i, pnl in enumerate(panels):
        vmax = float(np.max(pnl.exact))
        err = np.abs(pnl.approx - pnl.exact)
        data = [(pnl.exact, "exact p", "viridis", 0.0, vmax),
                (pnl.approx, "TT approximation + draws", "viridis", 0.0, vmax),
                (err, f"|TT − exact| (max {err.max():.2e})", "magma", 0.0,
                 float(err.max()) or 1.0)]
        for j, (arr, name, cmap, lo, hi) in enumerate(data):
            ax = axes[i, j]
            im = ax.imshow(arr.T, origin="lower", extent=ext, aspect="auto", cmap=cmap,
                           vmin=lo, vmax=hi, interpolation="nearest")
            if j == 1 and pnl.draws.shape[0]:
                ax.scatter(pnl.draws[:, 0], pnl.draws[:, 1], s=1.5, c="red", alpha=0.45,
                           linewidths=0, label=f"{pnl.draws.shape[0]} TT draws")
                ax.legend(loc="upper right", fontsize=7, markerscale=4)
            ax.set_xlim(ext[0], ext[1])
            ax.set_ylim(ext[2], ext[3])
            ax.set_xlabel("q2 [rad]")
            ax.set_ylabel("q3 [rad]")
            ax.set_title(f"{pnl.label}: {name}", fontsize=9)
            fig.colorbar(im, ax=ax, shrink=0.85)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return _save_figure(fig, path, dpi=100, bbox_inches="tight", pad_inches=0.15)


def singularity_histogram(sigma_min: Mapping[str, FloatArray], threshold: float,
                          path: str | os.PathLike[str], *, title: str = "") -> str:
    """Histograms of σ_min(J) per sampler, with the near-singularity threshold as a line.

    Parameters
    ----------
    sigma_min : mapping sampler name -> ndarray of shape (n,)
        Smallest singular value of the translational Jacobian at each draw (m).
    threshold : float
        Near-singularity threshold (m), drawn as a vertical line.
    path : path-like
        Output PNG.
    title : str

    Returns
    -------
    str
        ``path``.

    Raises
    ------
    InputError
        Empty mapping.
    """
    if not sigma_min:
        raise InputError("singularity_histogram needs at least one sampler")
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    hi = max(float(np.max(v)) for v in sigma_min.values() if v.size) if any(
        v.size for v in sigma_min.values()) else 1.0
    bins = np.linspace(0.0, hi, 60)
    for name, v in sigma_min.items():
        frac = float(np.mean(v < threshold)) if v.size else float("nan")
        ax.hist(v, bins=bins, histtype="step", lw=1.8, density=True,
                label=f"{name} ({frac:.2%} below)")
    ax.axvline(threshold, color="black", ls="--", lw=1, label=f"threshold {threshold:g} m")
    ax.set_xlabel("σ_min(J) [m]")
    ax.set_ylabel("density of draws")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return _save_figure(fig, path, dpi=100, bbox_inches="tight", pad_inches=0.15)


def _hull_2d(points: FloatArray) -> FloatArray | None:
    """Closed convex-hull outline of 2-D points, shape ``(k + 1, 2)``, or None if degenerate."""
    from scipy.spatial import ConvexHull, QhullError

    if points.shape[0] < 3:
        return None
    try:
        hull = ConvexHull(points)
    except (QhullError, ValueError):
        return None
    v = points[hull.vertices]
    return np.vstack([v, v[:1]])


def region_projections(regions: Sequence[Polytope], path: str | os.PathLike[str], *,
                       hulls: Sequence[FloatArray] = (), waypoints: FloatArray | None = None,
                       lower: FloatArray | None = None, upper: FloatArray | None = None,
                       labels: Sequence[str] = ("q1", "q2", "q3"), title: str = "") -> str:
    """Regions, obstacle hulls and a path projected on the (q1, q2), (q1, q3), (q2, q3) planes.

    The projection of a convex polytope is the convex hull of its projected vertices, so every
    outline is exact.

    Parameters
    ----------
    regions : sequence of Polytope (3-D)
        Drawn as blue outlines with a light fill.
    path : path-like
        Output PNG.
    hulls : sequence of ndarray of shape (k, 3)
        Obstacle vertex sets, filled red.
    waypoints : ndarray of shape (w, 3), optional
        The path, white with a black edge; start red, goal green.
    lower, upper : ndarray of shape (3,), optional
        Axis limits.
    labels : three str
    title : str

    Returns
    -------
    str
        ``path``.

    Raises
    ------
    InputError
        A region, hull or the waypoints are not 3-D.
    """
    for P in regions:
        if P.n_dim != 3:
            raise InputError(f"region_projections needs 3-D regions, got a {P.n_dim}-D one")
    for H in hulls:
        if np.ndim(H) != 2 or np.shape(H)[1] != 3:
            raise InputError(f"obstacle hulls must have shape (k, 3), got {np.shape(H)}")
    if waypoints is not None and (waypoints.ndim != 2 or waypoints.shape[1] != 3):
        raise InputError(f"waypoints must have shape (w, 3), got {waypoints.shape}")
    plt = _plt()
    verts = [polytope_vertices(P) for P in regions]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.9))
    for ax, (i, j) in zip(axes, ((0, 1), (0, 2), (1, 2)), strict=True):
        ax.set_facecolor("#1e1e1e")
        for v in verts:
            out = _hull_2d(v[:, [i, j]]) if v.shape[0] else None
            if out is not None:
                ax.fill(out[:, 0], out[:, 1], color="tab:blue", alpha=0.10, lw=0)
                ax.plot(out[:, 0], out[:, 1], color="#5aa0ff", lw=0.7, alpha=0.8)
        for H in hulls:
            out = _hull_2d(np.asarray(H)[:, [i, j]])
            if out is not None:
                ax.fill(out[:, 0], out[:, 1], color="tab:red", alpha=0.45, lw=0.8,
                        edgecolor="red")
        if waypoints is not None and waypoints.shape[0]:
            ax.plot(waypoints[:, i], waypoints[:, j], color="black", lw=4.5, zorder=4)
            ax.plot(waypoints[:, i], waypoints[:, j], "-o", color="white", lw=2.2, ms=4,
                    zorder=5)
            ax.scatter(waypoints[0, i], waypoints[0, j], color="red", s=70, zorder=6, clip_on=False,
                       edgecolor="white", label="start")
            ax.scatter(waypoints[-1, i], waypoints[-1, j], color="lime", s=70, zorder=6,
                       clip_on=False,
                       edgecolor="black", label="goal")
        if lower is not None and upper is not None:
            ax.set_xlim(lower[i], upper[i])
            ax.set_ylim(lower[j], upper[j])
        ax.set_xlabel(f"{labels[i]} [rad]")
        ax.set_ylabel(f"{labels[j]} [rad]")
        ax.set_aspect("equal")
        ax.set_title(f"projection on ({labels[i]}, {labels[j]})", fontsize=9)
    if waypoints is not None and waypoints.shape[0]:
        axes[0].legend(loc="upper right", fontsize=7)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return _save_figure(fig, path, dpi=100, bbox_inches="tight", pad_inches=0.15)
