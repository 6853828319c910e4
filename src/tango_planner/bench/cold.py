"""``tango bench cold MAP [MAP ...] --pairs 10``: what one cold ``tango plan --json`` costs.

For each map, ``--pairs`` seeded random safe pairs (the paper's distance rule) are each planned by
a fresh ``tango plan MAP --start .. --goal .. --json`` process, as a script calling the command
line would run it. Measured per process: CPU seconds (user + system of the child, from
``getrusage(RUSAGE_CHILDREN)``, so the machine's load does not count) and wall seconds. Beside
each plan process, and alternating with it (so that both see the same machine):

* a **load** process: the interpreter, the imports of :func:`~tango_planner.mapping.load_map`
  and one load of the map (its verdict remembered, so integrity checks only: the normal case
  after ``tango build`` or ``tango check``); the **plan phase** is the median plan process
  minus the median load process (imports of the planner, solve, time scaling, JSON);
* a **first load** process: the same with the verdict memory off
  (``TANGO_VERIFIED_CACHE=off``), i.e. the full re-derivation a file pays the first time it
  is seen (docs/map-file.md);

and ``tango --help`` (the interpreter and the command line alone). With ``--against SRC``, every
plan process is also run, alternating, with ``PYTHONPATH=SRC`` (another checkout's ``src``, e.g.
the code before a change; its bytecode goes to a private ``PYTHONPYCACHEPREFIX``), so that a
before/after ratio comes from one run on one machine. Before the timed runs, each
map is loaded once in this process (its verdict remembered) and one plan process is run
untimed (so that bytecode caches exist). Python's ``-X importtime`` tells where an import's
time goes; this benchmark only says how much a command costs.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from typing import Any

import numpy as np

DESCRIPTION = "CPU seconds of one cold 'tango plan --json' process (load vs plan phase)"

#: The load-only child: the imports of load_map and one load of the map given as argv[1].
_LOAD_CODE = "import sys; from tango_planner.mapping import load_map; load_map(sys.argv[1])"



def _has_bytecode() -> bool:
    """Whether this package's own modules have compiled bytecode next to them."""
    import importlib.util
    from pathlib import Path

    import tango_planner

    root = Path(tango_planner.__file__).parent
    src = root / "planning" / "gcs.py"
    return Path(importlib.util.cache_from_source(str(src))).exists()

def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("maps", nargs="+", metavar="MAP", help="map files (e.g. seeds 0-2 of a robot)")
    p.add_argument("--pairs", type=int, default=10,
                   help="random safe start/goal pairs per map, one plan process each "
                        "(default 10)")
    p.add_argument("--seed", type=int, default=0, help="seed of the pairs (default 0)")
    p.add_argument("--help-runs", type=int, default=5,
                   help="'tango --help' processes timed (default 5)")
    p.add_argument("--no-first-load", action="store_true",
                   help="skip the first-load processes (verdict memory off)")
    p.add_argument("--against", metavar="SRC",
                   help="also time each plan process with PYTHONPATH=SRC (another checkout's "
                        "src directory), alternating, for a before/after ratio")
    p.add_argument("--json", action="store_true", help="print the rows as JSON")


def _child(cmd: list[str], env: dict[str, str] | None = None) -> tuple[float, float, str, int]:
    """(CPU s, wall s, stdout, exit code) of one child process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, check=False)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, wall, proc.stdout, proc.returncode


def _vec(q: Any) -> str:
    return ",".join(repr(float(x)) for x in q)


def _stats(values: list[float]) -> dict[str, float]:
    a = np.asarray(values, dtype=float)
    if a.size == 0:
        return {"median": float("nan"), "p90": float("nan")}
    return {"median": float(np.median(a)), "p90": float(np.quantile(a, 0.9))}


def _loadavg() -> str:
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:  # pragma: no cover - no load average on this platform
        return "unknown"


def _against_env(src: str) -> dict[str, str]:
    """The environment of a child running the code under ``src``."""
    import tempfile

    prefix = os.path.join(tempfile.gettempdir(), f"tango-bench-cold-pyc-{os.getuid()}")
    return {**os.environ, "PYTHONPATH": os.path.abspath(src), "PYTHONPYCACHEPREFIX": prefix}


def bench_map(path: str, n_pairs: int, seed: int, *, first_load: bool = True,
              against: str | None = None) -> dict[str, Any]:
    """Time ``n_pairs`` cold plan processes (and the load processes beside them) on one map.

    Parameters
    ----------
    path : str
        Map file.
    n_pairs : int
        Random safe pairs (≥ 1), drawn with ``seed``.
    seed : int
    first_load : bool
        Also time load processes with the verdict memory off.
    against : str, optional
        Also time each plan process with ``PYTHONPATH=against`` (alternating).

    Returns
    -------
    dict
        The row: robot, regions, medians and p90 of CPU and wall seconds, solved count.

    Raises
    ------
    InputError
        ``n_pairs < 1``.
    MapFormatError
        The map cannot be loaded.
    """
    from tango_planner.errors import InputError
    from tango_planner.mapping.loading import check_map_file
    from tango_planner.mapping.verified import ENV_VAR
    from tango_planner.studies.pairs import random_pairs

    if n_pairs < 1:
        raise InputError(f"--pairs must be >= 1, got {n_pairs}")
    m = check_map_file(path).map  # the full check once: its verdict is remembered
    pairs = random_pairs(m.safe_set, n_pairs, rng=seed)
    plan_cmd = [sys.executable, "-m", "tango_planner.cli", "plan", path, "--json"]
    load_cmd = [sys.executable, "-c", _LOAD_CODE, path]
    off_env = {**os.environ, ENV_VAR: "off"}
    s0, g0 = pairs[0]
    other_env = None if against is None else _against_env(against)
    _child([*plan_cmd, f"--start={_vec(s0)}", f"--goal={_vec(g0)}"])  # untimed: caches
    if other_env is not None:
        _child([*plan_cmd, f"--start={_vec(s0)}", f"--goal={_vec(g0)}"], env=other_env)
    plan_cpu, plan_wall, load_cpu, first_cpu, plan_s, other_cpu = [], [], [], [], [], []
    solved = 0
    for s, g in pairs:
        cpu, wall, out, code = _child([*plan_cmd, f"--start={_vec(s)}", f"--goal={_vec(g)}"])
        plan_cpu.append(cpu)
        plan_wall.append(wall)
        if code == 0:
            solved += 1
        try:
            plan_s.append(float(json.loads(out)["plan_time_s"]))
        except (ValueError, KeyError, TypeError):
            pass
        cpu, _, _, code = _child(load_cmd)
        if code != 0:
            raise InputError(f"loading {path!r} in a child process failed (exit {code})")
        load_cpu.append(cpu)
        if first_load:
            first_cpu.append(_child(load_cmd, env=off_env)[0])
        if other_env is not None:
            other_cpu.append(_child([*plan_cmd, f"--start={_vec(s)}", f"--goal={_vec(g)}"],
                                    env=other_env)[0])
    plan, load = _stats(plan_cpu), _stats(load_cpu)
    return {
        "map": path, "robot": m.robot.name, "n_regions": m.graph.n_regions,
        "n_edges": m.graph.n_edges, "pairs": n_pairs, "seed": seed, "solved": solved,
        "plan_cpu_s": plan, "plan_wall_s": _stats(plan_wall), "load_cpu_s": load,
        "plan_phase_cpu_s": plan["median"] - load["median"],
        "first_load_cpu_s": _stats(first_cpu) if first_load else None,
        "plan_time_s": _stats(plan_s),
        "against": against, "against_plan_cpu_s": _stats(other_cpu) if against else None,
    }


def run(args: argparse.Namespace) -> int:
    from tango_planner._format import format_table, print_json
    from tango_planner.errors import InputError
    from tango_planner.studies.machine import machine_info, machine_line

    if args.pairs < 1:
        raise InputError(f"--pairs must be >= 1, got {args.pairs}")
    for path in args.maps:
        if not os.path.isfile(path):
            raise InputError(f"map file {path!r} does not exist or is not a regular file")
    load_before = _loadavg()
    help_cpu = [_child([sys.executable, "-m", "tango_planner.cli", "--help"])[0]
                for _ in range(args.help_runs)]
    if args.against is not None and not os.path.isdir(os.path.join(args.against,
                                                                   "tango_planner")):
        raise InputError(f"--against {args.against!r}: no tango_planner package there (give "
                         "a checkout's src directory)")
    rows = [bench_map(path, args.pairs, args.seed, first_load=not args.no_first_load,
                      against=args.against) for path in args.maps]
    load_after = _loadavg()
    # imports compile on every run only where the package has no bytecode and none is written
    # (make install compiles it: python -m compileall src)
    dont_write = bool(os.environ.get("PYTHONDONTWRITEBYTECODE")) and not _has_bytecode()
    if args.json:
        print_json({"rows": rows, "help_cpu_s": _stats(help_cpu), "machine": machine_info(),
                    "loadavg_before": load_before, "loadavg_after": load_after,
                    "pythondontwritebytecode": dont_write})
        return 0

    def cell(st: dict[str, float] | None, key: str = "median") -> str:
        return "–" if st is None else f"{st[key]:.3f}"

    table = [[r["map"], r["robot"], r["n_regions"], f"{r['solved']}/{r['pairs']}",
              cell(r["plan_cpu_s"]), cell(r["plan_cpu_s"], "p90"), cell(r["plan_wall_s"]),
              cell(r["load_cpu_s"]), f"{r['plan_phase_cpu_s']:.3f}",
              cell(r["first_load_cpu_s"]), cell(r["plan_time_s"])] for r in rows]
    print(format_table(["map", "robot", "regions", "exit 0", "plan CPU s", "p90",
                        "plan wall s", "load CPU s", "plan phase CPU s",
                        "first load CPU s", "plan_time_s"], table))
    if args.against is not None:
        print()
        print(format_table(["map", "plan CPU s", f"with {args.against}", "ratio"], [
            [r["map"], cell(r["plan_cpu_s"]), cell(r["against_plan_cpu_s"]),
             f"{r['plan_cpu_s']['median'] / r['against_plan_cpu_s']['median']:.2f}"]
            for r in rows]))
    robots = sorted({r["robot"] for r in rows})
    for robot in robots:
        mine = [r for r in rows if r["robot"] == robot]
        med = [r["plan_cpu_s"]["median"] for r in mine]
        line = (f"{robot}: median over maps of the median plan CPU s = {np.median(med):.3f} "
                f"({len(med)} maps)")
        if args.against is not None:
            other = [r["against_plan_cpu_s"]["median"] for r in mine]
            line += f"; with {args.against}: {np.median(other):.3f}"
        print(line)
    h = _stats(help_cpu)
    print(f"tango --help: {h['median']:.3f} CPU s median of {args.help_runs}")
    print(f"CPU s = user + system of the child process; load average {load_before} before, "
          f"{load_after} after; {args.pairs} pairs per map, seed {args.seed}"
          + ("; PYTHONDONTWRITEBYTECODE is set and the package has no bytecode (imports "
             "compile: python -m compileall src)"
             if dont_write else ""))
    print(machine_line())
    return 0
