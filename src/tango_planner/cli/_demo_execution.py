"""The "Execution" part of ``tango demo``: jerk-limited trajectories, limit plots, Meshcat pages.

For the demo's planar3 query and (unless disabled) one Panda query on a small ``panda4`` map
built here, it writes into the demo folder:

* ``view-<robot>.html``: the self-contained Meshcat page of the robot moving along the
  jerk-limited trajectory (the Panda's meshes; the planar arm as links);
* ``limits-<robot>.png``: velocity, acceleration and jerk of every joint with the limits;
* ``trajectory-<robot>.csv``: the controller-ready samples at 1 kHz (as ``tango plan
  --trajectory``);

and puts an "Execution" section first in ``report.html`` (the Panda plan leads: what a user came
for, then the paper's study) that shows the plots, the durations and
links the pages (a 3.5 MB Panda page is linked, not embedded).

The Panda map is a small build (32 bins, 3000 + 3000 draws, ≤ 16 regions: ≈ 25 s here) so the
demo stays reasonable; ``tango build panda4`` makes the full map.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from tango_planner.mapping.cspace_map import CSpaceMap

__all__ = ["PANDA_DEMO_BUILD", "write_execution"]

#: Build options of the demo's small panda4 map (documented in the module docstring).
PANDA_DEMO_BUILD = {"bins": 32, "n_good": 3000, "n_bad": 3000, "n_seeds": 100,
                    "n_obstacles": 2000, "max_regions": 16, "workers": 1}


def _case(m: CSpaceMap, start: Any, goal: Any, out_dir: Path, rate: float = 1000.0
          ) -> dict[str, Any]:
    """Plan with the jerk-limited timing and write the page, the plot and the CSV."""
    from tango_planner.io.trajectory_export import export_trajectory
    from tango_planner.planning.plan import PlanOptions
    from tango_planner.planning.session import plan
    from tango_planner.planning.trajectory import TrajectoryOptions, verify_executed
    from tango_planner.viz.figures import trajectory_limits
    from tango_planner.viz.meshcat_view import write_view

    r = m.robot
    opts = PlanOptions(trajectory=TrajectoryOptions(method="jerk", max_step=0.005,
                                                    jerk_limits=tuple(r.jerk_limits)))
    res = plan(m, start, goal, opts)
    case: dict[str, Any] = {"robot": r.name, "result": res}
    tr = res.trajectory
    if not res.success or tr is None or tr.profile is None:
        return case
    name = r.name
    case["view"] = write_view(out_dir / f"view-{name}.html", r, tr,
                              title=f"tango demo: {name} jerk-limited trajectory")
    t = np.linspace(0.0, tr.duration_s, 1500)
    _, qd, qdd, qddd = tr.profile.evaluate(t)
    case["limits"] = trajectory_limits(
        t, [qd, qdd, qddd], [r.velocity_limits, r.acceleration_limits, r.jerk_limits],
        out_dir / f"limits-{name}.png", names=r.joint_names,
        title=f"{name}: jerk-limited trajectory ({tr.duration_s:.3f} s, "
              f"{res.waypoints.shape[0]} waypoints, rest at each)")
    st = export_trajectory(out_dir / f"trajectory-{name}.csv", tr, r, rate)
    case["csv"] = str(out_dir / f"trajectory-{name}.csv")
    case["n_samples"] = int(st.times.size)
    case["recheck"] = verify_executed(tr, m.safe_set, st.times)
    return case


def _panda_map(seed: int) -> CSpaceMap:
    from tango_planner.mapping import BuildOptions, build_map
    from tango_planner.robots import get_robot

    return build_map(get_robot("panda4"), BuildOptions(**PANDA_DEMO_BUILD),
                     rng=seed)


def write_execution(out_dir: Path, planar_map: CSpaceMap, start: Any, goal: Any, *,
                    panda: bool, seed: int, report: str | Path,
                    log: Callable[[str], None] | None = None) -> dict[str, str]:
    """Write the execution outputs and append the "Execution" section to ``report``.

    Returns
    -------
    dict of str to str
        Name → path of the files written.

    Raises
    ------
    InputError
        A file cannot be written.
    """
    from tango_planner.studies.pairs import random_pairs
    from tango_planner.viz.report import (
        Section,
        append_sections,
        html_image,
        html_link,
        html_paragraph,
        html_table,
    )

    cases = [_case(planar_map, start, goal, out_dir)]
    if panda:
        if log:
            log("panda4: small map for the execution section "
                f"({PANDA_DEMO_BUILD['max_regions']} regions at most; seconds on a quiet "
                "machine, up to 40 s under load)")
        pm = _panda_map(seed)
        pairs = random_pairs(pm.safe_set, 4, rng=seed)
        best: dict[str, Any] | None = None
        for s, g in pairs:
            c = _case(pm, s, g, out_dir)
            if c["result"].success and (best is None or c["result"].waypoints.shape[0]
                                        > best["result"].waypoints.shape[0]):
                best = c
            if best is not None and best["result"].waypoints.shape[0] >= 3:
                break
        cases.insert(0, best if best is not None else c)  # the Panda leads the report
    paths: dict[str, str] = {}
    rows = []
    body = [html_paragraph(
        "Trajectories a controller accepts: along the verified polyline, at rest at each "
        "vertex, each segment timed by Ruckig's time-optimal jerk-limited profile within half "
        "(the default speed, 0.5) of the robot's velocity, acceleration and jerk limits (dashed "
        "in the plots: Franka's published limits for the "
        "Panda; for planar3 2.175 rad/s, 10 rad/s², 5000 rad/s³, our choice). The samples sent "
        "to the controller (1 kHz CSV) were re-checked with the true metric and "
        "self-collision.")]
    for c in cases:
        res = c["result"]
        tr = res.trajectory
        rows.append([c["robot"], res.status, res.waypoints.shape[0],
                     f"{tr.duration_s:.3f}" if tr is not None else "n/a",
                     f"{tr.max_jerk_ratio:.3f}" if tr is not None and tr.max_jerk_ratio
                     is not None else "n/a",
                     c["recheck"].message if "recheck" in c else "n/a"])
        for key in ("view", "limits", "csv"):
            if key in c:
                paths[f"{key}_{c['robot']}"] = str(c[key])
    body.append(html_table(["robot", "status", "waypoints", "duration [s]", "max |jerk| / limit",
                            "re-check of the 1 kHz samples"], rows))
    for c in cases:
        if "limits" not in c:
            continue
        body.append(f"<h3>{c['robot']}</h3>")
        body.append(html_link(Path(c["view"]).name,
                              f"Open the {c['robot']} Meshcat page (robot animated along the "
                              "trajectory, TCP path in orange, start red, goal green; works "
                              "offline)"))
        body.append(html_image(c["limits"], f"{c['robot']}: joint velocity, acceleration and "
                               "jerk (solid) with each joint's limits (dashed)."))
    if not panda:
        body.append(html_paragraph("The Panda part was skipped (--quick or --no-panda); run "
                                   "'tango demo' without them to add it."))
    title = ("The Panda plan: trajectory, Meshcat view, numbers" if panda
             else "Execution (jerk-limited, Meshcat)")
    # what a user came for comes first; the paper's planar3 study follows
    append_sections(report, [Section(title, "".join(body), "execution")], first=True)
    return paths
