"""Benchmark of the region stage: IRIS (ours vs Drake's ``Iris``), MVIE, certificate, map build.

Problem: ``panda4`` (default, the paper's parameters: 10⁴ obstacle points, 10³ seeds,
``n_IRIS = 2``) or a synthetic ``balls`` problem of any dimension. Obstacle points are the
``n_obstacles`` unsafe configurations of lowest density among uniform joint samples; seeds the
``n_seeds`` safe ones of highest density (uniform sampling stands in for the TT sampler here).

Run: ``python -m tango_planner.bench.iris [--robot panda4] [--n-obstacles 10000] [--n-seeds 1000]``.
"""

from __future__ import annotations

import argparse
import importlib
import statistics
import time
from typing import Any

import numpy as np

DESCRIPTION = "IRIS regions: ours vs Drake Iris, MVIE Drake vs Newton, certificate, full build"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``tango bench iris``."""
    parser.add_argument("--robot", default="panda4", help="panda4, planar3 or 'balls'")
    parser.add_argument("--dim", type=int, default=4, help="dimension of the 'balls' problem")
    parser.add_argument("--n-obstacles", type=int, default=10_000,
                        help="unsafe uniform samples kept as obstacle points (default 10000)")
    parser.add_argument("--n-seeds", type=int, default=1000,
                        help="safe samples of highest density used as IRIS seeds (default 1000)")
    parser.add_argument("--n-iter", type=int, default=2, help="IRIS iterations (paper: 2)")
    parser.add_argument("--regions", type=int, default=40,
                        help="regions timed one by one for the per-region tables")
    parser.add_argument("--drake-regions", type=int, default=3,
                        help="regions also grown by Drake's Iris (slow: seconds each)")
    parser.add_argument("--n-hulls", type=int, default=200,
                        help="hull obstacles (20-nearest groups of obstacle points) to time")
    parser.add_argument("--workers", type=int, nargs="*", default=[1, 2],
                        help="worker counts for the full build (0 skips it)")
    parser.add_argument("--runs", type=int, default=1, help="repetitions of the full build")
    parser.add_argument("--check-samples", type=int, default=2000,
                        help="fresh uniform samples per kept region for the independent check")
    parser.add_argument("--obstacles", choices=("lowest", "random", "boundary"), default="lowest",
                        help="which unsafe samples become obstacle points: lowest density "
                             "(deepest), a random subset, or highest density (nearest tau)")
    parser.add_argument("--seed", type=int, default=0,
                        help="seed of the uniform samples (default 0)")


class Balls:
    """Synthetic picklable safety oracle: unsafe inside any of the balls."""

    def __init__(self, centres: np.ndarray, radii: np.ndarray) -> None:
        self.centres = centres
        self.radii = radii

    def __call__(self, q: np.ndarray) -> np.ndarray:
        d = np.linalg.norm(np.atleast_2d(q)[:, None, :] - self.centres[None], axis=2)
        return np.asarray(~np.any(d < self.radii[None], axis=1))


def _problem(args: argparse.Namespace) -> tuple[Any, np.ndarray, np.ndarray, np.ndarray,
                                               np.ndarray, str]:
    rng = np.random.default_rng(args.seed)
    if args.robot == "balls":
        n = args.dim
        lo, hi = -np.pi * np.ones(n), np.pi * np.ones(n)
        centres = rng.uniform(lo, hi, (60, n))
        radii = rng.uniform(0.4, 0.9, 60)
        safe: Any = Balls(centres, radii)
        q = rng.uniform(lo, hi, (max(200_000, 4 * args.n_obstacles), n))
        ok = safe(q)
        score = -np.min(np.linalg.norm(q[:, None, :] - centres[None], axis=2) - radii, axis=1)
        label = f"balls {n}-D (60 unsafe balls)"
    else:
        from tango_planner.metrics.density import DensityOptions, make_density
        from tango_planner.metrics.safety import make_safe_set
        from tango_planner.robots.registry import default_gamma, get_robot

        robot = get_robot(args.robot)
        density = make_density(robot, DensityOptions(metric="riemannian",
                                                     gamma=default_gamma(robot, "riemannian")))
        safe = make_safe_set(density)
        lo, hi = np.asarray(robot.lower), np.asarray(robot.upper)
        q = rng.uniform(lo, hi, (max(100_000, 4 * args.n_obstacles), robot.dof))
        rep = safe.classify(q)
        ok = rep.safe
        score = -rep.p
        label = f"{args.robot} (tau={safe.tau:.3g}, uniform samples, {args.obstacles} obstacles)"
    bad = np.flatnonzero(~ok)
    if args.obstacles == "random":
        bad = rng.permutation(bad)[: args.n_obstacles]
    elif args.obstacles == "boundary":
        bad = bad[np.argsort(score[bad], kind="stable")][: args.n_obstacles]
    else:
        bad = bad[np.argsort(score[bad], kind="stable")[::-1]][: args.n_obstacles]
    good = np.flatnonzero(ok)
    good = good[np.argsort(score[good], kind="stable")][: args.n_seeds]
    return safe, q[bad], q[good], lo, hi, label


def _med_ms(xs: list[float]) -> str:
    return f"{1e3 * statistics.median(xs):.1f}" if xs else "–"


def run(args: argparse.Namespace) -> int:
    """Run the benchmark and print Markdown tables."""
    from concurrent.futures import ProcessPoolExecutor

    from tango_planner.graph.build import build_graph
    from tango_planner.regions.certify import certify_region
    from tango_planner.regions.iris import IrisOptions, ObstacleData, grow_regions, inflate_region
    from tango_planner.regions.mvie import mvie_drake, mvie_newton
    from tango_planner.regions.polytope import bounding_box
    from tango_planner.regions.prune import prune_regions
    from tango_planner.studies.machine import machine_line

    safe, X, seeds, lo, hi, label = _problem(args)
    n = lo.shape[0]
    print(f"## IRIS benchmark: {label}, {X.shape[0]} obstacle points, {seeds.shape[0]} seeds, "
          f"n_iter={args.n_iter}\n")
    obs = ObstacleData.build(X, [], lo, hi)
    opt_d = IrisOptions(n_iterations=args.n_iter, mvie_method="drake")
    opt_n = IrisOptions(n_iterations=args.n_iter, mvie_method="newton")
    idx = np.linspace(0, seeds.shape[0] - 1, min(args.regions, seeds.shape[0])).astype(int)
    inflate_region(seeds[idx[0]], obs, opt_d)  # warm up imports
    t_d: list[float] = []
    t_n: list[float] = []
    t_mvie_d: list[float] = []
    t_mvie_n: list[float] = []
    t_cert: list[float] = []
    t_box: list[float] = []
    faces: list[int] = []
    polys = []
    rng = np.random.default_rng(args.seed + 1)
    for i in idx:
        t0 = time.perf_counter()
        P, _, _ = inflate_region(seeds[i], obs, opt_d)
        t_d.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        inflate_region(seeds[i], obs, opt_n)
        t_n.append(time.perf_counter() - t0)
        polys.append(P)
        faces.append(P.n_faces)
        t0 = time.perf_counter()
        mvie_drake(P.A, P.b)
        t_mvie_d.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        mvie_newton(P.A, P.b, interior_point=seeds[i])
        t_mvie_n.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        box = bounding_box(P.A, P.b)
        t_box.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        certify_region(P, safe, rng=rng, box=box)
        t_cert.append(time.perf_counter() - t0)

    # Drake Iris on a few regions, same obstacles as Point sets, same iterations.
    drake_rows = []
    if args.drake_regions > 0:
        go: Any = importlib.import_module("pydrake.geometry.optimization")
        HPolyhedron, Iris, Point = go.HPolyhedron, go.Iris, go.Point
        dopt = go.IrisOptions()
        dopt.iteration_limit = args.n_iter
        dopt.termination_threshold = -1
        dopt.relative_termination_threshold = -1
        pts = [Point(x) for x in X]
        domain = HPolyhedron.MakeBox(lo, hi)
        ours0 = IrisOptions(n_iterations=args.n_iter, margin=0.0,
                            relative_termination_threshold=0.0)
        for i in idx[: args.drake_regions]:
            t0 = time.perf_counter()
            H = Iris(pts, seeds[i], domain, dopt)
            td = time.perf_counter() - t0
            t0 = time.perf_counter()
            P0, _, _ = inflate_region(seeds[i], obs, ours0)
            to = time.perf_counter() - t0
            Ed = mvie_drake(np.asarray(H.A()), np.asarray(H.b()))
            Eo = mvie_drake(P0.A, P0.b)
            drake_rows.append((td, to, np.asarray(H.A()).shape[0], P0.n_faces,
                               Eo.volume() / Ed.volume()))

    print("| IRIS per region | median ms | regions |")
    print("|---|---|---|")
    print(f"| ours, closed-form points + Drake MVIE | {_med_ms(t_d)} | {len(t_d)} |")
    print(f"| ours, closed-form points + Newton MVIE | {_med_ms(t_n)} | {len(t_n)} |")
    if drake_rows:
        print(f"| Drake `Iris`, {X.shape[0]} `Point` obstacles | "
              f"{1e3 * statistics.median(r[0] for r in drake_rows):.0f} | {len(drake_rows)} |")
        print(f"| ours on the same seeds (margin 0) | "
              f"{1e3 * statistics.median(r[1] for r in drake_rows):.1f} | {len(drake_rows)} |")
    print(f"\nfaces per region (incl. {2 * n} box faces): median {statistics.median(faces)}, "
          f"max {max(faces)}")
    if drake_rows:
        print("\n| seed | Drake Iris ms | ours ms | faces Drake | faces ours "
              "| MVIE vol ours/Drake |")
        print("|---|---|---|---|---|---|")
        for k, r in enumerate(drake_rows):
            print(f"| {k} | {1e3 * r[0]:.0f} | {1e3 * r[1]:.1f} | {r[2]} | {r[3]} | {r[4]:.6f} |")

    print("\n| MVIE on the IRIS polytopes | median ms |")
    print("|---|---|")
    print(f"| Drake `HPolyhedron.MaximumVolumeInscribedEllipsoid` (Clarabel) | "
          f"{_med_ms(t_mvie_d)} |")
    print(f"| ours, barrier Newton (numpy) | {_med_ms(t_mvie_n)} |")
    from tango_planner.regions.certify import CertificateOptions

    print(f"\n| certificate per region ({CertificateOptions().samples} samples) | median ms |")
    print("|---|---|")
    print(f"| exact bounding box (8 LPs, Drake) | {_med_ms(t_box)} |")
    print(f"| rejection sampling + safety oracle (incl. box) | {_med_ms(t_cert)} |")

    if args.n_hulls > 0:
        go = importlib.import_module("pydrake.geometry.optimization")
        HPolyhedron, Iris, VPolytope = go.HPolyhedron, go.Iris, go.VPolytope
        hr = np.random.default_rng(args.seed + 2)
        centres = X[hr.choice(X.shape[0], args.n_hulls, replace=False)]
        hulls = []
        for c in centres:
            d2 = np.sum((X - c) ** 2, axis=1)
            hulls.append(X[np.argsort(d2)[:20]])
        hobs = ObstacleData.build(None, hulls, lo, hi)
        t_h: list[float] = []
        for i in idx[: min(len(idx), 15)]:
            try:
                t0 = time.perf_counter()
                inflate_region(seeds[i], hobs, opt_d)
                t_h.append(time.perf_counter() - t0)
            except Exception:  # seed inside a hull: not timed
                continue
        dopt = go.IrisOptions()
        dopt.iteration_limit = args.n_iter
        dopt.termination_threshold = -1
        dopt.relative_termination_threshold = -1
        vps = [VPolytope(h.T) for h in hulls]
        t_hd: list[float] = []
        for i in idx[: min(len(idx), 3)]:
            t0 = time.perf_counter()
            try:
                Iris(vps, seeds[i], HPolyhedron.MakeBox(lo, hi), dopt)
            except RuntimeError:
                continue
            t_hd.append(time.perf_counter() - t0)
        print(f"\n| IRIS with {args.n_hulls} hull obstacles (20 vertices each) | median ms | "
              f"regions |")
        print("|---|---|---|")
        print(f"| ours, Wolfe min-norm QP, lazy lower bounds | {_med_ms(t_h)} | {len(t_h)} |")
        print(f"| Drake `Iris` with `VPolytope` | {_med_ms(t_hd)} | {len(t_hd)} |")

    workers = [w for w in args.workers if w > 0]
    if workers:
        print("\n| full build (grow + certify + refine) | workers | wall s (median) | regions | "
              "skipped | dropped | refined | median IRIS ms | median certify ms |")
        print("|---|---|---|---|---|---|---|---|---|")
        last = None
        for w in workers:
            walls = []
            for _ in range(args.runs):
                opts = IrisOptions(n_iterations=args.n_iter, n_workers=w)
                if w > 1:
                    with ProcessPoolExecutor(w) as ex:
                        ex.submit(int, 0).result()  # start the pool outside the timing
                        t0 = time.perf_counter()
                        rs = grow_regions(seeds, X, [], lo, hi, opts, safe_set=safe, executor=ex,
                                          rng=args.seed)
                        walls.append(time.perf_counter() - t0)
                else:
                    t0 = time.perf_counter()
                    rs = grow_regions(seeds, X, [], lo, hi, opts, safe_set=safe, rng=args.seed)
                    walls.append(time.perf_counter() - t0)
            refined = sum(1 for r in rs.regions if r.certificate and r.certificate.n_refinements)
            print(f"| grow_regions | {w} | {statistics.median(walls):.1f} | {len(rs.regions)} | "
                  f"{len(rs.skipped_covered)} | {rs.n_dropped} | {refined} | "
                  f"{_med_ms([r.iris_time_s for r in rs.regions])} | "
                  f"{_med_ms([r.certify_time_s for r in rs.regions])} |")
            if last is not None:
                same = len(last.regions) == len(rs.regions) and all(
                    a.polytope.A.tobytes() == b.polytope.A.tobytes()
                    and a.polytope.b.tobytes() == b.polytope.b.tobytes()
                    for a, b in zip(last.regions, rs.regions, strict=True))
                print(f"|   identical A, b to the previous worker count | {same} | | | | | | | |")
            last = rs
        assert last is not None
        # Independent check of the certificates: fresh uniform samples in every kept region.
        from tango_planner.regions.certify import sample_uniform

        vr = np.random.default_rng(args.seed + 3)
        fracs = []
        for reg in last.regions:
            xs = sample_uniform(reg.polytope, args.check_samples, vr,
                                box=(reg.box_lower, reg.box_upper))
            fracs.append(float(np.mean(~np.asarray(safe(xs), dtype=bool))))
        eps = last.options.certificate.epsilon
        if fracs:
            print(f"| independent check, {args.check_samples} fresh samples/region | | "
                  f"max unsafe {max(fracs):.4f} | median {statistics.median(fracs):.4f} | "
                  f"{sum(f > eps for f in fracs)} regions > eps={eps} | | | | |")
        t0 = time.perf_counter()
        pr = prune_regions(last.regions)
        t_prune = time.perf_counter() - t0
        t0 = time.perf_counter()
        g = build_graph(pr.regions)
        t_graph = time.perf_counter() - t0
        print(f"| prune_regions | 1 | {t_prune:.1f} | {len(pr.regions)} kept | "
              f"{len(pr.dropped_contained)} contained | {len(pr.dropped_covered)} covered | | | |")
        print(f"| build_graph | 1 | {t_graph:.1f} | {g.n_edges} edges | | | | | |")
    print(f"\n{machine_line()}")
    return 0


def main() -> int:
    """Entry point of ``python -m tango_planner.bench.iris``."""
    parser = argparse.ArgumentParser(description=DESCRIPTION)
    add_arguments(parser)
    return run(parser.parse_args())


if __name__ == "__main__":
    raise SystemExit(main())
