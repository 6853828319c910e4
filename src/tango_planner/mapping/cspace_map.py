"""The C-space map: everything a query needs, as one immutable, shareable, typed value.

A :class:`CSpaceMap` bundles the robot description, the safe set (density: metric, γ, σ; and τ),
the resolved :class:`~tango_planner.mapping.options.BuildOptions`, the stricter build threshold
``tau_build``, the tensor train ``p_TT``, the obstacles, the certified regions as
:class:`~tango_planner.regions.iris.Region` values (polytope, inscribed ellipsoid, seed, exact
bounding box, certificate), the region graph and the typed
:class:`~tango_planner.mapping.report.BuildReport`. Its invariants are checked on construction
(:class:`~tango_planner.errors.MapFormatError` otherwise). It is read-only: planning queries
keep their scratch in a per-query workspace and never modify it.

:func:`save_map` / :func:`load_map` store it through :mod:`tango_planner.io.mapfile` (JSON
manifest + ``.npy`` arrays, no pickle, atomic write, checksums). Map file format **version 3**
(:func:`map_payload` documents the layout); a version-1 file is refused with a one-line message
to rebuild it with ``tango build``.
"""

from __future__ import annotations

import dataclasses
import hashlib
import os
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tango_planner._format import format_table
from tango_planner.errors import ConfigError, MapFormatError
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.io.mapfile import write_archive
from tango_planner.mapping.options import FLAT, OPTION_STAGES, BuildOptions
from tango_planner.mapping.report import STAGES, BuildReport
from tango_planner.metrics.density import Density
from tango_planner.metrics.safety import SafeSet
from tango_planner.regions.certify import Certificate
from tango_planner.regions.iris import Region
from tango_planner.regions.polytope import Ellipsoid, Polytope
from tango_planner.robots.registry import load_robot
from tango_planner.robots.robot import Robot, RobotSpec
from tango_planner.scenes.scene import Scene

__all__ = ["CSpaceMap", "map_from_payload", "map_payload", "save_map"]

FloatArray = NDArray[np.float64]

#: Build options that depend on the machine, not on the inputs: left out of the file by default
#: so that the same seed gives a byte-identical map (any worker count). Flat names (the
#: ``info()`` view) and their nested paths (the file, format version 3).
VOLATILE_OPTIONS = ("workers",)
_VOLATILE_PATHS = (("workers",), ("iris", "n_workers"))
#: Options the resolved BuildOptions of a map must have filled in.
_RESOLVED = ("gamma", "reshape", "tt_max_rank", "tt_drop_joints", "n_good", "n_bad", "n_seeds",
             "n_obstacles", "max_regions", "max_refinements", "refine_samples", "tau_margin",
             "refinement_points", "bisection_points", "max_failed_seeds")
#: Build summary wording of :attr:`~tango_planner.mapping.report.RegionSummary.stop_reason`.
_STOPS = {"max_regions": "max_regions grown", "max_failed_seeds": "cap on failed seeds reached",
          "coverage_stall": "coverage stalled", "candidates": "no candidate seed left",
          "seeds": "all seeds used"}
#: Options added to format version 2 later, with the value every map written before had used
#: (such a map lacks the key and reads with this value). Format version 3 stores the options
#: nested by stage; a missing field there reads as the stage struct's default (a field is only
#: ever added with the default that reproduces the maps written before it).
ADDED_OPTIONS: dict[str, Any] = {"refinement_points": "own", "world_draws": 0, "tt_world": "off",
                                 "max_failed_seeds": 0, "obstacle_safe_samples": 0,
                                 "bisection_points": "all"}


@dataclass(frozen=True, eq=False)
class CSpaceMap:
    """An immutable C-space map.

    Attributes
    ----------
    robot : Robot
    safe_set : SafeSet
        Density (metric, γ, σ) and τ; ``safe_set.density`` is the density. Queries verify at τ.
    options : BuildOptions
        The resolved build options (no ``None`` left). A loaded map reports the default
        ``workers`` unless it was saved with ``include_timings`` (the worker count does not
        change the content).
    tau_build : float
        The stricter threshold (``min(1, tau_margin·τ)``, ≥ τ) the regions were built and
        certified against.
    tt_cores : tuple of ndarray
        Cores ``(r_{k-1}, n_k, r_k)`` of ``p_TT``.
    obstacle_points : ndarray of shape (p, dof)
        Point obstacles (noise points and split-off points).
    obstacle_hulls : tuple of ndarray
        Convex obstacles as vertex arrays ``(k_i, dof)``.
    regions : tuple of Region
        The certified regions: polytope, inscribed ellipsoid, seed, exact bounding box and
        certificate (``n_samples``, ``n_unsafe``, ``unsafe_upper_bound``) of each.
    graph : RegionGraph
        The regions' polytopes (same order, same objects) and their intersections.
    report : BuildReport
        What the build did (counts, coverage, versions; timings when kept).
    seed : int or None
        Build seed.

    Raises
    ------
    MapFormatError
        A violated invariant: a region, box, seed, ellipsoid or obstacle whose dimension is not
        ``robot.dof``; a graph whose regions or edge radius differ from the map's; an
        uncertified region or a certificate with other ε/δ than the options; ``tau_build < τ``;
        unresolved options or options that disagree with the safe set.
    """

    robot: Robot
    safe_set: SafeSet
    options: BuildOptions
    tau_build: float
    tt_cores: tuple[FloatArray, ...]
    obstacle_points: FloatArray
    obstacle_hulls: tuple[FloatArray, ...]
    regions: tuple[Region, ...]
    graph: RegionGraph
    report: BuildReport
    seed: int | None

    def __post_init__(self) -> None:
        for arr in (self.obstacle_points, *self.obstacle_hulls, *self.tt_cores):
            arr.setflags(write=False)
        _check_options(self)
        _check_regions(self)
        _check_graph(self)

    # ------------------------------------------------------------------------ derived values
    @property
    def density(self) -> Density:
        """The map's density."""
        return self.safe_set.density

    @property
    def build_safe_set(self) -> SafeSet:
        """The stricter safe set ``p ≥ tau_build`` the regions were built and certified against."""
        return SafeSet(density=self.density, tau=self.tau_build, tau_quantile=None)

    @property
    def bins(self) -> int:
        """Grid bins per joint."""
        return self.options.tt.bins

    @property
    def reshape(self) -> str:
        """Tensor reshape of the grid (``paper``, ``none``, ...)."""
        return str(self.options.tt.reshape)  # resolved in every map (never None)

    @property
    def polytopes(self) -> tuple[Polytope, ...]:
        """The regions' polytopes (``graph.regions``)."""
        return self.graph.regions

    @property
    def epsilon(self) -> float:
        """Certificate: maximum unsafe volume fraction of every region."""
        return self.options.iris.certificate.epsilon

    @property
    def delta(self) -> float:
        """Certificate: error probability (confidence ``1 − delta``)."""
        return self.options.iris.certificate.delta

    @property
    def tt_params(self) -> int:
        """Number of parameters of ``p_TT``."""
        return int(sum(c.size for c in self.tt_cores))

    def certificate_of(self, k: int) -> Certificate:
        """The certificate of region ``k`` (every map region has one)."""
        cert = self.regions[k].certificate
        assert cert is not None  # checked on construction
        return cert

    def summary(self) -> str:
        """The build summary table that ``tango build`` and ``tango info`` print: time per
        stage, counts, coverage, certificate results."""
        m = self
        rep = m.report
        t = rep.timings_s
        out = [f"C-space map of {m.robot.name} ({m.robot.dof} DoF), seed {m.seed}"]
        if t:
            rows = [[name, f"{t[name]:.2f}"] for name in STAGES if name in t]
            rows.append(["(median IRIS per region)", f"{t['median_iris_region']:.4f}"])
            if "median_certify_region" in t:
                rows.append(["(median certificate per region, all tests)",
                             f"{t['median_certify_region']:.4f}"])
            if "failed_seeds_worker_s" in t:
                rows.append(["(failed seeds, summed over workers)",
                             f"{t['failed_seeds_worker_s']:.2f}"])
            rows.append(["total", f"{t['total']:.2f}"])
            out.append(format_table(["stage", "time [s]"], rows))
        else:
            out.append("(timings not stored in this map; build with --record-timings to keep them)")
        tt, s, r, cov = rep.tt, rep.samples, rep.regions, rep.coverage
        uniform = m.options.draws.sampler == "uniform"
        good_src, bad_src = ("uniform", "uniform") if uniform else ("p_TT", "1⊖p_TT")
        ubs = [m.certificate_of(k).unsafe_upper_bound for k in range(len(m.regions))]
        n_unsafe = sum(m.certificate_of(k).n_unsafe for k in range(len(m.regions)))
        facts = [
            ["density", f"{m.density.metric}, γ = {m.density.gamma:g}, "
                        f"σ = {m.density.sigma:.4g} m, τ = {m.safe_set.tau:.4g} "
                        f"(regions built at {m.tau_build:.4g})"
                        + (f" (q{m.safe_set.tau_quantile:g})" if m.safe_set.tau_quantile else "")],
            ["tensor train", f"{m.bins} bins, reshape {m.reshape} {list(tt.shape)}, "
                             f"{m.tt_params} params, max rank {max(tt.ranks, default=0)}, "
                             f"{tt.n_evals} evals, val. err {tt.validation_error:.2e}, "
                             f"{tt.stop_reason}"],
            ["draws", f"{s.n_good_draws} from {good_src} ({s.good_draws_safe_fraction:.1%}"
                      f" safe), {s.n_bad_draws} from {bad_src} "
                      f"({s.bad_draws_unsafe_fraction:.1%} unsafe), "
                      f"{s.n_colliding} colliding"
                      + ("" if s.n_self_colliding is None or m.robot.scene is None else
                         f" ({s.n_self_colliding} self, {s.n_world_colliding} scene)")
                      + (" (self or scene)" if m.robot.scene is not None
                         and s.n_self_colliding is None else "")],
            ["seeds / obstacles", f"{s.n_seeds} seeds, {s.n_obstacle_points} "
                                  f"obstacle points → {len(m.obstacle_hulls)} hulls + "
                                  f"{m.obstacle_points.shape[0]} point obstacles"],
            ["regions", f"{r.n_grown} certified ({r.seeding} seeding, "
                        f"{r.n_skipped_covered} candidate seeds skipped as covered, "
                        f"{r.n_dropped} seeds failed {r.dropped_reasons}, {r.n_refined} "
                        f"refined), {m.graph.n_regions} after pruning"
                        + (f"; stopped: {_STOPS.get(r.stop_reason, r.stop_reason)}"
                           + (f" ({r.max_failed_seeds})" if r.stop_reason == "max_failed_seeds"
                              else "") if r.stop_reason else "")
                        + (f"; median IRIS {1e3 * t['median_iris_region']:.1f} ms/region"
                           if "median_iris_region" in t else "")],
            ["certificate", f"every region: unsafe fraction ≤ {m.epsilon:g} at confidence "
                            f"{1 - m.delta:g}; max upper bound "
                            f"{(max(ubs) if ubs else np.nan):.4f},"
                            f" unsafe samples found in final checks: {n_unsafe}"],
            ["graph", f"{m.graph.n_regions} regions, {m.graph.n_edges} edges"],
            ["scene", "none (self-collision only)" if m.robot.scene is None else
             _scene_line(m.robot.scene)],
            ["coverage", f"{cov.coverage:.1%} of uniform safe configurations "
                         f"({cov.coverage_best_half:.1%} of the best-p half); "
                         f"safe set = {cov.safe_fraction:.1%} of the box"],
        ]
        out.append(format_table(["", ""], facts))
        return "\n".join(out)

    def info(self) -> dict[str, Any]:
        """The ``tango info --json`` object (fields documented in docs/json.md)."""
        r = self.robot
        d = self.density
        vols = np.array([reg.ellipsoid.volume() for reg in self.regions])
        ubs = [self.certificate_of(k).unsafe_upper_bound for k in range(len(self.regions))]
        timed = bool(self.report.timings_s)  # a map saved without timings has no worker count
        options = {k: v for k, v in self.options.to_dict().items()
                   if timed or k not in VOLATILE_OPTIONS}
        provenance = {"options": options, **self.report.to_dict(include_timings=timed),
                      "tau_build": self.tau_build}
        provenance.pop("versions")
        return {
            "robot": r.name,
            "dof": r.dof,
            "joint_names": list(r.joint_names),
            "lower": r.lower.tolist(),
            "upper": r.upper.tolist(),
            "locked": r.locked_dict,
            "tcp_frame": r.tcp_frame,
            "metric": d.metric,
            "gamma": d.gamma,
            "sigma": d.sigma,
            "sigma_auto": d.sigma_auto,
            "tau": self.safe_set.tau,
            "tau_quantile": self.safe_set.tau_quantile,
            "tau_build": self.tau_build,
            "bins": self.bins,
            "reshape": self.reshape,
            "tt_params": self.tt_params,
            "tt_ranks": [1] + [int(c.shape[2]) for c in self.tt_cores] if self.tt_cores else [],
            "n_regions": self.graph.n_regions,
            "n_edges": self.graph.n_edges,
            "n_obstacle_points": int(self.obstacle_points.shape[0]),
            "n_obstacle_hulls": len(self.obstacle_hulls),
            "median_region_faces": float(np.median([P.n_faces for P in self.polytopes]))
            if self.regions else 0.0,
            "total_ellipsoid_volume": float(vols.sum()),
            "certificate": {"epsilon": self.epsilon, "delta": self.delta,
                            "max_upper_bound": float(max(ubs)) if ubs else None},
            "seed": self.seed,
            "scene": None if r.scene is None else r.scene.summary(),
            "versions": dict(self.report.versions),
            "provenance": provenance,
        }


def _scene_line(scene: Scene) -> str:
    counts = ", ".join(f"{n} {t}{'es' if t == 'box' and n != 1 else 's' if n != 1 else ''}"
                       for t, n in scene.counts().items() if n)
    names = ", ".join(scene.names[:6]) + (", ..." if len(scene) > 6 else "")
    return (f"{scene.name or '(unnamed)'}: {len(scene)} objects ({counts or 'none'}): {names}; "
            f"sha256 {scene.fingerprint()[:16]}…")


# ------------------------------------------------------------------------------ invariants
def _check_options(m: CSpaceMap) -> None:
    o = m.options
    unresolved = sorted({name for name in _RESOLVED if getattr(o, name) is None}
                        | o.robot_defaulted)
    if unresolved:
        raise MapFormatError(f"map: build options not resolved: {unresolved}")
    if o.density.metric != m.density.metric:
        raise MapFormatError(f"map: options say metric {o.density.metric!r}, the density "
                             f"{m.density.metric!r}")
    tau = m.safe_set.tau
    if not (np.isfinite(m.tau_build) and tau <= m.tau_build <= 1.0):
        raise MapFormatError(f"map: tau_build = {m.tau_build} must be in [tau, 1] = [{tau}, 1]")
    if m.seed is not None and not isinstance(m.seed, int):
        raise MapFormatError(f"map: seed must be an int or None, got {m.seed!r}")


def _check_regions(m: CSpaceMap) -> None:
    dof = m.robot.dof
    if m.obstacle_points.ndim != 2 or m.obstacle_points.shape[1] != dof:
        raise MapFormatError(f"map: obstacle points of shape {m.obstacle_points.shape}, expected "
                             f"(p, {dof})")
    if any(h.ndim != 2 or h.shape[1] != dof for h in m.obstacle_hulls):
        raise MapFormatError(f"map: an obstacle hull is not a (k, {dof}) vertex array")
    for k, reg in enumerate(m.regions):
        shapes = (reg.polytope.n_dim, reg.ellipsoid.d.shape[0], reg.seed.shape[0],
                  reg.box_lower.shape[0], reg.box_upper.shape[0])
        if any(s != dof for s in shapes):
            raise MapFormatError(f"map: region {k} has dimensions {shapes} (polytope, ellipsoid, "
                                 f"seed, box), the robot has {dof} DoF")
        c = reg.certificate
        if c is None or not c.certified:
            raise MapFormatError(f"map: region {k} is not certified")
        want = m.options.iris.certificate
        if c.epsilon != want.epsilon or c.delta != want.delta:
            raise MapFormatError(f"map: region {k} was certified at ε = {c.epsilon}, "
                                 f"δ = {c.delta}; the options say {want.epsilon}, "
                                 f"{want.delta}")


def _check_graph(m: CSpaceMap) -> None:
    g = m.graph
    if g.n_regions != len(m.regions) or any(
            P is not reg.polytope and not (np.array_equal(P.A, reg.polytope.A)
                                           and np.array_equal(P.b, reg.polytope.b))
            for P, reg in zip(g.regions, m.regions, strict=True)):
        raise MapFormatError(f"map: the graph's {g.n_regions} regions are not the map's "
                             f"{len(m.regions)} regions")
    if g.min_radius != m.options.graph.min_edge_radius:
        raise MapFormatError(f"map: graph built with min_radius {g.min_radius}, the options say "
                             f"{m.options.graph.min_edge_radius}")
    if not np.all(g.is_active):
        raise MapFormatError("map: the graph has dropped regions")


# ---------------------------------------------------------------------------------- file I/O
def _stack_ragged(mats: tuple[FloatArray, ...], ncols: int) -> tuple[FloatArray, NDArray[np.int64]]:
    offsets = np.zeros(len(mats) + 1, dtype=np.int64)
    offsets[1:] = np.cumsum([m.shape[0] for m in mats])
    data = np.vstack(mats) if mats else np.zeros((0, ncols))
    return data, offsets


def _split_ragged(data: FloatArray, offsets: NDArray[np.int64]) -> list[FloatArray]:
    return [np.array(data[offsets[i] : offsets[i + 1]]) for i in range(len(offsets) - 1)]


def _region_arrays(m: CSpaceMap, include_timings: bool) -> dict[str, NDArray[Any]]:
    dof = m.robot.dof
    regs = m.regions
    n = len(regs)
    certs = [m.certificate_of(k) for k in range(n)]
    A, a_off = _stack_ragged(tuple(r.polytope.A for r in regs), dof)
    out: dict[str, NDArray[Any]] = {
        "region_A": A,
        "region_b": np.concatenate([r.polytope.b for r in regs]) if regs else np.zeros(0),
        "region_offsets": a_off,
        "ellipsoid_C": np.array([r.ellipsoid.C for r in regs]).reshape(n, dof, dof),
        "ellipsoid_d": np.array([r.ellipsoid.d for r in regs]).reshape(n, dof),
        "region_seed": np.array([r.seed for r in regs]).reshape(n, dof),
        "region_seed_index": np.array([r.seed_index for r in regs], dtype=np.int64),
        "region_n_iterations": np.array([r.n_iterations for r in regs], dtype=np.int64),
        "box_lower": np.array([r.box_lower for r in regs]).reshape(n, dof),
        "box_upper": np.array([r.box_upper for r in regs]).reshape(n, dof),
        "cert_n_samples": np.array([c.n_samples for c in certs], dtype=np.int64),
        "cert_n_unsafe": np.array([c.n_unsafe for c in certs], dtype=np.int64),
        "cert_upper_bound": np.array([c.unsafe_upper_bound for c in certs], dtype=np.float64),
        "cert_n_refinements": np.array([c.n_refinements for c in certs], dtype=np.int64),
        "cert_n_added_obstacles": np.array([c.n_added_obstacles for c in certs], dtype=np.int64),
        "cert_test_delta": np.array([c.test_delta for c in certs], dtype=np.float64),
    }
    if include_timings:
        out["region_iris_time_s"] = np.array([r.iris_time_s for r in regs], dtype=np.float64)
        out["region_certify_time_s"] = np.array([r.certify_time_s for r in regs],
                                                dtype=np.float64)
    return out


def map_payload(m: CSpaceMap, *, include_timings: bool = False
                ) -> tuple[dict[str, Any], dict[str, NDArray[Any]]]:
    """The (metadata, arrays) pair stored in the map file (format version 3).

    Metadata: ``robot`` (spec), ``density`` (metric, γ, σ, σ auto, w_max), ``tau``,
    ``tau_quantile``, ``tau_build``, ``options`` (resolved BuildOptions), ``seed``,
    ``n_tt_cores``, ``report`` (the BuildReport). Arrays: the regions (``region_A`` /
    ``region_b`` stacked with ``region_offsets``, ``ellipsoid_C``/``ellipsoid_d``,
    ``region_seed``, ``region_seed_index``, ``region_n_iterations``, ``box_lower``/``box_upper``,
    ``cert_*``), the graph (``edges``, ``edge_centers``, ``edge_radii``), the obstacles
    (``obstacle_points``, ``hull_vertices`` + ``hull_offsets``) and ``tt_core_NNN``.

    Wall-clock timings (stage timings, per-region IRIS/certificate times) and the worker count
    are left out unless ``include_timings``: they do not affect the content, and leaving them
    out makes equal builds byte-identical.
    """
    options = m.options.to_nested()
    if not include_timings:
        for path in _VOLATILE_PATHS:
            node = options
            for part in path[:-1]:
                node = node[part]
            node.pop(path[-1])
    d = m.density
    meta = {
        "robot": m.robot.spec.to_dict(),
        "density": {"metric": d.metric, "gamma": d.gamma, "sigma": d.sigma,
                    "sigma_auto": d.sigma_auto, "w_max": d.w_max},
        "tau": m.safe_set.tau,
        "tau_quantile": m.safe_set.tau_quantile,
        "tau_build": m.tau_build,
        "options": options,
        "seed": m.seed,
        "n_tt_cores": len(m.tt_cores),
        "report": m.report.to_dict(include_timings=include_timings),
    }
    H, h_off = _stack_ragged(m.obstacle_hulls, m.robot.dof)
    arrays = _region_arrays(m, include_timings)
    arrays.update({
        "edges": m.graph.edges,
        "edge_centers": m.graph.centers,
        "edge_radii": m.graph.radii,
        "obstacle_points": m.obstacle_points,
        "hull_vertices": H,
        "hull_offsets": h_off,
    })
    for i, core in enumerate(m.tt_cores):
        arrays[f"tt_core_{i:03d}"] = core
    return meta, arrays


def save_map(m: CSpaceMap, path: str | os.PathLike[str], *, include_timings: bool = False) -> str:
    """Write ``m`` to ``path`` atomically; returns the file's SHA-256.

    Parameters
    ----------
    m : CSpaceMap
    path : path-like
    include_timings : bool
        Also store wall-clock timings and the worker count (then equal builds are no longer
        byte-identical).

    Raises
    ------
    MapFormatError
        The map cannot be serialised.
    """
    meta, arrays = map_payload(m, include_timings=include_timings)
    write_archive(path, meta, arrays)
    with open(path, "rb") as fh:
        return hashlib.sha256(fh.read()).hexdigest()


def _load_options(raw: Any) -> BuildOptions:
    """The resolved options of a map: nested by stage (format 3) or flat (format 2)."""
    if not isinstance(raw, dict):
        raise MapFormatError("map: options must be an object")
    try:
        if isinstance(raw.get("tt"), dict):
            stages = {k: _load_stage(k, OPTION_STAGES[k](), raw.get(k, {}))
                      for k in OPTION_STAGES}
            unknown = sorted(set(raw) - set(OPTION_STAGES) - {"workers"})
            if unknown:
                raise MapFormatError(f"map: build options with unknown stages {unknown}")
            workers = raw.get("workers", BuildOptions().workers)
            return BuildOptions(**stages, workers=workers, robot_defaulted=frozenset())
        return _load_flat_options(raw)
    except (ConfigError, TypeError) as exc:
        raise MapFormatError(f"map: invalid build options ({exc})") from None


def _load_stage(name: str, default: Any, raw: Any) -> Any:
    """One stage struct from its stored fields (missing ones: the struct's default)."""
    if not isinstance(raw, dict):
        raise MapFormatError(f"map: build options {name}: expected an object, got "
                             f"{type(raw).__name__}")
    names = {f.name for f in dataclasses.fields(default)}
    unknown = sorted(set(raw) - names)
    if unknown:
        raise MapFormatError(f"map: build options {name} with unknown keys {unknown}")
    given: dict[str, Any] = {}
    for key, value in raw.items():
        sub = getattr(default, key)
        if dataclasses.is_dataclass(sub) and not isinstance(sub, type):
            given[key] = _load_stage(f"{name}.{key}", sub, value)
        else:
            given[key] = tuple(value) if isinstance(value, list) else value
    return dataclasses.replace(default, **given)


def _load_flat_options(raw: dict[str, Any]) -> BuildOptions:
    """Format version 2: the flat names of :data:`~tango_planner.mapping.options.FLAT`."""
    names = set(FLAT)
    raw = {**{k: v for k, v in ADDED_OPTIONS.items() if k not in raw}, **raw}
    unknown = sorted(set(raw) - names)
    missing = sorted(names - set(raw) - set(VOLATILE_OPTIONS))
    if unknown or missing:
        raise MapFormatError(f"map: build options with unknown keys {unknown} / missing keys "
                             f"{missing}")
    return BuildOptions(**raw, robot_defaulted=frozenset())


def _load_regions(arrays: dict[str, NDArray[Any]], options: BuildOptions
                  ) -> tuple[Region, ...]:
    off = arrays["region_offsets"]
    A_parts = _split_ragged(arrays["region_A"], off)
    b_all = arrays["region_b"]
    n = len(A_parts)
    zeros = np.zeros(n)
    iris_t = arrays.get("region_iris_time_s", zeros)  # optional: timings are volatile
    cert_t = arrays.get("region_certify_time_s", zeros)
    out = []
    copts = options.iris.certificate
    for i in range(n):
        cert = Certificate(
            n_samples=int(arrays["cert_n_samples"][i]), n_unsafe=int(arrays["cert_n_unsafe"][i]),
            unsafe_upper_bound=float(arrays["cert_upper_bound"][i]), epsilon=copts.epsilon,
            delta=copts.delta, certified=True,
            n_refinements=int(arrays["cert_n_refinements"][i]),
            n_added_obstacles=int(arrays["cert_n_added_obstacles"][i]),
            test_delta=float(arrays["cert_test_delta"][i]))
        if not cert.unsafe_upper_bound <= copts.epsilon:
            raise MapFormatError(f"map: region {i} has an unsafe upper bound "
                                 f"{cert.unsafe_upper_bound} > ε = {copts.epsilon}")
        out.append(Region(
            polytope=Polytope(A_parts[i], b_all[off[i] : off[i + 1]]),
            ellipsoid=Ellipsoid(arrays["ellipsoid_C"][i], arrays["ellipsoid_d"][i]),
            seed=arrays["region_seed"][i], seed_index=int(arrays["region_seed_index"][i]),
            n_iterations=int(arrays["region_n_iterations"][i]),
            box_lower=arrays["box_lower"][i], box_upper=arrays["box_upper"][i],
            certificate=cert, iris_time_s=float(iris_t[i]), certify_time_s=float(cert_t[i])))
    return tuple(out)


def _real(value: Any, field: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise MapFormatError(f"map field {field}: expected a number, got {value!r:.40}")
    return float(value)


def map_from_payload(meta: dict[str, Any], arrays: dict[str, NDArray[Any]]) -> CSpaceMap:
    # a robot built from files must carry its fingerprints (checked against the files now)
    robot = load_robot(RobotSpec.from_dict(meta["robot"]), require_fingerprints=True)
    dens = meta["density"]
    # no coercion: a value of the wrong type is refused by the constructors, naming it
    density = Density(robot=robot, metric=dens["metric"], gamma=dens["gamma"],
                      sigma=dens["sigma"], w_max=dens["w_max"], sigma_auto=dens["sigma_auto"])
    safe_set = SafeSet(density=density, tau=meta["tau"], tau_quantile=meta["tau_quantile"])
    options = _load_options(meta["options"])
    regions = _load_regions(arrays, options)
    graph = RegionGraph(regions=tuple(r.polytope for r in regions), edges=arrays["edges"],
                        centers=arrays["edge_centers"], radii=arrays["edge_radii"],
                        box_lower=np.array([r.box_lower for r in regions]
                                           ).reshape(len(regions), robot.dof),
                        box_upper=np.array([r.box_upper for r in regions]
                                           ).reshape(len(regions), robot.dof),
                        min_radius=options.graph.min_edge_radius)
    hulls = tuple(_split_ragged(arrays["hull_vertices"], arrays["hull_offsets"]))
    cores = tuple(np.array(arrays[f"tt_core_{i:03d}"]) for i in range(int(meta["n_tt_cores"])))
    return CSpaceMap(robot=robot, safe_set=safe_set, options=options,
                     tau_build=_real(meta["tau_build"], "tau_build"), tt_cores=cores,
                     obstacle_points=np.array(arrays["obstacle_points"]), obstacle_hulls=hulls,
                     regions=regions, graph=graph, report=BuildReport.from_dict(meta["report"]),
                     seed=meta["seed"])


