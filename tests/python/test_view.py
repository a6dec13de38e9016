"""m.view(t, q, path): the viewer page of `tripodyn view` from numpy arrays. The page's motion JSON is read
back out of the HTML and compared with the model's contact_position (to the bit: the same generated code) and
with leg3's closed-form forward kinematics (an independent computation); bad arguments are ValueErrors naming
the argument, and write nothing."""

import json
import math
import os
import pathlib
import re
import shutil
import subprocess

import numpy as np
import pytest

import tripodyn
from conftest import same_bits

THREE_JS = pathlib.Path(os.environ.get("TRIPODYN_THREE_JS_DIR") or "/usr/share/javascript/three") / "three.min.js"
needs_three = pytest.mark.skipif(not THREE_JS.exists(), reason=f"three.js not installed ({THREE_JS}; apt-get install libjs-three)")


def motion_of(page):
    """The JSON object the page hands its player (window.TRIPODYN_MOTION)."""
    html = pathlib.Path(page).read_text()
    found = re.search(r"window\.TRIPODYN_MOTION = (.*);\n</script>", html)
    assert found, "no motion in the page"
    return json.loads(found.group(1))


def leg3_foot(q, r=0.12, d1=0.1, d2=0.4, d3=0.4):
    """leg3's foot (models/leg3.yaml): thesis eq. 3.4 shifted by the platform radius r (docs/thesis-errata.md)."""
    q1, q2, q3 = q
    rho = d1 + d2 * math.cos(q2) + d3 * math.cos(q2 + q3)
    return [r + rho * math.cos(q1), rho * math.sin(q1), -(d2 * math.sin(q2) + d3 * math.sin(q2 + q3))]


def leg3_run():
    m = tripodyn.models.leg3()
    run = m.simulate([0.3, -0.4, 0.9], [0.0, 0.0, 0.0], t_end=0.5, dt=0.01)
    assert run.ok and len(run.t) == 51
    return m, run


@needs_three
def test_the_page_holds_three_js_and_the_feet_where_the_kinematics_put_them(tmp_path):
    m, run = leg3_run()
    page = tmp_path / "leg3.html"
    assert m.view(run.t, run.q, page) == str(page)
    html = page.read_text()
    assert THREE_JS.read_text()[:2000].replace("</script", "<\\/script") in html  # three.js inlined
    assert "<script src" not in html  # nothing fetched when the page is opened
    motion = motion_of(page)
    assert motion["model"] == "leg3" and motion["contacts"] == ["foot"]
    assert motion["frames"] == ["hip_mount", "hip", "thigh", "shank"]
    assert same_bits(motion["t"], run.t)
    # shortest round-trip numbers: the same doubles (exact equality; JSON's -0 reads back as 0)
    assert np.array_equal(motion["P"], m.contact_position("foot", run.q))
    for q, p in zip(run.q, motion["P"]):
        assert np.allclose(p, leg3_foot(q), rtol=0, atol=1e-12)
    for q, T in zip(run.q, motion["T"]):  # the last frame's origin is the shank's: the foot's frame
        assert np.allclose(T[-3:], leg3_foot(q), rtol=0, atol=1e-12)
    assert not list(tmp_path.glob(".*tmp*"))  # the temporary was renamed


@needs_three
def test_a_run_of_simulate_is_a_trajectory(tmp_path):
    m, run = leg3_run()
    m.view(run, tmp_path / "run.html")
    m.view(run.t, run.q, tmp_path / "arrays.html")
    assert (tmp_path / "run.html").read_bytes() == (tmp_path / "arrays.html").read_bytes()
    with pytest.raises(ValueError, match="^trajectory: expected an object with t and q"):
        m.view(run.t, tmp_path / "none.html")
    assert not (tmp_path / "none.html").exists()


@needs_three
def test_the_page_uses_the_models_current_parameters(tmp_path):
    m, run = leg3_run()
    m.params.d2 = 0.5
    m.view(run.t, run.q, tmp_path / "long.html")
    for q, p in zip(run.q, motion_of(tmp_path / "long.html")["P"]):
        assert np.allclose(p, leg3_foot(q, d2=0.5), rtol=0, atol=1e-12)


@needs_three
def test_max_rows_keeps_every_kth_row_and_the_last(tmp_path):
    m, run = leg3_run()
    m.view(run.t, run.q, tmp_path / "thin.html", max_rows=10)
    k = math.ceil(50 / 9)  # 51 rows into at most 10: rows 0, k, 2k, .. and the last
    kept = list(range(0, 51, k)) + ([50] if 50 % k else [])
    assert len(kept) <= 10
    assert same_bits(motion_of(tmp_path / "thin.html")["t"], run.t[kept])


@needs_three
def test_forces_become_arrows_scaled_by_the_largest(tmp_path):
    m = tripodyn.models.tripod15()
    n = 4
    q = np.tile(m.posture, (n, 1))
    q[:, 2] += np.linspace(0.0, 0.05, n)  # the platform rises
    forces = np.random.default_rng(3).uniform(-5, 20, (n, 3, 3))
    m.view(np.linspace(0, 0.3, n), q, tmp_path / "stance.html", forces=forces)
    motion = motion_of(tmp_path / "stance.html")
    assert np.array_equal(motion["F"], forces.reshape(n, 9))
    assert motion["F_max"] == pytest.approx(np.linalg.norm(forces, axis=2).max(), rel=1e-15)
    assert motion["thickness"] == m.params.t
    for name, c in zip(m.contact_names, range(3)):
        assert np.array_equal(np.asarray(motion["P"])[:, 3 * c:3 * c + 3], m.contact_position(name, q))


def test_bad_arguments_are_value_errors_naming_them(tmp_path):
    m, run = leg3_run()
    page = tmp_path / "bad.html"
    t, q = run.t, run.q

    def refused(argument, **kwargs):
        args = {"t": t, "q": q, "path": page, **kwargs}
        with pytest.raises(ValueError, match=rf"^{argument}: "):
            m.view(**args)
        assert not page.exists()

    refused("q", q=q[:, :2])                       # (N, 2) for leg3's 3 coordinates
    refused("q", q=q[:-1])                         # one state fewer than times
    refused("q", q=q[0])                           # one state, not one a time
    refused("q", q=q.astype(np.float32))
    refused("q", q=np.asfortranarray(q))
    refused("t", t=t.reshape(-1, 1))
    refused("t", t=t[:0], q=q[:0])
    refused("t", t=t[::-1].copy())                 # times going back
    bad = q.copy()
    bad[7, 1] = np.nan
    refused("q", q=bad)
    refused("forces", forces=np.zeros((len(t), 3)))  # leg3 has one contact: (N, 1, 3)
    refused("max_rows", max_rows=1)
    with pytest.raises(OSError, match="does not exist"):
        m.view(t, q, tmp_path / "no" / "such" / "folder.html")


def test_without_three_js_nothing_is_written(tmp_path, monkeypatch):
    m, run = leg3_run()
    monkeypatch.setenv("TRIPODYN_THREE_JS_DIR", str(tmp_path / "empty"))
    with pytest.raises(FileNotFoundError, match="three.min.js"):
        m.view(run.t, run.q, tmp_path / "none.html")
    assert not list(tmp_path.iterdir())


@needs_three
def test_headless_chromium_draws_the_foot_where_contact_position_puts_it(tmp_path):
    chromium = shutil.which("chromium")
    if not chromium:
        pytest.skip("chromium not installed (apt-get install chromium)")
    m, run = leg3_run()
    page = tmp_path / "leg3.html"
    m.view(run.t, run.q, page)
    browser = subprocess.run(
        [chromium, "--headless=new", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--enable-logging=stderr", "--v=0", f"--user-data-dir={tmp_path / 'profile'}", "--window-size=800,600",
         "--virtual-time-budget=4000", "--dump-dom", f"file://{page}#selftest"],
        capture_output=True, text=True, timeout=60)
    assert browser.returncode == 0, browser.stderr
    assert "CONSOLE" not in browser.stderr  # no console message of the page
    found = re.search(r'<pre id="selftest">(.*?)</pre>', browser.stdout, re.S)
    assert found, browser.stdout[-2000:]
    result = json.loads(found.group(1))
    assert result["rows"] == 51 and result["distinct_colours"] >= 3  # the canvas is not blank
    assert len(result["feet"]) == 3
    for foot in result["feet"]:
        expected = leg3_foot(run.q[foot["row"]])
        assert np.allclose(foot["hook"], expected, rtol=0, atol=1e-12)
        assert np.allclose(foot["shown"], expected, rtol=0, atol=1e-6)  # the sphere drawn there (float32)
