"""Per-robot defaults: one γ rule (per robot and metric), no silent Panda defaults for others."""

from __future__ import annotations

import dataclasses
import pickle
import subprocess
import sys

import pytest

from tango_planner.errors import ConfigError
from tango_planner.mapping import BuildOptions, paper_defaults
from tango_planner.robots import (
    BUILTIN_ROBOTS,
    GENERIC_DEFAULTS,
    PANDA7_DEFAULTS,
    PANDA_DEFAULTS,
    PLANAR_DEFAULTS,
    RobotDefaults,
    RobotSpec,
    default_gamma,
    get_robot,
    make_planar,
    robot_defaults,
)

URDF_SPEC = RobotSpec(name="myarm", kind="urdf", urdf="myarm.urdf", tcp_frame="tool0")


def _urdf_like_robot():
    """A robot whose spec says it came from a URDF (its back ends are planar3's)."""
    return dataclasses.replace(get_robot("planar3"), name="myarm", spec=URDF_SPEC)


def test_the_papers_gamma_per_robot_and_metric():
    assert default_gamma("planar3", "riemannian") == 1.0
    assert default_gamma("planar3", "yoshikawa") == 0.1
    for name in ("panda4", "panda7"):
        assert default_gamma(name, "riemannian") == 0.1
        assert default_gamma(name, "yoshikawa") == 0.1
    assert robot_defaults(get_robot("planar3")) is PLANAR_DEFAULTS
    assert robot_defaults("panda4") is PANDA_DEFAULTS
    assert {k: e.defaults for k, e in BUILTIN_ROBOTS.items()} == {
        "planar3": PLANAR_DEFAULTS, "panda4": PANDA_DEFAULTS, "panda7": PANDA7_DEFAULTS}
    # any planar arm gets the planar study's values, whatever its name
    arm = make_planar(4, name="snake4")
    assert robot_defaults(arm) is PLANAR_DEFAULTS and default_gamma(arm, "riemannian") == 1.0


def test_resolved_fills_from_the_robot_and_the_metric():
    r = BuildOptions().resolved(get_robot("planar3"))
    assert (r.gamma, r.n_good, r.n_seeds, r.max_regions) == (1.0, 15_000, 500, 500)
    y = BuildOptions(metric="yoshikawa").resolved("planar3")
    assert y.gamma == 0.1
    p = BuildOptions(gamma=0.3).resolved("panda4")
    assert (p.gamma, p.n_good, p.max_regions, p.max_refinements) == (0.3, 50_000, 180, 1)
    p7 = BuildOptions().resolved("panda7")
    assert (p7.reshape, p7.tt_max_rank, p7.tt_drop_joints, p7.max_refinements) == (
        "none", 128, "auto", 8)
    # the margin and the refinement points per robot; an explicit value wins
    assert (p7.tau_margin, p7.refinement_points) == (1.2, "shared")
    assert (p.tau_margin, p.refinement_points) == (1.5, "own")
    assert BuildOptions(tau_margin=1.5, refinement_points="own").resolved("panda7") \
        .tau_margin == 1.5
    assert paper_defaults("planar3", "yoshikawa")["gamma"] == 0.1


def test_a_urdf_robot_does_not_silently_get_panda_defaults():
    robot = _urdf_like_robot()
    assert robot_defaults(robot) is None and robot_defaults(URDF_SPEC) is None
    with pytest.raises(ConfigError, match=r"'myarm' has no paper defaults.*gamma, n_good, "
                                          r"n_bad, n_seeds, n_obstacles"):
        BuildOptions().resolved(robot)
    with pytest.raises(ConfigError, match="no default γ"):
        default_gamma(robot, "riemannian")
    with pytest.raises(ConfigError, match="no paper defaults"):
        paper_defaults(robot)
    # given explicitly (here: the documented generic starting point) it resolves, and
    # max_regions falls back to n_seeds when not given
    fields = GENERIC_DEFAULTS.build_fields("riemannian")
    full = BuildOptions(**fields).resolved(robot)
    assert full.gamma == 0.1 and full.max_regions == 180
    assert (full.reshape, full.tt_max_rank, full.max_refinements) == ("paper", 64, 1)
    # given only the density and draw fields, the TT and certificate settings fall back to
    # robot-independent values
    core = {k: fields[k] for k in ("gamma", "n_good", "n_bad", "n_seeds", "n_obstacles")}
    bare = BuildOptions(**core).resolved(robot)
    assert (bare.reshape, bare.tt_max_rank, bare.max_refinements, bare.refine_samples,
            bare.tt_drop_joints, bare.tau_margin, bare.refinement_points) == (
        "paper", 64, 3, 0, "none", 1.5, "own")
    fields.pop("max_regions")
    assert BuildOptions(**fields).resolved(robot).max_regions == fields["n_seeds"]


def test_errors():
    with pytest.raises(ConfigError, match="unknown robot 'nope'"):
        robot_defaults("nope")
    with pytest.raises(ConfigError, match="unknown robot"):
        BuildOptions().resolved("nope")
    with pytest.raises(ConfigError, match="unknown metric"):
        default_gamma("planar3", "manhattan")
    with pytest.raises(ConfigError, match="γ must be > 0"):
        dataclasses.replace(PLANAR_DEFAULTS, gamma_yoshikawa=0.0)
    with pytest.raises(ConfigError, match="counts must be >= 1"):
        RobotDefaults(1.0, 0.1, 0, 1, 1, 1, 1, "test")
    with pytest.raises(ConfigError, match="TT rank"):
        dataclasses.replace(PLANAR_DEFAULTS, tt_max_rank=0)
    with pytest.raises(ConfigError, match="refine_samples"):
        dataclasses.replace(PLANAR_DEFAULTS, refine_samples=-1)
    with pytest.raises(ConfigError, match="tau_margin must be >= 1"):
        dataclasses.replace(PLANAR_DEFAULTS, tau_margin=0.9)
    with pytest.raises(ConfigError, match="refinement_points"):
        dataclasses.replace(PLANAR_DEFAULTS, refinement_points="all")
    with pytest.raises(ConfigError, match="refinement_points must be 'own' or 'shared'"):
        BuildOptions(refinement_points="all")
    with pytest.raises(ConfigError, match="tau_margin must be"):
        BuildOptions(tau_margin=0.5)


def test_robot_pickles_as_its_spec_in_a_fresh_interpreter(tmp_path):
    """The copyreg reducer is in place whichever robots module is imported first."""
    arm = make_planar(3, link_lengths=(1.0, 0.5, 0.25), name="short3")
    blob = tmp_path / "robot.pkl"
    blob.write_bytes(pickle.dumps(arm))
    assert b"load_robot" in blob.read_bytes()  # sent as (load_robot, spec), not its back ends
    code = ("import pickle, sys; r = pickle.loads(open(sys.argv[1], 'rb').read()); "
            "print(r.name, r.spec.kind, r.dof)")
    out = subprocess.run([sys.executable, "-c", code, str(blob)], capture_output=True,
                         text=True, timeout=60, check=True)
    assert out.stdout.split() == ["short3", "planar", "3"]
    assert pickle.loads(pickle.dumps(arm)).spec == arm.spec


def test_density_options_take_the_robots_gamma():
    from tango_planner.metrics import DensityOptions, make_density

    planar3 = get_robot("planar3")
    assert DensityOptions().gamma is None
    assert make_density(planar3).gamma == 1.0
    assert make_density(planar3, DensityOptions(metric="yoshikawa")).gamma == 0.1
    assert make_density(planar3, DensityOptions(gamma=0.5)).gamma == 0.5
    with pytest.raises(ConfigError, match="no default γ"):
        make_density(_urdf_like_robot())
    assert make_density(_urdf_like_robot(), DensityOptions(gamma=0.2)).gamma == 0.2
