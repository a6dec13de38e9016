"""Central differences in numpy agree with the emitted derivatives and the linearisation."""

import numpy as np

from conftest import random_states


def central_difference(f, x, h):
    """d f / d x, column j from x +- h e_j (f returns a vector)."""
    cols = []
    for j in range(x.size):
        e = np.zeros_like(x)
        e[j] = h
        cols.append((f(x + e) - f(x - e)) / (2 * h))
    return np.stack(cols, axis=1)


def test_inverse_dynamics_derivatives_match_central_differences(model):
    q, qd, qdd = (x[0] for x in random_states(model, 1, 11, 0.7))
    dtau_dq, dtau_dqd = model.inverse_dynamics_derivatives(q, qd, qdd)
    h = 1e-6
    fd_q = central_difference(lambda x: model.inverse_dynamics(x, qd, qdd), q, h)
    fd_qd = central_difference(lambda x: model.inverse_dynamics(q, x, qdd), qd, h)
    scale = max(1.0, np.abs(dtau_dq).max())
    np.testing.assert_allclose(dtau_dq, fd_q, rtol=0, atol=1e-7 * scale)
    np.testing.assert_allclose(dtau_dqd, fd_qd, rtol=0, atol=1e-7 * scale)
    # the batch gives the same matrices
    bq, bqd = model.inverse_dynamics_derivatives(np.stack([q, q]), np.stack([qd, qd]), np.stack([qdd, qdd]))
    assert np.array_equal(bq[1], dtau_dq) and np.array_equal(bqd[0], dtau_dqd)


def test_gravity_derivative_matches_central_differences(model):
    q = random_states(model, 1, 12, 0.7)[0][0]
    np.testing.assert_allclose(model.gravity_derivative(q), central_difference(model.gravity, q, 1e-6), rtol=0,
                               atol=1e-7 * max(1.0, np.abs(model.gravity(q)).max()))


def test_linearization_matches_central_differences_of_forward_dynamics(bundled):
    m = bundled
    q, qd, tau = (x[0] for x in random_states(m, 1, 13, 0.3))
    A, B = m.linearized_forward_dynamics(q, qd, tau)
    n = m.nq
    x = np.concatenate([q, qd])

    def xdot(state):
        return np.concatenate([state[n:], m.forward_dynamics(state[:n], state[n:], tau)])

    A_fd = central_difference(xdot, x, 1e-6)
    B_fd = central_difference(lambda t: np.concatenate([np.zeros(n), m.forward_dynamics(q, qd, t)]), tau, 1e-6)
    scale = max(1.0, np.abs(A).max())
    np.testing.assert_allclose(A, A_fd, rtol=0, atol=1e-6 * scale)
    np.testing.assert_allclose(B, B_fd, rtol=0, atol=1e-6 * max(1.0, np.abs(B).max()))
