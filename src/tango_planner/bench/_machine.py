"""Re-export of :mod:`tango_planner.studies.machine` for the benchmark modules."""

from tango_planner.studies.machine import machine_info, machine_line, time_runs

__all__ = ["machine_info", "machine_line", "time_runs"]
