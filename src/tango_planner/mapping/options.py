"""Options of the map build, nested by stage and resolved once per robot (paper §VII, Table I).

:class:`BuildOptions` holds one options struct per stage, the same structs the stages take
(Drake's pattern: ``CommonSampledIrisOptions`` is shared by ``IrisZo`` and ``IrisNp2``, never
copied field by field)::

    density     DensityOptions      metric, γ, σ                      (metrics.density)
    safety      SafetyOptions       τ, τ quantile, τ margin           (this module)
    tt          TTOptions           grid, reshape, dropped joints, TT-cross (CrossOptions)
    draws       DrawOptions         k_c, n_o, k'_c, n'_o, sampler     (sampling.draws)
    clustering  ClusterOptions      RNN-DBSCAN k                      (clustering)
    obstacles   ObstacleOptions     hull split                        (regions.obstacles)
    growth      GrowthOptions       seeding, region budget            (this module)
    iris        IrisOptions         IRIS and its CertificateOptions   (regions.iris, certify)
    prune       PruneOptions        pruning                           (regions.prune)
    graph       GraphOptions        edges                             (this module)

Some fields have per-robot defaults (:mod:`tango_planner.robots.defaults` holds the values):
they are listed in :attr:`BuildOptions.robot_defaulted` until :meth:`BuildOptions.resolved`
fills them, which gives the fully resolved options a map stores (a query-local region reads
``map.options.iris``).

The flat names (``n_good``, ``epsilon``, ``tt_max_rank``, ...: :data:`FLAT`, the ``tango
build`` flags) are a documented convenience: ``BuildOptions(n_good=2000)`` sets
``draws.n_good``, ``options.n_good`` reads it and :meth:`BuildOptions.to_dict` lists them.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field, fields, replace
from typing import Any, Literal

from tango_planner.clustering import ClusterOptions
from tango_planner.errors import ConfigError
from tango_planner.metrics.density import DensityOptions
from tango_planner.regions.certify import CertificateOptions
from tango_planner.regions.iris import IrisOptions
from tango_planner.regions.obstacles import ObstacleOptions
from tango_planner.regions.prune import PruneOptions
from tango_planner.robots.defaults import RobotDefaults
from tango_planner.robots.registry import robot_defaults
from tango_planner.robots.robot import Robot
from tango_planner.sampling.draws import DrawOptions
from tango_planner.tt.cross import CrossOptions

__all__ = [
    "FLAT",
    "LIMITS",
    "MAX_CERTIFICATE_SAMPLES",
    "OPTION_STAGES",
    "ROBOT_FIELDS",
    "BuildOptions",
    "GraphOptions",
    "GrowthOptions",
    "SafetyOptions",
    "TTOptions",
    "paper_defaults",
]

#: Closed ranges of the numeric build options, by flat name. The draw counts are
#: memory-implied: TT sampling and classification hold ≈ 60 bytes per draw and DoF (measured:
#: 10⁹ panda draws asked 52 GiB), so 5·10⁶ draws per set stay under ≈ 2 GiB for a 7-DoF arm;
#: the other caps keep TT cores (rank² · bins), the kNN graph of the obstacle points
#: (n'_o · k) and the number of regions within a few GiB as well.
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

#: Flat names with a per-robot default (the keys of ``RobotDefaults.build_fields``).
ROBOT_FIELDS = ("gamma", "n_good", "n_bad", "n_seeds", "n_obstacles", "max_regions",
                "max_refinements", "refine_samples", "reshape", "tt_max_rank", "tt_drop_joints",
                "tau_margin", "refinement_points", "bisection_points")
#: The ones every robot needs from its defaults or the caller (no robot-independent fallback).
_CORE = ("gamma", "n_good", "n_bad", "n_seeds", "n_obstacles", "max_regions")
#: Robot-independent fallback of the others (a URDF robot without defaults gets these): the
#: defaults of :class:`~tango_planner.robots.defaults.RobotDefaults`' tuned fields.
_TUNED: dict[str, Any] = {f.name: f.default for f in fields(RobotDefaults)
                          if f.name in ROBOT_FIELDS and f.default is not dataclasses.MISSING}


def _f(default: Any, help: str) -> Any:
    return field(default=default, metadata={"help": help})


@dataclass(frozen=True)
class SafetyOptions:
    """The safety threshold τ on p of the map and the stricter build threshold.

    Raises
    ------
    ConfigError
        A field out of its range (on construction).
    """

    tau: float | None = _f(None, "absolute safety threshold on p, in [0, 1] (default: "
                           "the tau_quantile of p)")
    tau_quantile: float = _f(0.2, "τ as this quantile of p over uniform samples, in (0, 1)")
    tau_margin: float | None = _f(None, "regions are built and certified at p ≥ tau_margin·τ, "
                                  "queries verified at τ: a buffer for paths along region faces "
                                  "(≥ 1)")

    def __post_init__(self) -> None:
        if not 0.0 < self.tau_quantile < 1.0:
            raise ConfigError(f"tau_quantile must be in (0, 1), got {self.tau_quantile}")
        if self.tau is not None and not 0.0 <= self.tau <= 1.0:
            raise ConfigError(f"tau must be in [0, 1], got {self.tau}")
        if self.tau_margin is not None and not self.tau_margin >= 1.0:
            raise ConfigError(f"tau_margin must be >= 1, got {self.tau_margin}")


def _cross_default() -> CrossOptions:
    return CrossOptions(rtol=1e-3, max_rank=64, max_sweeps=30)


@dataclass(frozen=True)
class TTOptions:
    """The grid of p and its TT-cross.

    Raises
    ------
    ConfigError
        A field out of its range (on construction).
    """

    bins: int = _f(128, "grid bins per joint (≥ 2)")
    reshape: str | None = _f(None, "tensor reshape: paper, none, binary, interleaved")
    drop_joints: str | None = _f(
        None, "TT-cross over the joints the density depends on, constant cores for the others "
        "(checked by probing): none, auto (detect), or 1-based joints like 1,7")
    world: Literal["off", "indicator"] = _f(
        "off", "scenes: off = TT-cross of p; indicator = of p·1[no world collision] (the world "
        "obstacles then get draws from 1 ⊖ p_TT; costs one world check per TT evaluation)")
    cross: CrossOptions = field(default_factory=_cross_default,
                                metadata={"help": "the TT-cross options"})

    def __post_init__(self) -> None:
        if self.bins < 2:
            raise ConfigError(f"bins must be >= 2, got {self.bins}")
        if self.drop_joints is not None and self.drop_joints not in ("none", "auto"):
            try:
                joints = [int(t) for t in self.drop_joints.split(",")]
            except ValueError:
                joints = []
            if not joints or min(joints) < 1:
                raise ConfigError(f"tt_drop_joints must be 'none', 'auto' or 1-based joints "
                                  f"like '1,7', got {self.drop_joints!r}")
        if self.world not in ("off", "indicator"):
            raise ConfigError(f"tt_world must be 'off' or 'indicator', got {self.world!r}")


@dataclass(frozen=True)
class GrowthOptions:
    """Which safe draws seed IRIS regions, and the region budget.

    Raises
    ------
    ConfigError
        A field out of its range (on construction).
    """

    mode: Literal["coverage", "paper"] = _f(
        "coverage", "paper: grow from the k'_c best safe draws only; coverage: walk all safe "
        "draws best-p first, skipping covered ones, until max_regions are grown")
    max_regions: int | None = _f(None, "coverage seeding: regions to grow at most (≥ 1; "
                                 "n_seeds for a robot without defaults)")
    coverage_stall: float = _f(0.0, "coverage seeding: stop when the last 40 regions covered "
                               "on average less than this fraction of the safe draws each, in "
                               "[0, 1) (0 = off; grow max_regions)")
    max_failed_seeds: int | None = _f(
        None, "coverage seeding: stop after this many seeds gave no certified region (each costs "
        "up to max_refinements + 1 IRIS runs and certificates); 0 = no cap (default: "
        "2 × max_regions)")
    chunk: int = _f(8, "coverage seeding: seeds grown per round (≥ 1; fixed, not the worker "
                    "count, so results do not depend on it)")
    separation: float = _f(0.05, "coverage seeding: minimum distance between seeds of one "
                           "round, as a fraction of the joint-box diagonal, in [0, 1)")
    refinement_points: str | None = _f(
        None, "unsafe points found by the certificate refinements: own (only the region that "
        "found them) or shared (also obstacles of the regions grown in later rounds)")

    def __post_init__(self) -> None:
        if self.mode not in ("coverage", "paper"):
            raise ConfigError(f"seeding must be 'coverage' or 'paper', got {self.mode!r}")
        if not 0.0 <= self.coverage_stall < 1.0:
            raise ConfigError(f"coverage_stall must be in [0, 1), got {self.coverage_stall}")
        if self.chunk < 1 or not 0.0 <= self.separation < 1.0:
            raise ConfigError("seed_chunk must be >= 1 and seed_separation in [0, 1)")
        if self.refinement_points not in (None, "own", "shared"):
            raise ConfigError(f"refinement_points must be 'own' or 'shared', got "
                              f"{self.refinement_points!r}")


@dataclass(frozen=True)
class GraphOptions:
    """Edges of the region graph.

    Raises
    ------
    ConfigError
        A field out of its range (on construction).
    """

    min_edge_radius: float = _f(1e-3, "minimum Chebyshev radius (rad, ≥ 0) of an edge's "
                                "intersection")

    def __post_init__(self) -> None:
        if not self.min_edge_radius >= 0.0:
            raise ConfigError(f"min_edge_radius must be >= 0, got {self.min_edge_radius}")


#: The stages of :class:`BuildOptions`, in pipeline order, with their default struct.
OPTION_STAGES: dict[str, Any] = {
    "density": DensityOptions,
    "safety": SafetyOptions,
    "tt": TTOptions,
    "draws": DrawOptions,
    "clustering": lambda: ClusterOptions(k=10),
    "obstacles": lambda: ObstacleOptions(safe_weight="balanced"),
    "growth": GrowthOptions,
    "iris": lambda: IrisOptions(certificate=CertificateOptions(max_refinements=3)),
    "prune": PruneOptions,
    "graph": GraphOptions,
}

#: Flat name (the ``tango build`` flag, :meth:`BuildOptions.to_dict` key) → nested path.
FLAT: dict[str, str] = {
    "metric": "density.metric", "gamma": "density.gamma", "sigma": "density.sigma",
    "tau": "safety.tau", "tau_quantile": "safety.tau_quantile",
    "tau_margin": "safety.tau_margin", "bins": "tt.bins", "reshape": "tt.reshape",
    "tt_rtol": "tt.cross.rtol", "tt_max_rank": "tt.cross.max_rank",
    "tt_drop_joints": "tt.drop_joints", "tt_max_sweeps": "tt.cross.max_sweeps",
    "sampler": "draws.sampler", "n_good": "draws.n_good", "n_bad": "draws.n_bad",
    "n_seeds": "draws.n_seeds", "n_obstacles": "draws.n_obstacles",
    "obstacle_selection": "draws.selection", "world_draws": "draws.world_draws",
    "tt_world": "tt.world", "obstacle_safe_samples": "draws.obstacle_safe_samples",
    "cluster_k": "clustering.k", "max_hull_safe_fraction": "obstacles.max_safe_fraction",
    "hull_form": "obstacles.form", "seeding": "growth.mode",
    "max_regions": "growth.max_regions", "coverage_stall": "growth.coverage_stall",
    "max_failed_seeds": "growth.max_failed_seeds", "seed_chunk": "growth.chunk",
    "seed_separation": "growth.separation", "iris_iterations": "iris.n_iterations",
    "epsilon": "iris.certificate.epsilon", "delta": "iris.certificate.delta",
    "max_refinements": "iris.certificate.max_refinements",
    "refine_samples": "iris.certificate.refine_samples",
    "refinement_points": "growth.refinement_points",
    "bisection_points": "iris.certificate.bisection_points",
    "prune_covered_fraction": "prune.max_covered_fraction",
    "min_edge_radius": "graph.min_edge_radius", "workers": "workers",
}


def get_path(obj: Any, path: str) -> Any:
    """The value at a dotted ``path`` (``"iris.certificate.epsilon"``) of nested options."""
    for part in path.split("."):
        obj = getattr(obj, part)
    return obj


def set_path(obj: Any, path: str, value: Any) -> Any:
    """A copy of frozen nested options with the value at a dotted ``path`` replaced.

    Raises
    ------
    ConfigError
        A field of a stage struct out of its range (its own check), or no such field.
    """
    head, _, rest = path.partition(".")
    if not dataclasses.is_dataclass(obj) or head not in {f.name for f in fields(obj)}:
        raise ConfigError(f"build options have no field {path!r}")
    new = set_path(getattr(obj, head), rest, value) if rest else value
    try:
        return replace(obj, **{head: new})  # type: ignore[type-var]
    except TypeError as exc:
        raise ConfigError(f"build option {path!r}: {exc}") from None


@dataclass(frozen=True, init=False)
class BuildOptions:
    """Every parameter of the map build, one options struct per stage.

    Each field of each stage struct carries a one-line help text in its metadata (shown by
    ``tango build --help``).

    Parameters
    ----------
    density, safety, tt, draws, clustering, obstacles, growth, iris, prune, graph : optional
        The stage's options (default: the stage's build default, see :data:`OPTION_STAGES`). A stage
        struct that is given is taken as it is: its fields are not in ``robot_defaulted``
        (only ``None`` fields of it still take the robot's value).
    workers : int
        Worker processes for classification, hull tests and region growing (local pool, or the
        local Dask cluster); results do not depend on it.
    robot_defaulted : frozenset of str, optional
        Flat names (:data:`ROBOT_FIELDS`) whose value :meth:`resolved` takes from the robot
        (default: every one neither given flat nor in a given stage struct). Until then those
        fields hold the stage struct's own default (or ``None``).
    **flat
        Flat names of :data:`FLAT` (``n_good=2000`` sets ``draws.n_good``): a convenience; a
        flat value given is never replaced by the robot's default.

    Raises
    ------
    ConfigError
        An unknown name or a value out of range (the message names the flat name).
    """

    density: DensityOptions
    safety: SafetyOptions
    tt: TTOptions
    draws: DrawOptions
    clustering: ClusterOptions
    obstacles: ObstacleOptions
    growth: GrowthOptions
    iris: IrisOptions
    prune: PruneOptions
    graph: GraphOptions
    workers: int = _f(2, "worker processes for classification, hull tests and region growing "
                      "(local pool, or the local Dask cluster); results do not depend on it")
    robot_defaulted: frozenset[str] = frozenset(ROBOT_FIELDS)

    def __init__(self, *, workers: int | None = None,
                 robot_defaulted: frozenset[str] | None = None, **kwargs: Any) -> None:
        given = {k: kwargs.pop(k) for k in list(kwargs)
                 if k in OPTION_STAGES and kwargs[k] is not None}
        for k in [k for k in kwargs if k in OPTION_STAGES]:
            kwargs.pop(k)  # an explicit None: the stage default
        unknown = sorted(set(kwargs) - set(FLAT))
        if unknown:
            raise ConfigError(f"unknown build options {unknown}; expected stage names "
                              f"({', '.join(OPTION_STAGES)}) or flat names like n_good, epsilon")
        if workers is not None:
            kwargs["workers"] = workers
        stages = {k: given.get(k) or OPTION_STAGES[k]() for k in OPTION_STAGES}
        for k, v in stages.items():
            object.__setattr__(self, k, v)
        object.__setattr__(self, "workers", 2)
        _check_flat(kwargs)
        for name, value in kwargs.items():
            if FLAT[name] == "workers":
                object.__setattr__(self, "workers", int(value))
                continue
            stage, _, rest = FLAT[name].partition(".")
            try:
                object.__setattr__(self, stage, set_path(getattr(self, stage), rest, value))
            except ConfigError as exc:
                msg = str(exc)
                raise ConfigError(msg if msg.startswith(name) else f"{name}: {msg}") from None
        if robot_defaulted is None:
            robot_defaulted = frozenset(k for k in ROBOT_FIELDS if k not in kwargs
                                        and FLAT[k].partition(".")[0] not in given)
        # a flat value given (also through dataclasses.replace) is never the robot's default
        object.__setattr__(self, "robot_defaulted", frozenset(robot_defaulted) - set(kwargs))
        # the IRIS stage's pool size is the build's (one worker count; not stored in maps)
        object.__setattr__(self, "iris", replace(self.iris, n_workers=self.workers))
        _check_flat(self.to_dict())
        _check_certificate(self)

    def __getattr__(self, name: str) -> Any:
        """The flat names (:data:`FLAT`) as read-only attributes: ``options.n_good``."""
        path = FLAT.get(name)
        if path is None or name == path:
            raise AttributeError(f"'BuildOptions' object has no attribute {name!r}")
        return get_path(self, path)

    def resolved(self, robot: Robot | str) -> BuildOptions:
        """The options with every per-robot default filled: the options a map stores.

        The density and draw fields (γ, k_c, n_o, k'_c, n'_o) must come from the robot's
        defaults or the caller; the certificate budget and the TT settings fall back to
        robot-independent values (3 refinements, no extra samples, ``paper`` reshape, rank 64,
        no dropped joints, τ margin 1.5, own refinement points) for a robot without defaults.
        Derived: ``max_regions`` None → ``n_seeds``, ``max_failed_seeds`` None →
        2 × ``max_regions`` (``iris.n_workers`` is always ``workers``).

        Parameters
        ----------
        robot : Robot or str
            The robot (or a built-in name); its defaults come from
            :func:`tango_planner.robots.robot_defaults` (the paper's values per robot and metric).

        Raises
        ------
        ConfigError
            A field is unset and the robot has no defaults (a URDF robot): the message names
            the fields to give (``max_regions`` falls back to ``n_seeds``).
        """
        todo = [k for k in ROBOT_FIELDS if k in self.robot_defaulted or getattr(self, k) is None]
        defaults = robot_defaults(robot) if todo else None
        if defaults is not None:
            fill = defaults.build_fields(self.density.metric)
        else:
            need = [k for k in todo if k in _CORE and k != "max_regions"]
            if need:
                name = robot if isinstance(robot, str) else robot.name
                raise ConfigError(
                    f"robot {name!r} has no paper defaults (it is not a built-in or planar "
                    f"arm): give {', '.join(need)} explicitly, e.g. "
                    f"BuildOptions(**GENERIC_DEFAULTS.build_fields({self.density.metric!r})) "
                    "from tango_planner.robots for the Panda's values as a starting point")
            fill = {**_TUNED, "max_regions": None}
        out = self.with_flat(**{k: fill[k] for k in todo})
        growth = out.growth
        if growth.max_regions is None:
            growth = replace(growth, max_regions=out.draws.n_seeds)
        if growth.max_failed_seeds is None:
            growth = replace(growth, max_failed_seeds=2 * int(growth.max_regions or 1))
        return replace(out, growth=growth, robot_defaulted=frozenset())

    def with_flat(self, **flat: Any) -> BuildOptions:
        """A copy with the flat names given (:data:`FLAT`) set; they leave ``robot_defaulted``.

        Raises
        ------
        ConfigError
            An unknown name or a value out of range.
        """
        stages = {k: getattr(self, k) for k in OPTION_STAGES}
        workers = int(flat.pop("workers", self.workers))
        return BuildOptions(**stages, workers=workers, robot_defaulted=self.robot_defaulted,
                            **flat)

    def to_dict(self) -> dict[str, Any]:
        """The flat view ``{flat name: value}`` (:data:`FLAT`; the ``tango build`` flags)."""
        return {name: get_path(self, path) for name, path in FLAT.items()}

    def to_nested(self) -> dict[str, Any]:
        """JSON-serialisable nested form ``{stage: {field: value}}`` (stored in a map file)."""
        out: dict[str, Any] = {k: _jsonable(dataclasses.asdict(getattr(self, k)))
                               for k in OPTION_STAGES}
        out["workers"] = self.workers
        return out


def _jsonable(v: Any) -> Any:
    if isinstance(v, dict):
        return {k: _jsonable(x) for k, x in v.items()}
    if isinstance(v, tuple):
        return [_jsonable(x) for x in v]
    return v


def _check_flat(flat: dict[str, Any]) -> None:
    """The ranges of :data:`LIMITS`, by flat name (``None`` = unset, skipped)."""
    for name, (lo, hi) in LIMITS.items():
        v = flat.get(name)
        if v is None:
            continue
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                or not lo <= v <= hi:
            hint = (" (memory-implied cap: ≈ 60 bytes per draw and DoF)"
                    if name in ("n_good", "n_bad") else "")
            raise ConfigError(f"{name} must be a finite number in [{_num(lo)}, {_num(hi)}], "
                              f"got {v!r}{hint}")
    if flat.get("gamma") is not None and not flat["gamma"] > 0:
        raise ConfigError(f"gamma must be > 0, got {flat['gamma']}")
    if "tt_rtol" in flat and not flat["tt_rtol"] > 0:
        raise ConfigError(f"tt_rtol must be > 0, got {flat['tt_rtol']}")
    sigma = flat.get("sigma", "auto")
    if sigma != "auto" and (isinstance(sigma, (str, bool)) or not isinstance(sigma, (int, float))
                            or not (math.isfinite(sigma) and 0 < sigma <= 1e3)):
        raise ConfigError(f"sigma must be 'auto' or a number in (0, 1000] m, got {sigma!r}")


def _check_certificate(o: BuildOptions) -> None:
    """The certificate's sample count per test (δ split over the refinements) within
    :data:`MAX_CERTIFICATE_SAMPLES` (an unset refinement budget counts as 8, panda7's)."""
    cert = o.iris.certificate
    refinements = 8 if "max_refinements" in o.robot_defaulted else cert.max_refinements
    log_delta = math.log(cert.delta / (refinements + 1))
    n_cert = log_delta / math.log1p(-cert.epsilon)
    eps_min = -math.expm1(log_delta / MAX_CERTIFICATE_SAMPLES)
    if n_cert > MAX_CERTIFICATE_SAMPLES:
        raise ConfigError(
            f"epsilon = {cert.epsilon:g} with delta = {cert.delta:g} needs {n_cert:.3g} "
            f"uniform samples per region certificate; the limit is "
            f"{MAX_CERTIFICATE_SAMPLES:.0e} (raise epsilon to at least {eps_min:.2g})")


def _num(v: float) -> str:
    return str(int(v)) if float(v).is_integer() and abs(v) < 1e7 else f"{v:g}"


def paper_defaults(robot: Robot | str, metric: str = "riemannian") -> dict[str, Any]:
    """The robot's default build fields (γ for ``metric``, k_c, n_o, k'_c, n'_o, max_regions).

    A view of :func:`tango_planner.robots.robot_defaults` (where the values live) as the
    flat :class:`BuildOptions` names they fill.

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
