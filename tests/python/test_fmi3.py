"""The FMI 3.0 FMUs (target/fmu3/*.fmu): static conformance (fmpy validate, the FMI 3.0 XSD
that ships with fmpy, fmutool -check, the exported symbols), fmpy simulations in Model
Exchange (CVode) and Co-Simulation against the FMI 2.0 FMUs of the same models, the waypoint
arrays, and the ctypes misuse suite for the FMI 3.0 functions (each case in its own process).
"""

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
MODELS = ("OrigamiRobot", "SmaHeater", "Steering", "Terrain", "CurrentProfile")
FMU3 = {m: ROOT / "target" / "fmu3" / f"{m}.fmu" for m in MODELS}
FMU2 = {m: ROOT / "target" / "fmu" / f"{m}.fmu" for m in MODELS}
DRIVER = Path(__file__).with_name("misuse3_driver.py")
OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4

# Every FMI 3.0 function (fmi3Functions.h of FMI 3.0), written out here on purpose.
TYPES = ("Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64",
         "UInt64", "Boolean", "String", "Binary", "Clock")
FMI3_FUNCTIONS = {
    "fmi3GetVersion", "fmi3SetDebugLogging", "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation", "fmi3InstantiateScheduledExecution", "fmi3FreeInstance",
    "fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3EnterEventMode",
    "fmi3Terminate", "fmi3Reset",
    *(f"fmi3Get{t}" for t in TYPES), *(f"fmi3Set{t}" for t in TYPES),
    "fmi3GetNumberOfVariableDependencies", "fmi3GetVariableDependencies", "fmi3GetFMUState",
    "fmi3SetFMUState", "fmi3FreeFMUState", "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState", "fmi3DeserializeFMUState", "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative", "fmi3EnterConfigurationMode", "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal", "fmi3GetIntervalFraction", "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction", "fmi3SetIntervalDecimal", "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal", "fmi3SetShiftFraction", "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates", "fmi3EnterContinuousTimeMode", "fmi3CompletedIntegratorStep",
    "fmi3SetTime", "fmi3SetContinuousStates", "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators", "fmi3GetContinuousStates", "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators", "fmi3GetNumberOfContinuousStates", "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives", "fmi3DoStep", "fmi3ActivateModelPartition",
}


def fmu3(model):
    p = FMU3[model]
    if not p.is_file():
        pytest.fail(f"{p} does not exist: run `cargo run --release --bin build-fmu` first")
    return p


@pytest.fixture(scope="session")
def extracted3(tmp_path_factory):
    out = {}
    for m in MODELS:
        d = tmp_path_factory.mktemp(f"fmu3-{m}")
        with zipfile.ZipFile(fmu3(m)) as z:
            z.extractall(d)
        out[m] = d
    return out


def test_the_fmi3_function_list_is_complete():
    assert len(FMI3_FUNCTIONS) == 75


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validate_reports_nothing(model):
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(fmu3(model))) == []


@pytest.mark.parametrize("model", MODELS)
def test_xmllint_against_the_fmi3_schema(model, extracted3):
    import fmpy

    xsd = Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3ModelDescription.xsd"
    assert xsd.is_file()
    xmllint = shutil.which("xmllint")
    assert xmllint, "xmllint (Debian libxml2-utils) is not installed"
    r = subprocess.run([xmllint, "--noout", "--schema", str(xsd),
                        str(extracted3[model] / "modelDescription.xml")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "validates" in r.stderr


def run_fmutool(path):
    fmutool = shutil.which("fmutool", path=os.path.dirname(sys.executable)) or shutil.which("fmutool")
    assert fmutool, "fmutool (fmu-manipulation-toolbox) is not installed"
    return subprocess.run([fmutool, "-input", str(path), "-check"], capture_output=True, text=True,
                          timeout=300)


@pytest.mark.parametrize("model", MODELS)
def test_fmutool_check_knows_fmi3_and_passes(model):
    r = run_fmutool(fmu3(model))
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "compliant with FMI-3.0" in out, out
    assert "No semantic error against the FMI-3 standard" in out, out


def test_fmutool_check_finds_an_fmi3_error(extracted3, tmp_path):
    """fmutool really checks FMI 3.0: an output missing from <ModelStructure> is reported."""
    xml = (extracted3["Steering"] / "modelDescription.xml").read_text()
    first_output = xml.index("<Output valueReference=")
    end = xml.index("/>", first_output) + 2
    broken = xml[:first_output] + xml[end:]
    bad = tmp_path / "Steering.fmu"
    with zipfile.ZipFile(fmu3("Steering")) as src, zipfile.ZipFile(bad, "w") as dst:
        for item in src.infolist():
            data = broken.encode() if item.filename == "modelDescription.xml" else src.read(item)
            dst.writestr(item, data)
    r = run_fmutool(bad)
    out = r.stdout + r.stderr
    assert "is not listed in <Output>" in out, out
    assert "semantic error(s) against the FMI-3 standard" in out, out


@pytest.mark.parametrize("model", MODELS)
def test_binary_and_exact_fmi3_symbols(model, extracted3):
    d = extracted3[model]
    binaries = sorted(str(p.relative_to(d)) for p in (d / "binaries").rglob("*") if p.is_file())
    so = f"binaries/x86_64-linux/{model}.so"
    # The Windows DLL is there when the cross toolchain was (scripts/test installs it; its
    # exports are checked with objdump in tests/windows_wine.rs); nothing else ever is.
    assert so in binaries and set(binaries) <= {so, f"binaries/x86_64-windows/{model}.dll"}, \
        binaries
    nm = shutil.which("nm")
    assert nm, "nm (Debian binutils) is not installed"
    r = subprocess.run([nm, "-D", "--defined-only", str(d / so)], capture_output=True,
                       text=True, check=True)
    exported = {line.split()[-1] for line in r.stdout.splitlines() if line.strip()}
    assert exported == FMI3_FUNCTIONS, (exported - FMI3_FUNCTIONS, FMI3_FUNCTIONS - exported)


@pytest.mark.parametrize("model", MODELS)
def test_token_and_interfaces(model):
    from fmpy import read_model_description

    md3 = read_model_description(str(fmu3(model)))
    md2 = read_model_description(str(FMU2[model]))
    assert md3.fmiVersion == "3.0"
    assert md3.instantiationToken.startswith("{") and md3.instantiationToken != md2.guid
    assert md3.modelExchange.modelIdentifier == md3.coSimulation.modelIdentifier == model
    # Capability flags from the XML itself: fmpy 0.3.32 reads the FMI 2.0 spelling
    # providesDirectionalDerivative for FMI 3.0 too and so never sees the FMI 3.0 attribute
    # providesDirectionalDerivatives (plural, as the FMI 3.0 XSD has it).
    import xml.etree.ElementTree as ET

    with zipfile.ZipFile(fmu3(model)) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    for element in ("ModelExchange", "CoSimulation"):
        flags = root.find(element).attrib
        for key in ("providesDirectionalDerivatives", "providesAdjointDerivatives",
                    "canGetAndSetFMUState", "canSerializeFMUState"):
            assert flags[key] == "true", (element, key)
        assert flags["providesPerElementDependencies"] == "false"
    cs = root.find("CoSimulation").attrib
    assert cs["hasEventMode"] == "false" and cs["providesIntermediateUpdate"] == "false"
    assert md3.coSimulation.canGetAndSetFMUstate
    # The same derivatives, states and outputs as the FMI 2.0 FMU, with the same value
    # references (arrays aside) and the same dependencies.
    deps2 = {u.variable.name: sorted(d.name for d in (u.dependencies or [])) for u in md2.outputs}
    deps3 = {u.variable.name: sorted(d.name for d in (u.dependencies or [])) for u in md3.outputs}
    assert deps2 == deps3
    assert [u.variable.name for u in md2.derivatives] == [u.variable.name for u in md3.derivatives]
    v2 = {v.name: v for v in md2.modelVariables}
    for v in md3.modelVariables:
        if v.name in v2:
            assert v.valueReference == v2[v.name].valueReference, v.name
            assert v.unit == v2[v.name].unit, v.name
    assert sum(v.causality == "independent" for v in md3.modelVariables) == 1


def test_waypoints_are_arrays_with_the_fmi2_starts():
    from fmpy import read_model_description

    md3 = read_model_description(str(fmu3("Steering")))
    md2 = read_model_description(str(FMU2["Steering"]))
    v3 = {v.name: v for v in md3.modelVariables}
    v2 = {v.name: v for v in md2.modelVariables}
    for name in ("x_wp", "y_wp"):
        a = v3[name]
        assert [d.start for d in a.dimensions] == ["32"] or [int(d.start) for d in a.dimensions] == [32]
        starts = [float(s) for s in str(a.start).split()]
        assert starts == [float(v2[f"{name}[{k}]"].start) for k in range(1, 33)]
        assert a.valueReference == v2[f"{name}[1]"].valueReference
        assert f"{name}[1]" not in v3
    assert v3["n_wp"].type == "Int32"


SCENARIOS = {
    "OrigamiRobot": {"tau_A": 0.02, "tau_B": 0.01},
    "SmaHeater": {"I_A": 1.5},
    # Hot wheels and a heading off the first segment: the controller turns (mode changes).
    "Steering": {"T_A": 330.0, "T_B": 330.0, "Phi": 1.0},
    # Wheel A's contact point on the first default patch: F_A follows the soil force.
    "Terrain": {"x_contact_A": 3.0, "y_contact_A": 5.0},
    # The default profile: wheel A's current ramps up at 2 s.
    "CurrentProfile": {},
}


def simulate(path, fmi_type, model, **kw):
    from fmpy import simulate_fmu

    extra = {}
    if model in ("Steering", "Terrain", "CurrentProfile") and fmi_type == "ModelExchange":
        # No continuous states: CVode cannot start on the output grid; Euler takes the events.
        extra = {"solver": "Euler", "step_size": 0.01}
    return simulate_fmu(str(path), fmi_type=fmi_type, stop_time=3.0, output_interval=0.01,
                        start_values=SCENARIOS[model], **extra, **kw)


@pytest.mark.parametrize("fmi_type", ("ModelExchange", "CoSimulation"))
@pytest.mark.parametrize("model", MODELS)
def test_fmpy_run_equals_the_fmi2_run(model, fmi_type):
    """The same scenario through fmpy on the FMI 2.0 and the FMI 3.0 FMU. Both layers call the
    same model, the same caching and the same embedded solver, and fmpy's CVode sees the same
    right-hand side: the results agree bit for bit (tolerance 0)."""
    r2 = simulate(FMU2[model], fmi_type, model)
    r3 = simulate(fmu3(model), fmi_type, model)
    # 301 output points (Euler of the controller adds its event instants to both).
    assert len(r2) == len(r3) >= 301
    common = [c for c in r2.dtype.names if c in r3.dtype.names]
    # The terrain has 4 outputs and a counter, the profile 2 and a counter.
    assert len(common) >= {"Terrain": 5, "CurrentProfile": 3}.get(model, 10)
    for c in common:
        assert np.array_equal(r2[c], r3[c]), (c, float(np.max(np.abs(r2[c] - r3[c]))))
    # Not a trivially constant run.
    moving = {"OrigamiRobot": "x", "SmaHeater": "T_A", "Steering": "mode", "Terrain": "F_A",
              "CurrentProfile": "I_A"}[model]
    assert np.ptp(r3[moving]) > 0, moving


def test_cs_output_follows_me_to_the_solver_tolerance():
    """The FMI 3.0 robot in CS (embedded Dormand-Prince, rtol 1e-6 from the DefaultExperiment)
    against ME (fmpy's CVode, rtol 1e-6): two different solvers, so they agree to the
    accumulated solver error, measured at about 2e-5 m and 1.2e-5 rad after 3 s. Bound:
    5e-5 * max(1, max |value|) for the positions, heading and speed, 1e-7 m for the radii."""
    me = simulate(fmu3("OrigamiRobot"), "ModelExchange", "OrigamiRobot")
    cs = simulate(fmu3("OrigamiRobot"), "CoSimulation", "OrigamiRobot")
    for c in ("x", "y", "Phi", "v", "R_A", "R_B"):
        scale = max(1.0, float(np.max(np.abs(me[c]))))
        tol = 1e-7 if c.startswith("R_") else 5e-5 * scale
        assert float(np.max(np.abs(me[c] - cs[c]))) < tol, c
    assert float(np.ptp(me["x"])) > 0.1


# --------------------------------------------------------------------------------------------
# The misuse suite.


@pytest.fixture(scope="session")
def robot_vrs():
    from fmpy import read_model_description

    md = read_model_description(str(fmu3("OrigamiRobot")))
    return md.instantiationToken, {v.name: v.valueReference for v in md.modelVariables}


def run_case(case, extracted3, robot_vrs):
    token, vrs = robot_vrs
    d = extracted3["OrigamiRobot"]
    lib = d / "binaries" / "x86_64-linux" / "OrigamiRobot.so"
    r = subprocess.run(
        [sys.executable, str(DRIVER), case, str(lib), token, str(d / "resources") + os.sep,
         json.dumps(vrs)],
        capture_output=True, text=True, timeout=300, cwd=str(DRIVER.parent))
    assert r.returncode == 0, (
        f"misuse case {case!r} crashed or failed (exit {r.returncode}; negative = signal)\n"
        f"stdout:\n{r.stdout}\nstderr:\n{r.stderr}")
    lines = [l for l in r.stdout.splitlines() if l.startswith("{")]
    out = json.loads(lines[-1])
    return out["result"], out["messages"]


@pytest.fixture
def case(extracted3, robot_vrs):
    return lambda name: run_case(name, extracted3, robot_vrs)


def test_misuse_wrong_token_and_arguments(case):
    res, msgs = case("wrong_token")
    assert res["right_token_not_null"] and res["cs_not_null"], res
    for key in ("wrong_token_is_null", "null_token_is_null", "null_name_is_null", "empty_name_is_null",
                "event_mode_is_null", "null_logger_wrong_token_is_null"):
        assert res[key], key
    assert res["wrong_token_logged"]
    assert any("hasEventMode" in m["message"] and m["status"] == ERROR for m in msgs)


def test_misuse_wrong_call_order(case):
    res, _ = case("call_order")
    for key in ("me_set_time_in_instantiated", "me_exit_init_in_instantiated",
                "me_derivatives_in_instantiated", "me_terminate_in_instantiated",
                "me_enter_ct_in_instantiated"):
        assert res[key] == ERROR, key
        assert res[key + "_illegal_logged"], key
        assert res[key + "_reset"] == OK, key
    assert res["cs_do_step_before_init"] == ERROR
    # After the error the instance is in Terminated: still no step.
    assert res["cs_do_step_after_error"] == ERROR
    assert res["cs_enter_init_twice"] == ERROR
    assert res["cs_step_past_stop"] == ERROR and res["cs_step_past_stop_logged"]
    assert res["cs_wrong_point"] == ERROR


def test_misuse_null_pointers(case):
    res, _ = case("null_pointers")
    assert res["null_instance"] == ERROR
    for key in ("get_null_values", "get_null_vrs", "set_null_values", "get_state_null_slot",
                "deserialize_null_bytes", "directional_null_seed", "do_step_null_outputs"):
        assert res[key] == ERROR, key
    for key in ("get_null_values", "get_null_vrs", "set_null_values", "get_state_null_slot",
                "deserialize_null_bytes", "directional_null_seed"):
        assert res[key + "_logged"], key
    # Zero-length arrays may come as NULL.
    assert res["zero_length_nulls"] == OK and res["zero_length_boolean"] == OK


def test_misuse_nan_and_non_finite(case):
    res, _ = case("nan")
    for key in ("input_nan", "input_inf", "states_nan", "time_nan"):
        assert res[key] == ERROR, key
        assert res[key + "_logged"], key
    for key in ("step_nan", "step_negative", "point_nan"):
        assert res[key] == ERROR, key
    assert res["out_of_domain"] in (DISCARD, ERROR), res["out_of_domain"]
    assert res["out_of_domain_all_finite_if_ok"]


def test_misuse_corrupted_blobs(case):
    res, _ = case("corrupted_blob")
    assert res["magic"] == "RSFMI3ST"
    assert res["good"] == OK
    checks = {
        "flipped": "checksum mismatch",
        "truncated": "serialized FMU state",
        "fmi2_magic": "this is a serialized FMI 2.0 FMU state; an FMI 3.0 FMU cannot restore it",
        "garbage": "wrong magic",
        "nan_time": "invalid time",
        "into_me": "CoSimulation instance, this one is ModelExchange",
    }
    for key, text in checks.items():
        assert res[key] == ERROR, key
        assert any(text in m for m in res[key + "_msg"]), (key, res[key + "_msg"])
    assert res["empty"] == ERROR


def test_misuse_many_instances(case):
    res, _ = case("many_instances")
    assert res["instantiated"] == 1000
