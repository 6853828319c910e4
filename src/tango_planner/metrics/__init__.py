"""Manipulability metrics (Riemannian index, Yoshikawa) and the density p = exp(−γ C).

Exports the public names (``__all__``) of :mod:`~tango_planner.metrics.density` and
:mod:`~tango_planner.metrics.safety`.
"""

from tango_planner.metrics import density as _density
from tango_planner.metrics import safety as _safety
from tango_planner.metrics.density import *  # noqa: F403  (the names of _density.__all__)
from tango_planner.metrics.safety import *  # noqa: F403  (the names of _safety.__all__)

__all__: list[str] = []
__all__ += _density.__all__
__all__ += _safety.__all__
