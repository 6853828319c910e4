"""Clustering stage: RNN-DBSCAN of obstacle configurations (Bryant & Kim 2017).

See :mod:`tango_planner.clustering.rnn_dbscan` for the algorithm, its definitions and the
tie convention; this package exports that module's public names (its ``__all__``, the one list).
"""

from tango_planner.clustering import rnn_dbscan as _module
from tango_planner.clustering.rnn_dbscan import *  # noqa: F403  (the names of _module.__all__)

__all__: list[str] = []
__all__ += _module.__all__
