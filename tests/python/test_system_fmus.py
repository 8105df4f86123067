"""The other FMUs of the system, SmaHeater.fmu, Steering.fmu, Terrain.fmu and CurrentProfile.fmu,
built by the same
command and the same FMI 2.0 layer as the robot: fmpy validate, fmutool -check, xmllint against the FMI
2.0 XSD, exactly the 44 FMI 2.0 symbols, both interfaces, and a short simulation in each
interface that checks behaviour (heating raises the temperature; the controller's currents
are piecewise constant on its sample grid, within I_max, and turn towards the waypoint)."""

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from test_conformance import ALL_FUNCTIONS

ROOT = Path(__file__).resolve().parents[2]
FMUS = {name: ROOT / "target" / "fmu" / f"{name}.fmu"
        for name in ("SmaHeater", "Steering", "Terrain", "CurrentProfile")}


@pytest.fixture(scope="module", params=sorted(FMUS))
def system_fmu(request, tmp_path_factory):
    path = FMUS[request.param]
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `cargo run --release --bin build-fmu` first")
    d = tmp_path_factory.mktemp(request.param)
    with zipfile.ZipFile(path) as z:
        z.extractall(d)
    return request.param, path, d


def test_fmpy_validate(system_fmu):
    from fmpy.validation import validate_fmu

    name, path, _ = system_fmu
    problems = validate_fmu(str(path))
    assert problems == [], f"{name}: " + "\n".join(problems)


def test_fmutool_check(system_fmu):
    name, path, _ = system_fmu
    fmutool = shutil.which("fmutool", path=str(Path(sys.executable).parent)) or shutil.which("fmutool")
    r = subprocess.run([fmutool, "-input", str(path), "-check"], capture_output=True, text=True,
                       timeout=300, stdin=subprocess.DEVNULL)
    out = r.stdout + r.stderr
    assert r.returncode == 0 and "No semantic error" in out, out


def test_xmllint(system_fmu):
    import fmpy

    name, _, d = system_fmu
    xsd = Path(fmpy.__file__).parent / "schema" / "fmi2" / "fmi2ModelDescription.xsd"
    r = subprocess.run(["xmllint", "--noout", "--schema", str(xsd), str(d / "modelDescription.xml")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "validates" in r.stderr, r.stderr


def test_exactly_the_44_symbols(system_fmu):
    name, _, d = system_fmu
    so = d / "binaries" / "linux64" / f"{name}.so"
    assert so.is_file(), so
    r = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, timeout=60)
    exported = {line.split()[-1] for line in r.stdout.splitlines() if line.strip()}
    assert exported == set(ALL_FUNCTIONS), sorted(exported ^ set(ALL_FUNCTIONS))


def test_both_interfaces(system_fmu):
    from fmpy import read_model_description

    name, path, _ = system_fmu
    md = read_model_description(str(path))
    assert md.modelExchange.modelIdentifier == name
    assert md.coSimulation.modelIdentifier == name
    assert md.coSimulation.canHandleVariableCommunicationStepSize


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_heater_heats_and_the_interfaces_agree(fmi_type):
    from fmpy import simulate_fmu

    kw = dict(stop_time=10.0, output_interval=0.01, start_values={"I_A": 8.0, "v": 2.0},
              output=["T_A", "T_B", "P_el", "P_el_A", "P_conv_A", "C_wheel"])
    r = simulate_fmu(str(FMUS["SmaHeater"]), fmi_type=fmi_type, relative_tolerance=1e-8,
                     set_stop_time=False, **kw) if fmi_type == "ModelExchange" else \
        simulate_fmu(str(FMUS["SmaHeater"]), fmi_type=fmi_type, **kw)
    # Wheel A heats, B (no current) stays at ambient; the power is I^2 R_e of wheel A.
    assert r["T_A"][-1] > 380.0 and np.all(np.diff(r["T_A"]) >= -1e-12)
    assert np.allclose(r["T_B"], 288.0)
    assert np.allclose(r["P_el"], r["P_el_A"])
    # Energy balance of wheel A: C dT/dt = P_el - P_conv (no spring motion here), with the
    # FMU's own heat capacity (2.66 J/K, docs/HEATER.md).
    t = r["time"]
    dT = np.gradient(r["T_A"], t)
    C = r["C_wheel"][0]
    assert 2.0 < C < 3.5, C
    resid = C * dT[5:-5] - (r["P_el_A"] - r["P_conv_A"])[5:-5]
    assert np.max(np.abs(resid)) < 0.02 * np.max(r["P_el_A"]), np.max(np.abs(resid))


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_controller_samples_and_turns_towards_the_waypoint(fmi_type):
    from fmpy import simulate_fmu

    # The robot at the origin heading +x, the only waypoint far to its left: the controller
    # must heat wheel A (turn left), never B, within I_max, on its 50 ms sample grid.
    # fmpy's CVode cannot start on a model without continuous states whose time events fall
    # on the output grid ("tout too close to t0"); its Euler handles the time events.
    extra = {"solver": "Euler", "step_size": 0.01} if fmi_type == "ModelExchange" else {}
    r = simulate_fmu(str(FMUS["Steering"]), fmi_type=fmi_type, stop_time=2.0, output_interval=0.01,
                     start_values={"n_wp": 1, "x_wp[1]": 0.0, "y_wp[1]": 20.0, "I_max": 10.0},
                     output=["I_A", "I_B", "mode", "waypoint"], **extra)
    assert r["I_A"].max() > 0.0 and r["I_A"].max() <= 10.0
    # Piecewise constant: changes only at multiples of T_s = 0.05 s.
    changes = r["time"][1:][np.abs(np.diff(r["I_A"])) > 0]
    assert len(changes) > 0
    assert np.all(np.abs(changes / 0.05 - np.round(changes / 0.05)) < 0.25), changes
    assert np.any(r["mode"] == 1.0), "never turning left"


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_current_profile_follows_its_points(fmi_type):
    """The default profile (the Fig. 11 manoeuvre): 0 A until 2 s, a 0.1 s ramp to 12 A on
    wheel A, held to 3.6 s, down to 5 A; the output derivative in Co-Simulation is the ramp's
    slope (the outputs depend on time alone)."""
    from fmpy import simulate_fmu

    extra = {"solver": "Euler", "step_size": 0.01} if fmi_type == "ModelExchange" else {}
    r = simulate_fmu(str(FMUS["CurrentProfile"]), fmi_type=fmi_type, stop_time=8.0, output_interval=0.01,
                     output=["I_A", "I_B"], **extra)
    t = r["time"]
    expected_a = np.interp(t, [0, 2.0, 2.1, 3.6, 3.7, 6.2, 6.3, 7.8, 7.9], [0, 0, 12, 12, 5, 5, 5, 5, 5])
    expected_b = np.interp(t, [0, 6.2, 6.3, 7.8, 7.9], [0, 0, 12, 12, 5])
    assert np.max(np.abs(r["I_A"] - expected_a)) < 1e-9
    assert np.max(np.abs(r["I_B"] - expected_b)) < 1e-9
    if fmi_type == "CoSimulation":
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        path = FMUS["CurrentProfile"]
        md = read_model_description(str(path))
        vr = {v.name: v.valueReference for v in md.modelVariables}
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                        modelIdentifier=md.coSimulation.modelIdentifier, instanceName="p")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.doStep(0.0, 2.05)
        slope = fmu.getRealOutputDerivatives([vr["I_A"], vr["I_B"]], [1, 1])
        assert slope[0] == pytest.approx(120.0, rel=1e-9) and slope[1] == 0.0
        fmu.terminate()
        fmu.freeInstance()
