"""Re-export of :mod:`tango_planner.studies.pairs` for the benchmark modules."""

from tango_planner.studies.pairs import MIN_DISTANCE_FRACTION, random_pairs

__all__ = ["MIN_DISTANCE_FRACTION", "random_pairs"]
