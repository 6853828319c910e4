"""The executor interface of the build (issue 15): same map bytes inline, on a local pool and on
a Dask LocalCluster (started and stopped here, loopback only); lost workers; Ctrl-C."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from tango_planner._parallel import dask_executor, executor_failure, local_executor
from tango_planner.errors import DependencyMissingError, ExecutorError
from tango_planner.mapping import BuildOptions, build_map
from tango_planner.mapping.cspace_map import save_map
from tango_planner.robots import get_robot

distributed = pytest.importorskip("distributed")

TINY = BuildOptions(bins=32, n_good=3000, n_bad=3000, n_seeds=100, n_obstacles=2000,
                    max_regions=24, workers=2)


def _bytes(m, path: Path) -> bytes:
    save_map(m, path)
    return path.read_bytes()


@pytest.fixture(scope="module")
def cluster():
    """A 2-worker LocalCluster of processes on loopback, closed after the module (bounded)."""
    import logging

    c = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                 host="127.0.0.1", dashboard_address="127.0.0.1:0",
                                 silence_logs=logging.ERROR)
    client = distributed.Client(c, timeout=60)
    try:
        yield client
    finally:
        client.close(timeout=30)
        c.close(timeout=30)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    robot = get_robot("planar3")
    path = tmp_path_factory.mktemp("ref") / "one.tmap"
    from dataclasses import replace

    return _bytes(build_map(robot, replace(TINY, workers=1), rng=3), path)


def test_same_bytes_inline_local_threads_dask(cluster, reference, tmp_path):
    robot = get_robot("planar3")
    local = build_map(robot, TINY, rng=3)  # the build's own pool of 2 processes
    assert _bytes(local, tmp_path / "local.tmap") == reference
    with ThreadPoolExecutor(3) as ex:
        threads = build_map(robot, TINY, rng=3, executor=ex)
    assert _bytes(threads, tmp_path / "threads.tmap") == reference
    dask = build_map(robot, TINY, rng=3, executor=cluster.get_executor())
    assert _bytes(dask, tmp_path / "dask.tmap") == reference
    # the cluster really ran tasks on its two worker processes
    pids = set(cluster.run(os.getpid).values())
    assert len(pids) == 2 and os.getpid() not in pids


def test_dask_worker_killed_mid_build_is_retried(cluster, reference, tmp_path):
    """A worker SIGKILLed while it runs IRIS tasks: Dask reruns its tasks elsewhere; the map
    is the same as without the failure (never partial)."""
    robot = get_robot("planar3")
    killed: list[int] = []
    stop = threading.Event()

    def killer() -> None:
        deadline = time.monotonic() + 60
        while not stop.is_set() and time.monotonic() < deadline:
            busy = {w: ks for w, ks in cluster.processing().items()
                    if any("_run_chunk" in str(k) for k in ks)}
            if busy:
                worker = sorted(busy)[0]
                pid = cluster.run(os.getpid, workers=[worker])[worker]
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)
                return
            time.sleep(0.02)

    t = threading.Thread(target=killer, daemon=True)
    t.start()
    from dataclasses import replace

    try:
        # a slower certificate keeps IRIS tasks running long enough to be caught
        m = build_map(robot, replace(TINY, epsilon=0.004, max_regions=12), rng=3,
                      executor=cluster.get_executor())
    finally:
        stop.set()
        t.join(10)
    assert killed, "no IRIS task was seen running"
    ref = build_map(robot, replace(TINY, epsilon=0.004, max_regions=12, workers=1), rng=3)
    assert _bytes(m, tmp_path / "a.tmap") == _bytes(ref, tmp_path / "b.tmap")
    cluster.wait_for_workers(2, timeout=60)  # the nanny restarted it


def test_lost_worker_errors_are_executor_errors():
    from concurrent.futures.process import BrokenProcessPool

    err = executor_failure(BrokenProcessPool("boom"))
    assert isinstance(err, ExecutorError) and "no map was written" in str(err)
    err = executor_failure(distributed.KilledWorker("task-1", SimpleNamespace(address="tcp://127.0.0.1:1"),
                                                   3))
    assert isinstance(err, ExecutorError) and "Dask" in str(err)
    assert executor_failure(ValueError("x")) is None


def test_local_pool_worker_killed_raises_executor_error():
    """Killing a worker of the build's own pool: ExecutorError, no map returned."""
    robot = get_robot("planar3")
    from dataclasses import replace

    ex = local_executor(2)
    stop = threading.Event()

    def killer() -> None:
        deadline = time.monotonic() + 60
        while not stop.is_set() and time.monotonic() < deadline:
            procs = list((getattr(ex, "_processes", None) or {}).values())
            if procs:
                time.sleep(0.3)
                os.kill(procs[0].pid, signal.SIGKILL)
                return
            time.sleep(0.02)

    t = threading.Thread(target=killer, daemon=True)
    t.start()
    try:
        with pytest.raises(ExecutorError, match="worker process died"):
            build_map(robot, replace(TINY, epsilon=0.002), rng=3, executor=ex)
    finally:
        stop.set()
        t.join(10)
        ex.shutdown(wait=False, cancel_futures=True)


def test_dask_unreachable_scheduler_and_missing_dependency(monkeypatch):
    t0 = time.perf_counter()
    with pytest.raises(ExecutorError, match="cannot connect to the Dask scheduler"):
        with dask_executor("tcp://127.0.0.1:9", 1, timeout_s=2):
            pass
    assert time.perf_counter() - t0 < 30
    monkeypatch.setitem(sys.modules, "distributed", None)
    with pytest.raises(DependencyMissingError, match=r"pip install 'tango-planner\[dask\]'"):
        with dask_executor(None, 1):
            pass


def test_cli_dask_ctrl_c_one_line_no_orphans(tmp_path):
    """``tango build --executor dask`` (its own LocalCluster): Ctrl-C to the process group stops
    the build with one line and leaves no process behind."""
    from test_process_safety import TANGO, _descendants, _env, _wait_gone

    out = tmp_path / "d.tmap"
    proc = subprocess.Popen([*TANGO, "build", "planar3", "-o", str(out), "--epsilon", "0.001",
                             "--quiet", "--executor", "dask", "--workers", "2"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            env=_env(), start_new_session=True)
    deadline = time.monotonic() + 90
    kids: set[int] = set()
    while time.monotonic() < deadline and proc.poll() is None and len(kids) < 2:
        kids = _descendants(proc.pid)
        time.sleep(0.1)
    time.sleep(3.0)  # workers import the robot libraries, then run tasks
    kids |= _descendants(proc.pid)
    assert proc.poll() is None and len(kids) >= 2
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=90)
    assert proc.returncode == 130 and err == "tango: interrupted\n", err
    assert not _wait_gone(kids, timeout=20)
    assert not out.exists() and not list(tmp_path.glob(".d.tmap.*.tmp"))


def test_classification_blocks_do_not_change_results():
    """The draws are classified in fixed blocks whatever the executor."""
    from tango_planner.metrics.density import DensityOptions, make_density
    from tango_planner.metrics.safety import make_safe_set
    from tango_planner.sampling.draws import CLASSIFY_CHUNK, DrawOptions, classify_draws

    robot = get_robot("planar3")
    ss = make_safe_set(make_density(robot, DensityOptions(gamma=1.0)), None, quantile=0.2)
    rng = np.random.default_rng(0)
    good = rng.uniform(robot.lower, robot.upper, size=(CLASSIFY_CHUNK + 100, 3))
    bad = rng.uniform(robot.lower, robot.upper, size=(CLASSIFY_CHUNK, 3))
    opts = DrawOptions(n_good=good.shape[0], n_bad=bad.shape[0], n_seeds=50, n_obstacles=500)
    a = classify_draws(good, bad, ss, opts, rng=1)
    with ThreadPoolExecutor(2) as ex:
        b = classify_draws(good, bad, ss, opts, rng=1, executor=ex)
    np.testing.assert_array_equal(a.seeds, b.seeds)
    np.testing.assert_array_equal(a.obstacle_points, b.obstacle_points)
    rep = ss.classify(np.vstack([good, bad]))
    assert a.n_good_safe == int(rep.safe[: good.shape[0]].sum())


def test_swallowing_tests_in_parallel_give_the_serial_result():
    """A curved cluster that is split many times: the parts of each level run as parallel
    tasks; hulls, point obstacles and statistics equal the inline run, in the same order."""
    from tango_planner.regions.obstacles import ObstacleOptions, make_obstacles

    rng = np.random.default_rng(0)
    t = rng.uniform(0, 2 * np.pi, 3000)
    ring = np.c_[np.cos(t), np.sin(t), 0.05 * rng.standard_normal(3000)]
    ring += 0.02 * rng.standard_normal(ring.shape)
    pts = np.vstack([ring, 3 + 0.1 * rng.standard_normal((500, 3)), rng.uniform(-4, 4, (20, 3))])
    labels = np.r_[np.zeros(3000, int), np.ones(500, int), -np.ones(20, int)]
    safe = rng.uniform(-1.5, 1.5, (4000, 3))
    safe[:, 2] *= 0.02  # safe samples in the ring's plane: its hull swallows them
    opts = ObstacleOptions(safe_weight="balanced")
    a = make_obstacles(pts, labels, safe, opts)
    with ThreadPoolExecutor(3) as ex:
        b = make_obstacles(pts, labels, safe, opts, executor=ex)
    assert a.stats.n_splits > 20 and a.stats.n_demoted_points > 0
    assert len(a.hulls) == len(b.hulls)
    for h1, h2 in zip(a.hulls, b.hulls, strict=True):
        np.testing.assert_array_equal(h1.member_indices, h2.member_indices)
        np.testing.assert_array_equal(h1.vertices, h2.vertices)
    np.testing.assert_array_equal(a.point_indices, b.point_indices)
    assert a.stats.n_safe_swallowed == b.stats.n_safe_swallowed
    assert max(h.safe_fraction for h in a.hulls) <= opts.max_safe_fraction
