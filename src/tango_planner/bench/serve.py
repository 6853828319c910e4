"""``tango bench serve MAP --clients 8 --queries 1000``: a bounded load test of ``tango serve``.

Starts the real server (``tango serve MAP --port 0``) in a subprocess on loopback, sends
``--queries`` ``POST /plan`` requests (seeded random safe pairs, the paper's distance rule) from
``--clients`` concurrent HTTP clients (httpx, one keep-alive connection each), and reports HTTP
errors, planning statuses, client-side latency (p50/p90/p99/max), throughput, and the server's
resident memory (``VmRSS``) after one warm-up request and after the load. The server is stopped
with SIGTERM at the end (its exit code is reported). Bounded: each request times out after
``--request-timeout`` s and no request is started after ``--time-limit`` s.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
from typing import Any

import numpy as np

DESCRIPTION = "load test of 'tango serve' on loopback: errors, p50/p99 latency, throughput, RSS"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("map", help="map file")
    p.add_argument("--clients", type=int, default=8, help="concurrent HTTP clients (default 8)")
    p.add_argument("--queries", type=int, default=1000, help="requests in total (default 1000)")
    p.add_argument("--seed", type=int, default=0, help="seed of the random pairs (default 0)")
    p.add_argument("--threads", type=int, default=None,
                   help="server threadpool size (default: the server's own)")
    p.add_argument("--no-samples", action="store_true",
                   help="ask for results without the trajectory samples (smaller responses)")
    p.add_argument("--request-timeout", type=float, default=60.0,
                   help="seconds per request (default 60)")
    p.add_argument("--time-limit", type=float, default=900.0,
                   help="no new request after this many seconds (default 900)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")


def _rss_mib(pid: int) -> float:
    """Resident set size of process ``pid`` in MiB (Linux ``/proc``), NaN if unknown."""
    try:
        with open(f"/proc/{pid}/status") as fh:
            for line in fh:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return float("nan")


def _start(map_path: str, threads: int | None) -> tuple[subprocess.Popen[str], str]:
    from tango_planner.errors import InputError

    cmd = [sys.executable, "-m", "tango_planner.cli", "serve", map_path, "--port", "0"]
    if threads is not None:
        cmd += ["--threads", str(threads)]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    assert proc.stderr is not None
    deadline = time.monotonic() + 120
    lines = []
    while time.monotonic() < deadline:
        line = proc.stderr.readline()
        lines.append(line)
        m = re.search(r"listening on (http://127\.0\.0\.1:\d+)", line)
        if m:
            # keep draining stderr so the server never blocks on a full pipe
            threading.Thread(target=proc.stderr.read, daemon=True).start()
            return proc, m.group(1)
        if not line and proc.poll() is not None:
            break
    proc.kill()
    raise InputError("the server did not start: " + "".join(lines).strip()[-300:])


def run(args: argparse.Namespace) -> int:
    import httpx

    from tango_planner._format import format_table
    from tango_planner.errors import InputError
    from tango_planner.mapping import load_map
    from tango_planner.studies.machine import machine_info, machine_line
    from tango_planner.studies.pairs import random_pairs

    if args.clients < 1 or args.queries < 1:
        raise InputError("--clients and --queries must be >= 1")
    if not (args.request_timeout > 0 and args.time_limit > 0):
        raise InputError("--request-timeout and --time-limit must be > 0")
    m = load_map(args.map)
    pairs = random_pairs(m.safe_set, args.queries, rng=args.seed)
    bodies = [json.dumps({"id": i, "start": s.tolist(), "goal": g.tolist()})
              for i, (s, g) in enumerate(pairs)]
    params = {"trajectory_samples": "false"} if args.no_samples else {}
    proc, url = _start(args.map, args.threads)
    try:
        with httpx.Client(base_url=url, timeout=args.request_timeout) as c:
            c.get("/health").raise_for_status()
            c.post("/plan", content=bodies[0], params=params,
                   headers={"content-type": "application/json"}).raise_for_status()
        rss_before = _rss_mib(proc.pid)
        latencies = np.full(args.queries, np.nan)
        server_ms = np.full(args.queries, np.nan)
        codes = np.zeros(args.queries, dtype=np.int64)
        statuses: list[str | None] = [None] * args.queries
        fallbacks = np.zeros(args.queries, dtype=bool)
        errors: list[str] = []
        next_i = iter(range(args.queries))
        lock = threading.Lock()
        n_done = [0]
        marks = {int(np.ceil(f * args.queries)): f for f in (0.25, 0.5, 0.75)}
        rss_marks: dict[str, float] = {}
        t_start = time.perf_counter()

        def client() -> None:
            with httpx.Client(base_url=url, timeout=args.request_timeout) as c:
                while True:
                    with lock:
                        i = next(next_i, None)
                    if i is None or time.perf_counter() - t_start > args.time_limit:
                        return
                    t0 = time.perf_counter()
                    try:
                        r = c.post("/plan", content=bodies[i], params=params,
                                   headers={"content-type": "application/json"})
                        latencies[i] = time.perf_counter() - t0
                        codes[i] = r.status_code
                        if r.status_code == 200:
                            body = r.json()
                            statuses[i] = body["status"]
                            fallbacks[i] = body.get("fallback") is not None
                            server_ms[i] = 1e3 * float(body["plan_time_s"])
                        else:
                            with lock:
                                errors.append(f"{r.status_code}: {r.text[:200]}")
                    except httpx.HTTPError as exc:
                        with lock:
                            errors.append(f"{type(exc).__name__}: {exc}")
                    with lock:
                        n_done[0] += 1
                        if n_done[0] in marks:
                            rss_marks[f"{marks[n_done[0]]:.0%}"] = _rss_mib(proc.pid)

        workers = [threading.Thread(target=client) for _ in range(args.clients)]
        for w in workers:
            w.start()
        for w in workers:
            w.join()
        wall = time.perf_counter() - t_start
        rss_after = _rss_mib(proc.pid)
    finally:
        proc.send_signal(signal.SIGTERM)
        try:
            server_exit = proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            server_exit = -9
    done = np.isfinite(latencies)
    lat_ms = 1e3 * latencies[done]
    st_counts: dict[str, int] = {}
    for st in statuses:
        if st is not None:
            st_counts[st] = st_counts.get(st, 0) + 1

    def q(a: np.ndarray, p: float) -> float:
        return float(np.quantile(a, p)) if a.size else float("nan")

    summary: dict[str, Any] = {
        "map": args.map, "robot": m.robot.name, "n_regions": m.graph.n_regions,
        "clients": args.clients, "queries": args.queries, "sent": int(done.sum()),
        "http_errors": len(errors),
        "statuses": st_counts, "fallbacks": int(fallbacks.sum()),
        "latency_ms": {"p50": q(lat_ms, 0.5), "p90": q(lat_ms, 0.9), "p99": q(lat_ms, 0.99),
                       "max": float(lat_ms.max()) if lat_ms.size else float("nan")},
        "server_plan_ms_median": float(np.nanmedian(server_ms)) if np.any(
            np.isfinite(server_ms)) else float("nan"),
        "throughput_qps": float(done.sum() / wall) if wall > 0 else float("nan"),
        "wall_s": wall, "rss_mib_before": rss_before, "rss_mib_after": rss_after,
        "rss_mib_during": rss_marks, "load_average_1min": os.getloadavg()[0],
        "server_exit_code": server_exit, "errors": errors[:5],
        "trajectory_samples": not args.no_samples, "machine": machine_info(),
    }
    if args.json:
        print(json.dumps(summary, indent=1, default=float))
    else:
        lat = summary["latency_ms"]
        solved = st_counts.get("solved", 0)
        print(f"tango bench serve {args.map} --clients {args.clients} --queries {args.queries}"
              f" --seed {args.seed}{' --no-samples' if args.no_samples else ''}  "
              f"({m.robot.name}: {m.graph.n_regions} regions)")
        print(format_table(["metric", "value"], [
            ["requests sent / HTTP errors", f"{summary['sent']} / {summary['http_errors']}"],
            ["solved (of which by the fallback)",
             f"{solved / max(summary['sent'], 1):.1%} ({summary['fallbacks']}); {st_counts}"],
            ["latency ms p50 / p90 / p99 / max",
             " / ".join(f"{lat[k]:.1f}" for k in ("p50", "p90", "p99", "max"))],
            ["server plan_time_s median [ms]", f"{summary['server_plan_ms_median']:.1f}"],
            ["throughput [queries/s]", f"{summary['throughput_qps']:.1f}"],
            ["server RSS before / at 25-50-75 % / after [MiB]",
             f"{rss_before:.1f} / " + " - ".join(f"{v:.1f}" for v in rss_marks.values())
             + f" / {rss_after:.1f}"],
            ["server exit code after SIGTERM", str(server_exit)],
        ]))
        for e in errors[:5]:
            print(f"error: {e}")
        print(machine_line() + f"; load average {summary['load_average_1min']:.1f} "
              "(other processes share the cores)")
    return 0 if summary["http_errors"] == 0 and summary["sent"] == args.queries else 1


if __name__ == "__main__":  # pragma: no cover
    parser = argparse.ArgumentParser(prog="python -m tango_planner.bench.serve")
    add_arguments(parser)
    raise SystemExit(run(parser.parse_args()))
