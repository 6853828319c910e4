"""``tango bench iriszo SCENE``: Drake's IrisZo as a region generator in a scene, next to TANGO's.

Protocol
--------
* **Scene and robot**: SCENE (MoveIt planning-scene YAML, e.g. an MBM ``sceneNNNN.yaml``, or the
  project's scene YAML), the Panda of example-robot-data with all seven arm joints free and the
  fingers fixed at ``--finger-opening`` m (alias ``--fingers``). TANGO's collision model is the
  scene robot
  (``Robot.with_scene``: coal on the URDF's meshes, self and world); Drake's is a
  ``SceneGraphCollisionChecker`` on the same URDF with the meshes' convex hulls
  (:mod:`tango_planner.bench.drake_panda`).
* **Seeds**: ``--regions`` uniform joint samples that are in TANGO's safe set (limits, no self or
  world collision, ``p ≥ τ``, τ the build default: the 0.2 quantile of p unless ``--tau-quantile``),
  drawn from ``--seed``.
* **IrisZo**: ``IrisZo(checker, sphere(1e-2, seed), joint box, IrisZoOptions())`` with Drake's
  defaults (ε = 0.01, δ = 0.05, 1000 particles, 3 iterations) and ``--threads`` threads; time
  per region, faces, whether the region contains its own seed.
* **Coverage**: ``--points`` independent uniform joint samples, classified by TANGO's model:
  the share of the collision-free ones (limits + no collision) inside the union of the regions,
  and the share of the safe ones (also ``p ≥ τ``).
* **Certificate check**: per region ``--check-points`` i.i.d. uniform points inside it (rejection
  from its bounding box); the fraction in collision (TANGO's model, and Drake's own) and, for
  TANGO's regions, outside the safe set; a region is over ε when that fraction exceeds ε = 0.01.
* **TANGO** (``--map MAP``, a map built in the same scene): the same coverage and check on its
  regions (their certificate is on the safe set, ``p ≥ tau_margin·τ`` included; IrisZo's on
  collision alone).

Run: ``tango bench iriszo data/mbm/panda/table_pick/scene0001.yaml --regions 20``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from typing import Any

import numpy as np

DESCRIPTION = ("Drake IrisZo regions in a scene (time per region, faces, coverage, certificate) "
               "next to a TANGO map of the same scene")
#: IrisZo's default ε, also the bar of the independent check.
EPSILON = 0.01


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``tango bench iriszo``."""
    parser.description = (
        "Drake IrisZo regions (SceneGraphCollisionChecker on the Panda's convex-hull meshes in "
        "SCENE; seeds: uniform safe configurations) and, with --map, a TANGO map of the same "
        "scene: time per region, faces, seed containment, coverage of independent "
        "collision-free / safe points, and per-region unsafe fractions on i.i.d. points "
        "inside each region (over epsilon = 0.01).")
    parser.add_argument("scene", help="scene file (MoveIt planning-scene YAML or project YAML)")
    parser.add_argument("--map", default=None,
                        help="TANGO map built in the same scene (tango build panda7 --scene "
                             "SCENE ...): its regions are measured alongside")
    parser.add_argument("--regions", type=int, default=20,
                        help="IrisZo regions (seeds); 0 measures only the --map regions")
    parser.add_argument("--points", type=int, default=20_000,
                        help="independent uniform points for the coverage")
    parser.add_argument("--check-points", type=int, default=1000,
                        help="uniform points inside each region for the certificate check")
    parser.add_argument("--finger-opening", "--fingers", dest="fingers", type=float,
                        default=0.04, metavar="M",
                        help="finger opening in m, each finger (default 0.04: open)")
    parser.add_argument("--tau-quantile", type=float, default=0.2,
                        help="τ as this quantile of p over uniform samples (seeds need p ≥ τ)")
    parser.add_argument("--threads", type=int, default=1, help="IrisZo threads")
    parser.add_argument("--seed", type=int, default=0,
                        help="seed of the IrisZo seeds and the uniform points (default 0)")
    parser.add_argument("--out", default=None, help="write results.json here (a folder)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of Markdown")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def _summary(rows: list[dict[str, float]], key: str) -> dict[str, float]:
    v = np.array([r[key] for r in rows], dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return {"n": 0, "over_eps": 0, "max": float("nan"), "mean": float("nan")}
    return {"n": int(v.size), "over_eps": int(np.sum(v > EPSILON)), "max": float(v.max()),
            "mean": float(v.mean())}


def run_iriszo(scene_path: str, *, n_regions: int = 20, n_points: int = 20_000,
               check_points: int = 1000, fingers: float = 0.04, tau_quantile: float = 0.2,
               threads: int = 1, seed: int = 0, map_path: str | None = None,
               progress: bool = False) -> dict[str, Any]:
    """Grow IrisZo regions in a scene and measure them (and a TANGO map's) as the module says.

    Returns
    -------
    dict
        JSON-ready: ``iriszo`` (per-region times, faces, seed containment, coverage, check),
        ``tango`` (the map's, or None), ``setup``.

    Raises
    ------
    InputError
        Unreadable scene; a map built for another scene or robot.
    DependencyMissingError
        Drake missing.
    """
    import logging

    import pydrake.geometry.optimization as optimization_module
    import pydrake.planning as planning_module

    from tango_planner.bench.drake_panda import make_collision_checker
    from tango_planner.bench.scene_checks import (
        check_regions,
        free_and_safe,
        panda7,
        sample_safe,
        union_contains,
    )
    from tango_planner.errors import InputError
    from tango_planner.metrics.density import DensityOptions, make_density
    from tango_planner.metrics.safety import make_safe_set
    from tango_planner.robots.defaults import PANDA7_DEFAULTS
    from tango_planner.scenes import load_scene

    # Drake logs every IrisZo iteration at INFO through Python's "drake" logger
    logging.getLogger("drake").setLevel(logging.WARNING)
    dopt: Any = optimization_module  # the stubs are stricter than the bindings
    dplan: Any = planning_module
    HPolyhedron, Hyperellipsoid = dopt.HPolyhedron, dopt.Hyperellipsoid
    IrisZo, IrisZoOptions = dplan.IrisZo, dplan.IrisZoOptions
    scene = load_scene(scene_path)
    robot = panda7(fingers).with_scene(scene)
    density = make_density(robot, DensityOptions(metric="riemannian",
                                                 gamma=PANDA7_DEFAULTS.gamma("riemannian")))
    safe_set = make_safe_set(density, quantile=tau_quantile)
    tango_map = None
    if map_path is not None:
        from tango_planner.mapping import load_map

        tango_map = load_map(map_path)
        mscene = getattr(tango_map.robot, "scene", None)
        if mscene is None or mscene.fingerprint() != scene.fingerprint():
            raise InputError(f"{map_path}: the map was not built in {scene_path} (scene "
                             "fingerprints differ); build it with --scene")
    # separate streams: the independent points and checks do not depend on --regions
    rng = np.random.default_rng([seed, 0])
    rng_points = np.random.default_rng([seed, 1])
    rng_check = np.random.default_rng([seed, 2])

    seeds = list(sample_safe(robot, safe_set, n_regions, rng))  # uniform safe samples
    with tempfile.TemporaryDirectory(prefix="tango-drake-") as tmp:
        t0 = time.perf_counter()
        dp = make_collision_checker(scene, tmp, fingers=fingers)
        setup_s = time.perf_counter() - t0
        opts = IrisZoOptions()
        opts.sampled_iris_options.parallelism = type(opts.sampled_iris_options.parallelism)(
            int(threads))
        opts.sampled_iris_options.random_seed = int(seed)
        domain = HPolyhedron.MakeBox(dp.lower, dp.upper)
        regions: list[dict[str, Any]] = []
        polys: list[tuple[np.ndarray, np.ndarray]] = []
        it: Any = seeds
        if progress:
            from tqdm import tqdm

            it = tqdm(seeds, desc="IrisZo regions", unit="region", file=sys.stderr)
        for s in it:
            t = time.perf_counter()
            err = None
            try:
                H = IrisZo(dp.checker, Hyperellipsoid.MakeHypersphere(1e-2, s), domain, opts)
            except RuntimeError as exc:  # Drake reports a failed region as RuntimeError
                H, err = None, str(exc).splitlines()[0]
            dt = time.perf_counter() - t
            if H is None:
                regions.append({"time_s": dt, "faces": 0, "contains_seed": False, "error": err})
                continue
            A, b = np.array(H.A()), np.array(H.b())
            polys.append((A, b))
            regions.append({"time_s": dt, "faces": int(A.shape[0]),
                            "contains_seed": bool(H.PointInSet(s, 1e-9)), "error": None})
        # coverage on independent points
        q = rng_points.uniform(robot.lower, robot.upper, size=(n_points, robot.dof))
        free, safe = free_and_safe(q, robot, safe_set)
        t = time.perf_counter()
        drake_free = dp.collision_free(q[:2000])
        drake_rate = 2000 / (time.perf_counter() - t)
        agree = float(np.mean(drake_free == free[:2000]))
        cov_zo = union_contains(polys, q)
        checks = check_regions(polys, check_points, rng_check, robot, safe_set,
                               dp.collision_free)
    out: dict[str, Any] = {
        "setup": {"scene": os.path.abspath(scene_path), "scene_sha256": scene.fingerprint(),
                  "n_objects": len(scene), "fingers_m": fingers, "tau": safe_set.tau,
                  "tau_quantile": tau_quantile, "n_points": n_points,
                  "collision_free_fraction": float(free.mean()),
                  "safe_fraction": float(safe.mean()), "drake_setup_s": setup_s,
                  "drake_checks_per_s": drake_rate,
                  "drake_agrees_with_tango": agree,
                  "drake_free_tango_colliding": float(np.mean(drake_free & ~free[:2000])),
                  "drake_filtered_pairs": dp.n_filtered_pairs, "seed": seed,
                  "threads": threads},
        "iriszo": {
            "regions": regions,
            "n_regions": len(polys),
            "time_per_region_s": {
                "median": float(np.median([r["time_s"] for r in regions])) if regions
                else float("nan"),
                "p90": float(np.percentile([r["time_s"] for r in regions], 90)) if regions
                else float("nan")},
            "faces_median": float(np.median([r["faces"] for r in regions if r["faces"]]))
            if polys else float("nan"),
            "seed_not_contained": int(sum(1 for r in regions if not r["contains_seed"])),
            "coverage_free": float(cov_zo[free].mean()) if free.any() else float("nan"),
            "coverage_safe": float(cov_zo[safe].mean()) if safe.any() else float("nan"),
            "check": {"collision": _summary(checks, "collision"),
                      "unsafe": _summary(checks, "unsafe"),
                      "drake_collision": _summary(checks, "drake_collision")},
        },
        "tango": None,
    }
    if tango_map is not None:
        tpolys = [(np.array(r.polytope.A), np.array(r.polytope.b)) for r in tango_map.regions]
        cov_t = union_contains(tpolys, q)
        tchecks = check_regions(tpolys, check_points, np.random.default_rng([seed, 3]), robot,
                                safe_set)
        rep = tango_map.report
        tot = rep.timings_s.get("total")
        out["tango"] = {
            "n_regions": len(tpolys),
            "build_time_s": tot,
            "iris_time_per_region_s": rep.timings_s.get("median_iris_region"),
            "certify_time_per_region_s": rep.timings_s.get("median_certify_region"),
            "faces_median": float(np.median([A.shape[0] for A, _ in tpolys])),
            "seed_not_contained": int(sum(1 for r in tango_map.regions
                                          if not r.polytope.contains(r.seed[None])[0])),
            "coverage_free": float(cov_t[free].mean()) if free.any() else float("nan"),
            "coverage_safe": float(cov_t[safe].mean()) if safe.any() else float("nan"),
            "check": {"collision": _summary(tchecks, "collision"),
                      "unsafe": _summary(tchecks, "unsafe")},
        }
    return out


def to_markdown(res: dict[str, Any]) -> str:
    """Markdown table of :func:`run_iriszo`'s result."""
    s = res["setup"]
    z = res["iriszo"]
    t = res["tango"]

    def f(v: Any, nd: int = 3) -> str:
        if v is None or (isinstance(v, float) and not np.isfinite(v)):
            return "–"
        return f"{v:.{nd}g}" if isinstance(v, float) else str(v)

    lines = [f"scene {os.path.basename(s['scene'])} ({s['n_objects']} objects), fingers "
             f"{s['fingers_m']} m, τ = {s['tau']:.4g} (quantile {s['tau_quantile']}); of "
             f"{s['n_points']} uniform points {100 * s['collision_free_fraction']:.1f} % are "
             f"collision-free, {100 * s['safe_fraction']:.1f} % safe; Drake's checker agrees "
             f"with TANGO's on {100 * s['drake_agrees_with_tango']:.1f} % "
             f"({s['drake_checks_per_s']:.0f} checks/s)", "",
             "| generator | regions | time/region [s] (median, p90) | faces (median) | "
             "seed outside | coverage of free | coverage of safe | over ε (collision) | "
             "over ε (safe set) |", "|---|---|---|---|---|---|---|---|---|"]
    zc = z["check"]
    if z["regions"]:
        lines.append(
            f"| Drake IrisZo | {z['n_regions']} | {f(z['time_per_region_s']['median'])}, "
            f"{f(z['time_per_region_s']['p90'])} | {f(z['faces_median'])} | "
            f"{z['seed_not_contained']} of {len(z['regions'])} | "
            f"{100 * z['coverage_free']:.1f} % | {100 * z['coverage_safe']:.1f} % | "
            f"{zc['collision']['over_eps']} of {zc['collision']['n']} (Drake's model: "
            f"{zc['drake_collision']['over_eps']}) | {zc['unsafe']['over_eps']} of "
            f"{zc['unsafe']['n']} |")
    if t is not None:
        tc = t["check"]
        tt = t["iris_time_per_region_s"]
        ct = t["certify_time_per_region_s"]
        per = f"{f(tt)} + {f(ct)} certificate" if tt is not None else "–"
        lines.append(
            f"| TANGO map | {t['n_regions']} | {per} | {f(t['faces_median'])} | "
            f"{t['seed_not_contained']} of {t['n_regions']} | "
            f"{100 * t['coverage_free']:.1f} % | {100 * t['coverage_safe']:.1f} % | "
            f"{tc['collision']['over_eps']} of {tc['collision']['n']} | "
            f"{tc['unsafe']['over_eps']} of {tc['unsafe']['n']} |")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Run the benchmark, print the table (or JSON), write results.json with ``--out``."""
    from tango_planner._format import to_jsonable
    from tango_planner.io.atomic import write_text
    from tango_planner.studies.machine import machine_line

    if args.points < 1 or args.check_points < 1 or args.threads < 1 or \
            (args.regions < 1 and not args.map):
        from tango_planner.errors import ConfigError

        raise ConfigError("--points, --check-points, --threads must be >= 1, and --regions "
                          ">= 1 unless --map is given")
    res = run_iriszo(args.scene, n_regions=args.regions, n_points=args.points,
                     check_points=args.check_points, fingers=args.fingers,
                     tau_quantile=args.tau_quantile, threads=args.threads, seed=args.seed,
                     map_path=args.map, progress=not args.quiet)
    res["machine"] = machine_line()
    obj = to_jsonable(res)
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        write_text(os.path.join(args.out, "results.json"), json.dumps(obj, indent=1))
    if args.json:
        print(json.dumps(obj))
    else:
        print(to_markdown(res))
        print(f"\n{res['machine']}")
    return 0
