"""Executors for the stages that parallelise: local worker pools that die with their parent, a
Dask executor, and the shared-context wrapper that ships large read-only data once per worker.

The build stages take any :class:`concurrent.futures.Executor` (``map`` and ``submit``); this
module only makes the two executors the CLI offers:

* :func:`local_executor` — a :class:`~concurrent.futures.ProcessPoolExecutor` whose workers
  ignore SIGINT (Ctrl-C reaches the whole process group; only the parent reports it), reset
  SIGTERM to its default action, ask the kernel to SIGKILL them when the parent dies
  (``prctl(PR_SET_PDEATHSIG)``, Linux) and, as a portable fallback, watch their parent PID and
  exit when it changes. So no worker outlives its parent, even after a SIGKILL of the parent.
* :func:`dask_executor` — ``distributed.Client(...).get_executor()`` on an existing scheduler, or
  on a :class:`distributed.LocalCluster` started (and stopped) for the build. Dask retries the
  tasks of a worker that dies (up to ``distributed.scheduler.allowed-failures`` times, then
  ``KilledWorker``); :func:`executor_failure` turns that, and a broken local pool, into one
  :class:`~tango_planner.errors.ExecutorError`.

Results never depend on the executor: every stage splits its work into tasks whose composition
is fixed by the data (not by the worker count) and collects them in submission order.
"""

from __future__ import annotations

import os
import pickle
import re
import signal
import sys
import threading
import time
import weakref
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any, TypeGuard, TypeVar

from tango_planner.errors import ConfigError, DependencyMissingError, ExecutorError

if TYPE_CHECKING:  # concurrent.futures.process imports multiprocessing: only a build needs it
    from concurrent.futures import Executor, ProcessPoolExecutor

__all__ = [
    "PARENT_POLL_S",
    "SharedPayload",
    "dask_executor",
    "executor_failure",
    "group_by_size",
    "local_executor",
    "map_tasks",
    "needs_pickling",
    "owned",
    "terminate_executor",
]

T = TypeVar("T")
#: Seconds between two parent-PID checks of a local worker (fallback where prctl is missing).
PARENT_POLL_S = 0.5
#: Seconds to wait for terminated local workers to exit before giving up on them.
_JOIN_TIMEOUT_S = 5.0
_PR_SET_PDEATHSIG = 1


def _loaded(module: str, name: str) -> Any:
    """``module.name`` if ``module`` was imported, else None: an object of a class of a module
    nobody imported cannot exist, so the isinstance checks below need not import it."""
    mod = sys.modules.get(module)
    return None if mod is None else getattr(mod, name, None)


def _is_process_pool(executor: object) -> TypeGuard[ProcessPoolExecutor]:
    pool = _loaded("concurrent.futures.process", "ProcessPoolExecutor")
    return pool is not None and isinstance(executor, pool)


def group_by_size(items: Sequence[T], sizes: Sequence[int], target: int) -> list[list[T]]:
    """Consecutive items in groups of about ``target`` total size (tasks for an executor).

    A group is closed once its size reaches ``target``; the grouping depends only on the sizes,
    never on the executor, so results assembled in item order do not depend on it.

    Parameters
    ----------
    items : sequence
    sizes : sequence of int
        Size of each item (same length as ``items``).
    target : int
        Size at which a group is closed (≥ 1).

    Returns
    -------
    list of list
        Non-empty groups, in item order (none for no items).

    Raises
    ------
    ConfigError
        ``target < 1`` or ``sizes`` of another length than ``items``.
    """
    if target < 1 or len(sizes) != len(items):
        raise ConfigError(f"group_by_size: target must be >= 1 and one size per item, got "
                          f"target {target}, {len(sizes)} sizes for {len(items)} items")
    groups: list[list[T]] = [[]]
    size = 0
    for item, n in zip(items, sizes, strict=True):
        if size >= target:
            groups.append([])
            size = 0
        groups[-1].append(item)
        size += int(n)
    return [g for g in groups if g]


def _set_parent_death_signal() -> bool:
    """Ask the kernel to SIGKILL this process when its parent dies (Linux only)."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        return int(libc.prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)) == 0
    except (OSError, AttributeError):  # pragma: no cover - no libc prctl
        return False


def _watch_parent(parent_pid: int) -> None:
    while True:
        if os.getppid() != parent_pid:
            os._exit(1)
        time.sleep(PARENT_POLL_S)


def _worker_init(parent_pid: int) -> None:
    """Initializer of every local worker (see the module docstring)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if hasattr(signal, "pthread_sigmask"):  # forked while the parent blocked them
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT, signal.SIGTERM})
    _set_parent_death_signal()
    if os.getppid() != parent_pid:  # the parent died before prctl took effect
        os._exit(1)
    threading.Thread(target=_watch_parent, args=(parent_pid,), name="tango-parent-watch",
                     daemon=True).start()


def local_executor(n_workers: int) -> ProcessPoolExecutor:
    """A process pool of ``n_workers`` workers that die with this process and ignore Ctrl-C.

    Uses the ``fork`` start method on Linux (workers inherit the imported robot libraries
    instead of importing them again; the robots are not used by any thread at fork time) and
    the platform default elsewhere.

    Parameters
    ----------
    n_workers : int
        ≥ 1.

    Returns
    -------
    ProcessPoolExecutor

    Raises
    ------
    ConfigError
        ``n_workers < 1``.
    """
    if n_workers < 1:
        raise ConfigError(f"workers must be >= 1, got {n_workers}")
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    ctx = mp.get_context("fork") if sys.platform.startswith("linux") else mp.get_context()
    ex = ProcessPoolExecutor(max_workers=n_workers, mp_context=ctx, initializer=_worker_init,
                             initargs=(os.getpid(),))
    # start the workers now (with fork, the first task starts all of them) while Ctrl-C and
    # SIGTERM are blocked, so none arrives between fork and the initializer; a signal that came
    # meanwhile is delivered here when the block ends
    try:
        with _signals_blocked():
            ex.submit(_ready).result()
    except BaseException:
        terminate_executor(ex)
        raise
    return ex


def _ready() -> bool:
    return True


#: Pool-management threads of executors being torn down: an exception they raise while their
#: workers are killed (a closed queue, a broken pipe) is expected and not printed.
_SILENCED: weakref.WeakSet[threading.Thread] = weakref.WeakSet()
_HOOK_LOCK = threading.Lock()
_previous_hook: Any = None


def _excepthook(args: threading.ExceptHookArgs) -> None:
    if args.thread is not None and args.thread in _SILENCED:
        return
    _previous_hook(args)


def _silence(thread: threading.Thread | None) -> None:
    """Do not print what ``thread`` raises from now on (installs the filter hook once)."""
    global _previous_hook
    if thread is None:
        return
    with _HOOK_LOCK:
        if threading.excepthook is not _excepthook:
            _previous_hook = threading.excepthook
            threading.excepthook = _excepthook
        _SILENCED.add(thread)


def terminate_executor(executor: Executor | None) -> None:
    """Stop an executor now: cancel queued tasks and kill local workers (bounded wait).

    Used on Ctrl-C, SIGTERM and errors; a normal end calls ``executor.shutdown()`` instead.
    The pool's management thread may raise while its workers are killed under it (Ctrl-C reaches
    the whole process group); that exception is not printed, since the caller reports the
    interruption itself.
    """
    if executor is None:
        return
    if _is_process_pool(executor):
        manager = getattr(executor, "_executor_manager_thread", None)
        _silence(manager)
        procs = list((getattr(executor, "_processes", None) or {}).values())
        for p in procs:
            if p.is_alive():
                p.terminate()
        executor.shutdown(wait=False, cancel_futures=True)
        deadline = time.monotonic() + _JOIN_TIMEOUT_S
        for p in procs:
            p.join(max(0.0, deadline - time.monotonic()))
            if p.is_alive():  # pragma: no cover - SIGTERM ignored
                p.kill()
                p.join(1.0)
        if manager is not None and manager is not threading.current_thread():
            manager.join(max(0.0, deadline - time.monotonic()))
    else:
        executor.shutdown(wait=False, cancel_futures=True)


def _worker_died(executor: ProcessPoolExecutor) -> bool:
    """Whether a worker process of ``executor`` has exited (a pool's workers live until its
    shutdown, so an exit while tasks are pending means it was killed or crashed)."""
    procs = getattr(executor, "_processes", None) or {}
    try:
        return any(p.exitcode is not None for p in list(procs.values()))
    except RuntimeError:  # the management thread changed the dict meanwhile: look next time
        return False


def map_tasks(executor: Executor, fn: Any, *iterables: Sequence[Any]) -> Iterator[Any]:
    """``executor.map(fn, *iterables)``: results in order, with a watchdog for local pools.

    A :class:`~concurrent.futures.ProcessPoolExecutor` can hang for good when a worker is
    killed at the wrong moment: while holding the call queue's lock, or half-way through
    writing a result (the pool's management thread then waits on the rest of that message and
    never marks the pool broken; seen once in the test suite, a killed worker at load 14). So
    every wait for a local pool's result is bounded by :data:`PARENT_POLL_S`, after which the
    workers' exit codes are checked; a dead worker raises
    :class:`~concurrent.futures.process.BrokenProcessPool` (→ :class:`ExecutorError` via
    :func:`executor_failure`). Other executors (Dask, threads) are their own ``map``.

    Parameters
    ----------
    executor : Executor
    fn : callable
    *iterables : sequence
        Argument sequences of equal length.

    Yields
    ------
    object
        ``fn(*args)`` for each argument tuple, in order.

    Raises
    ------
    BrokenProcessPool
        A local worker died while tasks were pending.
    """
    if not _is_process_pool(executor):
        yield from executor.map(fn, *iterables)
        return
    from concurrent.futures.process import BrokenProcessPool
    futures = [executor.submit(fn, *args) for args in zip(*iterables, strict=True)]
    try:
        for fut in futures:
            while True:
                try:
                    res = fut.result(timeout=PARENT_POLL_S)
                except TimeoutError:
                    if _worker_died(executor):
                        raise BrokenProcessPool(
                            "a worker process exited while tasks were running (killed?)"
                        ) from None
                    continue
                break
            yield res
    finally:
        for fut in futures:
            fut.cancel()


@contextmanager
def owned(executor: Executor | None) -> Iterator[Executor | None]:
    """Context manager: shut ``executor`` down normally, or terminate it on any exception."""
    try:
        yield executor
    except BaseException:
        terminate_executor(executor)
        raise
    if executor is not None:
        executor.shutdown(wait=True)


def needs_pickling(executor: Executor | None) -> bool:
    """Whether tasks sent to ``executor`` are pickled (anything but inline or threads)."""
    threads = _loaded("concurrent.futures.thread", "ThreadPoolExecutor")
    return executor is not None and not (threads is not None and isinstance(executor, threads))


def executor_failure(exc: BaseException) -> ExecutorError | None:
    """The :class:`ExecutorError` for a lost worker or cluster, or None for other errors."""
    broken = _loaded("concurrent.futures.process", "BrokenProcessPool")
    if broken is not None and isinstance(exc, broken):
        return ExecutorError(f"a worker process died during the build ({exc}); the build was "
                             "stopped and no map was written; hint: check memory (the kernel's "
                             "OOM killer) or run with --workers 1")
    name = type(exc).__name__
    if name == "KilledWorker":
        return ExecutorError(f"Dask workers died while running a build task ({exc}); the "
                             "build was stopped after Dask's retries and no map was written")
    if name in ("CommClosedError", "FutureCancelledError") or (
            name == "CancelledError" and type(exc).__module__.startswith("distributed")):
        return ExecutorError(f"lost the Dask cluster during the build ({name}: {exc}); no map "
                             "was written")
    return None


def _import_distributed() -> Any:
    try:
        import distributed
    except ImportError:
        raise DependencyMissingError(
            "--executor dask needs dask.distributed; install it with "
            "pip install 'tango-planner[dask]' (dask==2026.8.0 distributed==2026.8.0)") from None
    return distributed


#: Seconds a scheduler address may take to connect and greet before it is refused (a Dask
#: scheduler greets as it accepts, in well under a millisecond on a LAN).
PROBE_TIMEOUT_S = 1.0
#: Largest first message accepted from a scheduler's greeting (its handshake is ~1 kB).
_MAX_GREETING = 64 * 1024**2
_ADDRESS_RE = re.compile(r"(?:tcp://)?(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.-]+):([0-9]{1,5})")


def check_scheduler(scheduler: str, *, timeout_s: float = PROBE_TIMEOUT_S) -> str:
    """The ``tcp://host:port`` address of a Dask scheduler, checked to answer like one.

    A scheduler file (``*.json``) must exist and name an ``address``. The address must be
    ``tcp://host:port`` (or ``host:port``); something must accept a connection there within
    ``timeout_s`` and send a Dask greeting (a Dask comm sends its handshake on connecting: a
    message whose 8-byte little-endian length prefix is plausible). A closed port, a silent
    server or another protocol fail here, in bounded time, instead of hanging in the client.

    Raises
    ------
    ConfigError
        Not an address, or a scheduler file that is missing, unreadable or without ``address``.
    ExecutorError
        Nothing accepts connections there, or what does is not a Dask scheduler.
    """
    if scheduler.endswith(".json"):
        import json

        try:
            with open(scheduler, encoding="utf-8") as fh:
                info = json.load(fh)
        except (OSError, UnicodeDecodeError, ValueError) as exc:
            raise ConfigError(f"cannot read the Dask scheduler file {scheduler!r}: "
                              f"{getattr(exc, 'strerror', None) or exc}") from None
        address = info.get("address") if isinstance(info, dict) else None
        if not isinstance(address, str):
            raise ConfigError(f"Dask scheduler file {scheduler!r} has no 'address'")
    else:
        address = scheduler
    m = _ADDRESS_RE.fullmatch(address.strip())
    if m is None or not 0 < int(m.group(2)) < 65536:
        raise ConfigError(f"--scheduler {address!r:.80} is not a Dask scheduler address; "
                          "expected tcp://host:port (e.g. tcp://127.0.0.1:8786) or a "
                          "scheduler file ending in .json")
    host, port = m.group(1).strip("[]"), int(m.group(2))
    _probe_greeting(host, port, address, timeout_s)
    return f"tcp://{m.group(1)}:{port}"


def _probe_greeting(host: str, port: int, address: str, timeout_s: float) -> None:
    """Connect and read the first 8 bytes a Dask comm sends (see :func:`check_scheduler`)."""
    import socket
    import struct

    try:
        with socket.create_connection((host, port), timeout=timeout_s) as sock:
            sock.settimeout(timeout_s)
            head = b""
            while len(head) < 8:
                chunk = sock.recv(8 - len(head))
                if not chunk:
                    break
                head += chunk
    except TimeoutError:
        raise ExecutorError(f"the Dask scheduler {address!r} did not answer within "
                            f"{timeout_s:g} s (not a Dask scheduler, or unreachable)") from None
    except OSError as exc:
        raise ExecutorError(f"cannot connect to the Dask scheduler {address!r}: "
                            f"{exc.strerror or exc}") from None
    size = struct.unpack("<Q", head)[0] if len(head) == 8 else 0
    if not 0 < size <= _MAX_GREETING:
        raise ExecutorError(f"{address!r} is not a Dask scheduler (it does not greet like one)")


@contextmanager
def dask_executor(scheduler: str | None, n_workers: int, *,
                  timeout_s: float = 30.0) -> Iterator[Executor]:
    """A ``concurrent.futures`` executor on a Dask cluster, closed on exit.

    Parameters
    ----------
    scheduler : str or None
        Scheduler address (``tcp://host:8786``, or a scheduler-file path ending in ``.json``).
        ``None`` starts a :class:`distributed.LocalCluster` of ``n_workers`` single-threaded
        worker processes on loopback, and stops it on exit.
    n_workers : int
        Workers of the local cluster; with ``scheduler``, the smallest parallelism the stages
        plan their task sizes for (the cluster's thread count when larger).
    timeout_s : float
        Connection timeout.

    Yields
    ------
    concurrent.futures.Executor
        ``Client.get_executor()``; the workers must be able to import ``tango_planner``.

    Raises
    ------
    DependencyMissingError
        dask/distributed not installed.
    ExecutorError
        The scheduler cannot be reached.
    """
    cluster: Any = None
    client: Any = None
    try:
        try:
            if scheduler is None:
                # distributed's threads (created on import) and the workers they start inherit
                # this thread's blocked SIGINT: Ctrl-C then reaches only this process, which
                # closes the cluster (a Ctrl-C meanwhile is delivered when the block ends).
                # The resource tracker is started first: starting it later from distributed's
                # thread would unblock SIGINT there (multiprocessing.resource_tracker does)
                import logging
                from multiprocessing import resource_tracker

                resource_tracker.ensure_running()
                with _sigint_blocked():
                    distributed = _import_distributed()
                    # CRITICAL: workers log heartbeat errors while the cluster shuts down on
                    # Ctrl-C; task errors still reach the build as exceptions
                    cluster = distributed.LocalCluster(
                        n_workers=n_workers, threads_per_worker=1, processes=True,
                        host="127.0.0.1", dashboard_address="127.0.0.1:0",
                        silence_logs=logging.CRITICAL)
                client = distributed.Client(cluster, timeout=timeout_s)
                # workers restarted later by their nanny: ignore SIGINT from the plugin
                client.register_plugin(_quiet_worker_plugin(distributed), name="tango-quiet")
            else:
                address = check_scheduler(scheduler, timeout_s=min(timeout_s, PROBE_TIMEOUT_S))
                distributed = _import_distributed()
                client = distributed.Client(address, timeout=timeout_s)
        except (OSError, TimeoutError) as exc:
            raise ExecutorError(f"cannot connect to the Dask scheduler {scheduler!r}: "
                                f"{exc}") from None
        ex = client.get_executor()
        # how finely the stages split their work (never changes results): the cluster's
        # threads when they exceed the requested worker count
        try:
            n_threads = sum(client.nthreads().values())
        except (OSError, TimeoutError):  # pragma: no cover - scheduler gone
            n_threads = 0
        ex._max_workers = max(n_workers, int(n_threads))
        yield ex
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()


@contextmanager
def _signals_blocked() -> Iterator[None]:
    """Block SIGINT and SIGTERM in this thread (POSIX) for the duration of the block."""
    if not hasattr(signal, "pthread_sigmask"):  # pragma: no cover - not POSIX
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


@contextmanager
def _sigint_blocked() -> Iterator[None]:
    """Block SIGINT in this thread while worker processes start.

    The mask is inherited by threads created meanwhile (the cluster's event-loop thread) and by
    the processes they start (through fork and exec), so those workers never see Ctrl-C; a Ctrl-C
    that arrives meanwhile stays pending here and is delivered when the block ends.
    """
    if not hasattr(signal, "pthread_sigmask"):  # pragma: no cover - not POSIX
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _ignore_sigint_in_worker() -> None:
    try:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    except ValueError:  # pragma: no cover - not the worker's main thread
        pass


def _quiet_worker_plugin(distributed: Any) -> Any:
    """A Dask worker plugin that makes a (local) worker ignore SIGINT."""

    class QuietWorker(distributed.WorkerPlugin):
        def setup(self, worker: Any) -> None:
            _ignore_sigint_in_worker()

    return QuietWorker()


class SharedPayload:
    """Large read-only task context, pickled once per process and cached in each worker.

    Pickling sends a token and a pre-pickled blob; a worker thread unpickles the blob only the
    first time it sees the token, so e.g. the robots inside a safety oracle are rebuilt once per
    worker thread, not once per task. (The blob itself still travels with every task.) Read in
    another thread of the creating process (a thread pool), :attr:`payload` is a per-thread copy
    too, since robot models keep per-call scratch data and are not safe to share between
    threads; a payload that cannot be pickled is shared as is.

    Attributes
    ----------
    token : str
    """

    def __init__(self, payload: Any) -> None:
        import uuid

        self.token = uuid.uuid4().hex
        self._payload = payload
        self._owner = threading.get_ident()
        self._blob: bytes | None = None

    @property
    def payload(self) -> Any:
        """The payload (this thread's copy)."""
        if threading.get_ident() == self._owner:
            return self._payload
        try:
            blob = self.blob()
        except (pickle.PicklingError, AttributeError, TypeError):
            return self._payload
        return _restore_shared(self.token, blob).payload

    def blob(self) -> bytes:
        """The pickled payload (computed once)."""
        if self._blob is None:
            self._blob = pickle.dumps(self._payload, protocol=pickle.HIGHEST_PROTOCOL)
        return self._blob

    def __reduce__(self) -> tuple[Any, ...]:
        return (_restore_shared, (self.token, self.blob()))


#: Unpickled payloads by (token, thread): every thread (of a Dask worker with ``--nthreads 2``,
#: of a thread pool) gets its own copy.
_SHARED_CACHE: dict[tuple[str, int], SharedPayload] = {}
_SHARED_LOCK = threading.Lock()
_SHARED_MAX = 16


def _restore_shared(token: str, blob: bytes) -> SharedPayload:
    key = (token, threading.get_ident())
    with _SHARED_LOCK:
        hit = _SHARED_CACHE.get(key)
    if hit is not None:
        return hit
    obj = SharedPayload.__new__(SharedPayload)
    obj.token = token
    obj._payload = pickle.loads(blob)
    obj._owner = threading.get_ident()
    obj._blob = blob
    with _SHARED_LOCK:
        if len(_SHARED_CACHE) >= _SHARED_MAX:
            _SHARED_CACHE.clear()
        _SHARED_CACHE[key] = obj
    return obj
