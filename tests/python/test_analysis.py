"""The analysis layer through the bindings: against the model's own equations in numpy, and the CLI's JSON."""

import numpy as np
import pytest

import tripodyn
from conftest import run_cli


def frozen_state(m, frozen, s):
    """q with the passive coordinate s and the actuated ones frozen."""
    p = m.passive_coordinates[0]
    q = np.insert(np.asarray(frozen, dtype=float), p, s)
    e = np.zeros(m.nq)
    e[p] = 1.0
    return q, e, p


def test_frozen_phase_portrait_is_the_passive_row_of_the_equations_of_motion():
    m = tripodyn.models.semisimple()
    frozen = [0.0, np.pi / 6]
    pp = m.phase_portrait(frozen=frozen, grid=(9, 5))
    c = pp.coefficients
    for i, s in enumerate(c.s):
        q, e, p = frozen_state(m, frozen, s)
        # alpha s'' + beta s'^2 + gamma = 0 with qd = e s': alpha = D_pp, beta = (C(q, e) e)_p, gamma = g_p
        assert c.alpha[i] == pytest.approx(m.mass_matrix(q)[p, p], rel=1e-12)
        assert c.beta[i] == pytest.approx(m.coriolis_times_velocity(q, e)[p], rel=1e-9, abs=1e-12)
        assert c.gamma[i] == pytest.approx(m.gravity(q)[p], rel=1e-12, abs=1e-12)
        np.testing.assert_allclose(pp.field.accel[i], -(c.beta[i] * pp.field.rate**2 + c.gamma[i]) / c.alpha[i],
                                   rtol=1e-12, atol=1e-12)
    (eq,) = pp.equilibria
    q, _, p = frozen_state(m, frozen, eq.s)
    assert abs(m.gravity(q)[p]) < 1e-9  # at rest there
    k = m.gravity_derivative(q)[p, p] / m.mass_matrix(q)[p, p]
    assert eq.type == "saddle" and eq.k == pytest.approx(k, rel=1e-6)
    assert eq.eigenvalues[0].real == pytest.approx(np.sqrt(-k), rel=1e-6)
    for tr in pp.trajectories:  # the torques the frozen coordinates need: tau = D q'' + h along the motion
        for j in range(0, len(tr.t), 300):
            q, e, p = frozen_state(m, frozen, tr.s[j])
            tau = m.inverse_dynamics(q, e * tr.rate[j], e * tr.accel[j])
            np.testing.assert_allclose(tr.torques[j], tau, rtol=1e-9, atol=1e-9)


def test_phase_portrait_equals_the_cli():
    m = tripodyn.models.semisimple()
    ref = run_cli("phase-portrait", "semisimple", "--constraint", "linear", "--coordinate", "theta2c",
                  "--through-equilibrium", "--gain", "-2", "--json")
    pp = m.phase_portrait(constraint="linear", coordinate="theta2c", through_equilibrium=True, gain=-2.0)
    assert [e.s for e in pp.equilibria] == [e["s"] for e in ref["equilibria"]]
    assert [e.type for e in pp.equilibria] == [e["type"] for e in ref["equilibria"]]


def test_push_equals_the_cli_and_its_critical_force_reaches_upright():
    m = tripodyn.models.pendulum2()
    ref = run_cli("push", "pendulum2", "--d", "0.9", "--phi0", "0.7853981633974483", "--duration", "0.5",
                  "--critical", "--json")
    p = m.push(0.7853981633974483, frozen=[0.9], duration=0.5, forces=[8.0, 9.5])
    assert p.s_upright == ref["s_upright"]
    assert p.critical.f_star_euler == ref["f_star"]["euler"]
    assert p.critical.f_star_dopri5 == ref["f_star"]["dopri5"]
    assert abs(p.critical.energy_residual_at_f_star) < 1e-9
    weak, strong = p.runs
    assert not weak.euler_crosses and not weak.dopri5_crosses and strong.euler_crosses and strong.dopri5_crosses
    assert weak.euler_t.shape == (10001,) and weak.euler_s[0] == 0.7853981633974483


def test_three_leg_stance_balances_the_robot():
    m = tripodyn.models.tripod15()
    r = m.three_leg_stance(steps=40)
    g, feet = r.gravity, ["foot_A", "foot_B", "foot_C"]
    np.testing.assert_allclose(r.thesis.forces[:, 2::3].sum(axis=1), r.platform_mass * g, rtol=1e-12)
    np.testing.assert_allclose(r.full_static.forces[:, 2::3].sum(axis=1), r.total_mass * g, rtol=1e-12)
    for i in range(0, 41, 10):
        q, qd, qdd = r.q[i], r.qd[i], r.qdd[i]
        for k, f in enumerate(feet):  # the feet stand where they were put
            np.testing.assert_allclose(m.contact_position(f, q), r.feet[k], atol=1e-9)
        # D qdd + h = tau + J^T lambda: the legs' motors and the ground hold the whole robot
        J = np.vstack([m.contact_jacobian(f, q) for f in feet])
        tau = np.concatenate([np.zeros(6), r.full_dynamic.tau[i]])
        lhs = m.mass_matrix(q) @ qdd + m.nonlinear_effects(q, qd)
        np.testing.assert_allclose(lhs, tau + J.T @ r.full_dynamic.forces[i], rtol=0, atol=1e-9)


def test_analysis_options_are_checked():
    s = tripodyn.models.semisimple()
    with pytest.raises(ValueError, match="no option 'bogus'"):
        s.phase_portrait(bogus=1)
    with pytest.raises(ValueError, match="grid"):
        s.phase_portrait(grid=(1, 5))
    with pytest.raises(ValueError, match="constraint: expected frozen, linear"):
        s.phase_portrait(constraint="spline")
    with pytest.raises(ValueError, match="expected two numbers"):
        s.phase_portrait(range="wide")
    with pytest.raises(ValueError, match="steps"):
        tripodyn.models.tripod15().three_leg_stance(steps=10**6)
    with pytest.raises(ValueError, match="forces"):
        tripodyn.models.pendulum2().push(0.5, forces=[1.0] * 65)
    assert not hasattr(tripodyn.models.leg3(), "phase_portrait")  # no passive coordinate: no analysis compiled
    assert not hasattr(tripodyn.models.leg3(), "three_leg_stance")
