"""Helpers shared by the MBM benchmarks (:mod:`~tango_planner.bench.mbm`, multi/single, and
:mod:`~tango_planner.bench.scene_protocols`, own-scene/cell): the build options and the cached
map build, the usability of problems, a map's facts, the PDF-score comparison and the
``--build-option`` parser."""

from __future__ import annotations

import hashlib
import json
import os
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from tango_planner.errors import ConfigError, InputError

if TYPE_CHECKING:
    from tango_planner.bench.mbm_problems import MbmProblem, ProblemUsability
    from tango_planner.mapping.build import PrebuiltTT
    from tango_planner.mapping.cspace_map import CSpaceMap
    from tango_planner.mapping.options import BuildOptions
    from tango_planner.robots.robot import Robot

__all__ = ["build_options", "cached_map", "cpu_s", "map_facts", "parse_build_options",
           "pdf_comparison", "robot_title", "usability_of"]

#: Relative tolerance under which two PDF scores tie.
_TIE_RTOL = 1e-9


def build_options(tau_quantile: float, build: dict[str, Any]) -> BuildOptions:
    """:class:`~tango_planner.mapping.options.BuildOptions` at ``tau_quantile`` with the extra
    fields ``build``.

    Raises
    ------
    ConfigError
        An unknown build option.
    """
    from tango_planner.mapping.options import BuildOptions

    try:
        return BuildOptions(tau_quantile=tau_quantile, **build)
    except TypeError as exc:
        raise ConfigError(f"unknown build option: {exc}") from None


def cached_map(robot: Robot, bopts: BuildOptions, seed: int, cache_dir: str | None, tag: str,
               progress: bool, tt_slot: list[PrebuiltTT]
               ) -> tuple[CSpaceMap, float, bool, float | None]:
    """Build (or load from the cache) the map of ``robot``.

    Parameters
    ----------
    robot : Robot
    bopts : BuildOptions
    seed : int
        Build seed.
    cache_dir : str or None
        Directory of cached maps (keyed by robot spec, options and seed); None: no cache.
    tag : str
        File-name prefix of the cached map.
    progress : bool
        Stage progress bars on stderr.
    tt_slot : list of PrebuiltTT
        Holds the TT-cross of the last map built here (p does not depend on the scene):
        reused when it fits this build, else replaced; its time counts in the build that ran it.

    Returns
    -------
    cspace_map : CSpaceMap
    build_s : float
        Wall time of the build (a cached map: its recorded total, or NaN).
    cached : bool
    build_cpu_s : float or None
        User + system CPU s of this process and its reaped workers; None when cached.
    """
    from tango_planner.mapping import load_map, save_map
    from tango_planner.mapping.build import PrebuiltTT, build_map

    # keyed by the options as the build resolves them for this robot, so that a change of the
    # defaults rule (or of a robot's table) is a new map, never a stale cached one
    key = hashlib.sha256(json.dumps({"spec": robot.spec.to_dict(),
                                     "opts": bopts.resolved(robot).to_dict(), "seed": seed},
                                    sort_keys=True, default=str).encode()).hexdigest()[:12]
    path = os.path.join(cache_dir, f"{tag}-{key}.tmap") if cache_dir else None
    if path and os.path.exists(path):
        m = load_map(path)
        total = m.report.timings_s.get("total")
        return m, float(total) if total is not None else float("nan"), True, None
    t0 = time.perf_counter()
    c0 = cpu_s()
    tt = tt_slot[0] if tt_slot and tt_slot[0].fits(robot, bopts, rng=seed) else None
    m = build_map(robot, bopts, rng=seed, progress=progress, tt=tt)
    cpu = cpu_s() - c0
    if tt is None:
        tt_slot[:] = [PrebuiltTT.from_map(m)]
    dt = time.perf_counter() - t0
    if path:
        os.makedirs(cache_dir or ".", exist_ok=True)
        save_map(m, path, include_timings=True)
    return m, dt, False, cpu


def cpu_s() -> float:
    """User + system CPU seconds of this process and its terminated children."""
    import resource

    a, b = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return a.ru_utime + a.ru_stime + b.ru_utime + b.ru_stime


def usability_of(problems: list[MbmProblem], base: Robot, robot: Robot, safe_set: Any
               ) -> list[ProblemUsability]:
    """The usability of ``problems`` for ``robot`` (with its scene) and ``safe_set``."""
    from tango_planner.bench.mbm_problems import usability

    return usability(problems, within_limits=robot.within_limits,
                     self_collision=base.in_collision, world_collision=robot.world_collision,
                     density=safe_set.density, tau=safe_set.tau)


def map_facts(m: CSpaceMap, build_s: float, cached: bool, build_cpu_s: float | None
               ) -> dict[str, Any]:
    """A map's facts (regions, coverage, ...) with its build time, CPU and stop reason."""
    from tango_planner.bench.plan import map_facts

    facts = map_facts(m)
    facts["build_time_s"] = build_s
    facts["build_cpu_s"] = build_cpu_s
    facts["cached"] = cached
    r = m.report.regions
    facts["failed_seeds"] = r.n_dropped
    facts["failed_seed_reasons"] = dict(r.dropped_reasons)
    facts["region_stop_reason"] = r.stop_reason
    return facts


def pdf_comparison(records: list[dict[str, Any]], a: str, b: str, protocol: str
                   ) -> dict[str, int]:
    """Problems where planner ``a``'s PDF score beats ``b``'s, both solved, ties apart.

    A tie: both scores equal within a relative 1e-9 (typically both at the endpoint bound).

    Returns
    -------
    dict
        ``wins``, ``losses``, ``ties``, ``non_tied`` counts.
    """
    by: dict[tuple[str, str], dict[str, Any]] = {(r["problem"], r["planner"]): r
                                                 for r in records if r["protocol"] == protocol}
    out = {"wins": 0, "losses": 0, "ties": 0}
    for (prob, pl), ra in by.items():
        if pl != a or not ra["success"]:
            continue
        rb = by.get((prob, b))
        if rb is None or not rb["success"]:
            continue
        x, y = ra["pdf_score"], rb["pdf_score"]
        if abs(x - y) <= _TIE_RTOL * max(abs(x), abs(y)):
            out["ties"] += 1
        elif x > y:
            out["wins"] += 1
        else:
            out["losses"] += 1
    out["non_tied"] = out["wins"] + out["losses"]
    return out


def parse_build_options(items: list[str], max_regions: int | None) -> dict[str, Any]:
    """``--build-option NAME=VALUE`` items as build keywords (``-`` in NAME read as ``_``).

    Parameters
    ----------
    items : list of str
        ``NAME=VALUE``; VALUE is read as JSON when it parses (numbers, booleans), else as text.
    max_regions : int or None
        ``--max-regions``, added as ``max_regions`` when given.

    Returns
    -------
    dict
        Keyword arguments of :class:`~tango_planner.mapping.options.BuildOptions`.

    Raises
    ------
    InputError
        An item without ``=``.
    """
    out: dict[str, Any] = {}
    for it in items:
        if "=" not in it:
            raise InputError(f"--build-option expects NAME=VALUE, got {it!r}")
        k, v = it.split("=", 1)
        try:
            out[k.strip().replace("-", "_")] = json.loads(v)
        except json.JSONDecodeError:
            out[k.strip().replace("-", "_")] = v
    if max_regions is not None:
        out["max_regions"] = int(max_regions)
    return out


def run_and_report(args: Any, out_default: str, runner: Callable[..., dict[str, Any]],
                   to_markdown: Callable[..., str]) -> int:
    """Run an MBM protocol and write ``results.json`` / ``results.md`` into ``--out``.

    ``runner(dir, cache_dir=..., on_partial=...)`` runs the protocol (the options are already in
    it); the files are rewritten after each scenario (``on_partial``) and at the end. Prints the
    Markdown report, or the JSON with ``--json``.

    Returns
    -------
    int
        0 (the exit code).
    """
    import shlex
    import sys

    from tango_planner._format import to_jsonable
    from tango_planner.io.atomic import write_text
    from tango_planner.studies.machine import machine_line

    out_dir = args.out or os.path.join("bench-out", out_default)
    os.makedirs(out_dir, exist_ok=True)
    command = "tango bench mbm " + " ".join(map(shlex.quote, sys.argv[3:])) \
        if sys.argv[1:3] == ["bench", "mbm"] else " ".join(map(shlex.quote, sys.argv))
    machine = machine_line()

    def write(res: dict[str, Any]) -> tuple[dict[str, Any], str]:
        obj = to_jsonable({**res, "command": command, "machine": machine})
        write_text(os.path.join(out_dir, "results.json"), json.dumps(obj, indent=1))
        md = to_markdown(obj, command=command, machine=machine)
        write_text(os.path.join(out_dir, "results.md"), md + "\n")
        return obj, md

    res = runner(args.dir, cache_dir=None if args.no_cache else os.path.join(out_dir, "maps"),
                 on_partial=write)
    obj, md = write(res)
    if args.json:
        print(json.dumps(obj))
    else:
        print(md)
        print(f"\nwritten: {out_dir}/results.json, results.md")
    return 0


def check_run_options(opts: Any, positive: tuple[str, ...]) -> None:
    """The checks the MBM protocols' options share: ``positive`` fields finite and > 0 (s, rad),
    ``recheck`` in (0, 0.005] rad, ``tau_quantile`` in (0, 1).

    Raises
    ------
    ConfigError
        The first field out of range, named with its value.
    """
    import numpy as np

    for name in positive:
        v = getattr(opts, name)
        if not (np.isfinite(v) and v > 0):
            raise ConfigError(f"{name} must be > 0, got {v}")
    if not 0.0 < opts.recheck <= 0.005:
        raise ConfigError(f"recheck must be in (0, 0.005] rad, got {opts.recheck}")
    if not 0.0 < opts.tau_quantile < 1.0:
        raise ConfigError(f"tau_quantile must be in (0, 1), got {opts.tau_quantile}")


def robot_title(setup: dict[str, Any]) -> str:
    """``"panda7, fingers 0.04 m"`` or ``"ur5"`` for a report title (older results: panda7)."""
    robot = setup.get("robot", "panda7")
    fingers = setup.get("fingers_m")
    return f"{robot}, fingers {fingers} m" if fingers is not None else str(robot)
