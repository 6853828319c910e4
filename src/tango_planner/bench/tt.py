"""``tango bench tt ROBOT``: the paper's Table II, peers side by side, sampling, TT-SVD limit.

For one robot density (panda4: γ = 0.1, σ auto; planar3: γ = 1.0) on a ``bins``-per-joint grid:

1. our TT-cross for every reshape over ``--trials`` seeds: parameters and time (mean, std, min,
   max, as the paper's Table II), evaluations and the relative RMS error on 10⁵ random grid points
   (the whole grid for planar3);
2. teneva's ``cross`` and tntorch's ``cross`` on the same density, grid and tolerance (peers are
   run to the validation target ``rtol/2`` and rounded with ``TensorTrain.round(rtol)``; ours
   rounds to the largest tolerance whose validation error is ≤ 0.9 rtol); errors are computed
   by us with an O(n r²) evaluation, never by the peers' own checks (notes: pitfall 1);
3. time of 5·10⁴ draws from p_TT and from 1 ⊖ p_TT;
4. the TT-SVD optimum: the fewest parameters TT-SVD reaches at our median error, from the dense
   tensor (panda4: p does not depend on q1, so the dense tensor is ``1 ⊗ A₃`` and the q1-only
   leading modes are split off exactly; not available for the interleaved reshape).

tntorch needs torch; when it cannot be imported the peer is skipped with a note.
"""

from __future__ import annotations

import argparse
import json
import math
import time
import warnings
from typing import Any

DESCRIPTION = "TT-cross vs teneva/tntorch: Table II, sampling, TT-SVD optimum"

RESHAPE_ORDER = ("none", "paper", "binary", "interleaved")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from tango_planner.bench.robot_arg import add_robot_argument

    add_robot_argument(parser, "robot name (panda4, planar3)", default="panda4")
    parser.add_argument("--trials", type=int, default=15, help="seeds per reshape (Table II: 15)")
    parser.add_argument("--peer-trials", type=int, default=3, help="seeds per peer and reshape")
    parser.add_argument("--rtol", type=float, default=1e-3, help="target relative RMS error")
    parser.add_argument("--bins", type=int, default=128, help="bins per joint")
    parser.add_argument("--gamma", type=float, default=None,
                        help="density scale (default 0.1, planar3 1.0)")
    parser.add_argument("--reshapes", default=",".join(RESHAPE_ORDER),
                        help="comma-separated reshapes")
    parser.add_argument("--peer-reshapes", default="none,paper", help="reshapes run by peers")
    parser.add_argument("--no-peers", action="store_true", help="skip teneva and tntorch")
    parser.add_argument("--no-svd", action="store_true", help="skip the dense TT-SVD optimum")
    parser.add_argument("--json", action="store_true", help="print one JSON object instead")


def _stats(x: list[float]) -> dict[str, float]:
    import numpy as np

    a = np.asarray(x, dtype=float)
    return {"mean": float(a.mean()), "std": float(a.std(ddof=1)) if a.size > 1 else 0.0,
            "min": float(a.min()), "max": float(a.max()), "median": float(np.median(a))}


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from tango_planner.bench.robot_arg import robot_from_arg
    from tango_planner.errors import ConvergenceWarning
    from tango_planner.metrics import DensityOptions, make_density
    from tango_planner.robots import default_gamma
    from tango_planner.studies.machine import machine_info, machine_line
    from tango_planner.tt import (
        CrossOptions,
        JointGrid,
        TensorTrain,
        cross_approximate,
        inverse_density,
        sample,
        tt_svd,
    )
    from tango_planner.tt._blas import one_blas_thread

    robot = robot_from_arg(args)
    gamma = args.gamma if args.gamma is not None else default_gamma(robot, "riemannian")
    density = make_density(robot, DensityOptions(metric="riemannian", gamma=gamma))
    rtol = float(args.rtol)
    reshapes = [r for r in args.reshapes.split(",") if r]
    out: dict[str, Any] = {"robot": args.robot, "gamma": gamma, "sigma": density.sigma,
                           "bins": args.bins, "rtol": rtol, "machine": machine_info(),
                           "ours": {}, "peers": {}, "sampling": {}, "svd": {}, "notes": []}
    log = (lambda *a: None) if args.json else print

    # exact values: the whole grid for small grids, else 1e5 random cells
    grid_none = JointGrid.for_robot(robot, args.bins, "none")
    full_grid = grid_none.n_cells <= 2**21
    rng_test = np.random.default_rng(20260313)
    if full_grid:
        test_bins = np.stack(np.unravel_index(np.arange(grid_none.n_cells),
                                              (args.bins,) * robot.dof), axis=1)
    else:
        test_bins = rng_test.integers(0, args.bins, (100_000, robot.dof))
    test_y = density(grid_none.bins_to_configs(test_bins))
    test_norm = float(np.linalg.norm(test_y))
    out["test_points"] = int(test_bins.shape[0])

    def test_error(tt: TensorTrain, grid: JointGrid) -> float:
        return float(np.linalg.norm(tt.evaluate(grid.bins_to_multi(test_bins)) - test_y)
                     / test_norm)

    grids = {r: JointGrid.for_robot(robot, args.bins, r) for r in reshapes}
    first_tt: dict[str, TensorTrain] = {}
    log(f"# tango bench tt {args.robot}: γ = {gamma}, σ = {density.sigma:.4g} m, "
        f"{args.bins} bins, rtol = {rtol:g}, error on "
        f"{'the full grid' if full_grid else '1e5 random grid points'}\n")
    for r in reshapes:
        rows = []
        for t in range(args.trials):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", ConvergenceWarning)
                tt, rep = cross_approximate(density, grids[r], CrossOptions(rtol=rtol), rng=t)
            rows.append({"params": tt.n_params, "time": rep.time_s, "evals": rep.n_evals,
                         "error": test_error(tt, grids[r]), "val": rep.validation_error,
                         "sweeps": rep.n_sweeps, "max_rank": max(tt.ranks),
                         "converged": rep.converged, "time_eval": rep.time_eval_s})
            if t == 0:
                first_tt[r] = tt
        out["ours"][r] = {
            "shape": f"{grids[r].shape[0]}^{grids[r].ndim}",
            "params": _stats([x["params"] for x in rows]),
            "time_s": _stats([x["time"] for x in rows]),
            "time_eval_s": _stats([x["time_eval"] for x in rows]),
            "evals": _stats([x["evals"] for x in rows]),
            "error": _stats([x["error"] for x in rows]),
            "sweeps": _stats([x["sweeps"] for x in rows]),
            "max_rank": _stats([x["max_rank"] for x in rows]),
            "converged": int(sum(x["converged"] for x in rows)),
            "trials": args.trials,
        }
    # Table II
    log("## TT-cross (ours), Table II layout, "
        f"{args.trials} trials per reshape\n")
    log("| | " + " | ".join(f"{r} ({out['ours'][r]['shape']})" for r in reshapes) + " |")
    log("|---|" + "---|" * len(reshapes))
    for key, label, fmt in (("params", "params", "{:.3g}"), ("time_s", "time [s]", "{:.3g}")):
        for s in ("mean", "std", "min", "max"):
            log(f"| {label} {s} | " + " | ".join(fmt.format(out["ours"][r][key][s])
                                                 for r in reshapes) + " |")
    for key, label, fmt in (("evals", "evaluations (median)", "{:.3g}"),
                            ("error", "rel. RMS error (median)", "{:.2e}"),
                            ("max_rank", "max rank (median)", "{:.0f}"),
                            ("sweeps", "sweeps (median)", "{:.0f}"),
                            ("time_eval_s", "time in f [s] (median)", "{:.3g}")):
        log(f"| {label} | " + " | ".join(fmt.format(out["ours"][r][key]["median"])
                                         for r in reshapes) + " |")
    log("| max error | " + " | ".join(f"{out['ours'][r]['error']['max']:.2e}"
                                      for r in reshapes) + " |")
    log("| converged | " + " | ".join(f"{out['ours'][r]['converged']}/{args.trials}"
                                      for r in reshapes) + " |")
    log("")

    # peers
    if not args.no_peers:
        peer_reshapes = [r for r in args.peer_reshapes.split(",") if r in grids]
        for r in peer_reshapes:
            grid = grids[r]
            val_multi = grid.random_multi(10_000, np.random.default_rng(999))
            val_y = density(grid.multi_to_configs(val_multi))
            counter = {"n": 0}

            def f_multi(idx: Any, grid: JointGrid = grid, counter: dict[str, int] = counter
                        ) -> Any:
                idx = np.asarray(idx, dtype=np.int64)
                counter["n"] += idx.shape[0]
                return density(grid.multi_to_configs(idx))

            for lib in ("teneva", "tntorch"):
                res = []
                note = None
                for t in range(args.peer_trials):
                    counter["n"] = 0
                    try:
                        t0 = time.perf_counter()
                        with one_blas_thread():
                            cores = _run_peer(lib, f_multi, grid.shape, rtol, val_multi, val_y,
                                              seed=t)
                        dt = time.perf_counter() - t0
                    except ImportError as exc:
                        note = f"{lib} not available ({exc}); skipped"
                        break
                    raw = TensorTrain(cores)
                    rounded = raw.round(rtol)
                    res.append({"time": dt, "evals": counter["n"], "params_raw": raw.n_params,
                                "params": rounded.n_params, "error": test_error(rounded, grid),
                                "error_raw": test_error(raw, grid), "max_rank": max(rounded.ranks)})
                if note:
                    out["notes"].append(note)
                    continue
                entry = {k: _stats([x[k] for x in res]) for k in res[0]}
                out["peers"].setdefault(r, {})[lib] = entry
        log("## Peers on the same density, grid and tolerance "
            f"(median of {args.peer_trials}; ours: median of {args.trials})\n")
        log("| reshape | lib | time [s] | evals | params (rounded) | params (raw) | max rank | "
            "rel. error | ours/best time | ours/best evals |")
        log("|---|---|---|---|---|---|---|---|---|---|")
        for r, libs in out["peers"].items():
            ours = out["ours"][r]
            best_t = min(v["time"]["median"] for v in libs.values())
            best_e = min(v["evals"]["median"] for v in libs.values())
            for lib, v in libs.items():
                log(f"| {r} | {lib} | {v['time']['median']:.3g} | {v['evals']['median']:.3g} | "
                    f"{v['params']['median']:.3g} | {v['params_raw']['median']:.3g} | "
                    f"{v['max_rank']['median']:.0f} | {v['error']['median']:.2e} | | |")
            log(f"| {r} | **ours** | {ours['time_s']['median']:.3g} | "
                f"{ours['evals']['median']:.3g} | {ours['params']['median']:.3g} | | "
                f"{ours['max_rank']['median']:.0f} | {ours['error']['median']:.2e} | "
                f"{ours['time_s']['median'] / best_t:.2f} | "
                f"{ours['evals']['median'] / best_e:.2f} |")
            out["ours"][r]["vs_best_peer"] = {"time": ours["time_s"]["median"] / best_t,
                                              "evals": ours["evals"]["median"] / best_e}
        for note in out["notes"]:
            log(f"\nNote: {note}")
        log("")

    # sampling
    log("## Sampling 5·10⁴ draws (median of 5 runs)\n")
    log("| reshape | p_TT [s] | 1 ⊖ p_TT [s] | build 1 ⊖ p_TT [s] | ranks of 1 ⊖ p_TT |")
    log("|---|---|---|---|---|")
    for r, tt in first_tt.items():
        t0 = time.perf_counter()
        inv = inverse_density(tt, rtol=rtol)
        t_inv = time.perf_counter() - t0
        times = {}
        for name, which in (("p", tt), ("inv", inv)):
            sample(which, 1000, 0)
            ts = []
            for seed in range(5):
                t0 = time.perf_counter()
                sample(which, 50_000, seed)
                ts.append(time.perf_counter() - t0)
            times[name] = float(np.median(ts))
        out["sampling"][r] = {"p_s": times["p"], "inv_s": times["inv"], "build_inv_s": t_inv,
                              "inv_max_rank": max(inv.ranks)}
        log(f"| {r} | {times['p']:.3f} | {times['inv']:.3f} | {t_inv:.4f} | {max(inv.ranks)} |")
    log("")

    # TT-SVD optimum
    if not args.no_svd:
        log("## TT-SVD optimum at our median error (dense tensor)\n")
        log("| reshape | our params (median) | our error | TT-SVD params | TT-SVD error | ratio |")
        log("|---|---|---|---|---|---|")
        dense, lead = _dense_tensor(robot, density, args.bins)
        for r in reshapes:
            target = out["ours"][r]["error"]["median"]
            try:
                best = _svd_optimum(dense, lead, grids[r], robot.dof, args.bins, target, tt_svd)
            except ValueError as exc:
                out["svd"][r] = {"note": str(exc)}
                log(f"| {r} | {out['ours'][r]['params']['median']:.3g} | {target:.2e} | n/a "
                    f"({exc}) | | |")
                continue
            ratio = out["ours"][r]["params"]["median"] / best["params"]
            out["svd"][r] = {**best, "ratio": ratio}
            log(f"| {r} | {out['ours'][r]['params']['median']:.3g} | {target:.2e} | "
                f"{best['params']} | {best['error']:.2e} | {ratio:.2f} |")
        log("")
    log(machine_line())
    if args.json:
        print(json.dumps(out, indent=1, default=float))
    return 0


def _run_peer(lib: str, f_multi: Any, shape: tuple[int, ...], rtol: float, val_multi: Any,
              val_y: Any, seed: int) -> list[Any]:
    """Cores of a peer's TT-cross run to the validation target rtol/2 (ImportError if missing)."""
    import numpy as np

    if lib == "teneva":
        import teneva

        y0 = teneva.rand(list(shape), 1, seed=seed)
        cores = teneva.cross(f_multi, y0, m=20_000_000, nswp=30, dr_min=1, dr_max=2,
                             I_vld=val_multi, y_vld=val_y, e_vld=rtol / 2, info={})
        return [np.asarray(c) for c in cores]
    import tntorch
    import torch

    torch.manual_seed(seed)
    torch.set_num_threads(1)
    domain = [torch.arange(n) for n in shape]

    def fun(x: Any) -> Any:
        return torch.as_tensor(f_multi(x.numpy().astype(np.int64)), dtype=torch.float64)

    t = tntorch.cross(function=fun, domain=domain, function_arg="matrix", eps=rtol / 2,
                      rmax=128, max_iter=30, val_size=10_000, verbose=False,
                      suppress_warnings=True)
    return [c.detach().numpy().astype(np.float64) for c in t.cores]


def _dense_tensor(robot: Any, density: Any, bins: int) -> tuple[Any, int]:
    """Dense tensor of the density: the full grid, or (panda) ``A₃`` over joints 2.. with joint 1
    fixed when the density does not depend on joint 1 (checked on random points).

    Returns the array over bin indices and the number of leading joints it omits (0 or 1)."""
    import numpy as np

    from tango_planner.tt import JointGrid

    g = JointGrid.for_robot(robot, bins, "none")
    rng = np.random.default_rng(5)
    q = g.bins_to_configs(rng.integers(0, bins, (2000, robot.dof)))
    q2 = q.copy()
    q2[:, 0] = g.bins_to_configs(rng.integers(0, bins, (2000, robot.dof)))[:, 0]
    lead = 1 if np.allclose(density(q), density(q2), rtol=1e-9, atol=1e-12) else 0
    if bins**robot.dof <= 2**22:
        lead = 0  # small enough: use the whole grid
    if bins ** (robot.dof - lead) > 2**24:
        raise ValueError("dense tensor too large")
    cells = np.arange(bins ** (robot.dof - lead))
    sub = np.stack(np.unravel_index(cells, (bins,) * (robot.dof - lead)), axis=1)
    b = np.concatenate([np.zeros((sub.shape[0], lead), dtype=np.int64), sub], axis=1)
    vals = np.empty(cells.size)
    for s in range(0, cells.size, 1 << 16):
        vals[s : s + (1 << 16)] = density(g.bins_to_configs(b[s : s + (1 << 16)]))
    return vals.reshape((bins,) * (robot.dof - lead)), lead


def _svd_optimum(dense: Any, lead: int, grid: Any, dof: int, bins: int, target: float,
                 tt_svd: Any) -> dict[str, Any]:
    """Fewest TT-SVD parameters with error ≤ target for ``grid``'s reshape (bisection on rtol)."""
    import numpy as np

    from tango_planner.tt import TensorTrain

    bits = round(math.log2(bins))
    if lead and grid.reshape == "interleaved":
        raise ValueError("interleaved modes mix joint 1 into every level; dense tensor too large")
    if grid.reshape == "none":
        shape = (bins,) * (dof - lead)
        n_lead_modes, lead_size = lead, bins
        arr = dense
    else:
        m = grid.mode_size
        s = round(math.log2(m))
        if 2**s != m or 2**bits != bins:
            raise ValueError("TT-SVD optimum implemented for power-of-two bins and modes")
        n_lead_modes = (lead * bits) // s
        extra_bits = lead * bits - n_lead_modes * s
        arr = np.broadcast_to(dense, (2**extra_bits, *dense.shape)) if extra_bits else dense
        lead_size = m
        if grid.reshape == "interleaved":  # lead == 0 here: permute bits level-major
            nb = (2,) * (dof * bits)
            arr = np.ascontiguousarray(dense.reshape(nb).transpose(
                [j * bits + t for t in range(bits) for j in range(dof)]))
        shape = (m,) * (grid.ndim - n_lead_modes)
        arr = np.asarray(arr).reshape(shape)
    ref = tt_svd(arr, rtol=1e-7)
    norm = float(np.linalg.norm(arr))
    lo, hi = 1e-5, 0.5
    best = None
    for _ in range(18):
        mid = math.sqrt(lo * hi)
        cand = ref.round(mid)
        err = (ref - cand).norm() / norm
        if err <= target:
            best, lo = (cand, err), mid
        else:
            hi = mid
    if best is None:
        raise ValueError("no TT-SVD truncation reaches the target")
    cand, err = best
    cores = [np.ones((1, lead_size, 1))] * n_lead_modes + list(cand.cores)
    full = TensorTrain(cores)
    return {"params": full.n_params, "error": float(err), "max_rank": max(full.ranks)}


def main() -> int:
    parser = argparse.ArgumentParser(prog="python -m tango_planner.bench.tt",
                                     description=DESCRIPTION)
    add_arguments(parser)
    return run(parser.parse_args())


if __name__ == "__main__":
    raise SystemExit(main())
