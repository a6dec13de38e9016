"""Bad arguments are ValueErrors (AttributeErrors for parameters) that say what was expected; never a crash."""

import numpy as np
import pytest

import tripodyn


@pytest.fixture
def m():
    return tripodyn.models.tripod15()


@pytest.mark.parametrize("bad, said", [
    (np.zeros(14), r"q: expected a float64 array of shape \(15,\) or \(N, 15\), got an array of dtype float64 and shape \(14,\)"),
    (np.zeros((3, 14)), r"shape \(3, 14\)"),
    (np.zeros((2, 3, 15)), r"shape \(2, 3, 15\)"),
    (np.zeros(15, dtype=np.int64), r"dtype int64"),
    (np.zeros(15, dtype=np.float32), r"dtype float32"),
    (np.zeros(15, dtype=">f8"), r"dtype >f8"),
    (np.zeros((15, 2))[:, 0], r"non-contiguous"),
    ("q", r"got a str"),
    (None, r"got a NoneType"),
    (["a"] * 15, r"got a list"),
])
def test_a_wrong_shape_or_dtype_is_a_value_error(m, bad, said):
    with pytest.raises(ValueError, match=said):
        m.mass_matrix(bad)


def test_lists_of_numbers_are_converted(m):
    assert np.array_equal(m.gravity([0.0] * 15), m.gravity(np.zeros(15)))


def test_non_finite_values_are_refused_with_the_state_and_coordinate(m):
    q = np.zeros((4, 15))
    q[2, 7] = np.nan
    with pytest.raises(ValueError, match=r"q: state 2, entry 7 \(q8\) is nan"):
        m.inverse_dynamics(q, np.zeros((4, 15)), np.zeros((4, 15)))
    qd = np.zeros(15)
    qd[0] = np.inf
    with pytest.raises(ValueError, match=r"qd: entry 0 \(q1\) is inf"):
        m.coriolis(np.zeros(15), qd)
    with pytest.raises(ValueError, match="tau"):
        m.simulate(np.zeros(15), np.zeros(15), tau=np.full(15, np.nan))


def test_state_arguments_of_different_batch_sizes_are_refused(m):
    with pytest.raises(ValueError, match=r"qd: 3 states, but q is 2 states"):
        m.inverse_dynamics(np.zeros((2, 15)), np.zeros((3, 15)), np.zeros((2, 15)))
    with pytest.raises(ValueError, match=r"qdd: one state, but q is 2 states"):
        m.inverse_dynamics(np.zeros((2, 15)), np.zeros((2, 15)), np.zeros(15))


def test_unknown_contacts_and_bad_restitution(m):
    with pytest.raises(ValueError, match=r"no contact 'foot_D' \(contacts: foot_A, foot_B, foot_C\)"):
        m.contact_jacobian("foot_D", np.zeros(15))
    with pytest.raises(ValueError, match=r"restitution must be in \[0, 1\]"):
        m.impact(np.zeros(15), np.zeros(15), contacts=["foot_A"], e=1.5)
    with pytest.raises(ValueError, match="e: expected a finite number"):
        m.impact(np.zeros(15), np.zeros(15), contacts=["foot_A"], e=float("nan"))
    with pytest.raises(ValueError, match="contacts: expected"):
        m.impact(np.zeros(15), np.zeros(15), contacts=[1, 2])


def test_bad_simulation_requests(m):
    with pytest.raises(ValueError, match="integrator: expected 'euler', 'rk4' or 'dopri5'"):
        m.simulate(np.zeros(15), np.zeros(15), integrator="rk45")
    with pytest.raises(ValueError, match="invalid time interval"):
        m.simulate(np.zeros(15), np.zeros(15), t_end=-1.0)
    with pytest.raises(ValueError, match="dt too small"):
        m.simulate(np.zeros(15), np.zeros(15), t_end=1.0, dt=1e-9, integrator="euler")
    with pytest.raises(ValueError, match="at most"):
        m.simulate(np.zeros(15), np.zeros(15), t_end=1e3, dt=1e-5)


def test_baked_parameters_are_read_only_and_say_so(m):
    assert m.params.d2 == 0.4
    with pytest.raises(AttributeError, match=r"parameter 'd2' of model tripod15 is baked .*value 0.4.* tripod15.yaml"):
        m.params.d2 = 0.45
    with pytest.raises(AttributeError):
        m.params.no_such_parameter = 1.0


def test_runtime_parameters_are_checked_and_change_the_results():
    leg = tripodyn.models.leg3()
    q = np.array([-0.5, 1.2, 0.0])
    before = leg.gravity(q)
    leg.params.d2 = 0.45
    assert leg.params.d2 == 0.45 and not np.array_equal(leg.gravity(q), before)
    with pytest.raises(ValueError, match="m1: -1.000000 is negative, but it is a hip link mass"):
        leg.params.m1 = -1.0
    with pytest.raises(ValueError, match="finite"):
        leg.params.g = float("inf")
    assert leg.params.m1 == 0.1  # unchanged by the refused values
    assert tripodyn.models.leg3().params.d2 == 0.4  # each model object has its own parameters


def test_an_unknown_model_names_the_ones_there_are():
    with pytest.raises(AttributeError, match=r"no model 'tripod99' \(found: .*tripod15"):
        tripodyn.models.tripod99
