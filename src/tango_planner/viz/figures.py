"""Figures (matplotlib, imported lazily with the Agg backend; nothing here runs at import).

* :func:`density_slices`: the density on joint-space slices, next to an approximation (the TT),
  with draws overlaid (paper Figs. 5–8);
* :func:`regions_3d`: safe regions (blue) and obstacle hulls (red) in a 3-D joint space with the
  planned path (white) (paper Fig. 6);
* :func:`planar_motion`: a planar arm's executed motion in the workspace from start (red) to goal
  (green) (paper Fig. 4);
* :func:`box_plots`: per-planner box plots of benchmark metrics (paper Fig. 9), with a legend
  that says what the box, line, triangle, whiskers and circles are;
* :func:`trajectory_limits`: joint velocity, acceleration and jerk of a trajectory over time with
  each joint's limits.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.regions.polytope import Polytope

__all__ = ["box_plots", "density_slices", "planar_motion", "polytope_vertices", "regions_3d",
           "trajectory_limits"]

FloatArray = NDArray[np.float64]


def _plt() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save_figure(fig: Any, path: str | os.PathLike[str], **savefig_kw: Any) -> str:
    """Write ``fig`` to ``path`` atomically (:func:`~tango_planner.io.atomic.atomic_output`) and
    close it.

    The format comes from the file's suffix (PNG without one); ``savefig_kw`` go to
    ``Figure.savefig`` (``dpi``, ``bbox_inches``, ...).

    Returns
    -------
    str
        ``path``.

    Raises
    ------
    OSError
        The folder does not exist or cannot be written (no partial file is left).
    ValueError
        A suffix matplotlib cannot write.
    """
    from tango_planner.io.atomic import save_figure

    try:
        save_figure(fig, path, **savefig_kw)
    finally:
        _plt().close(fig)
    return os.fspath(path)


def polytope_vertices(P: Polytope) -> FloatArray:
    """Vertices of a bounded polytope, shape ``(k, n)`` (qhull half-space intersection).

    Returns an empty ``(0, n)`` array for an empty or flat polytope.
    """
    from scipy.spatial import ConvexHull, HalfspaceIntersection, QhullError

    centre, radius = P.chebyshev()
    if not radius > 1e-9:
        return np.zeros((0, P.n_dim))
    try:
        hs = HalfspaceIntersection(np.hstack([P.A, -P.b[:, None]]), centre)
        pts = hs.intersections
        hull = ConvexHull(pts)
        return np.asarray(pts[hull.vertices])
    except (QhullError, ValueError):
        return np.zeros((0, P.n_dim))


def density_slices(grid_axes: Sequence[FloatArray], exact: FloatArray, approx: FloatArray | None,
                   path: str | os.PathLike[str], *, draws: FloatArray | None = None,
                   labels: Sequence[str] = ("q2", "q3"), title: str = "",
                   slice_values: Sequence[float] = ()) -> str:
    """Heat maps of the density over 2-D slices: exact (top row) and approximation (bottom row).

    Parameters
    ----------
    grid_axes : sequence of two ndarrays of shape (n1,), (n2,)
        Slice axes (bin centres).
    exact : ndarray of shape (s, n1, n2)
        Exact density on ``s`` slices.
    approx : ndarray of shape (s, n1, n2) or None
        Approximation (e.g. the TT) on the same slices.
    path : path-like
        Output PNG.
    draws : ndarray of shape (k, 2), optional
        Draws projected onto the slice axes, overlaid in red on the approximation row.
    labels : two str
    title : str
    slice_values : sequence of float
        The fixed coordinate of each slice (for the panel titles).

    Returns
    -------
    str
        ``path``.
    """
    plt = _plt()
    s = exact.shape[0]
    rows = 1 if approx is None else 2
    fig, axes = plt.subplots(rows, s, figsize=(3.2 * s, 3.0 * rows), squeeze=False)
    ext = [grid_axes[1][0], grid_axes[1][-1], grid_axes[0][0], grid_axes[0][-1]]
    vmax = float(np.max(exact))
    for j in range(s):
        for i, data in enumerate([exact] + ([] if approx is None else [approx])):
            ax = axes[i, j]
            im = ax.imshow(data[j], origin="lower", extent=ext, aspect="auto", vmin=0, vmax=vmax,
                           cmap="viridis")
            ax.set_xlabel(labels[1])
            ax.set_ylabel(labels[0])
            name = "exact" if i == 0 else "TT"
            sv = f" at q1 = {slice_values[j]:.2f}" if j < len(slice_values) else ""
            ax.set_title(f"{name}{sv}", fontsize=9)
            if i == 1 and draws is not None and j == s - 1:
                ax.scatter(draws[:, 1], draws[:, 0], s=2, c="red", alpha=0.5, label="draws")
                ax.legend(loc="upper right", fontsize=7)
    fig.colorbar(im, ax=axes.ravel().tolist(), shrink=0.8, label="p")
    if title:
        fig.suptitle(title)
    return _save_figure(fig, path, dpi=110, bbox_inches="tight")


def regions_3d(regions: Sequence[Polytope], path: str | os.PathLike[str], *,
               hulls: Sequence[FloatArray] = (), waypoints: FloatArray | None = None,
               lower: FloatArray | None = None, upper: FloatArray | None = None,
               labels: Sequence[str] = ("q1", "q2", "q3"), title: str = "",
               max_regions: int = 200) -> str:
    """Safe regions (blue), obstacle hulls (red) and a path (white) in a 3-D joint space.

    Parameters
    ----------
    regions : sequence of Polytope (3-D)
    path : path-like
        Output PNG.
    hulls : sequence of ndarray of shape (k, 3)
        Obstacle vertex sets (convex hulls are drawn).
    waypoints : ndarray of shape (w, 3), optional
    lower, upper : ndarray of shape (3,), optional
        Axis limits.
    labels : three str
    title : str
    max_regions : int
        Draw at most this many regions (largest first in the given order).

    Returns
    -------
    str
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    from scipy.spatial import ConvexHull, QhullError

    plt = _plt()
    fig = plt.figure(figsize=(7, 6))
    # computed_zorder=False: artists are drawn in the order given, so the path (added last)
    # stays visible over the translucent regions
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    ax.set_facecolor("#202020")

    def draw(vertices: FloatArray, colour: str, alpha: float) -> None:
        if vertices.shape[0] < 4:
            return
        try:
            hull = ConvexHull(vertices)
        except (QhullError, ValueError):
            return
        tris = [vertices[s] for s in hull.simplices]
        ax.add_collection3d(Poly3DCollection(tris, facecolor=colour, edgecolor="none",
                                             alpha=alpha))

    for P in list(regions)[:max_regions]:
        draw(polytope_vertices(P), "tab:blue", 0.12)
    for H in hulls:
        draw(np.asarray(H), "tab:red", 0.25)
    if waypoints is not None and len(waypoints):
        import matplotlib.patheffects as pe

        ax.plot(waypoints[:, 0], waypoints[:, 1], waypoints[:, 2], color="white", lw=2.8,
                marker="o", ms=4, label="path", zorder=10,
                path_effects=[pe.Stroke(linewidth=5.5, foreground="black"), pe.Normal()])
        ax.scatter(*waypoints[0], color="red", s=60, zorder=11, edgecolors="black",
                   depthshade=False)
        ax.scatter(*waypoints[-1], color="lime", s=60, zorder=11, edgecolors="black",
                   depthshade=False)
    if lower is not None and upper is not None:
        ax.set_xlim(lower[0], upper[0])
        ax.set_ylim(lower[1], upper[1])
        ax.set_zlim(lower[2], upper[2])
    ax.set_xlabel(f"{labels[0]} [rad]")
    ax.set_ylabel(f"{labels[1]} [rad]")
    ax.set_zlabel(f"{labels[2]} [rad]")
    if title:
        ax.set_title(title)
    return _save_figure(fig, path, dpi=110, bbox_inches="tight", pad_inches=0.3)


def planar_motion(tcp_and_joints: Callable[[FloatArray], FloatArray], positions: FloatArray,
                  path: str | os.PathLike[str], *, n_frames: int = 12, title: str = "") -> str:
    """Snapshots of a planar arm along a trajectory, from start (red) to goal (green).

    Parameters
    ----------
    tcp_and_joints : callable
        Maps one configuration ``(dof,)`` to the arm's joint positions ``(dof + 1, 2)`` (base
        first, TCP last).
    positions : ndarray of shape (T, dof)
        Trajectory samples.
    path : path-like
    n_frames : int
        Number of snapshots.
    title : str

    Returns
    -------
    str
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 6))
    idx = np.unique(np.linspace(0, len(positions) - 1, n_frames).round().astype(int))
    cmap = plt.get_cmap("RdYlGn")
    tcp = np.array([tcp_and_joints(q)[-1] for q in positions])
    ax.plot(tcp[:, 0], tcp[:, 1], color="black", lw=1, ls="--", label="TCP path")
    for k, i in enumerate(idx):
        pts = tcp_and_joints(positions[i])
        c = cmap(k / max(len(idx) - 1, 1))
        ax.plot(pts[:, 0], pts[:, 1], "-o", color=c, lw=2, ms=3, alpha=0.9)
    start, goal = tcp_and_joints(positions[0]), tcp_and_joints(positions[-1])
    ax.scatter(*start[-1], color="red", s=120, zorder=5, label="start")
    ax.scatter(*goal[-1], color="green", s=120, zorder=5, label="goal")
    reach = float(np.max(np.linalg.norm(start - start[0], axis=1))) * 1.1 + 0.5
    ax.set_xlim(-reach, reach)
    ax.set_ylim(-reach, reach)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower left")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if title:
        ax.set_title(title)
    return _save_figure(fig, path, dpi=110, bbox_inches="tight")


def box_plots(data: Mapping[str, Mapping[str, Sequence[float]]], path: str | os.PathLike[str],
              *, metrics: Sequence[tuple[str, str]], title: str = "") -> str:
    """Side-by-side box plots, one panel per metric, one box per planner.

    Parameters
    ----------
    data : mapping planner -> mapping metric -> values
    path : path-like
    metrics : sequence of (metric key, axis label)
    title : str

    Returns
    -------
    str
    """
    plt = _plt()
    fig, axes = plt.subplots(1, len(metrics), figsize=(4.2 * len(metrics), 4), squeeze=False)
    names = list(data)
    for ax, (key, label) in zip(axes[0], metrics, strict=True):
        vals = [np.asarray(data[n].get(key, []), dtype=float) for n in names]
        vals = [v[np.isfinite(v)] for v in vals]
        ax.boxplot(vals, tick_labels=names, showmeans=True)
        ax.set_ylabel(label)
        ax.tick_params(axis="x", rotation=30)
        ax.grid(alpha=0.3, axis="y")
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    legend = [Patch(facecolor="white", edgecolor="black", label="box: 25–75 % of the runs"),
              Line2D([], [], color="tab:orange", label="median"),
              Line2D([], [], color="tab:green", marker="^", ls="none", label="mean"),
              Line2D([], [], color="black", label="whiskers: data within 1.5 × box height"),
              Line2D([], [], color="black", marker="o", mfc="none", ls="none",
                     label="circles: runs beyond the whiskers")]
    fig.legend(handles=legend, loc="lower center", ncol=len(legend), fontsize=8, frameon=False)
    if title:
        fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    return _save_figure(fig, path, dpi=110, bbox_inches="tight")


def trajectory_limits(times: FloatArray, derivatives: Sequence[FloatArray | None],
                      limits: Sequence[FloatArray], path: str | os.PathLike[str], *,
                      names: Sequence[str], title: str = "") -> str:
    """Velocity, acceleration and jerk of every joint over time, with the joint's ±limits.

    Parameters
    ----------
    times : ndarray of shape (T,)
    derivatives : three ndarrays of shape (T, n) (or None for a row not drawn)
        Velocity (rad/s), acceleration (rad/s²), jerk (rad/s³).
    limits : three ndarrays of shape (n,)
        The limits the trajectory must respect (already scaled by the speed), drawn dashed in
        the joint's colour.
    path : path-like
        Output PNG.
    names : sequence of str
        Joint names (legend).
    title : str

    Returns
    -------
    str

    Raises
    ------
    InputError
        Shapes that do not match.
    """
    from tango_planner.errors import InputError

    rows = [(d, lim, lab) for d, lim, lab in zip(
        derivatives, limits, ("velocity [rad/s]", "acceleration [rad/s²]", "jerk [rad/s³]"),
        strict=True) if d is not None]
    n = len(names)
    for d, lim, _ in rows:
        if d.shape != (times.size, n) or np.asarray(lim).shape != (n,):
            raise InputError(f"trajectory_limits: expected ({times.size}, {n}) arrays and {n} "
                             f"limits, got {d.shape} and {np.asarray(lim).shape}")
    plt = _plt()
    fig, axes = plt.subplots(len(rows), 1, figsize=(8, 2.4 * len(rows)), sharex=True,
                             squeeze=False)
    colours = plt.get_cmap("tab10")
    for ax, (d, lim, label) in zip(axes[:, 0], rows, strict=True):
        for j in range(n):
            c = colours(j % 10)
            ax.plot(times, d[:, j], color=c, lw=1.3, label=names[j])
            ax.axhline(lim[j], color=c, ls="--", lw=0.9, alpha=0.8)
            ax.axhline(-lim[j], color=c, ls="--", lw=0.9, alpha=0.8)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        top = 1.15 * float(np.max(lim))
        ax.set_ylim(-top, top)
    axes[0, 0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7,
                      title="solid: joint\ndashed: its ± limit", title_fontsize=7)
    axes[-1, 0].set_xlabel("time [s]")
    if title:
        axes[0, 0].set_title(title)
    fig.tight_layout()
    return _save_figure(fig, path, dpi=110, bbox_inches="tight")
