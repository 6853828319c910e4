"""Region graph: safe regions, their intersections, and the edits a query makes."""

from tango_planner.graph.build import build_graph
from tango_planner.graph.edges import candidate_pairs, edges_to
from tango_planner.graph.region_graph import RegionGraph, StackedInequalities

__all__ = ["RegionGraph", "StackedInequalities", "build_graph", "candidate_pairs", "edges_to"]
