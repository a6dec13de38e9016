"""The bindings give the CLI's `eval --json` results to the last bit, one state and in batches."""

import numpy as np
import pytest

from conftest import numbers, random_states, run_cli, same_bits


def runtime_params(m):
    """A change of every runtime parameter (by 5 %), so that the constants really come from m.params."""
    changed = {}
    for name, value in m.params.as_dict().items():
        try:
            setattr(m.params, name, value * 1.05)
            changed[name] = value * 1.05
        except AttributeError:  # baked
            pass
    return changed


def eval_cli(m, q, qd, qdd, params):
    args = ["eval", m.name, "--q", numbers(q), "--qd", numbers(qd), "--qdd", numbers(qdd), "--json"]
    for name, value in params.items():
        args += ["--param", f"{name}={value!r}"]
    return run_cli(*args)


@pytest.mark.parametrize("seed", [1, 2])
def test_eval_terms_equal_cli_bit_for_bit(bundled, seed):
    m = bundled
    params = runtime_params(m)
    q, qd, qdd = (x[0] for x in random_states(m, 1, seed))
    ref = eval_cli(m, q, qd, qdd, params)
    assert same_bits(m.mass_matrix(q), ref["D"])
    assert same_bits(m.coriolis(q, qd), ref["C"])
    assert same_bits(m.coriolis_times_velocity(q, qd), ref["Cqd"])
    assert same_bits(m.gravity(q), ref["g"])
    assert same_bits(m.inverse_dynamics(q, qd, qdd), ref["tau"])
    kinetic, potential = m.energies(q, qd)
    assert same_bits(kinetic, ref["kinetic"]) and same_bits(potential, ref["potential"])
    for name in m.contact_names:
        c = ref["contacts"][name]
        assert same_bits(m.contact_position(name, q), c["p"])
        assert same_bits(m.contact_jacobian(name, q), c["J"])
        assert same_bits(m.contact_jdot_qd(name, q, qd), c["Jdot_qd"])


def test_batch_equals_one_state_at_a_time(model):
    q, qd, qdd = random_states(model, 7, 3)
    tau = model.inverse_dynamics(q, qd, qdd)
    assert tau.shape == (7, model.nq)
    D = model.mass_matrix(q)
    assert D.shape == (7, model.nq, model.nq)
    K, P = model.energies(q, qd)
    assert K.shape == P.shape == (7,)
    for i in range(7):
        assert same_bits(tau[i], model.inverse_dynamics(q[i], qd[i], qdd[i]))
        assert same_bits(D[i], model.mass_matrix(q[i]))
        assert same_bits(model.coriolis(q, qd)[i], model.coriolis(q[i], qd[i]))
        assert same_bits(K[i], model.energies(q[i], qd[i])[0]) and same_bits(P[i], model.energies(q[i], qd[i])[1])
        for name in model.contact_names:
            assert same_bits(model.contact_jacobian(name, q)[i], model.contact_jacobian(name, q[i]))


def test_an_empty_batch_gives_empty_results(model):
    z = np.zeros((0, model.nq))
    assert model.inverse_dynamics(z, z, z).shape == (0, model.nq)
    assert model.mass_matrix(z).shape == (0, model.nq, model.nq)
