"""One BLAS thread for the small dense linear algebra of the TT code.

The matrices of TT-cross and rounding are small (at most a few hundred rows), where a
multithreaded BLAS spends more time synchronising its threads than computing, and competes with
the process pools of the map build for the cores; one thread is faster there (the measurement is
in docs/results.md). The controller is created lazily, after
numpy and scipy have loaded their BLAS, and reused (entering a limit costs microseconds).
"""

from __future__ import annotations

from contextlib import AbstractContextManager
from typing import Any

__all__ = ["one_blas_thread"]

_CONTROLLER: Any = None


def one_blas_thread() -> AbstractContextManager[Any]:
    """Context manager limiting every loaded BLAS library to one thread."""
    global _CONTROLLER
    if _CONTROLLER is None:
        import scipy.linalg  # noqa: F401  (make sure scipy's BLAS is loaded and seen)
        from threadpoolctl import ThreadpoolController

        _CONTROLLER = ThreadpoolController()
    return _CONTROLLER.limit(limits=1, user_api="blas")
