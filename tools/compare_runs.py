"""Compare two runs of the baseline commands (``before`` and ``after`` directories).

Each directory holds what ``tools/baseline_run.sh`` writes: ``planar3.tmap`` / ``panda4.tmap``
(built with ``--seed 0``), ``query_<robot>.json`` (``tango bench query MAP --pairs 100 --json``),
``plan_<robot>.json`` (``tango bench plan MAP --pairs 30 --planners tango --json --quiet``) and
``batch_<robot>.jsonl`` (``tango plan MAP --queries pairs_<robot>.jsonl``, the CLI's defaults).

Checked, per robot:

* the maps hold the same regions: region count, stacked ``A`` and ``b`` per region and seeds
  (relative difference ≤ ``--rtol``, default 1e-12), edge count and edge list; the edge
  centres and radii are reported too;
* ``bench query``: same success, status, repairs and attachments per pair, costs and the
  exhaustive baseline's costs within ``--cost-atol`` (1e-9);
* ``bench plan``: the same per pair, path lengths and PDF scores within ``--cost-atol``;
* the CLI batch (when both runs have it): per line the same status, fallback and attachments,
  cost, path length, PDF score and trajectory duration within ``--cost-atol``, waypoints within
  ``--rtol`` relative to their magnitude.

The map files are read directly (zip + ``.npy``, no pickle) so that both format versions can be
compared: a version-1 file stores the seeds as ``seeds``, a version-2 file as ``region_seed``.

Usage::

    python tools/compare_runs.py /work/baseline /tmp/after [--robots planar3 panda4]

Exit status 0 when everything matches, 1 otherwise.
"""

from __future__ import annotations

import argparse
import io
import json
import sys
import zipfile
from pathlib import Path
from typing import Any

import numpy as np


def read_map(path: Path) -> tuple[int, dict[str, np.ndarray]]:
    """Format version and arrays of a map file (any version)."""
    with zipfile.ZipFile(path) as zf:
        manifest = json.loads(zf.read("manifest.json"))
        arrays = {name: np.load(io.BytesIO(zf.read(info["file"])), allow_pickle=False)
                  for name, info in manifest["arrays"].items()}
    return int(manifest["version"]), arrays


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    if a.shape != b.shape:
        return float("inf")
    if a.size == 0:
        return 0.0
    scale = max(float(np.max(np.abs(a))), float(np.max(np.abs(b))), 1e-300)
    return float(np.max(np.abs(a - b))) / scale


def compare_maps(before: Path, after: Path, rtol: float) -> tuple[bool, list[str]]:
    vb, A = read_map(before)
    va, B = read_map(after)
    seeds_a = A["seeds"] if "seeds" in A else A["region_seed"]
    seeds_b = B["seeds"] if "seeds" in B else B["region_seed"]
    nb, na = len(A["region_offsets"]) - 1, len(B["region_offsets"]) - 1
    lines = [f"  map format version {vb} -> {va}",
             f"  regions {nb} -> {na}, edges {A['edges'].shape[0]} -> {B['edges'].shape[0]}"]
    ok = nb == na and A["edges"].shape == B["edges"].shape
    if ok:
        worst_A = worst_b = 0.0
        for i in range(nb):
            sa, ea = A["region_offsets"][i], A["region_offsets"][i + 1]
            sb, eb = B["region_offsets"][i], B["region_offsets"][i + 1]
            worst_A = max(worst_A, _rel(A["region_A"][sa:ea], B["region_A"][sb:eb]))
            worst_b = max(worst_b, _rel(A["region_b"][sa:ea], B["region_b"][sb:eb]))
        worst_seed = _rel(seeds_a, seeds_b)
        same_edges = bool(np.array_equal(A["edges"], B["edges"]))
        d_c = _rel(A["edge_centers"], B["edge_centers"])
        d_r = _rel(A["edge_radii"], B["edge_radii"])
        lines += [f"  max rel. diff: A {worst_A:.3g}, b {worst_b:.3g}, seeds {worst_seed:.3g}, "
                  f"edge centres {d_c:.3g}, edge radii {d_r:.3g}; edge lists identical: "
                  f"{same_edges}"]
        ok = max(worst_A, worst_b, worst_seed) <= rtol and same_edges
    return ok, lines


def _pairs(kind: str, data: dict[str, Any]) -> list[dict[str, Any]]:
    if kind == "query":
        return [{"success": r["success"], "status": r["status"], "value": r["cost"],
                 "other": r.get("exhaustive_cost", 0.0), "repairs": r["n_repairs"],
                 "attached": r["attached"]} for r in data["rows"]]
    out = []
    for p in data["pairs"]:
        t = p["planners"]["tango"]
        out.append({"success": t["success"], "status": t["status"],
                    "value": t["path_length"], "other": t["pdf_score"] or 0.0,
                    "repairs": t["info"].get("n_repairs", 0),
                    "attached": t["info"].get("attached", {})})
    return out


def compare_bench(kind: str, before: Path, after: Path, atol: float
                  ) -> tuple[bool, list[str]]:
    a = _pairs(kind, json.loads(before.read_text()))
    b = _pairs(kind, json.loads(after.read_text()))
    what, other = ("cost", "exhaustive cost") if kind == "query" else ("path length", "PDF score")
    if len(a) != len(b):
        return False, [f"  bench {kind}: {len(a)} vs {len(b)} pairs"]
    n_succ = (sum(r["success"] for r in a), sum(r["success"] for r in b))
    same_status = all(x["status"] == y["status"] and x["success"] == y["success"]
                      for x, y in zip(a, b, strict=True))
    diffs = [abs(x["value"] - y["value"]) for x, y in zip(a, b, strict=True)
             if x["success"] and y["success"]]
    worst = max(diffs) if diffs else 0.0
    worst_other = max((abs(x["other"] - y["other"]) for x, y in zip(a, b, strict=True)
                       if x["success"] and y["success"]), default=0.0)
    same_path = all(x["repairs"] == y["repairs"] and x["attached"] == y["attached"]
                    for x, y in zip(a, b, strict=True))
    grown = sum(v != "region" for r in a for v in r["attached"].values())
    ok = same_status and same_path and max(worst, worst_other) <= atol
    return ok, [f"  bench {kind}: {len(a)} pairs, successes {n_succ[0]} -> {n_succ[1]}, "
                f"statuses identical: {same_status}, max |Δ {what}| = {worst:.3g}, "
                f"max |Δ {other}| = {worst_other:.3g} (tolerance {atol:g}); repairs "
                f"({sum(r['repairs'] for r in a)}) and "
                f"attachments ({grown} endpoints not in a map region) identical: {same_path}"]


def compare_batch(before: Path, after: Path, rtol: float, atol: float
                  ) -> tuple[bool, list[str]]:
    a = [json.loads(x) for x in before.read_text().splitlines() if x.strip()]
    b = [json.loads(x) for x in after.read_text().splitlines() if x.strip()]
    if len(a) != len(b):
        return False, [f"  batch: {len(a)} vs {len(b)} lines"]
    bad: list[str] = []
    worst = 0.0
    for x, y in zip(a, b, strict=True):
        for key in ("status", "fallback", "attached", "n_waypoints"):
            if x.get(key) != y.get(key):
                bad.append(f"line {x.get('line')}: {key} {x.get(key)!r} -> {y.get(key)!r}")
        for key in ("cost", "path_length", "pdf_score"):
            u, v = x.get(key), y.get(key)
            if (u is None) != (v is None) or (u is not None and abs(u - v) > atol):
                bad.append(f"line {x.get('line')}: {key} {u!r} -> {v!r}")
        tu, tv = x.get("trajectory") or {}, y.get("trajectory") or {}
        du, dv = tu.get("duration_s"), tv.get("duration_s")
        if (du is None) != (dv is None) or (du is not None and abs(du - dv) > atol):
            bad.append(f"line {x.get('line')}: duration {du!r} -> {dv!r}")
        wa, wb = np.asarray(x.get("waypoints") or []), np.asarray(y.get("waypoints") or [])
        worst = max(worst, _rel(wa, wb))
    ok = not bad and worst <= rtol
    lines = [f"  batch: {len(a)} lines, solved {sum(r['success'] for r in a)} -> "
             f"{sum(r['success'] for r in b)}, max rel. waypoint diff {worst:.3g}, "
             f"{len(bad)} field differences"] + [f"    {m}" for m in bad[:10]]
    return ok, lines


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("before", type=Path)
    p.add_argument("after", type=Path)
    p.add_argument("--robots", nargs="+", default=["planar3", "panda4"])
    p.add_argument("--rtol", type=float, default=1e-12)
    p.add_argument("--cost-atol", type=float, default=1e-9)
    args = p.parse_args(argv)
    all_ok = True
    for robot in args.robots:
        print(f"{robot}:")
        checks = [compare_maps(args.before / f"{robot}.tmap", args.after / f"{robot}.tmap",
                               args.rtol)]
        for kind in ("query", "plan"):
            checks.append(compare_bench(kind, args.before / f"{kind}_{robot}.json",
                                        args.after / f"{kind}_{robot}.json", args.cost_atol))
        if (args.before / f"batch_{robot}.jsonl").exists() and \
                (args.after / f"batch_{robot}.jsonl").exists():
            checks.append(compare_batch(args.before / f"batch_{robot}.jsonl",
                                        args.after / f"batch_{robot}.jsonl", args.rtol,
                                        args.cost_atol))
        for ok, lines in checks:
            print("\n".join(lines) + ("" if ok else "   <-- MISMATCH"))
            all_ok &= ok
    print("all identical" if all_ok else "DIFFERENCES FOUND")
    return 0 if all_ok else 1


if __name__ == "__main__":
    sys.exit(main())
