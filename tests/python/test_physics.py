"""Physics identities through the bindings, each against numpy's own computation."""

import concurrent.futures

import numpy as np
import pytest

import tripodyn
from conftest import random_states


def test_forward_dynamics_inverts_inverse_dynamics(model):
    q, qd, qdd = random_states(model, 5, 21, 0.5)
    tau = model.inverse_dynamics(q, qd, qdd)
    np.testing.assert_allclose(model.forward_dynamics(q, qd, tau), qdd, rtol=0, atol=1e-9)
    D = model.mass_matrix(q)
    h = model.nonlinear_effects(q, qd)
    np.testing.assert_allclose(np.einsum("nij,nj->ni", D, qdd) + h, tau, rtol=0, atol=1e-9 * max(1, np.abs(tau).max()))


def test_energies_are_the_quadratic_form_of_D(model):
    q, qd, _ = random_states(model, 4, 22)
    K, _ = model.energies(q, qd)
    np.testing.assert_allclose(K, 0.5 * np.einsum("ni,nij,nj->n", qd, model.mass_matrix(q), qd), rtol=1e-12)


def test_coriolis_matrix_times_qd_is_coriolis_vector_and_Ddot_minus_2C_is_skew(model):
    q, qd, _ = (x[0] for x in random_states(model, 1, 23, 0.5))
    C = model.coriolis(q, qd)
    np.testing.assert_allclose(C @ qd, model.coriolis_times_velocity(q, qd), rtol=0, atol=1e-10)
    h = 1e-6
    Ddot = (model.mass_matrix(q + h * qd) - model.mass_matrix(q - h * qd)) / (2 * h)
    N = Ddot - 2 * C
    np.testing.assert_allclose(N, -N.T, rtol=0, atol=1e-7 * max(1, np.abs(Ddot).max()))


def test_impact_conserves_momentum_and_stops_the_feet():
    m = tripodyn.models.tripod15()
    q = np.zeros(15)
    q[2] = 0.6  # the platform above the ground, the legs hanging straight: the feet below the hips
    q[[7, 10, 13]] = 0.5
    q[[8, 11, 14]] = 1.0
    qd = np.zeros(15)
    qd[2] = -1.0  # falling
    feet = ["foot_A", "foot_B", "foot_C"]
    r = m.impact(q, qd, contacts=feet, e=0.0)
    D = m.mass_matrix(q)
    J = np.vstack([m.contact_jacobian(f, q) for f in feet])
    # D (qd+ - qd-) = J^T Lambda (thesis eq. 2.21), Lambda of every active foot
    np.testing.assert_allclose(D @ (r.qd_plus - qd), J.T @ r.impulse.reshape(-1), rtol=0, atol=1e-12)
    for k, f in enumerate(feet):
        if r.active[k]:
            np.testing.assert_allclose(m.contact_jacobian(f, q) @ r.qd_plus, 0, atol=1e-12)
            np.testing.assert_allclose(r.velocity_after[k], m.contact_jacobian(f, q) @ r.qd_plus, atol=1e-14)
    assert r.active.all() and r.kinetic_energy_after <= r.kinetic_energy_before
    assert r.kinetic_energy_before == pytest.approx(0.5 * qd @ D @ qd, rel=1e-14)


def test_simulation_keeps_energy_and_samples_every_dt():
    m = tripodyn.models.pendulum2()
    s = m.simulate(np.array([1.0, 0.1]), np.zeros(2), t_end=1.0, dt=0.01, rel_tol=1e-12, abs_tol=1e-12)
    assert s.ok and s.status == "ok"
    np.testing.assert_allclose(s.t, np.arange(101) * 0.01, atol=1e-12)
    K, P = m.energies(s.q, s.qd)
    np.testing.assert_allclose(s.energy, K + P, rtol=0, atol=1e-12)
    np.testing.assert_allclose(s.energy, s.energy[0], rtol=0, atol=1e-9)
    runs = m.simulate(np.array([[1.0, 0.1], [1.0, 0.2]]), np.zeros((2, 2)), t_end=0.5, dt=0.01)
    assert len(runs) == 2 and runs[0].q.shape == (51, 2)
    assert np.array_equal(runs[1].q, m.simulate(np.array([1.0, 0.2]), np.zeros(2), t_end=0.5, dt=0.01).q)


def test_simulation_that_reaches_a_singular_state_stops_with_its_reason():
    m = tripodyn.models.pendulum2()
    # upright (phi = 0) and falling along the rod, d'' = -g: d = 0.5 - t - g t^2 / 2 reaches 0 at t*
    s = m.simulate(np.array([0.5, 0.0]), np.array([-1.0, 0.0]), t_end=2.0, dt=1e-3)
    g = m.params.g
    t_star = (-1 + np.sqrt(1 + 2 * g * 0.5)) / g
    assert not s.ok and s.status == "singular mass matrix" and abs(s.t_event - t_star) < 2e-3
    assert s.t[-1] < s.t_event and s.q.shape == (s.t.size, 2)


def test_singular_mass_matrix_raises_dynamics_error_naming_pivot_and_state():
    m = tripodyn.models.pendulum2()
    q = np.array([[1.0, 0.2], [0.0, 0.2]])  # d = 0 in the second state
    with pytest.raises(tripodyn.DynamicsError, match=r"singular mass matrix .*coordinate .* at state 1") as e:
        m.forward_dynamics(q, np.zeros((2, 2)), np.zeros((2, 2)))
    assert e.value.status == "singular mass matrix" and e.value.state == 1 and e.value.index >= 0
    with pytest.raises(tripodyn.DynamicsError):
        m.forward_dynamics(q[1], np.zeros(2), np.zeros(2))


def test_batches_on_several_threads_give_the_same_results():
    m = tripodyn.models.tripod15()
    q, qd, qdd = random_states(m, 2000, 24)
    expected = m.inverse_dynamics(q, qd, qdd)
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        results = list(pool.map(lambda _: m.inverse_dynamics(q, qd, qdd), range(8)))
    for r in results:
        assert np.array_equal(r, expected)
