"""The Python package `origami_robot` (python/) as a user gets it: scripts/test builds its wheel
(`pip wheel ./python`, which runs the FMU build) and installs it into a fresh venv with nothing
else; ORIGAMI_PACKAGE_PYTHON names that venv's interpreter. Every check runs in that
interpreter, so the package is tested with only what it declares."""

import json
import os
import subprocess
import tomllib
import zipfile
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT

NAMES = ("CurrentProfile", "OrigamiRobot", "SmaHeater", "Steering", "Terrain")
SYSTEMS = ("ClosedLoopPatches", "ClosedLoopSlalom", "ClosedLoopSquare", "OpenLoopFig11")


@pytest.fixture(scope="module")
def python() -> str:
    p = os.environ.get("ORIGAMI_PACKAGE_PYTHON")
    if not p or not Path(p).is_file():
        pytest.fail("ORIGAMI_PACKAGE_PYTHON must name the interpreter of a venv with the built wheel "
                    "installed (scripts/test does that: section 'python package')")
    return p


def run(python, code: str, cwd: Path) -> subprocess.CompletedProcess:
    r = subprocess.run([python, "-c", code], capture_output=True, text=True, cwd=cwd, timeout=900)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return r


def test_the_issue_one_liner_writes_a_png(python, tmp_path):
    run(python, "import origami_robot as o; r = o.simulate_system('ClosedLoopSquare', stop_time=20); "
                "o.plot(r, 'square.png')", tmp_path)
    png = (tmp_path / "square.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000


def test_the_package_ships_the_built_fmus_and_archives_and_names_them(python, tmp_path):
    r = run(python, """
import json, origami_robot as o
print(json.dumps({
    "version": o.__version__,
    "names2": o.fmu_names("2.0"), "names3": o.fmu_names("3.0"), "systems": o.system_names(),
    "fmus": {f"{n}/{v}": str(o.fmu_path(n, fmi_version=v)) for n in o.fmu_names() for v in ("2.0", "3.0")},
    "ssps": {n: str(o.ssp_path(n)) for n in o.system_names()},
    "default": str(o.fmu_path()),
}))
""", tmp_path)
    got = json.loads(r.stdout.strip().splitlines()[-1])
    with open(ROOT / "Cargo.toml", "rb") as f:
        assert got["version"] == tomllib.load(f)["package"]["version"]
    assert got["names2"] == got["names3"] == list(NAMES)
    assert got["systems"] == list(SYSTEMS)
    assert Path(got["default"]).name == "OrigamiRobot.fmu" and "2.0" in Path(got["default"]).parts
    for key, path in got["fmus"].items():
        name, version = key.split("/")
        built = ROOT / "target" / ("fmu" if version == "2.0" else "fmu3") / f"{name}.fmu"
        assert Path(path).read_bytes() == built.read_bytes(), f"{path} is not {built}"
        with zipfile.ZipFile(path) as z:
            assert f'fmiVersion="{version}"' in z.read("modelDescription.xml").decode()
    for name, path in got["ssps"].items():
        assert Path(path).read_bytes() == (ROOT / "target" / "systems" / f"{name}.ssp").read_bytes()


def test_a_wrong_name_is_refused_with_a_suggestion(python, tmp_path):
    r = subprocess.run([python, "-c", "import origami_robot as o; o.fmu_path('OrigamiRobt')"],
                       capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode != 0 and "did you mean 'OrigamiRobot'" in r.stderr, r.stderr
    r = subprocess.run([python, "-c", "import origami_robot as o; o.fmu_path(fmi_version='1.0')"],
                       capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode != 0 and "'2.0' or '3.0'" in r.stderr, r.stderr


def test_simulate_system_is_fmpy_on_the_archive_with_its_own_stop_time_and_step(python, tmp_path):
    """simulate_system = fmpy's simulate_ssp on the archive as released (the bindings it adds
    are the values the configured copies start from: the same run bit for bit), at the
    archive's stop time and step, with `time` at the end of each step."""
    r = run(python, """
import numpy as np, origami_robot as o
from origami_robot.systems import experiment
from fmpy.ssp.simulation import simulate_ssp
stop, h = experiment('OpenLoopFig11')
mine = o.simulate_system('OpenLoopFig11')
theirs = simulate_ssp(str(o.ssp_path('OpenLoopFig11')), stop_time=stop, step_size=h)
np.save('mine.npy', mine); np.save('theirs.npy', theirs)
print(stop, h)
""", tmp_path)
    stop, h = map(float, r.stdout.strip().splitlines()[-1].split())
    mine, theirs = np.load(tmp_path / "mine.npy"), np.load(tmp_path / "theirs.npy")
    assert mine.dtype.names == theirs.dtype.names
    for c in mine.dtype.names:
        if c == "time":
            assert np.array_equal(mine[c], theirs[c] + h), c
        else:
            assert np.array_equal(mine[c], theirs[c]), c
    # The archive's own experiment (30 s at 0.01 s), and the Fig. 11 manoeuvre really ran
    # (wheel A closes while heated: its radius drops by more than a centimetre).
    assert (stop, h) == (30.0, 0.01)
    assert abs(mine["time"][-1] - stop) < 1e-9 and len(mine) == round(stop / h)
    r_a = mine["robot.R_A"]
    assert r_a.max() - r_a.min() > 0.01


def test_plot_draws_an_fmpy_model_exchange_run(python, tmp_path):
    run(python, """
import origami_robot as o
from fmpy import simulate_fmu
r = simulate_fmu(str(o.fmu_path()), stop_time=4, start_values={'drive_mode': 2, 'v': 2.0},
                 output=['x_G', 'y_G', 'R_A', 'R_B', 'T_A', 'T_B'])
o.plot(r, 'robot.png', title='fmpy ME')
""", tmp_path)
    assert (tmp_path / "robot.png").read_bytes()[:4] == b"\x89PNG"
