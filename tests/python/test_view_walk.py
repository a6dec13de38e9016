"""`tripodyn view` of a walk's CSV (the layout of `tripodyn walk`: t, step, mode, q, qd_, qdd_, tau_, then the
ground's force on each foot F_<foot>_x/_y/_z): the non-numeric mode column is skipped, the page's feet are
contact_position's at the CSV's rows (to the bit: the same generated code), its arrows the CSV's forces."""

import os
import pathlib
import subprocess

import numpy as np
import pytest

import tripodyn
from conftest import cli_path
from test_view import motion_of, needs_three

FEET = ["foot_A", "foot_B", "foot_C"]


def walk_header(m):
    names = list(m.coordinate_names)
    cols = ["t", "step", "mode"] + names + [f"{p}_{n}" for p in ("qd", "qdd", "tau") for n in names]
    return cols + [f"F_{f}_{a}" for f in FEET for a in "xyz"]


def write_walk_csv(path, m, t, q, modes, forces):
    """A CSV in the walk's layout; the velocities, accelerations and torques are noise (the viewer reads q)."""
    rng = np.random.default_rng(3)
    lines = [",".join(walk_header(m))]
    for k in range(len(t)):
        rest = rng.uniform(-1, 1, 3 * m.nq)
        cells = [repr(float(t[k])), str(k // 4), modes[k]] + [repr(float(x)) for x in q[k]]
        cells += [repr(float(x)) for x in rest] + [repr(float(x)) for x in forces[k]]
        lines.append(",".join(cells))
    pathlib.Path(path).write_text("\n".join(lines) + "\n")


def view(csv, page):
    run = subprocess.run([cli_path(), "view", "tripod15", str(csv), "--max-rows", "100000", "--out", str(page)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "held at the posture" not in run.stdout  # every coordinate is in the file
    return motion_of(page)


@needs_three
def test_a_walk_csv_becomes_a_page_with_the_feet_where_contact_position_puts_them(tmp_path):
    m = tripodyn.models.tripod15()
    n = 12
    rng = np.random.default_rng(7)
    stance = np.r_[0, 0, 0.6, 0, 0, 0, np.tile([0, np.pi / 6, np.pi / 3], 3)]  # thesis Fig. 4.1's posture
    q = np.tile(stance, (n, 1))
    q += rng.uniform(-0.05, 0.05, q.shape)
    q[:, 0] += np.linspace(0, 0.3, n)  # the platform moves on: the world frame is kept along a walk
    t = np.linspace(0, 0.55, n)
    t[5] = t[4]  # a touchdown's row and the next step's start share their time
    modes = ["foot_A+foot_B+foot_C"] * 4 + ["foot_A+foot_B"] * 4 + ["foot_B+foot_C", "", "foot_A+foot_B+foot_C", "foot_C"]
    forces = rng.uniform(-3, 20, (n, 9))
    forces[9] = 0  # no foot on the ground: no force
    csv, page = tmp_path / "walk.csv", tmp_path / "walk.html"
    write_walk_csv(csv, m, t, q, modes, forces)
    motion = view(csv, page)
    assert motion["contacts"] == FEET
    assert np.array_equal(motion["t"], t)
    P = np.asarray(motion["P"]).reshape(n, 3, 3)
    for k, f in enumerate(FEET):
        assert np.array_equal(P[:, k, :], m.contact_position(f, q))
    assert np.array_equal(np.asarray(motion["F"]).reshape(n, 9), forces)
    assert motion["F_max"] == max(np.linalg.norm(forces.reshape(n, 3, 3), axis=2).ravel())


def walk_command_exists():
    return subprocess.run([cli_path(), "walk", "--help"], capture_output=True).returncode == 0


@needs_three
def test_the_csv_of_tripodyn_walk_becomes_a_page(tmp_path):
    if not walk_command_exists():
        pytest.skip("this CLI has no walk command")
    csv, page = tmp_path / "walk.csv", tmp_path / "walk.html"
    walked = subprocess.run([cli_path(), "walk", "tripod15", "--steps", "2", "--from-gait", "--out", str(csv)],
                            capture_output=True, text=True)
    assert walked.returncode == 0, walked.stderr
    header = csv.read_text().splitlines()[0].split(",")
    assert header[:3] == ["t", "step", "mode"] and "F_foot_C_z" in header
    rows = [line.split(",") for line in csv.read_text().splitlines()[1:] if line]
    data = np.array([[float(c) for i, c in enumerate(r) if i != 2] for r in rows])  # mode is a name
    names = [h for i, h in enumerate(header) if i != 2]
    col = {h: i for i, h in enumerate(names)}
    m = tripodyn.models.tripod15()
    q = np.ascontiguousarray(data[:, [col[c] for c in m.coordinate_names]])
    motion = view(csv, page)
    n = len(rows)
    assert np.array_equal(motion["t"], data[:, 0])
    P, F = np.asarray(motion["P"]).reshape(n, 3, 3), np.asarray(motion["F"]).reshape(n, 3, 3)
    for k, f in enumerate(FEET):
        assert np.array_equal(P[:, k, :], m.contact_position(f, q))
        assert np.array_equal(F[:, k, :], data[:, [col[f"F_{f}_{a}"] for a in "xyz"]])
