"""Shared fixtures of the Python binding tests (run by ctest as tripodyn_python_tests, or
PYTHONPATH=build/python TRIPODYN_CLI=build/runtime/cli/tripodyn python3 -m pytest tests/python)."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import tripodyn

BUNDLED = ["leg3", "pendulum2", "tripod15", "tripod12", "semisimple"]  # the models of `tripodyn list`
ALL_MODELS = BUNDLED + ["tripod15_rt"]


def cli_path():
    path = os.environ.get("TRIPODYN_CLI") or str(pathlib.Path(__file__).parents[2] / "build/runtime/cli/tripodyn")
    if not pathlib.Path(path).exists():
        pytest.skip(f"no tripodyn CLI at {path} (set TRIPODYN_CLI)")
    return path


def run_cli(*args):
    """The CLI's stdout, parsed as the JSON of its last line."""
    out = subprocess.run([cli_path(), *args], check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def numbers(x):
    """Comma-separated shortest round-trip decimals: the CLI reads back the same doubles."""
    return ",".join(repr(float(v)) for v in np.ravel(x))


def same_bits(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


def random_states(m, n, seed, scale=1.0):
    """n states (q, qd, qdd) of model m: the posture plus uniform noise in [-scale, scale]."""
    rng = np.random.default_rng(seed)
    q = m.posture + rng.uniform(-scale, scale, (n, m.nq))
    return q, rng.uniform(-scale, scale, (n, m.nq)), rng.uniform(-scale, scale, (n, m.nq))


@pytest.fixture(params=ALL_MODELS)
def model(request):
    return getattr(tripodyn.models, request.param)()


@pytest.fixture(params=BUNDLED)
def bundled(request):
    return getattr(tripodyn.models, request.param)()
