"""The typed record of a map build: what each stage did, how long it took, which versions ran.

:class:`BuildReport` replaces an untyped provenance dict. It is stored in the map file (without
the wall-clock timings unless asked, so equal builds stay byte-identical) and shown by
``tango build`` / ``tango info``. Every part is a frozen dataclass with a ``to_dict`` (JSON) and a
strict ``from_dict`` (a missing or extra key raises :class:`~tango_planner.errors.MapFormatError`).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields
from typing import Any, TypeVar

from tango_planner.errors import MapFormatError

__all__ = ["BuildReport", "ClusterSummary", "CoverageSummary", "ObstacleSummary",
           "RegionSummary", "SampleSummary", "TTSummary"]

_T = TypeVar("_T")


#: Report keys added after maps of format version 2 were first written: a map that lacks them
#: reads with the field's default (``None``: not recorded, or ``""``).
ADDED_REPORT_KEYS: dict[str, frozenset[str]] = {
    "samples": frozenset({"n_self_colliding", "n_world_colliding"}),
    "regions": frozenset({"stop_reason", "max_failed_seeds"}),
}


def _strict(cls: type[_T], data: Any, what: str) -> _T:
    """``cls(**data)`` with exactly the dataclass's keys (MapFormatError otherwise); the keys
    of :data:`ADDED_REPORT_KEYS` may be absent."""
    if not isinstance(data, dict):
        raise MapFormatError(f"build report: {what} must be an object, got {type(data).__name__}")
    names = {f.name for f in fields(cls)}  # type: ignore[arg-type]
    optional = ADDED_REPORT_KEYS.get(what, frozenset())
    if not names - optional <= set(data) <= names:
        missing, extra = sorted(names - optional - set(data)), sorted(set(data) - names)
        raise MapFormatError(f"build report: {what} has missing keys {missing} / unknown keys "
                             f"{extra}")
    return cls(**data)


#: The build stages, in order (keys of :attr:`BuildReport.timings_s`).
STAGES = ("TT-cross", "inverse TT", "TT sampling", "classification", "clustering",
          "convex obstacles", "IRIS regions", "pruning", "region graph", "coverage")

@dataclass(frozen=True)
class TTSummary:
    """The TT-cross run (from :class:`~tango_planner.tt.cross.CrossReport`) and the inverse train.

    Attributes
    ----------
    n_evals : int
        Distinct grid points evaluated.
    n_sweeps : int
    ranks : tuple of int
        Ranks of the returned train.
    n_params : int
        Parameters of ``p_TT``.
    validation_error : float
        Relative RMS error on the held-out set.
    stop_reason : str
        ``converged``, ``max_sweeps``, ``max_evals`` or ``stagnated``.
    inverse_params : int
        Parameters of ``1 ⊖ p_TT``.
    shape : tuple of int
        Tensor shape after the reshape.
    """

    n_evals: int
    n_sweeps: int
    ranks: tuple[int, ...]
    n_params: int
    validation_error: float
    stop_reason: str
    inverse_params: int
    shape: tuple[int, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "ranks", tuple(int(r) for r in self.ranks))
        object.__setattr__(self, "shape", tuple(int(r) for r in self.shape))


@dataclass(frozen=True)
class SampleSummary:
    """Draws and their classification (:meth:`~tango_planner.sampling.draws.SampleSet.stats`).

    Attributes
    ----------
    n_good_draws, n_bad_draws : int
        Draws from ``p_TT`` / ``1 ⊖ p_TT`` (or uniform draws for the ablation).
    good_draws_safe_fraction, bad_draws_unsafe_fraction : float
        In [0, 1].
    n_colliding : int
        Draws with p ≥ τ inside the limits that collide (self or scene).
    n_seeds, n_obstacle_points, n_safe_points : int
    n_self_colliding, n_world_colliding : int or None
        ``n_colliding`` split into self-collision and collision with the scene only (they add
        up to it); ``None`` in maps written before the split was recorded.
    """

    n_good_draws: int
    n_bad_draws: int
    good_draws_safe_fraction: float
    bad_draws_unsafe_fraction: float
    n_colliding: int
    n_seeds: int
    n_obstacle_points: int
    n_safe_points: int
    n_self_colliding: int | None = None
    n_world_colliding: int | None = None


@dataclass(frozen=True)
class ClusterSummary:
    """RNN-DBSCAN result: ``n_clusters`` clusters and ``n_noise`` noise points."""

    n_clusters: int
    n_noise: int


@dataclass(frozen=True)
class ObstacleSummary:
    """Convex obstacles: ``n_hulls`` hulls and ``n_points`` point obstacles."""

    n_hulls: int
    n_points: int


@dataclass(frozen=True)
class RegionSummary:
    """Region growing and pruning.

    Attributes
    ----------
    n_grown : int
        Certified regions grown (before pruning).
    seeding : str
        ``coverage`` or ``paper``.
    n_skipped_covered : int
        Candidate seeds skipped because a region already contained them.
    n_dropped : int
        Seeds that gave no kept region (the failed seeds); ``dropped_reasons`` counts them by
        reason: ``uncertified`` (still over ε after the refinements), ``unsafe_seed``,
        ``failed`` (IRIS or the sampler raised).
    dropped_reasons : dict of str to int
    n_pruned_contained, n_pruned_covered : int
        Regions pruned as contained in / covered by larger ones.
    n_refined : int
        Regions that needed at least one certificate refinement.
    stop_reason : str
        Why region growing stopped: ``max_regions`` (the budget was grown), ``max_failed_seeds``
        (the cap on failed seeds was reached), ``coverage_stall``, ``candidates`` (every
        candidate seed was covered or tried), ``seeds`` (paper seeding: the k'_c seeds were
        used); ``""`` in maps written before it was recorded.
    max_failed_seeds : int or None
        The cap on failed seeds that applied (0: none); ``None`` in maps written before.
    """

    n_grown: int
    seeding: str
    n_skipped_covered: int
    n_dropped: int
    dropped_reasons: dict[str, int]
    n_pruned_contained: int
    n_pruned_covered: int
    n_refined: int
    stop_reason: str = ""
    max_failed_seeds: int | None = None


@dataclass(frozen=True)
class CoverageSummary:
    """Uniform-sample coverage estimate (:func:`~tango_planner.mapping.build.coverage`).

    Attributes
    ----------
    safe_fraction : float
        Fraction of the joint box that is safe.
    coverage : float
        Fraction of the safe samples inside some region.
    coverage_best_half : float
        The same for the safe samples with p above the median.
    n_safe_samples : int
    """

    safe_fraction: float
    coverage: float
    coverage_best_half: float
    n_safe_samples: int


@dataclass(frozen=True)
class BuildReport:
    """What a map build did (typed; replaces the provenance dict).

    Attributes
    ----------
    tt : TTSummary
    samples : SampleSummary
    clusters : ClusterSummary
    obstacles : ObstacleSummary
    regions : RegionSummary
    coverage : CoverageSummary
    versions : dict of str to str
        Versions of tango-planner and its main dependencies.
    timings_s : dict of str to float
        Wall time per stage (s), plus ``total`` and ``median_iris_region``; empty when the map
        was saved without timings (the default, so equal builds are byte-identical).
    """

    tt: TTSummary
    samples: SampleSummary
    clusters: ClusterSummary
    obstacles: ObstacleSummary
    regions: RegionSummary
    coverage: CoverageSummary
    versions: dict[str, str] = field(default_factory=dict)
    timings_s: dict[str, float] = field(default_factory=dict)

    def to_dict(self, *, include_timings: bool = True) -> dict[str, Any]:
        """JSON-serialisable form (``timings_s`` left out unless ``include_timings``)."""
        out = asdict(self)
        out["tt"]["ranks"] = list(self.tt.ranks)
        out["tt"]["shape"] = list(self.tt.shape)
        if not include_timings:
            out.pop("timings_s")
        return out

    def without_timings(self) -> BuildReport:
        """A copy with empty ``timings_s``."""
        return BuildReport(self.tt, self.samples, self.clusters, self.obstacles, self.regions,
                           self.coverage, dict(self.versions), {})

    @classmethod
    def from_dict(cls, data: Any) -> BuildReport:
        """Parse :meth:`to_dict`'s output; ``timings_s`` may be absent.

        Raises
        ------
        MapFormatError
            Missing or unknown keys, or values of the wrong kind.
        """
        if not isinstance(data, dict):
            raise MapFormatError("build report must be an object")
        body = dict(data)
        timings = body.pop("timings_s", {})
        body["timings_s"] = {}
        names = {f.name for f in fields(cls)}
        if set(body) != names:
            raise MapFormatError(f"build report: keys {sorted(body)} differ from {sorted(names)}")
        try:
            return cls(
                tt=_strict(TTSummary, body["tt"], "tt"),
                samples=_strict(SampleSummary, body["samples"], "samples"),
                clusters=_strict(ClusterSummary, body["clusters"], "clusters"),
                obstacles=_strict(ObstacleSummary, body["obstacles"], "obstacles"),
                regions=_strict(RegionSummary, body["regions"], "regions"),
                coverage=_strict(CoverageSummary, body["coverage"], "coverage"),
                versions={str(k): str(v) for k, v in dict(body["versions"]).items()},
                timings_s={str(k): float(v) for k, v in dict(timings).items()},
            )
        except (TypeError, ValueError) as exc:
            raise MapFormatError(f"build report: invalid content ({exc})") from None
