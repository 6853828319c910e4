"""The Robot type on the planar arm: validation errors, immutability, rebuild from spec."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

from tango_planner.errors import ConfigError, InputError
from tango_planner.robots import get_robot, load_robot, make_planar


def test_planar3_facts():
    r = get_robot("planar3")
    assert r.dof == 3 and r.tcp_frame == "tip" and r.collision is None
    np.testing.assert_array_equal(r.lower, -2.8)
    assert not r.in_collision(np.zeros((4, 3))).any()
    with pytest.raises(ValueError):
        r.lower[0] = 0.0  # read-only


def test_check_configs_errors_name_robot_shape_and_value():
    r = get_robot("planar3")
    with pytest.raises(InputError, match=r"planar3.*expected shape \(3,\).*got shape \(2,\)"):
        r.check_configs([0.1, 0.2])
    with pytest.raises(InputError, match="NaN"):
        r.check_configs([0.1, np.nan, 0.0])
    with pytest.raises(InputError, match="inf"):
        r.check_configs([[0.1, np.inf, 0.0]])
    with pytest.raises(InputError, match=r"joint2 = 3 rad is outside its limits \[-2.8, 2.8\]"):
        r.check_configs([0.1, 3.0, 0.0])
    with pytest.raises(InputError, match="not numeric"):
        r.check_configs(["a", "b", "c"])
    out = r.check_configs([0.1, 0.2, 0.3])
    assert out.shape == (1, 3)


def test_spec_round_trip_and_pickle():
    r = make_planar(4, link_lengths=(1.0, 0.5, 0.5, 0.25), limit=2.0)
    r2 = load_robot(r.spec)
    assert r2.dof == 4
    np.testing.assert_array_equal(r2.upper, r.upper)
    q = np.random.default_rng(0).uniform(r.lower, r.upper, size=(10, 4))
    np.testing.assert_array_equal(r2.jacobian(q), r.jacobian(q))
    r3 = pickle.loads(pickle.dumps(r))
    np.testing.assert_array_equal(r3.jacobian(q), r.jacobian(q))


def test_registry_errors():
    with pytest.raises(ConfigError, match="unknown robot"):
        get_robot("ur6")
    with pytest.raises(ConfigError):
        make_planar(1)
    with pytest.raises(ConfigError):
        make_planar(3, link_lengths=(1.0, -1.0, 1.0))
    with pytest.raises(ConfigError):
        make_planar(3, limit=4.0)
