"""Per-robot defaults: the paper's tables for planar3/panda4/panda7, one documented rule for
every other robot, which reproduces the Panda tables but for panda7's bisection."""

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
        "planar3": PLANAR_DEFAULTS, "panda4": PANDA_DEFAULTS, "panda7": PANDA7_DEFAULTS,
        "ur5": None}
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


def _same_but_source(a: RobotDefaults, b: RobotDefaults, *skip: str) -> bool:
    da, db = dataclasses.asdict(a), dataclasses.asdict(b)
    return all(da[k] == db[k] for k in da if k not in ("source", *skip))


def test_the_rule_reproduces_the_panda_tables_and_says_where_it_differs():
    from tango_planner.robots.defaults import derive_defaults

    assert _same_but_source(derive_defaults(get_robot("panda4")), PANDA_DEFAULTS)
    # the rule's >= 5-joint row is panda7's with the faces bisection (measured on the UR5);
    # panda7's table keeps the bisection of every unsafe point it was measured with
    p7 = derive_defaults(get_robot("panda7"))
    assert _same_but_source(p7, PANDA7_DEFAULTS, "bisection_points")
    assert p7.bisection_points == "faces" and PANDA7_DEFAULTS.bisection_points == "all"
    assert robot_defaults("panda7") is PANDA7_DEFAULTS
    planar = derive_defaults(get_robot("planar3"))
    # the one difference, documented: the paper's planar study used γ = 1.0
    assert _same_but_source(planar, PLANAR_DEFAULTS, "gamma_riemannian")
    assert planar.gamma_riemannian == 0.1 and PLANAR_DEFAULTS.gamma_riemannian == 1.0
    ur5 = robot_defaults("ur5")  # no table: the rule
    assert _same_but_source(ur5, PANDA7_DEFAULTS, "bisection_points")
    assert ur5.bisection_points == "faces" and ur5.source.startswith("rule")
    assert "faces bisection" in ur5.source
    assert BuildOptions().resolved("ur5").iris.certificate.bisection_points == "faces"
    for name in ("planar3", "panda4", "panda7"):  # the tables' maps do not change
        assert BuildOptions().resolved(name).iris.certificate.bisection_points == "all"
    assert robot_defaults(get_robot("ur5")) is ur5  # computed once


def test_the_rules_median_cost_is_the_density_definition():
    """median_costs (robots layer) computes ξ as metrics.density does, σ from the same
    samples: the two agree to rounding."""
    import numpy as np

    from tango_planner.metrics import DensityOptions, make_density
    from tango_planner.robots.defaults import RULE_SAMPLES, RULE_SEED, median_costs

    for name in ("planar3", "panda4"):
        robot = get_robot(name)
        q = np.random.default_rng(RULE_SEED).uniform(robot.lower, robot.upper,
                                                     size=(RULE_SAMPLES, robot.dof))
        lam = np.linalg.eigvalsh(np.einsum("nij,nkj->nik", robot.jacobian(q),
                                           robot.jacobian(q)))
        sigma = float(np.exp(0.5 * np.mean(np.log(np.maximum(lam, 1e-12)))))
        d = make_density(robot, DensityOptions(gamma=1.0, sigma=sigma))
        xi = d.evaluate(q).cost
        assert median_costs(robot)[0] == pytest.approx(float(np.median(xi)), rel=1e-9)


def test_decade_gamma():
    import math

    from tango_planner.robots.defaults import decade_gamma

    assert decade_gamma(math.log(2) / 0.1) == pytest.approx(0.1)
    assert decade_gamma(math.log(2) / 0.3) == pytest.approx(0.1)  # log10 0.3 = -0.52
    assert decade_gamma(math.log(2) / 0.35) == pytest.approx(1.0)
    with pytest.raises(ConfigError, match="finite median cost"):
        decade_gamma(0.0)


def test_a_urdf_robot_gets_the_rules_defaults():
    robot = _urdf_like_robot()  # planar back ends: the planar family of the rule
    d = robot_defaults(robot)
    assert d.source.startswith("rule") and d.n_good == PLANAR_DEFAULTS.n_good
    assert BuildOptions().resolved(robot).gamma == d.gamma_riemannian == 0.1
    assert default_gamma(robot, "yoshikawa") == 0.1
    assert paper_defaults(robot)["n_seeds"] == PLANAR_DEFAULTS.n_seeds
    # given explicitly (here: the documented generic starting point), the values win; what
    # is not given comes from the rule's row
    fields = GENERIC_DEFAULTS.build_fields("riemannian")
    full = BuildOptions(**fields).resolved(robot)
    assert full.gamma == 0.1 and full.max_regions == 180 and full.n_good == 50_000
    assert (full.reshape, full.tt_max_rank, full.max_refinements) == ("paper", 64, 1)
    core = {k: fields[k] for k in ("gamma", "n_good", "n_bad", "n_seeds", "n_obstacles")}
    bare = BuildOptions(**core).resolved(robot)
    assert (bare.max_regions, bare.max_refinements, bare.tau_margin) == (
        PLANAR_DEFAULTS.max_regions, PLANAR_DEFAULTS.max_refinements, PLANAR_DEFAULTS.tau_margin)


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
    with pytest.raises(ConfigError, match="bisection_points must be 'all' or 'faces'"):
        dataclasses.replace(PLANAR_DEFAULTS, bisection_points="some")
    with pytest.raises(ConfigError, match="bisection_points must be 'all' or 'faces'"):
        BuildOptions(bisection_points="some")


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
    assert make_density(_urdf_like_robot()).gamma == 0.1  # the rule's
    assert make_density(_urdf_like_robot(), DensityOptions(gamma=0.2)).gamma == 0.2
