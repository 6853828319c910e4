"""Options of the map build; ``None`` fields take the robot's defaults (paper §VII, Table I).

The per-robot values themselves live with the robots (:mod:`tango_planner.robots.defaults`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import Any, Literal

from tango_planner.errors import ConfigError
from tango_planner.robots.registry import robot_defaults
from tango_planner.robots.robot import Robot
from tango_planner.tt.cross import CrossOptions

__all__ = ["LIMITS", "MAX_CERTIFICATE_SAMPLES", "BuildOptions", "paper_defaults"]

#: Closed ranges of the numeric build options (None = the value may also be None). The draw
#: counts are memory-implied: TT sampling and classification hold ≈ 60 bytes per draw and DoF
#: (measured: 10⁹ panda draws asked 52 GiB), so 5·10⁶ draws per set stay under ≈ 2 GiB for a
#: 7-DoF arm; the other caps keep TT cores (rank² · bins), the kNN graph of the obstacle
#: points (n'_o · k) and the number of regions within a few GiB as well.
LIMITS: dict[str, tuple[float, float]] = {
    "gamma": (0.0, 1e3), "tau_margin": (1.0, 1e3), "bins": (2, 4096), "tt_rtol": (0.0, 1.0),
    "tt_max_rank": (1, 512), "tt_max_sweeps": (1, 1000), "n_good": (1, 5_000_000),
    "n_bad": (1, 5_000_000), "n_seeds": (1, 100_000), "n_obstacles": (1, 1_000_000),
    "cluster_k": (1, 1000), "max_hull_safe_fraction": (0.0, 1.0), "max_regions": (1, 100_000),
    "seed_chunk": (1, 10_000), "seed_separation": (0.0, 1.0), "iris_iterations": (1, 100),
    "max_refinements": (0, 100), "prune_covered_fraction": (0.0, 1.0),
    "min_edge_radius": (0.0, 1e3), "workers": (1, 1024), "world_draws": (0, 5_000_000),
    "max_failed_seeds": (0, 1_000_000), "obstacle_safe_samples": (0, 100_000_000),
}
#: Most uniform samples one region certificate may need (ε and δ imply the count, see
#: :func:`tango_planner.regions.certify.required_samples`).
MAX_CERTIFICATE_SAMPLES = 1_000_000

#: Fields whose ``None`` means "the robot's default" (see :meth:`BuildOptions.resolved`).
_DEFAULTED = ("gamma", "n_good", "n_bad", "n_seeds", "n_obstacles", "max_regions")
#: Per-robot fields with a robot-independent fallback (a URDF robot gets these values).
_TUNED: dict[str, Any] = {"max_refinements": 3, "refine_samples": 0, "reshape": "paper",
                          "tt_max_rank": 64, "tt_drop_joints": "none", "tau_margin": 1.5,
                          "refinement_points": "own"}


def _f(default: Any, help: str) -> Any:
    return field(default=default, metadata={"help": help})


@dataclass(frozen=True)
class BuildOptions:
    """Every parameter of ``tango build`` (``None`` = the paper's default for the robot).

    Each field carries a one-line help text in its metadata (shown by ``tango build --help``).
    """

    metric: Literal["riemannian", "yoshikawa"] = _f("riemannian", "density metric")
    gamma: float | None = _f(None, "density scale γ > 0 (default per robot and metric: 1.0 planar "
                             "Riemannian, 0.1 otherwise)")
    sigma: float | str = _f("auto", "reference radius σ in m, or 'auto' (geometric mean)")
    tau: float | None = _f(None, "absolute safety threshold on p in [0, 1] (default: quantile)")
    tau_quantile: float = _f(0.2, "τ as this quantile of p over uniform samples, in (0, 1)")
    tau_margin: float | None = _f(None, "regions are built and certified at p ≥ tau_margin·τ, "
                                  "queries verified at τ: a buffer for paths along region faces "
                                  "(≥ 1; 1.5, 1.2 on panda7)")
    bins: int = _f(128, "grid bins per joint")
    reshape: str | None = _f(None, "tensor reshape: paper, none, binary, interleaved "
                             "(paper; none on panda7)")
    tt_rtol: float = _f(1e-3, "TT-cross relative validation error target")
    tt_max_rank: int | None = _f(None, "TT-cross maximum rank (64; 128 on panda7)")
    tt_drop_joints: str | None = _f(
        None, "TT-cross over the joints the density depends on, constant cores for the others "
        "(checked by probing): none, auto (detect), or 1-based joints like 1,7 (none; auto on "
        "panda7)")
    tt_max_sweeps: int = _f(30, "TT-cross maximum sweeps (paper n_nswp = 30)")
    sampler: Literal["tt", "uniform"] = _f(
        "tt", "tt: draws from p_TT and 1 ⊖ p_TT (TANGO); uniform: ablation with uniform draws at "
        "the same number of metric evaluations (TT-cross evaluations included)")
    n_good: int | None = _f(None, "k_c: draws from p_TT (paper 1.5e4 planar3, 5e4 panda)")
    n_bad: int | None = _f(None, "n_o: draws from 1 ⊖ p_TT (paper 1.5e4 planar3, 5e4 panda)")
    n_seeds: int | None = _f(None, "k'_c: best safe draws used as IRIS seeds (500 / 1000)")
    n_obstacles: int | None = _f(None, "n'_o: worst unsafe draws kept as obstacles (1e4)")
    obstacle_selection: Literal["boundary", "worst"] = _f(
        "boundary", "which unsafe draws fill n'_o: nearest τ (boundary) or lowest p (worst)")
    world_draws: int = _f(
        0, "scenes: extra uniform draws checked against the scene; the ones in world collision "
        "become obstacle points on top of n'_o, the safe ones seed candidates (0 = off: only "
        "the TT draws that collide are reclassified as obstacles)")
    tt_world: Literal["off", "indicator"] = _f(
        "off", "scenes: off = TT-cross of p; indicator = of p·1[no world collision] (the world "
        "obstacles then get draws from 1 ⊖ p_TT; costs one world check per TT evaluation)")
    obstacle_safe_samples: int = _f(
        0, "at most this many safe draws (a seeded uniform subset) are tested against the hull "
        "obstacles and offered as coverage seeds (0 = all; the balanced safe weight makes the "
        "hulls insensitive to it; for uniform-draw maps with millions of safe draws, e.g. the "
        "panda7 ablation)")
    cluster_k: int = _f(10, "RNN-DBSCAN neighbour count k")
    max_hull_safe_fraction: float = _f(0.05, "split a cluster whose hull swallows more safe "
                                       "samples than this fraction")
    hull_form: Literal["auto", "facets", "vertices"] = _f(
        "auto", "hull obstacles: facets (qhull), vertices (no facet enumeration: QP membership "
        "and separation), auto: facets up to 5 joints, vertices above")
    seeding: Literal["coverage", "paper"] = _f(
        "coverage", "paper: grow from the k'_c best safe draws only; coverage: walk all safe "
        "draws best-p first, skipping covered ones, until max_regions are grown")
    max_regions: int | None = _f(None, "coverage seeding: regions to grow at most "
                                 "(default 500 planar3, 180 panda4, 200 panda7)")
    coverage_stall: float = _f(0.0, "coverage seeding: stop when the last 40 regions covered "
                               "on average less than this fraction of the safe draws each "
                               "(0 = off; grow max_regions)")
    max_failed_seeds: int | None = _f(
        None, "coverage seeding: stop after this many seeds gave no certified region (each costs "
        "up to max_refinements + 1 IRIS runs and certificates); 0 = no cap (default: "
        "2 × max_regions)")
    seed_chunk: int = _f(8, "coverage seeding: seeds grown per round (fixed; not the worker "
                         "count, so results do not depend on it)")
    seed_separation: float = _f(0.05, "coverage seeding: minimum distance between seeds of one "
                                "round, as a fraction of the joint-box diagonal")
    iris_iterations: int = _f(2, "n_IRIS: IRIS iterations per region (paper 2)")
    epsilon: float = _f(0.01, "certificate: maximum unsafe volume fraction ε")
    delta: float = _f(0.05, "certificate: confidence 1 − δ")
    max_refinements: int | None = _f(None, "regrow a region at most this many times with found "
                                     "unsafe points (3 planar3, 1 panda4, 8 panda7)")
    refine_samples: int | None = _f(None, "extra uniform samples drawn in a region that failed "
                                    "its test, to find unsafe points for the regrowth (0; 3000 "
                                    "on panda7)")
    refinement_points: str | None = _f(
        None, "unsafe points found by the certificate refinements: own (only the region that "
        "found them) or shared (also obstacles of the regions grown in later rounds) (own; "
        "shared on panda7)")
    prune_covered_fraction: float = _f(0.9, "drop a region covered more than this by larger ones")
    min_edge_radius: float = _f(1e-3, "minimum Chebyshev radius (rad) of an edge's intersection")
    workers: int = _f(2, "worker processes for classification, hull tests and region growing "
                      "(local pool, or the local Dask cluster); results do not depend on it")

    def __post_init__(self) -> None:
        for name, (lo, hi) in LIMITS.items():
            v = getattr(self, name)
            if v is None:
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                    or not lo <= v <= hi:
                hint = (" (memory-implied cap: ≈ 60 bytes per draw and DoF)"
                        if name in ("n_good", "n_bad") else "")
                raise ConfigError(f"{name} must be a finite number in [{_num(lo)}, {_num(hi)}], "
                                  f"got {v!r}{hint}")
        if self.gamma is not None and not self.gamma > 0:
            raise ConfigError(f"gamma must be > 0, got {self.gamma}")
        if not self.tt_rtol > 0:
            raise ConfigError(f"tt_rtol must be > 0, got {self.tt_rtol}")
        if isinstance(self.sigma, str):
            if self.sigma != "auto":
                raise ConfigError(f"sigma must be 'auto' or a number in (0, 1000] m, got "
                                  f"{self.sigma!r}")
        elif not (math.isfinite(self.sigma) and 0 < self.sigma <= 1e3):
            raise ConfigError(f"sigma must be 'auto' or a number in (0, 1000] m, got "
                              f"{self.sigma!r}")
        if self.bins < 2:
            raise ConfigError(f"bins must be >= 2, got {self.bins}")
        if not 0.0 < self.tau_quantile < 1.0:
            raise ConfigError(f"tau_quantile must be in (0, 1), got {self.tau_quantile}")
        if self.tau is not None and not 0.0 <= self.tau <= 1.0:
            raise ConfigError(f"tau must be in [0, 1], got {self.tau}")
        if self.tau_margin is not None and not self.tau_margin >= 1.0:
            raise ConfigError(f"tau_margin must be >= 1, got {self.tau_margin}")
        if self.refinement_points not in (None, "own", "shared"):
            raise ConfigError(f"refinement_points must be 'own' or 'shared', got "
                              f"{self.refinement_points!r}")
        if not 0.0 < self.epsilon < 1.0 or not 0.0 < self.delta < 1.0:
            raise ConfigError("epsilon and delta must be in (0, 1)")
        # the certificate's sample count, per test (δ split over the refinements)
        # (None: the per-robot default, at most 8 refinements)
        refinements = self.max_refinements if self.max_refinements is not None else 8
        log_delta = math.log(self.delta / (refinements + 1))
        n_cert = log_delta / math.log1p(-self.epsilon)
        eps_min = -math.expm1(log_delta / MAX_CERTIFICATE_SAMPLES)
        if n_cert > MAX_CERTIFICATE_SAMPLES:
            raise ConfigError(
                f"epsilon = {self.epsilon:g} with delta = {self.delta:g} needs {n_cert:.3g} "
                f"uniform samples per region certificate; the limit is "
                f"{MAX_CERTIFICATE_SAMPLES:.0e} (raise epsilon to at least {eps_min:.2g})")
        if self.workers < 1:
            raise ConfigError(f"workers must be >= 1, got {self.workers}")
        for name in ("n_good", "n_bad", "n_seeds", "n_obstacles"):
            v = getattr(self, name)
            if v is not None and v < 1:
                raise ConfigError(f"{name} must be >= 1, got {v}")
        if self.sampler not in ("tt", "uniform"):
            raise ConfigError(f"sampler must be 'tt' or 'uniform', got {self.sampler!r}")
        if self.max_refinements is not None and self.max_refinements < 0:
            raise ConfigError(f"max_refinements must be >= 0, got {self.max_refinements}")
        if self.refine_samples is not None and self.refine_samples < 0:
            raise ConfigError(f"refine_samples must be >= 0, got {self.refine_samples}")
        if self.tt_max_rank is not None and self.tt_max_rank < 1:
            raise ConfigError(f"tt_max_rank must be >= 1, got {self.tt_max_rank}")
        if self.tt_drop_joints is not None and self.tt_drop_joints not in ("none", "auto"):
            try:
                joints = [int(t) for t in self.tt_drop_joints.split(",")]
            except ValueError:
                joints = []
            if not joints or min(joints) < 1:
                raise ConfigError(f"tt_drop_joints must be 'none', 'auto' or 1-based joints "
                                  f"like '1,7', got {self.tt_drop_joints!r}")
        if self.hull_form not in ("auto", "facets", "vertices"):
            raise ConfigError(f"hull_form must be 'auto', 'facets' or 'vertices', got "
                              f"{self.hull_form!r}")
        if self.tt_world not in ("off", "indicator"):
            raise ConfigError(f"tt_world must be 'off' or 'indicator', got {self.tt_world!r}")
        if self.seeding not in ("coverage", "paper"):
            raise ConfigError(f"seeding must be 'coverage' or 'paper', got {self.seeding!r}")
        if self.max_regions is not None and self.max_regions < 1:
            raise ConfigError(f"max_regions must be >= 1, got {self.max_regions}")
        if not 0.0 <= self.coverage_stall < 1.0:
            raise ConfigError(f"coverage_stall must be in [0, 1), got {self.coverage_stall}")
        if self.seed_chunk < 1 or not 0.0 <= self.seed_separation < 1.0:
            raise ConfigError("seed_chunk must be >= 1 and seed_separation in [0, 1)")
        if self.iris_iterations < 1 or self.cluster_k < 1 or self.tt_max_sweeps < 1:
            raise ConfigError("iris_iterations, cluster_k and tt_max_sweeps must be >= 1")

    def resolved(self, robot: Robot | str) -> BuildOptions:
        """A copy with every ``None`` replaced by the robot's default.

        The density and draw fields (γ, k_c, n_o, k'_c, n'_o) must come from the robot's
        defaults or the caller; the certificate budget and the TT settings fall back to
        robot-independent values (3 refinements, no extra samples, ``paper`` reshape, rank 64,
        no dropped joints, τ margin 1.5, own refinement points) for a robot without defaults.

        Parameters
        ----------
        robot : Robot or str
            The robot (or a built-in name); its defaults come from
            :func:`tango_planner.robots.robot_defaults` (the paper's values per robot and metric).

        Raises
        ------
        ConfigError
            A field is ``None`` and the robot has no defaults (a URDF robot): the message names
            the fields to give (``max_regions`` falls back to ``n_seeds``).
        """
        missing = [k for k in _DEFAULTED if getattr(self, k) is None]
        tuned = [k for k in _TUNED if getattr(self, k) is None]
        out = self
        defaults = robot_defaults(robot) if missing or tuned else None
        if tuned:
            fill: dict[str, Any] = (defaults.build_fields(self.metric) if defaults is not None
                                    else dict(_TUNED))
            out = replace(out, **{k: fill[k] for k in tuned})
        if missing:
            if defaults is None:
                need = [k for k in missing if k != "max_regions"]
                if need:
                    name = robot if isinstance(robot, str) else robot.name
                    raise ConfigError(
                        f"robot {name!r} has no paper defaults (it is not a built-in or planar "
                        f"arm): give {', '.join(need)} explicitly, e.g. "
                        f"BuildOptions(**GENERIC_DEFAULTS.build_fields({self.metric!r})) from "
                        "tango_planner.robots for the Panda's values as a starting point")
            else:
                given = defaults.build_fields(self.metric)
                out = replace(out, **{k: given[k] for k in missing})
        if out.max_regions is None:
            out = replace(out, max_regions=out.n_seeds)
        if out.max_failed_seeds is None:
            out = replace(out, max_failed_seeds=2 * int(out.max_regions or 1))
        return out

    def cross_options(self) -> CrossOptions:
        """The TT-cross options of this build (``tt_rtol``, ``tt_max_rank``, ``tt_max_sweeps``).

        Raises
        ------
        ConfigError
            One of them out of range.
        """
        # an unresolved tt_max_rank (None = the robot's default, filled by resolved()) falls
        # back to the paper's rank 64
        return CrossOptions(rtol=self.tt_rtol,
                            max_rank=self.tt_max_rank if self.tt_max_rank is not None else 64,
                            max_sweeps=self.tt_max_sweeps)

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable form (recorded in the map's provenance)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


def _num(v: float) -> str:
    return str(int(v)) if float(v).is_integer() and abs(v) < 1e7 else f"{v:g}"


def paper_defaults(robot: Robot | str, metric: str = "riemannian") -> dict[str, Any]:
    """The robot's default build fields (γ for ``metric``, k_c, n_o, k'_c, n'_o, max_regions).

    A view of :func:`tango_planner.robots.robot_defaults` (where the values live) as the
    :class:`BuildOptions` fields they fill.

    Raises
    ------
    ConfigError
        The robot has no defaults (a URDF robot), an unknown built-in name, or unknown metric.
    """
    defaults = robot_defaults(robot)
    if defaults is None:
        name = robot if isinstance(robot, str) else robot.name
        raise ConfigError(f"robot {name!r} has no paper defaults (it is not a built-in or "
                          "planar arm)")
    return defaults.build_fields(metric)
