"""The C-space map: everything a query needs, as one immutable, shareable value.

A :class:`CSpaceMap` bundles the robot description, the density parameters (metric, γ, σ, τ), the
grid and reshape, the tensor train ``p_TT``, the obstacles, the certified regions (polytope,
inscribed ellipsoid, seed, certificate), the region graph and the provenance of the build. It is
read-only: planning queries keep their scratch in a per-query workspace and never modify it.

:func:`save_map` / :func:`load_map` store it through :mod:`tango_planner.io.mapfile` (JSON
manifest + ``.npy`` arrays, no pickle, atomic write, checksums).
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tango_planner.errors import MapFormatError, TangoError
from tango_planner.graph.region_graph import RegionGraph
from tango_planner.io.mapfile import read_archive, write_archive
from tango_planner.metrics.density import Density
from tango_planner.metrics.safety import SafeSet
from tango_planner.regions.polytope import Ellipsoid, Polytope
from tango_planner.robots.registry import load_robot
from tango_planner.robots.robot import Robot, RobotSpec

__all__ = ["CSpaceMap", "RegionCertificate", "load_map", "save_map"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class RegionCertificate:
    """Sampling certificates of the map's regions (arrays of shape ``(n_regions,)``).

    Attributes
    ----------
    n_samples : ndarray of int64
        Uniform samples drawn inside each region for its final check.
    n_unsafe : ndarray of int64
        Unsafe samples among them (0 for a certified region).
    upper_bound : ndarray of float
        One-sided (1 − δ) upper confidence bound on each region's unsafe volume fraction.
    epsilon, delta : float
        Certificate parameters: every region has ``upper_bound ≤ epsilon`` at confidence 1 − δ.
    """

    n_samples: NDArray[np.int64]
    n_unsafe: NDArray[np.int64]
    upper_bound: FloatArray
    epsilon: float
    delta: float


@dataclass(frozen=True, eq=False)
class CSpaceMap:
    """An immutable C-space map.

    Attributes
    ----------
    robot : Robot
    safe_set : SafeSet
        Density (metric, γ, σ) and τ; ``safe_set.density`` is the density.
    bins : int
        Grid bins per joint.
    reshape : str
        Tensor reshape of the grid (``paper``, ``none``, ...).
    tt_cores : tuple of ndarray
        Cores ``(r_{k-1}, n_k, r_k)`` of ``p_TT`` (empty if the map was built without a TT).
    obstacle_points : ndarray of shape (p, dof)
        Point obstacles (noise points and split-off points).
    obstacle_hulls : tuple of ndarray
        Convex obstacles as vertex arrays ``(k_i, dof)``.
    graph : RegionGraph
        Certified regions and their intersections.
    ellipsoids : tuple of Ellipsoid
        The IRIS inscribed ellipsoid of each region.
    seeds : ndarray of shape (n_regions, dof)
        The seed each region was grown from.
    box_lower, box_upper : ndarray of shape (n_regions, dof)
        Exact axis-aligned bounding box of each region (graph pre-filter for queries).
    certificate : RegionCertificate
    seed : int or None
        Build seed.
    provenance : dict
        Options, timings, statistics, package versions (JSON-serialisable).
    """

    robot: Robot
    safe_set: SafeSet
    bins: int
    reshape: str
    tt_cores: tuple[FloatArray, ...]
    obstacle_points: FloatArray
    obstacle_hulls: tuple[FloatArray, ...]
    graph: RegionGraph
    ellipsoids: tuple[Ellipsoid, ...]
    seeds: FloatArray
    box_lower: FloatArray
    box_upper: FloatArray
    certificate: RegionCertificate
    seed: int | None
    provenance: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for arr in (self.obstacle_points, self.seeds, self.box_lower, self.box_upper,
                    *self.obstacle_hulls, *self.tt_cores):
            arr.setflags(write=False)
        n = self.graph.n_regions
        if len(self.ellipsoids) != n or self.seeds.shape[0] != n:
            raise MapFormatError(
                f"map has {n} regions but {len(self.ellipsoids)} ellipsoids and "
                f"{self.seeds.shape[0]} seeds"
            )

    @property
    def density(self) -> Density:
        """The map's density."""
        return self.safe_set.density

    @property
    def build_safe_set(self) -> SafeSet:
        """The stricter safe set the regions were built and certified against."""
        tau_b = float(self.provenance.get("tau_build", self.safe_set.tau))
        return SafeSet(density=self.density, tau=tau_b, tau_quantile=None)

    @property
    def regions(self) -> tuple[Polytope, ...]:
        """The certified regions."""
        return self.graph.regions

    @property
    def tt_params(self) -> int:
        """Number of parameters of ``p_TT``."""
        return int(sum(c.size for c in self.tt_cores))

    def info(self) -> dict[str, Any]:
        """The ``tango info --json`` object (DESIGN §4)."""
        r = self.robot
        d = self.density
        vols = np.array([e.volume() for e in self.ellipsoids]) if self.ellipsoids else np.zeros(0)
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
            "tau_build": self.provenance.get("tau_build", self.safe_set.tau),
            "bins": self.bins,
            "reshape": self.reshape,
            "tt_params": self.tt_params,
            "tt_ranks": [1] + [int(c.shape[2]) for c in self.tt_cores] if self.tt_cores else [],
            "n_regions": self.graph.n_regions,
            "n_edges": self.graph.n_edges,
            "n_obstacle_points": int(self.obstacle_points.shape[0]),
            "n_obstacle_hulls": len(self.obstacle_hulls),
            "median_region_faces": float(np.median([P.n_faces for P in self.regions]))
            if self.regions
            else 0.0,
            "total_ellipsoid_volume": float(vols.sum()),
            "certificate": {
                "epsilon": self.certificate.epsilon,
                "delta": self.certificate.delta,
                "max_upper_bound": float(self.certificate.upper_bound.max())
                if self.certificate.upper_bound.size
                else None,
            },
            "seed": self.seed,
            "versions": self.provenance.get("versions", {}),
            "provenance": {k: v for k, v in self.provenance.items() if k != "versions"},
        }


# ---------------------------------------------------------------------------------- file I/O
def _stack_ragged(mats: tuple[FloatArray, ...], ncols: int) -> tuple[FloatArray, NDArray[np.int64]]:
    offsets = np.zeros(len(mats) + 1, dtype=np.int64)
    offsets[1:] = np.cumsum([m.shape[0] for m in mats])
    data = np.vstack(mats) if mats else np.zeros((0, ncols))
    return data, offsets


def _split_ragged(data: FloatArray, offsets: NDArray[np.int64]) -> list[FloatArray]:
    return [np.array(data[offsets[i] : offsets[i + 1]]) for i in range(len(offsets) - 1)]


#: Provenance entries that depend on the machine, not on the inputs: left out of the file by
#: default so that the same seed gives a byte-identical map (any worker count, any machine load).
VOLATILE_PROVENANCE = ("timings_s",)
VOLATILE_OPTIONS = ("workers",)


def map_payload(m: CSpaceMap, *, include_timings: bool = False
                ) -> tuple[dict[str, Any], dict[str, NDArray[Any]]]:
    """The (metadata, arrays) pair stored in the map file.

    Wall-clock timings and the worker count are left out unless ``include_timings``: they do not
    affect the content, and leaving them out makes equal builds byte-identical.
    """
    prov = dict(m.provenance)
    if not include_timings:
        for key in VOLATILE_PROVENANCE:
            prov.pop(key, None)
        if isinstance(prov.get("options"), dict):
            prov["options"] = {k: v for k, v in prov["options"].items()
                               if k not in VOLATILE_OPTIONS}
    dof = m.robot.dof
    d = m.density
    meta = {
        "robot": m.robot.spec.to_dict(),
        "density": {"metric": d.metric, "gamma": d.gamma, "sigma": d.sigma,
                    "sigma_auto": d.sigma_auto, "w_max": d.w_max},
        "tau": m.safe_set.tau,
        "tau_quantile": m.safe_set.tau_quantile,
        "bins": m.bins,
        "reshape": m.reshape,
        "n_tt_cores": len(m.tt_cores),
        "certificate": {"epsilon": m.certificate.epsilon, "delta": m.certificate.delta},
        "seed": m.seed,
        "provenance": prov,
    }
    A, a_off = _stack_ragged(tuple(P.A for P in m.regions), dof)
    b = np.concatenate([P.b for P in m.regions]) if m.regions else np.zeros(0)
    H, h_off = _stack_ragged(m.obstacle_hulls, dof)
    arrays: dict[str, NDArray[Any]] = {
        "region_A": A,
        "region_b": b,
        "region_offsets": a_off,
        "ellipsoid_C": np.array([e.C for e in m.ellipsoids]).reshape(-1, dof, dof),
        "ellipsoid_d": np.array([e.d for e in m.ellipsoids]).reshape(-1, dof),
        "seeds": m.seeds,
        "box_lower": m.box_lower,
        "box_upper": m.box_upper,
        "edges": m.graph.edges,
        "edge_centers": m.graph.centers,
        "edge_radii": m.graph.radii,
        "obstacle_points": m.obstacle_points,
        "hull_vertices": H,
        "hull_offsets": h_off,
        "cert_n_samples": m.certificate.n_samples,
        "cert_n_unsafe": m.certificate.n_unsafe,
        "cert_upper_bound": m.certificate.upper_bound,
    }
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


def _real(value: Any, field: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise MapFormatError(f"map field {field}: expected a number, got {value!r:.40}")
    return float(value)


def load_map(path: str | os.PathLike[str]) -> CSpaceMap:
    """Read a map written by :func:`save_map`.

    Raises
    ------
    MapFormatError
        Truncated, corrupted, wrong version, or inconsistent content (values out of range,
        shapes that do not match the robot, see :func:`~tango_planner.mapping.validate.check_map`),
        or a robot whose URDF/SRDF/mesh files changed since the build.
    """
    meta, arrays = read_archive(path)
    from tango_planner.mapping.validate import check_map

    try:
        spec = RobotSpec.from_dict(meta["robot"])
        robot = load_robot(spec, require_fingerprints=True)
        dens = meta["density"]
        # no coercion: a value of the wrong type is refused by the constructors, naming it
        density = Density(robot=robot, metric=dens["metric"], gamma=dens["gamma"],
                          sigma=dens["sigma"], w_max=dens["w_max"],
                          sigma_auto=dens["sigma_auto"])
        safe_set = SafeSet(density=density, tau=meta["tau"], tau_quantile=meta["tau_quantile"])
        A_parts = _split_ragged(arrays["region_A"], arrays["region_offsets"])
        b_all = arrays["region_b"]
        off = arrays["region_offsets"]
        regions = tuple(Polytope(A_parts[i], b_all[off[i] : off[i + 1]])
                        for i in range(len(A_parts)))
        graph = RegionGraph(regions=regions, edges=arrays["edges"], centers=arrays["edge_centers"],
                            radii=arrays["edge_radii"])
        ells = tuple(Ellipsoid(C, d) for C, d in zip(arrays["ellipsoid_C"],
                                                      arrays["ellipsoid_d"], strict=True))
        hulls = tuple(_split_ragged(arrays["hull_vertices"], arrays["hull_offsets"]))
        cores = tuple(np.array(arrays[f"tt_core_{i:03d}"]) for i in range(int(meta["n_tt_cores"])))
        cert = RegionCertificate(
            n_samples=np.array(arrays["cert_n_samples"]),
            n_unsafe=np.array(arrays["cert_n_unsafe"]),
            upper_bound=np.array(arrays["cert_upper_bound"]),
            epsilon=_real(meta["certificate"]["epsilon"], "certificate.epsilon"),
            delta=_real(meta["certificate"]["delta"], "certificate.delta"),
        )
        m = CSpaceMap(
            robot=robot, safe_set=safe_set, bins=meta["bins"], reshape=meta["reshape"],
            tt_cores=cores, obstacle_points=np.array(arrays["obstacle_points"]),
            obstacle_hulls=hulls, graph=graph, ellipsoids=ells, seeds=np.array(arrays["seeds"]),
            box_lower=np.array(arrays["box_lower"]), box_upper=np.array(arrays["box_upper"]),
            certificate=cert, seed=meta["seed"], provenance=dict(meta["provenance"]),
        )
        check_map(m)
        return m
    except MapFormatError as exc:
        raise MapFormatError(f"{os.fspath(path)!r}: {exc}") from None
    except Exception as exc:  # untrusted content: any failure is a bad map, never a traceback
        what = f"{type(exc).__name__}: {exc}" if isinstance(exc, TangoError) else repr(exc)
        msg = " ".join(f"{os.fspath(path)!r}: inconsistent map content ({what})".split())
        raise MapFormatError(msg[:400]) from None
