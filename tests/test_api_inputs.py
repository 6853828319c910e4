"""Python API inputs (issue 10, defect 9): shape, dtype (real, not bool/complex/object), finiteness
and limits are checked at the entry points and raise InputError naming the robot, the expected
shape and what came; density/safe-set parameters are checked by their constructors."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from tango_planner.errors import ConfigError, InputError
from tango_planner.metrics.density import Density, DensityOptions, make_density
from tango_planner.metrics.safety import SafeSet, make_safe_set
from tango_planner.planning.session import plan
from tango_planner.robots import get_robot

GOOD = [0.3, 1.0, 0.5]
GOAL = [0.5, 1.0, 0.5]


@pytest.fixture(autouse=True)
def _warnings_are_errors():
    # a complex start used to pass with a ComplexWarning: no warning may be emitted now
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


@pytest.mark.parametrize("start, match", [
    (np.array([GOOD, GOAL]), r"planar3.*expected shape \(3,\).*got shape \(2, 3\)"),
    (np.array([GOOD]), r"planar3.*expected shape \(3,\).*got shape \(1, 3\)"),
    ([0.3, 1.0], r"planar3.*expected shape \(3,\).*got shape \(2,\)"),
    (0.3, r"planar3.*expected shape \(3,\).*got shape \(\)"),
    (np.array(GOOD) + 0.5j, r"planar3.*start is not numeric.*complex"),
    (np.array(GOOD, dtype=complex), r"complex"),
    ([True, False, True], r"planar3.*start is not numeric.*boolean"),
    (np.array([1, 0, 1], dtype=bool), r"boolean"),
    ([True, 0.5, 0.5], r"boolean"),
    (["0.3", "1.0", "0.5"], r"strings"),
    ([0.3, None, 0.5], r"Python objects"),
    (np.array(GOOD, dtype=object), r"Python objects"),
    ([[0.3, 1.0], [0.5]], r"not a numeric array|Python objects"),
    ([0.3, np.nan, 0.5], r"planar3.*start contains NaN or inf"),
    ([0.3, np.inf, 0.5], r"NaN or inf"),
    ([0.3, 3.5, 0.5], r"joint2 = 3.5 rad is outside its limits"),
])
def test_plan_start_validated(tiny_map, start, match):
    with pytest.raises(InputError, match=match):
        plan(tiny_map, start, GOAL)
    with pytest.raises(InputError, match=match.replace("start", "goal")):
        plan(tiny_map, GOAL, start)


def test_plan_accepts_ints_and_lists(tiny_map):
    res = plan(tiny_map, np.array([0, 1, 1]), [0.5, 1.0, 0.5])
    assert res.start.dtype == np.float64 and res.start.shape == (3,)
    np.testing.assert_array_equal(res.start, [0.0, 1.0, 1.0])


@pytest.fixture(scope="module")
def planar_sets():
    r = get_robot("planar3")
    d = make_density(r, DensityOptions(gamma=1.0, sigma=1.0))
    return d, SafeSet(density=d, tau=0.01)


@pytest.mark.parametrize("q, match", [
    (np.zeros((3, 1)), r"planar3.*expected shape \(3,\) or \(n, 3\), got shape \(3, 1\)"),
    (np.zeros((2, 2)), r"expected shape \(3,\) or \(n, 3\), got shape \(2, 2\)"),
    (np.zeros((2, 3, 1)), r"got shape \(2, 3, 1\)"),
    ([0.1, np.nan, 0.2], r"planar3.*contains NaN or inf"),
    (np.array([[0.1, 0.2, 0.3], [0.1, np.inf, 0.0]]), r"configuration 1 contains NaN"),
    (np.array(GOOD) * 1j, r"complex"),
    (np.ones(3, dtype=bool), r"boolean"),
    (["a", "b", "c"], r"not numeric"),
])
def test_density_and_safe_set_inputs(planar_sets, q, match):
    d, s = planar_sets
    for fn in (d, d.evaluate, d.cost, s, s.classify):
        with pytest.raises(InputError, match=match):
            fn(q)


def test_density_values_for_valid_inputs(planar_sets):
    d, s = planar_sets
    one = d(GOOD)
    batch = d(np.array([GOOD, GOAL]))
    assert one.shape == (1,) and batch.shape == (2,)
    np.testing.assert_allclose(batch[0], one[0], rtol=1e-12)
    np.testing.assert_allclose(d(np.array([0, 1, 1])), d([0.0, 1.0, 1.0]), rtol=1e-12)
    # outside the limits: defined for the density, unsafe (not an error) for the safe set
    out = [0.3, 2.9, 0.5]
    assert np.isfinite(d(out)).all()
    rep = s.classify(out)
    assert not rep.in_limits[0] and not rep.safe[0]


def test_panda4_nan_is_an_input_error_not_linalg():
    r = get_robot("panda4")
    d = make_density(r, DensityOptions(gamma=0.1, sigma=0.2))
    with pytest.raises(InputError, match=r"panda4.*NaN"):
        d([0.0, np.nan, 0.0, -1.0])
    with pytest.raises(InputError, match=r"panda4.*expected shape \(4,\) or \(n, 4\)"):
        SafeSet(density=d, tau=0.01)(np.zeros((4, 1)))


@pytest.mark.parametrize("kwargs, match", [
    ({"gamma": -1.0}, "gamma must be a finite number > 0"),
    ({"gamma": 0.0}, "gamma"),
    ({"gamma": float("inf")}, "gamma"),
    ({"gamma": True}, "gamma"),
    ({"gamma": "1"}, "gamma"),
    ({"sigma": float("nan")}, "sigma"),
    ({"sigma": -0.1}, "sigma"),
    ({"metric": "yoshikawa", "w_max": None}, "w_max"),
    ({"w_max": 0.0}, "w_max"),
    ({"metric": "other"}, "metric"),
    ({"sigma_auto": "yes"}, "sigma_auto"),
])
def test_density_constructor_validates(planar_sets, kwargs, match):
    d, _ = planar_sets
    args = {"robot": d.robot, "metric": "riemannian", "gamma": 1.0, "sigma": 1.0,
            "w_max": None, "sigma_auto": False}
    args.update(kwargs)
    with pytest.raises(ConfigError, match=match):
        Density(**args)


@pytest.mark.parametrize("kwargs, match", [
    ({"tau": 0.0}, r"tau must be a number in \(0, 1\]"),
    ({"tau": -0.1}, "tau"),
    ({"tau": 1.5}, "tau"),
    ({"tau": float("nan")}, "tau"),
    ({"tau": True}, "tau"),
    ({"tau": 0.1, "tau_quantile": 1.0}, "tau_quantile"),
    ({"tau": 0.1, "tau_quantile": 0.0}, "tau_quantile"),
])
def test_safe_set_constructor_validates(planar_sets, kwargs, match):
    d, _ = planar_sets
    with pytest.raises(ConfigError, match=match):
        SafeSet(density=d, **kwargs)
    if "tau_quantile" not in kwargs:
        with pytest.raises(ConfigError, match="tau"):
            make_safe_set(d, kwargs["tau"])


def test_safe_set_needs_a_density():
    with pytest.raises(ConfigError, match="density must be a Density"):
        SafeSet(density="p", tau=0.1)  # type: ignore[arg-type]


def test_quantile_tau_of_zero_is_refused(planar_sets):
    d, _ = planar_sets
    steep = Density(robot=d.robot, metric="riemannian", gamma=1e300, sigma=1.0, w_max=None)
    with pytest.raises(ConfigError, match=r"quantile of p .* is 0 .*underflows.*: τ must be > 0"):
        make_safe_set(steep, n_samples=200)
