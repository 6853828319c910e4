"""Measure the build on the local pool and on Dask (docs/results.md §7).

Usage: python tools/measure_executors.py ROBOT MODE...   (MODE: local-1, local-2, dask-2)

For each mode: one build with seed 0 and the paper's options; prints the stage times, the
number of tasks and the bytes pickled per task for each parallel stage (counted by a wrapping
executor that pickles every task's arguments), the per-task compute time from Dask's task
stream (dask modes), and the round-trip overhead of an empty task on the executor.
"""

from __future__ import annotations

import json
import pickle
import statistics
import sys
import time
from collections import defaultdict
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Executor, Future
from typing import Any


class CountingExecutor(Executor):
    """Delegates to ``inner``; records the pickled size of every task's arguments."""

    def __init__(self, inner: Executor) -> None:
        self.inner = inner
        self.bytes: dict[str, list[int]] = defaultdict(list)
        self._max_workers = getattr(inner, "_max_workers", None) or 2

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> Future[Any]:
        self.bytes[fn.__name__].append(len(pickle.dumps((fn, args, kwargs), protocol=5)))
        return self.inner.submit(fn, *args, **kwargs)

    def map(self, fn: Callable[..., Any], *iterables: Iterable[Any], timeout: float | None = None,
            chunksize: int = 1) -> Iterator[Any]:
        tasks = list(zip(*iterables, strict=True))
        futures = [self.submit(fn, *a) for a in tasks]
        return (f.result(timeout) for f in futures)

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        self.inner.shutdown(wait=wait, cancel_futures=cancel_futures)


def _noop(x: int) -> int:
    return x


def _overhead(ex: Executor, n: int = 200) -> float:
    list(ex.map(_noop, range(10)))  # warm up
    t0 = time.perf_counter()
    list(ex.map(_noop, range(n)))
    return (time.perf_counter() - t0) / n


def main() -> None:
    from tango_planner._parallel import dask_executor, local_executor
    from tango_planner.mapping import BuildOptions, build_map
    from tango_planner.robots import get_robot

    robot = get_robot(sys.argv[1])
    for mode in sys.argv[2:]:
        kind, n = mode.split("-")
        workers = int(n)
        opts = BuildOptions(workers=workers)
        out: dict[str, Any] = {"mode": mode}
        if kind == "local":
            inner = local_executor(workers) if workers > 1 else None
            ex = CountingExecutor(inner) if inner is not None else None
            t0 = time.perf_counter()
            m = build_map(robot, opts, rng=0, executor=ex)
            out["wall_s"] = time.perf_counter() - t0
            if inner is not None:
                out["overhead_per_empty_task_ms"] = 1e3 * _overhead(inner)
                inner.shutdown()
        else:
            import distributed

            with dask_executor(None, workers) as dex:
                client = distributed.get_client()
                ex = CountingExecutor(dex)
                ex._max_workers = workers
                with distributed.get_task_stream(client) as ts:
                    t0 = time.perf_counter()
                    m = build_map(robot, opts, rng=0, executor=ex)
                    out["wall_s"] = time.perf_counter() - t0
                per: dict[str, list[float]] = defaultdict(list)
                for rec in ts.data:
                    name = str(rec["key"]).split("-")[0]
                    for ss in rec["startstops"]:
                        if ss["action"] == "compute":
                            per[name].append(ss["stop"] - ss["start"])
                out["task_compute_s"] = {k: {"n": len(v), "median": statistics.median(v),
                                             "total": sum(v)} for k, v in per.items()}
                out["overhead_per_empty_task_ms"] = 1e3 * _overhead(dex)
        t = dict(m.report.timings_s)
        out["stages_s"] = {k: round(v, 3) for k, v in t.items()}
        if ex is not None:
            out["task_bytes"] = {k: {"n": len(v), "median": statistics.median(v),
                                     "max": max(v)} for k, v in ex.bytes.items()}
        out["n_regions"] = m.graph.n_regions
        print(json.dumps(out, indent=1), flush=True)


if __name__ == "__main__":
    main()
