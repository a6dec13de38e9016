"""find_gait and gait_return_map: the periodic kick-and-swing gait of tripod15 (and of the prototype on
tripod15_rt) from Python, checked against the physics of the state it returns, the return map itself, finite
differences of it, the C++ example's output, and the CLI's `tripodyn gait --json` (to the bit); the gait found with
jacobian="differences" against the default's."""

import pathlib
import re
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import tripodyn
from conftest import cli_path, run_cli

FEET = ["foot_A", "foot_B", "foot_C"]


@pytest.fixture(scope="module")
def tripod15():
    return tripodyn.models.tripod15()


@pytest.fixture(scope="module")
def gait(tripod15):
    return tripod15.find_gait()


def test_the_gait_is_a_fixed_point_of_the_return_map(tripod15, gait):
    assert gait.periodic and gait.step_ok, gait.newton_reason
    assert gait.residual < 1e-9
    s = gait.section
    assert s.shape == (15,) and s.dtype == np.float64
    p = tripod15.gait_return_map(s)
    assert p.step_ok
    assert np.linalg.norm(p.next - s) < 1e-8  # P(s*) = s*, by a step of its own
    assert p.period_s == gait.period_s and p.impact_loss_J == gait.impact_loss_J
    assert 0.3 < gait.period_s < 0.7 and gait.impact_loss_J > 0


def test_the_section_state_stands_on_three_feet_at_rest(tripod15, gait):
    q, qd = gait.section_q, gait.section_qd
    assert q.shape == (15,) and qd.shape == (15,)
    np.testing.assert_array_equal(q[6:], gait.section[:9])  # the legs A, B, C (q7..q15) are s(0..8)
    np.testing.assert_array_equal(qd[:6], gait.section[9:])
    assert q[0] == 0 and q[1] == 0 and q[3] == 0  # the canonical frame: over the origin, yaw 0
    for f in FEET:
        assert abs(tripod15.contact_position(f, q)[2]) < 1e-12
        np.testing.assert_allclose(tripod15.contact_jacobian(f, q) @ qd, 0, atol=1e-12)


def test_the_multipliers_lie_inside_the_unit_circle(gait):
    mu = gait.floquet_multipliers
    assert mu.dtype == np.complex128 and mu.shape == (15,)
    moduli = np.abs(mu)
    assert np.all(moduli < 1) and gait.stable
    assert np.all(np.diff(moduli) <= 0)  # by decreasing modulus
    np.testing.assert_allclose(np.sort_complex(mu), np.sort_complex(np.linalg.eigvals(gait.jacobian)), rtol=0, atol=1e-9)


def test_the_jacobian_is_the_return_maps_derivative(tripod15, gait):
    s, h = gait.section, 1e-6
    for i in (0, 4, 9, 13):  # hip yaw A, hip pitch B, platform's x rate, pitch rate
        e = np.zeros(15)
        e[i] = h
        fd = (tripod15.gait_return_map(s + e).next - tripod15.gait_return_map(s - e).next) / (2 * h)
        np.testing.assert_allclose(fd, gait.jacobian[:, i], rtol=0, atol=2e-3 * max(1.0, np.abs(fd).max()))


def test_the_jacobian_by_differences_finds_the_same_gait(tripod15, gait):
    d = tripod15.find_gait(jacobian="differences")
    assert d.periodic and d.residual < 1e-9, d.newton_reason
    # two fixed points within Newton's 1e-9 of P(s) = s: the same orbit; DP by the two methods to the
    # differences' noise (steps 1e-5: about 1e-5 an entry), and the multipliers that are not the hold's
    np.testing.assert_allclose(d.section, gait.section, rtol=0, atol=1e-7)
    assert abs(d.period_s - gait.period_s) < 1e-7
    np.testing.assert_allclose(d.jacobian, gait.jacobian, rtol=0, atol=2e-4 * np.abs(d.jacobian).max())
    np.testing.assert_allclose(np.abs(d.floquet_multipliers[:4]), np.abs(gait.floquet_multipliers[:4]), rtol=1e-3)


def example_output(*args):
    """The stdout of example_kick_and_swing_gait (examples/kick_and_swing/gait_main.cpp), beside the CLI's build."""
    exe = pathlib.Path(cli_path()).parents[2] / "examples" / "example_kick_and_swing_gait"
    if not exe.exists():
        pytest.skip(f"no {exe} (cmake --build build --target example_kick_and_swing_gait)")
    return subprocess.run([str(exe), *args], capture_output=True, text=True, check=True).stdout


def same_as_example(m, g, out):
    """find_gait's g against the example's printed lines, to the digits it prints."""
    step = m.gait_return_map(g.section, **g.options)  # the example's step from s*, measured at the output samples
    numbers = lambda line: [float(x) for x in re.findall(r"[-+]?\d+\.\d+(?:e[-+]?\d+)?", line)]
    lines = out.splitlines()
    assert lines[0].startswith(f"converged after {g.newton_steps} Newton steps")
    assert abs(numbers(lines[0])[-1] - g.residual) <= 5e-4 * g.residual  # %.3e
    np.testing.assert_allclose(numbers(lines[1]), g.section, rtol=0, atol=5e-10)  # %.9f
    period, tx, ty, turn, loss = numbers(lines[2])
    assert abs(period - g.period_s) <= 5e-7 and abs(turn - g.yaw_turn_rad) <= 5e-7
    np.testing.assert_allclose([tx, ty], g.translation_m, rtol=0, atol=5e-7)
    assert abs(loss - g.impact_loss_J) <= 5e-7
    torque, normal, friction = numbers(lines[4])
    assert abs(torque - step.max_torque_Nm) <= 5e-4 and abs(normal - step.min_normal_force_N) <= 5e-4
    assert abs(friction - step.max_friction_ratio) <= 5e-5
    mu = [complex(a, b) for a, b, _ in (numbers(line) for line in lines[6:21])]
    np.testing.assert_allclose(mu, g.floquet_multipliers, rtol=0, atol=5e-7 * np.sqrt(2))


def test_the_gait_equals_the_cpp_example_to_its_printed_digits(tripod15, gait):
    gait.options = {}
    same_as_example(tripod15, gait, example_output())


def test_the_friction_preset_is_the_examples_friction_feasible_gait(tripod15):
    g = tripod15.find_gait(preset="friction", warmup_steps=6)
    assert g.periodic
    g.options = {"preset": "friction"}
    same_as_example(tripod15, g, example_output("--friction"))


def has_gait_command():
    return subprocess.run([cli_path(), "gait", "--help"], capture_output=True).returncode == 0


def same_as_cli(ref, g):
    """Every field of `tripodyn gait --json` against find_gait's: the same code on the same doubles, to the bit."""
    assert ref["periodic"] == g.periodic and ref["stable"] == g.stable
    for key in ("residual", "period_s", "step_length_m", "heading_change_rad", "motor_limit_ratio",
                "min_normal_force_N", "max_friction_ratio", "energy_per_step_J", "cost_of_transport"):
        assert ref[key] == getattr(g, key), key
    assert np.array_equal(ref["max_abs_torque_Nm"], g.max_abs_torque_Nm)
    assert np.array_equal(ref["section_state"]["q"], g.section_q)
    assert np.array_equal(ref["section_state"]["qd"], g.section_qd)
    mu = np.array([complex(re, im) for re, im in ref["floquet_multipliers"]])
    assert np.array_equal(mu, g.floquet_multipliers)
    assert ref["events"] == g.events


def test_the_gait_equals_the_cli(gait):
    if not has_gait_command():
        pytest.skip("this CLI has no gait command")
    same_as_cli(run_cli("gait", "tripod15", "--json"), gait)
    assert gait.in_place and gait.cost_of_transport is None  # the gait steps in place (docs/gait.md)
    assert gait.energy_per_step_J == gait.impact_loss_J
    assert gait.max_joint_torque_Nm == gait.max_abs_torque_Nm.max()
    assert np.all(gait.max_abs_torque_Nm[:6] == 0)  # no motor on the platform's coordinates
    assert [e["kind"] for e in gait.events] == ["lift-off", "touchdown"]
    assert gait.events[1]["contacts"] == FEET and gait.events[1]["t"] == gait.period_s


def test_the_prototype_on_tripod15_rt_equals_the_cli():
    if not has_gait_command():
        pytest.skip("this CLI has no gait command")
    m = tripodyn.models.tripod15_rt()
    m.params.M, m.params.d1, m.params.d2, m.params.d3 = 3.0, 0.04, 0.2, 0.2  # models/prototype.urdf
    g = m.find_gait()
    assert g.periodic and np.all(np.abs(g.floquet_multipliers) < 1) == g.stable
    same_as_cli(run_cli("gait", "tripod15", "--prototype", "--json"), g)
    for f in FEET:  # the section state stands on the prototype's feet
        assert abs(m.contact_position(f, g.section_q)[2]) < 1e-12


def test_find_gait_lets_other_threads_run(tripod15):
    """With the GIL held through the search, the main thread would stand still for the whole call; released, it
    keeps running: its longest pause is a small part of the call (a comparison of two times of one run)."""
    done, span = threading.Event(), []

    def search():
        start = time.monotonic()
        tripod15.find_gait(warmup_steps=0, max_iterations=1)
        span.append(time.monotonic() - start)
        done.set()

    worker = threading.Thread(target=search)
    last, longest = time.monotonic(), 0.0
    worker.start()
    while not done.is_set():
        now = time.monotonic()
        longest, last = max(longest, now - last), now
    worker.join()
    assert longest < 0.5 * span[0], (longest, span[0])


def test_gait_options_are_checked(tripod15):
    with pytest.raises(ValueError, match="no option 'bogus'"):
        tripod15.find_gait(bogus=1)
    with pytest.raises(ValueError, match="warmup_steps: expected 0 to 100"):
        tripod15.find_gait(warmup_steps=-1)
    with pytest.raises(ValueError, match="dt: expected 1e-06 to 0.1"):
        tripod15.find_gait(dt=0)
    with pytest.raises(ValueError, match="phi_land: expected 0 < phi_land < 0.5"):
        tripod15.find_gait(phi_land=0.6)
    with pytest.raises(ValueError, match="preset: expected 'gait' or 'friction'"):
        tripod15.find_gait(preset="fast")
    with pytest.raises(ValueError, match="face_feet: expected True or False"):
        tripod15.find_gait(face_feet="yes")
    with pytest.raises(ValueError, match="find_gait: jacobian: expected 'variational' or 'differences', got 'exact'"):
        tripod15.find_gait(jacobian="exact")
    with pytest.raises(ValueError, match="find_gait: jacobian: expected 'variational' or 'differences'"):
        tripod15.find_gait(jacobian=1)
    with pytest.raises(ValueError, match="phi_land: expected a finite number"):
        tripod15.find_gait(phi_land=float("nan"))
    with pytest.raises(ValueError, match=r"s: expected a float64 array of shape \(15,\)"):
        tripod15.gait_return_map(np.zeros(14))
    with pytest.raises(ValueError, match="not finite"):
        tripod15.gait_return_map(np.full(15, np.nan))
    failed = tripod15.gait_return_map(np.zeros(15))  # legs straight out: no step, a reason
    assert not failed.step_ok and failed.step_failure
    assert not hasattr(tripodyn.models.leg3(), "find_gait")


def test_the_snippet_of_docs_gait_runs():
    doc = (pathlib.Path(__file__).parents[2] / "docs/gait.md").read_text().splitlines()
    start = doc.index("<!-- snippet: gait-python -->") + 2
    code = "\n".join(doc[start:doc.index("```", start)])
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split("\n")
    assert out[0].startswith("True ")
    assert float(out[2]) < 1e-8
