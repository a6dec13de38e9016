"""examples/python runs and draws its figure."""

import pathlib
import subprocess
import sys

import pytest

EXAMPLE = pathlib.Path(__file__).parents[2] / "examples/python/semisimple_phase_portrait.py"


def test_the_phase_portrait_example_writes_a_png(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "portrait.png"
    run = subprocess.run([sys.executable, str(EXAMPLE), str(out)], capture_output=True, text=True, check=True)
    assert "1 equilibria" in run.stdout
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 20000
