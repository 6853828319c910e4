"""Interrupted builds, worker pools, temporary files, output paths and option bounds (issue 10).

The subprocess tests start ``tango build planar3`` (a slow certificate, so the region stage runs
for seconds), wait for its worker processes, signal it and check, with bounded waits, that no
worker survives and no temporary file is left.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

from tango_planner.cli import main

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="uses /proc")

SLOW = ["--epsilon", "0.001", "--quiet", "--workers", "2"]
TANGO = [sys.executable, "-c", "from tango_planner.cli import entry; entry()"]


def _children(pid: int) -> set[int]:
    out: set[int] = set()
    try:
        tasks = os.listdir(f"/proc/{pid}/task")
    except OSError:
        return out
    for t in tasks:
        try:
            with open(f"/proc/{pid}/task/{t}/children") as fh:
                out |= {int(x) for x in fh.read().split()}
        except OSError:
            continue
    return out


def _descendants(pid: int) -> set[int]:
    out: set[int] = set()
    todo = [pid]
    while todo:
        for c in _children(todo.pop()):
            if c not in out:
                out.add(c)
                todo.append(c)
    return out


def _alive(pid: int) -> bool:
    """Running (a zombie waiting for its reaper has exited and counts as dead)."""
    try:
        with open(f"/proc/{pid}/stat") as fh:
            state = fh.read().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return False
    return state not in ("Z", "X")


def _wait_gone(pids: set[int], timeout: float = 10.0) -> set[int]:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        left = {p for p in pids if _alive(p)}
        if not left:
            return left
        time.sleep(0.1)
    return {p for p in pids if _alive(p)}


def _communicate(proc: subprocess.Popen[str], timeout: float = 90.0) -> tuple[str, str]:
    """``proc.communicate`` with a bound; a process that does not end in time is sent SIGABRT
    (faulthandler, enabled by :func:`_env`, prints every thread's stack) and the test fails
    with that dump, so a rare hang on a loaded machine can be diagnosed from the CI log."""
    try:
        return proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.send_signal(signal.SIGABRT)
        try:
            _, err = proc.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            _, err = proc.communicate(timeout=30)
        pytest.fail(f"the build did not end within {timeout} s; its threads:\n{err[-6000:]}")


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONFAULTHANDLER"] = "1"  # stacks on SIGABRT (see _communicate)
    src = str(Path(__file__).resolve().parents[1] / "src")
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    env.setdefault("OMP_NUM_THREADS", "1")
    return env


def _start_build(out: Path, extra: list[str] | None = None,
                 n_workers: int = 2) -> tuple[subprocess.Popen[str], set[int]]:
    """Start a build in its own session; return it once its pool workers run (bounded)."""
    proc = subprocess.Popen([*TANGO, "build", "planar3", "-o", str(out), *SLOW, *(extra or [])],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            env=_env(), start_new_session=True)
    deadline = time.monotonic() + 90
    kids: set[int] = set()
    while time.monotonic() < deadline and proc.poll() is None:
        kids = _descendants(proc.pid)
        if len(kids) >= n_workers:
            break
        time.sleep(0.05)
    if proc.poll() is not None or len(kids) < n_workers:
        proc.kill()
        proc.communicate(timeout=30)
        pytest.fail(f"the build did not start {n_workers} workers in time")
    time.sleep(1.5)
    kids |= _descendants(proc.pid)
    assert proc.poll() is None, "the build ended before it could be interrupted"
    return proc, kids


def _temp_files(out: Path) -> list[Path]:
    return sorted(out.parent.glob(f".{out.name}.*.tmp"))


@pytest.mark.parametrize("sig, code, message", [
    (signal.SIGTERM, 143, "tango: terminated\n"),
    (signal.SIGINT, 130, "tango: interrupted\n"),
])
def test_signal_stops_workers_one_line_no_temp(tmp_path, sig, code, message):
    out = tmp_path / "x.tmap"
    proc, kids = _start_build(out)
    if sig == signal.SIGINT:
        os.killpg(proc.pid, sig)  # Ctrl-C reaches the whole process group
    else:
        proc.send_signal(sig)
    _, err = _communicate(proc)
    assert proc.returncode == code
    assert err == message  # exactly one line: no worker traceback
    assert not _wait_gone(kids), "worker processes survived their parent"
    assert not out.exists() and not _temp_files(out)


def test_sigkill_of_parent_kills_workers(tmp_path):
    out = tmp_path / "x.tmap"
    proc, kids = _start_build(out)
    proc.kill()
    _communicate(proc)
    assert not _wait_gone(kids), "worker processes survived a SIGKILL of their parent"


def test_killed_local_worker_fails_cleanly(tmp_path):
    out = tmp_path / "x.tmap"
    proc, kids = _start_build(out)
    os.kill(min(kids), signal.SIGKILL)
    _, err = _communicate(proc)
    assert proc.returncode == 2
    assert err.startswith("tango: ExecutorError: a worker process died") and err.count("\n") == 1
    assert not out.exists() and not _temp_files(out)
    assert not _wait_gone(kids)


def test_stale_temp_files_removed(tmp_path, capsys):
    out = tmp_path / "x.tmap"
    dead = tmp_path / ".x.tmap.999999999.abcdefgh.tmp"   # a writer PID that cannot exist
    old = tmp_path / ".x.tmap.k2j4h5g6.tmp"              # the naming before PIDs were added
    live = tmp_path / f".x.tmap.{os.getpid()}.zzzzzzzz.tmp"  # a live writer: kept
    other = tmp_path / ".x.tmap.other.12.abcdefgh.tmp"   # belongs to 'x.tmap.other'
    for f in (dead, old, live, other):
        f.write_bytes(b"partial")
        os.utime(f, (time.time() - 3600, time.time() - 3600))
    fresh = tmp_path / ".x.tmap.999999998.abcdefgh.tmp"  # too young to judge
    fresh.write_bytes(b"partial")
    capsys.readouterr()
    from tango_planner.cli._common import clean_stale_outputs

    clean_stale_outputs(out)
    err = capsys.readouterr().err
    assert not dead.exists() and not old.exists()
    assert live.exists() and other.exists() and fresh.exists()
    assert err.count("tango: note: removed") == 2 and len(err.splitlines()) == 2


def test_write_interrupted_leaves_no_temp_and_keeps_target(tmp_path, monkeypatch):
    from tango_planner.io.mapfile import read_archive, write_archive

    out = tmp_path / "m.tmap"
    write_archive(out, {"a": 1}, {"x": np.arange(3.0)})
    before = out.read_bytes()

    def boom(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(zipfile.ZipFile, "writestr", boom)
    with pytest.raises(KeyboardInterrupt):
        write_archive(out, {"a": 2}, {"x": np.arange(4.0)})
    monkeypatch.undo()
    assert out.read_bytes() == before and not _temp_files(out)
    assert read_archive(out)[0] == {"a": 1}


def test_symlink_output_target_replaced_link_kept(tmp_path):
    from tango_planner.io.mapfile import read_archive, write_archive

    real = tmp_path / "store" / "m.tmap"
    real.parent.mkdir()
    write_archive(real, {"v": 1}, {"x": np.zeros(2)})
    link = tmp_path / "link.tmap"
    link.symlink_to(real)
    write_archive(link, {"v": 2}, {"x": np.ones(2)})
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert read_archive(real)[0] == {"v": 2}
    assert (real.stat().st_mode & 0o777) == 0o644


# ---------------------------------------------------------------------------------------------
# Output paths checked before any work
# ---------------------------------------------------------------------------------------------

@pytest.fixture
def no_build(monkeypatch):
    """Fail loudly if a build or a plan starts (the checks must come first)."""
    import tango_planner.mapping.build as mb
    import tango_planner.planning.plan as pp

    def fail(*args, **kwargs):
        raise AssertionError("work started before the output path was checked")

    monkeypatch.setattr(mb, "build_map", fail)
    monkeypatch.setattr(pp.PlanningWorkspace, "plan", fail)  # every entry point's query


def _exit_code(argv: list[str]) -> int:
    """main()'s exit code; argparse errors exit through SystemExit."""
    try:
        return main(argv)
    except SystemExit as exc:
        return int(exc.code or 0)


def _one_line_error(capsys, needle: str) -> None:
    err = capsys.readouterr().err
    assert needle in err, err
    assert len(err.strip().splitlines()) == 1


def test_build_output_path_checks(tmp_path, capsys, no_build):
    capsys.readouterr()
    cases = [
        (str(tmp_path / "nonexistent" / "x.tmap"), "does not exist"),
        (str(tmp_path), "is a directory"),
        (str(tmp_path / "x.zip"), "unsupported extension"),
    ]
    existing = tmp_path / "old.tmap"
    existing.write_bytes(b"old map")
    cases.append((str(existing), "already exists; pass --force"))
    dangling = tmp_path / "dangling.tmap"
    dangling.symlink_to(tmp_path / "missing" / "t.tmap")
    cases.append((str(dangling), "dangling symlink"))
    for path, needle in cases:
        assert main(["build", "planar3", "-o", path, "--quiet"]) == 2
        _one_line_error(capsys, needle)
    assert existing.read_bytes() == b"old map"


def test_build_force_replaces_existing(tmp_path, capsys):
    out = tmp_path / "m.tmap"
    out.write_bytes(b"old")
    tiny = ["--bins", "32", "--n-good", "500", "--n-bad", "500", "--n-seeds", "20",
            "--n-obstacles", "300", "--max-regions", "4", "--workers", "1", "--quiet"]
    assert main(["build", "planar3", "-o", str(out), "--force", *tiny]) == 0
    from tango_planner.mapping import load_map

    assert load_map(out).robot.name == "planar3"


def test_plan_output_paths_checked_before_planning(tmp_path, capsys, no_build):
    fake_map = tmp_path / "m.tmap"
    fake_map.write_bytes(b"not read: the outputs are checked first")
    q = ["--start", "0.1,0.2,0.3", "--goal", "0.3,0.2,0.1"]
    capsys.readouterr()
    assert main(["plan", str(fake_map), *q, "--trajectory", str(tmp_path)]) == 2
    _one_line_error(capsys, "is a directory")
    assert main(["plan", str(fake_map), *q, "--plot", str(tmp_path / "t.xyz")]) == 2
    _one_line_error(capsys, "unsupported extension '.xyz'")
    (tmp_path / "t.csv").write_text("x")
    assert main(["plan", str(fake_map), *q, "--trajectory", str(tmp_path / "t.csv")]) == 2
    _one_line_error(capsys, "already exists; pass --force")
    assert main(["plan", str(tmp_path), *q]) == 2
    _one_line_error(capsys, "is a directory, not a map file")
    assert main(["info", str(tmp_path)]) == 2
    _one_line_error(capsys, "is a directory, not a map file")


# ---------------------------------------------------------------------------------------------
# Numeric options: bounded, one clear line, before any work
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("argv, needle", [
    (["--seed", "-5"], "expected an integer in [0, 9223372036854775807], got -5"),
    (["--seed", "x"], "expected an integer in"),
    (["--n-good", "1000000000"], "n_good must be a finite number in [1, 5000000]"),
    (["--gamma", "1e308"], "gamma must be a finite number in [0, 1000]"),
    (["--gamma", "nan"], "gamma must be"),
    (["--epsilon", "1e-12"], "uniform samples per region certificate"),
    (["--sigma", "foo"], "expected 'auto' or a number, got 'foo'"),
    (["--sigma", "-1"], "sigma must be 'auto' or a number in (0, 1000]"),
    (["--workers", "0"], "workers must be"),
    (["--bins", "100000"], "bins must be"),
    (["--tt-max-rank", "100000"], "tt_max_rank must be"),
    (["--scheduler", "tcp://127.0.0.1:1"], "--scheduler needs --executor dask"),
])
def test_build_numeric_bounds(tmp_path, capsys, no_build, argv, needle):
    capsys.readouterr()
    t0 = time.perf_counter()
    assert _exit_code(["build", "planar3", "-o", str(tmp_path / "x.tmap"), *argv]) == 2
    assert time.perf_counter() - t0 < 10
    _one_line_error(capsys, needle)


@pytest.mark.parametrize("argv, needle", [
    (["plan", "m.tmap", "--start", "0", "--goal", "0", "--clearance", "2"],
     "expected a number in [0, 1)"),
    (["density", "planar3", "--q", "0,0,0", "--gamma", "inf"], "expected a number in (0, 1000]"),
    (["density", "planar3", "--q", "0,0,0", "--sigma", "foo"], "expected 'auto' or a number"),
    (["demo", "--seed", "-1"], "expected an integer in [0,"),
])
def test_other_numeric_bounds(capsys, argv, needle):
    capsys.readouterr()
    assert _exit_code(argv) == 2
    _one_line_error(capsys, needle)


def test_gamma_that_underflows_p_is_refused_before_the_tt(tmp_path, capsys):
    capsys.readouterr()
    t0 = time.perf_counter()
    assert main(["build", "planar3", "-o", str(tmp_path / "x.tmap"), "--gamma", "1000",
                 "--quiet"]) == 2
    assert time.perf_counter() - t0 < 20
    _one_line_error(capsys, "underflows")
    assert not (tmp_path / "x.tmap").exists()


@pytest.mark.parametrize("sig, code, line", [(signal.SIGINT, 130, "tango: interrupted\n"),
                                             (signal.SIGTERM, 143, "tango: terminated\n")])
def test_signal_turned_into_another_error_is_still_one_line(monkeypatch, capsys, sig, code,
                                                            line):
    """A C extension interrupted during its import raises ImportError, not KeyboardInterrupt."""
    import tango_planner.cli.robots as robots_cli

    def handler(args):
        try:
            os.kill(os.getpid(), sig)
            time.sleep(5)
        except BaseException:
            raise ImportError("initialization failed") from None
        return 0

    monkeypatch.setattr(robots_cli, "run", handler)
    capsys.readouterr()
    assert main(["robots"]) == code
    assert capsys.readouterr().err == line
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    assert signal.getsignal(signal.SIGTERM) == signal.SIG_DFL


def test_terminated_pool_manager_thread_exception_not_printed(monkeypatch):
    """What a pool's management thread raises while terminate_executor kills its workers is not
    reported (Ctrl-C reaches the whole process group); other threads still report theirs."""
    import threading

    from tango_planner import _parallel

    seen: list[str] = []
    monkeypatch.setattr(threading, "excepthook",
                        lambda args: seen.append(f"{args.thread.name}: {args.exc_value}"))
    monkeypatch.setattr(_parallel, "_previous_hook", None)

    def boom() -> None:
        raise RuntimeError("queue closed under the manager")

    quiet = threading.Thread(target=boom, name="manager-like")
    _parallel._silence(quiet)
    quiet.start()
    quiet.join()
    loud = threading.Thread(target=boom, name="ordinary")
    loud.start()
    loud.join()
    assert seen == ["ordinary: queue closed under the manager"]

    ex = _parallel.local_executor(1)
    manager = ex._executor_manager_thread
    _parallel.terminate_executor(ex)
    assert manager is not None and manager in _parallel._SILENCED
    assert not manager.is_alive()  # joined within the bound


def test_pool_threads_alive_tracks_live_pools():
    """entry() exits with os._exit while a pool's management thread lives (the interpreter's
    exit hook would join it without a bound); the check sees a live pool and a shut one."""
    from tango_planner import _parallel
    from tango_planner.cli import _pool_threads_alive

    before = _pool_threads_alive()  # another test's pool may still be alive
    ex = _parallel.local_executor(1)
    manager = ex._executor_manager_thread
    assert _pool_threads_alive() and manager is not None and manager.is_alive()
    ex.shutdown(wait=True)
    assert not manager.is_alive() and _pool_threads_alive() == before


def test_group_by_size_closes_groups_at_the_target() -> None:
    from tango_planner._parallel import group_by_size
    from tango_planner.errors import ConfigError

    assert group_by_size(list("abcde"), [3, 1, 5, 1, 1], 4) == [["a", "b"], ["c"], ["d", "e"]]
    assert group_by_size([], [], 10) == []
    assert group_by_size([1, 2], [0, 0], 1) == [[1, 2]]
    for bad in ((["a"], [1], 0), (["a", "b"], [1], 3)):
        with pytest.raises(ConfigError, match="group_by_size"):
            group_by_size(*bad)


def _square_after(x: float) -> float:
    time.sleep(x)
    return x * x


def test_map_tasks_in_order_like_executor_map():
    from concurrent.futures import ThreadPoolExecutor

    from tango_planner import _parallel

    xs = [0.2, 0.0, 0.1, 0.05]
    ex = _parallel.local_executor(2)
    try:
        assert list(_parallel.map_tasks(ex, _square_after, xs)) == [x * x for x in xs]
    finally:
        ex.shutdown(wait=True)
    with ThreadPoolExecutor(2) as tp:
        assert list(_parallel.map_tasks(tp, _square_after, xs)) == [x * x for x in xs]


def test_map_tasks_watchdog_raises_when_a_worker_died(monkeypatch):
    """A pool whose management thread never marks it broken (a worker killed half-way through
    a result) must not hang the build: the bounded wait sees the dead worker and raises."""
    from concurrent.futures.process import BrokenProcessPool

    from tango_planner import _parallel

    ex = _parallel.local_executor(1)
    try:
        # the real check sees a real SIGKILL
        proc = next(iter(ex._processes.values()))
        assert not _parallel._worker_died(ex)
        # the watchdog path: a task that would run 30 s, a worker reported dead
        monkeypatch.setattr(_parallel, "_worker_died", lambda executor: True)
        t0 = time.monotonic()
        with pytest.raises(BrokenProcessPool, match="exited while tasks were running"):
            list(_parallel.map_tasks(ex, _square_after, [30.0]))
        assert time.monotonic() - t0 < 5
        monkeypatch.undo()
        os.kill(proc.pid, signal.SIGKILL)
        deadline = time.monotonic() + 10
        while not _parallel._worker_died(ex) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert _parallel._worker_died(ex)
    finally:
        _parallel.terminate_executor(ex)
