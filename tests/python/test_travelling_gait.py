"""find_travelling_gait: the travelling kick-and-swing gait of tripod15 (a period-3 orbit of the return map) from
Python, checked against the CLI's `tripodyn gait --travel --json` (to the bit where the two compute the same thing),
against the return map itself (three steps with the solved landing offsets come back to s* and advance 3 L), and its
options' checks."""

import numpy as np
import pytest

import tripodyn
from conftest import run_cli

STEP_LENGTH = 0.003  # m a step
# the base step as docs/gait.md describes it: the friction-feasible step, a stiffer snap onto the swing's
# constraint, the sideways offset's smoothstep ending at the touchdown
BASE = {"preset": "friction", "kp_swing": 2500.0, "kd_swing": 100.0, "side_end": 1.0}


@pytest.fixture(scope="module")
def tripod15():
    return tripodyn.models.tripod15()


@pytest.fixture(scope="module")
def travel(tripod15):
    return tripod15.find_travelling_gait(step_length=STEP_LENGTH)


def test_the_travelling_gait_equals_the_cli(travel):
    ref = run_cli("gait", "tripod15", "--travel", str(STEP_LENGTH), "--json")
    assert travel.periodic and ref["periodic"], travel.newton_reason
    assert travel.residual == ref["residual"]
    mu = np.array([complex(a, b) for a, b in ref["floquet_multipliers"]])
    assert np.array_equal(mu, travel.floquet_multipliers)
    assert travel.stable == ref["stable"]
    assert np.array_equal(travel.section_q, ref["section_state"]["q"])
    assert np.array_equal(travel.section_qd, ref["section_state"]["qd"])
    t = ref["travel"]
    assert travel.cycle_steps == t["cycle_steps"] == 3
    assert np.array_equal(travel.cycle_translation_m, t["cycle_translation_m"])
    assert travel.cycle_heading_change_rad == t["cycle_heading_change_rad"]
    assert np.array_equal(travel.landing_offsets_m, t["landing_offsets_m"])
    assert travel.step_length_m == ref["step_length_m"]
    assert travel.heading_change_rad == ref["heading_change_rad"]
    # the CLI times each step on its sampled orbit (output every 1 ms), find_travelling_gait on the cycle's run
    np.testing.assert_allclose(travel.step_periods_s, t["step_periods_s"], rtol=1e-12, atol=0)
    assert travel.period_s == pytest.approx(ref["period_s"], rel=1e-12, abs=0)


def test_three_steps_with_its_landing_offsets_return_to_s_and_advance_three_steps(tripod15, travel):
    s, moved, turn = travel.section, np.zeros(2), 0.0
    for step, side in travel.landing_offsets_m:
        p = tripod15.gait_return_map(s, **BASE, step=step, step_side=side)
        assert p.step_ok, p.step_failure
        c, si = np.cos(turn), np.sin(turn)
        moved += np.array([[c, -si], [si, c]]) @ p.translation_m  # each step's move in its own start's frame
        turn += p.yaw_turn_rad
        s = p.next
    assert np.linalg.norm(s - travel.section) < 1e-8
    assert np.remainder(turn + np.pi, 2 * np.pi) - np.pi == pytest.approx(0.0, abs=1e-9)  # three relabellings: 2π
    theta = -0.4084  # the default direction (docs/gait.md)
    np.testing.assert_allclose(moved, 3 * STEP_LENGTH * np.array([np.cos(theta), np.sin(theta)]), rtol=0, atol=1e-8)
    np.testing.assert_allclose(moved, travel.cycle_translation_m, rtol=0, atol=1e-12)
    assert np.all(np.abs(travel.floquet_multipliers) < 1) and travel.stable
    np.testing.assert_allclose(np.sort_complex(travel.floquet_multipliers),
                               np.sort_complex(np.linalg.eigvals(travel.jacobian)), rtol=0, atol=1e-9)


def test_travelling_gait_options_are_checked(tripod15):
    with pytest.raises(ValueError, match="find_travelling_gait: step_length: expected 0 < step_length <= 0.05 m"):
        tripod15.find_travelling_gait(step_length=0.0)
    with pytest.raises(ValueError, match="find_travelling_gait: direction: expected -4 to 4 rad"):
        tripod15.find_travelling_gait(direction=5.0)
    with pytest.raises(ValueError, match="step_length: expected a finite number"):
        tripod15.find_travelling_gait(step_length=float("nan"))
    with pytest.raises(ValueError, match="find_travelling_gait: warmup_cycles: expected 0 to 100"):
        tripod15.find_travelling_gait(warmup_cycles=-1)
    with pytest.raises(ValueError, match="find_travelling_gait: jacobian: expected 'variational' or 'differences', "
                                         "got 'exact'"):
        tripod15.find_travelling_gait(jacobian="exact")
    for name in ("preset", "warmup_steps", "dt", "bogus"):
        with pytest.raises(ValueError, match=f"find_travelling_gait: no option '{name}'"):
            tripod15.find_travelling_gait(**{name: 1})
    with pytest.raises(ValueError, match="find_travelling_gait: phi_land: expected 0 < phi_land < 0.5"):
        tripod15.find_travelling_gait(phi_land=0.6)
    assert not hasattr(tripodyn.models.leg3(), "find_travelling_gait")
