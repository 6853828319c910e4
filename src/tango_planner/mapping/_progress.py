"""Progress of a map build on stderr: one line that says where the build is.

A build of a panda7 map in a scene takes 20–50 minutes; two stacked tqdm bars filled a log with
thousands of lines when stderr was not a terminal. :class:`BuildProgress` writes instead:

* on a terminal: one line, rewritten in place (``\\r``, at most every 0.2 s): stage ``k/N``, its
  name, the elapsed time and the inner count (``TT-cross sweeps 3/8``, ``regions grown 12/40``)
  with its details;
* otherwise (a log file, a pipe, CI): the same line at the first event, then at most one line per
  ``interval_s`` (60 s) when something changed, and a final ``build: done`` line. A three-second
  build therefore writes two lines, a 30-minute build about thirty.

Disabled (``tango build --quiet``), it writes nothing. It only records the stage times then.
Lines are written on events (a stage starts or ends, a counter moves): a long stage without a
counter (classification, pruning) is silent until it ends.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import IO

__all__ = ["BuildProgress", "Counter"]


def _clock(seconds: float) -> str:
    m, s = divmod(int(seconds), 60)
    return f"{m // 60}:{m % 60:02d}:{s:02d}" if m >= 60 else f"{m:02d}:{s:02d}"


class Counter:
    """A count inside a stage (the part of tqdm's interface the build uses)."""

    def __init__(self, owner: BuildProgress, desc: str, total: int | None, unit: str) -> None:
        self.owner, self.desc, self.total, self.unit = owner, desc.strip(), total, unit
        self.n = 0
        self.postfix = ""

    def update(self, n: int = 1) -> None:
        """Add ``n`` to the count."""
        self.n += int(n)
        self.owner.refresh()

    def set_postfix_str(self, text: str, refresh: bool = True) -> None:
        """Details shown after the count."""
        self.postfix = text
        if refresh:
            self.owner.refresh()

    def close(self) -> None:
        """The count is over (the line goes back to the stage alone)."""
        if self.owner.current is self:
            self.owner.current = None

    def text(self) -> str:
        of = f"/{self.total}" if self.total is not None else ""
        return f"{self.desc} {self.n}{of}" + (f" ({self.postfix})" if self.postfix else "")


class BuildProgress:
    """Where a build is, on one line of ``stream`` (module docstring).

    Parameters
    ----------
    enabled : bool
        False: nothing is written (stage times are still recorded in :attr:`times`).
    stages : int
        Number of stages, for ``k/N``.
    stream : text stream, optional
        Default ``sys.stderr``.
    interval_s : float
        Smallest time between two lines when ``stream`` is not a terminal.

    Attributes
    ----------
    times : dict of str to float
        Wall time of each finished stage, s.
    cpu_times : dict of str to float
        CPU time of this process (``time.process_time``, all its threads) in each finished
        stage, s; worker processes' CPU is not included.
    bar : BuildProgress or None
        Itself when enabled (``bar.set_postfix_str`` sets the stage's details), else None.
    """

    def __init__(self, enabled: bool, stages: int, stream: IO[str] | None = None,
                 interval_s: float = 60.0) -> None:
        self.enabled = enabled
        self.stream = stream if stream is not None else sys.stderr
        self.tty = bool(enabled and getattr(self.stream, "isatty", lambda: False)())
        self.n_stages, self.k, self.name, self.postfix = stages, 0, "start", ""
        self.interval_s = interval_s
        self.current: Counter | None = None
        self.times: dict[str, float] = {}
        self.cpu_times: dict[str, float] = {}
        self.bar: BuildProgress | None = self if enabled else None
        self._t0 = time.perf_counter()
        self._last_emit = -float("inf")
        self._last_text = ""
        self._width = 0

    @contextmanager
    def stage(self, name: str) -> Iterator[None]:
        """Time the stage ``name`` (and show it)."""
        self.k += 1
        self.name, self.postfix, self.current = name, "", None
        self.refresh()
        t0, c0 = time.perf_counter(), time.process_time()
        yield
        self.times[name] = time.perf_counter() - t0
        self.cpu_times[name] = time.process_time() - c0
        self.current = None

    def counter(self, desc: str, total: int | None, unit: str) -> Counter | None:
        """A count inside the current stage (None when disabled)."""
        if not self.enabled:
            return None
        self.current = Counter(self, desc, total, unit)
        return self.current

    def set_postfix_str(self, text: str, refresh: bool = True) -> None:
        """Details of the current stage (e.g. regions and coverage so far)."""
        self.postfix = text
        if refresh:
            self.refresh()

    def line(self) -> str:
        """The current progress line."""
        parts = [f"build {self.k}/{self.n_stages} {self.name}",
                 f"[{_clock(time.perf_counter() - self._t0)}]"]
        if self.current is not None:
            parts.append(self.current.text())
        if self.postfix:
            parts.append(self.postfix)
        return " ".join(parts)

    def refresh(self, *, force: bool = False) -> None:
        """Write the line if it is time to (terminal: 0.2 s; otherwise :attr:`interval_s`)."""
        if not self.enabled:
            return
        now = time.perf_counter()
        wait = 0.2 if self.tty else self.interval_s
        if not force and now - self._last_emit < wait:
            return
        text = self.line()
        if self.tty:
            pad = max(self._width - len(text), 0)
            self.stream.write("\r" + text + " " * pad)
            self._width = len(text)
        elif text != self._last_text:
            self.stream.write(text + "\n")
        self.stream.flush()
        self._last_emit, self._last_text = now, text

    def close(self) -> None:
        """The final line: ``build: done``, the total time (a newline ends the terminal line)."""
        if not self.enabled:
            return
        took = _clock(time.perf_counter() - self._t0)
        text = (f"build: done, {len(self.times)} stages in {took}" if self.name in self.times
                or self.k == 0 else f"build: stopped in stage {self.k}/{self.n_stages} "
                f"{self.name} after {took}")
        if self.tty:
            self.stream.write("\r" + text + " " * max(self._width - len(text), 0) + "\n")
        else:
            self.stream.write(text + "\n")
        self.stream.flush()
