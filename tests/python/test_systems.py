"""The coupled systems of issue 8 (target/systems/*.ssp, written by `cargo run --release --bin
build-systems` from target/fmu/*.fmu) run by two third-party masters:

* fmpy 0.3.32's SSP master `fmpy.ssp.simulation.simulate_ssp` (Co-Simulation, fixed step);
* a container FMU built by fmu-manipulation-toolbox 2.0 (`fmucontainer`) from the same SSP,
  simulated by fmpy's `simulate_fmu` as one Co-Simulation FMU.

What the two masters really do (read from their sources, checked by the runs here)
---------------------------------------------------------------------------------------------
fmpy `simulate_ssp`:
  * sets parameters only from its `parameter_set=` argument, never from the SSD's
    ParameterBindings. The archives therefore carry each component as a configured copy of its
    FMU (`resources/<component>/<id>.fmu`): its modelDescription.xml has the binding's values as
    start values, and its binary starts from them (`resources/start_values.txt`). The archives
    run as released, with no `parameter_set` (`test_archive_structure`, `run`);
  * starts every connector at 0.0 and applies the connections only after all components have
    stepped (Jacobi). During the first step every connected input therefore sees 0.0, a 0 K
    temperature for the robot and the controller. No wiring avoids it: fmpy never reads an
    output before the first doStep, and it ignores the SSD's LinearTransformation offsets.
    The configured copies have `invalid_inputs = hold`, so the FMUs keep the inputs' start
    values for that step and report it in the log (the call returns fmi2OK); the runs are then
    the same, bit for bit, as those of a master that propagates the connections before the
    first step (`test_fmpy_runs_the_archives_as_released`). With the FMUs' default
    `invalid_inputs = refuse` fmpy raises on the robot's fmi2SetReal;
  * records one column per connector (system connectors by their bare name, component
    connectors as `component.name`), and labels the values reached at t + h with t.

The open loop's currents come from a source FMU (CurrentProfile.fmu, whose default profile is
the Fig. 11 manoeuvre): every master runs the archive with nothing fed from outside.

fmucontainer (CLI: `fmucontainer -container SYS.ssp[:STEP] [-fmu-directory DIR] [-mt]
[-sequential] [-datalog] [-debug] [-dump-json] [-fmi 2|3] ...`; `-help` lists the rest):
  * from an .ssp it reads only System, Component and Connection elements (auto-link, auto-input,
    auto-output and auto-parameter are forced off); ParameterBindings are ignored and
    parameters are not exposed: the configured copies carry the values. The container is built
    here with the toolbox's Python API (`Assembly(...).make_fmu()`, what the CLI calls):
    `container_fmu()`; `test_fmucontainer_cli_builds_the_ssp` runs the CLI itself;
  * embedded FMUs are named after their files (OrigamiRobot.fmu, ...), not the SSD's component
    names; container inputs and outputs are the SSD's system connectors;
  * STEP is the container's fixed internal step; by default the FMUs step in parallel
    (Jacobi: all inputs set from the previous outputs, all FMUs stepped, all outputs read);
  * initialization: start values are set after fmi2SetupExperiment, the FMUs are initialized
    in the topological order of the links, a loop is cut before its first FMU in the SSD's
    order ("Loop of links through the embedded FMU 'SmaHeater.fmu': it is initialized without
    the values its inputs get from the loop"), i.e. the heater starts from its own input start
    values (I = 0, v = 0, L1 = L1_0); after fmi2ExitInitializationMode every output is read,
    and the first step's inputs are those values. So the robot gets the heater's initial
    288 K, never 0 K. This is also what fmpy's first step gives with the held start values
    (288 K), and with communication steps that are binary fractions (1/32, 1/128, 1/512 s:
    fmpy's `time += h` then equals the container's `k * h` exactly) the two masters give
    identical closed-loop runs.

Communication steps: with decimal steps (0.05, 0.01, 0.002 s) the masters' times differ by
ulps (fmpy accumulates `time += h`, the container computes `k * h`); the closed loop (relay
switching, snap-through wheels) amplifies those 1e-12 differences to 0.1-2 m over a lap, and
at h = T_s = 0.05 s the Steering FMU takes a sample due at a communication point either at the
end of the step (with the held inputs) or at the start of the next one, depending on those
ulps. Largest difference between the masters in x_G, y_G on the square: 5.1 m (h = 0.05),
0.24 m (0.01), 0.22 m (0.002); in T_A, T_B on the open loop: 1.7e-11 K, 8e-10 K, 1.8e-5 K.
Hence the binary steps below.

The slalom (ClosedLoopSlalom.ssp, gates (24 k, +-5 m)) is built and both masters agree on it
exactly, but its behaviour is not tested: in co-simulation the controller is at its margin.
Closest approaches to the six gates (both masters identical):
  h = 1/32 s:  0.27 0.26 1.58 2.41 0.82 1.08 m, done at 91.6 s;
  h = 1/128 s: 0.27 2.32 0.38 1.44 0.29 1.48 m, done at 83.4 s;
  h = 1/512 s: 0.27 0.50 0.02 1.33 0.39 2.20 m, gate 6 flagged unreachable, done at 95.3 s;
against 0.28 0.43 0.03 0.31 0.28 0.92 m and 79.95 s in tests/steering_closed_loop.rs (exact
sampling, one integrator). Its path does not converge as the step shrinks (a relay switch one
step earlier changes the rest of the run).

Every run the tests check is written to target/systems/runs/<system>-<master>-<h>.csv.
"""

import functools
import io
import json
import shutil
import subprocess
import sys
import time
import tomllib
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
SYSTEMS = ROOT / "target" / "systems"
RUNS = SYSTEMS / "runs"
BUILD = "cargo run --release --bin build-systems"

SYSTEM_NAMES = ("OpenLoopFig11", "ClosedLoopSquare", "ClosedLoopSlalom")
# The FMU of each component of the systems.
IDENTIFIERS = {"currents": "CurrentProfile", "heater": "SmaHeater", "robot": "OrigamiRobot",
               "controller": "Steering", "terrain": "Terrain"}
# Communication steps [s]: binary fractions, so that both masters step at identical times.
STEPS = (1 / 32, 1 / 128, 1 / 512)
# Signals compared between masters and between steps.
SIGNALS = ("x_G", "y_G", "Phi", "T_A", "T_B")
# Closed loop: every waypoint within this distance of G (the controller's r_pass).
WAYPOINT_DISTANCE = 2.0

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
}


def ssp_path(name: str) -> Path:
    path = SYSTEMS / f"{name}.ssp"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `{BUILD}` (after `cargo run --release --bin build-fmu`)")
    return path


def ssd_root(name: str) -> ET.Element:
    with zipfile.ZipFile(ssp_path(name)) as z:
        return ET.fromstring(z.read("SystemStructure.ssd"))


def ssv_values(name: str) -> dict:
    """{(component, variable): value text} from the archive's ParameterBindings."""
    from fmpy.ssp.ssd import read_ssd

    values = {}
    for c in read_ssd(str(ssp_path(name))).system.elements:
        for binding in c.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    values[(c.name, p.name)] = (p.type, p.value)
    return values


def parameter_set(name: str):
    """fmpy's `parameter_set` argument (names `component.variable`) from the archive's .ssv."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    params = []
    for (component, variable), (kind, value) in ssv_values(name).items():
        if kind == "Boolean":  # fmpy's set_value tests `value != 0.0`: give it a number
            value = 1.0 if value in ("true", "1") else 0.0
        params.append(Parameter(name=f"{component}.{variable}", type=kind, value=value))
    return ParameterSet(parameters=params)


def container_fmu(name: str, h: float, work: Path) -> Path:
    """The container FMU of system `name` with internal step h, built from the archive as
    released (its components are configured copies: no start values to add)."""
    import logging

    from fmu_manipulation_toolbox.assembly import Assembly

    work.mkdir(parents=True, exist_ok=True)
    ssp = shutil.copy(ssp_path(name), work / f"{name}.ssp")
    logging.getLogger("fmu_manipulation_toolbox").setLevel(logging.ERROR)
    Assembly(Path(ssp).name, default_step_size=h, fmu_directory=work).make_fmu()
    fmu = work / f"{name}.fmu"
    assert fmu.is_file(), f"fmucontainer did not write {fmu}"
    return fmu


def stop_time(name: str) -> float:
    return float(ssd_root(name).find("ssd:DefaultExperiment", NS).get("stopTime"))


WALL = {}


@functools.cache
def run(name: str, master: str, h: float) -> dict:
    """One run: {signal: values at t_k = k h, k = 1..N}, plus 'time'."""
    from fmpy import simulate_fmu
    from fmpy.ssp.simulation import simulate_ssp

    stop = stop_time(name)
    n = int(round(stop / h))
    assert abs(n * h - stop) < 1e-12, "the stop time must be a multiple of the step"
    work = RUNS / f"work-{name}-{h:.9f}"
    if master == "fmpy":
        t0 = time.perf_counter()
        # As released: no parameter_set, no input.
        r = simulate_ssp(str(ssp_path(name)), stop_time=stop, step_size=h)
        WALL[(name, master, h)] = time.perf_counter() - t0
        assert len(r) >= n
        out = {c: np.asarray(r[c][:n], dtype=float) for c in r.dtype.names if c != "time"}
    else:
        fmu = container_fmu(name, h, work)
        t0 = time.perf_counter()
        r = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=stop, step_size=h,
                         output_interval=h)
        WALL[(name, master, h)] = time.perf_counter() - t0
        assert len(r) == n + 1 and abs(r["time"][-1] - stop) < 1e-9
        out = {c: np.asarray(r[c][1:], dtype=float) for c in r.dtype.names if c != "time"}
    out["time"] = h * np.arange(1, n + 1)
    RUNS.mkdir(parents=True, exist_ok=True)
    cols = ["time"] + [c for c in out if c != "time"]
    np.savetxt(RUNS / f"{name}-{master}-{h:.9f}.csv", np.column_stack([out[c] for c in cols]),
               delimiter=",", header=",".join(cols), comments="")
    shutil.rmtree(work, ignore_errors=True)
    return out


# ---------------------------------------------------------------------------------------------
# The archives.

def check_configured_copy(data: bytes, identifier: str, bound: dict, source: str):
    """An archive's copy of an FMU for one component: the binaries and documentation of the FMU
    build-fmu wrote, a modelDescription.xml that differs only in the start values of the bound
    variables (equal to the binding's values), and resources/start_values.txt listing exactly
    those values (which the binary applies at instantiation)."""
    with zipfile.ZipFile(io.BytesIO(data)) as copy, zipfile.ZipFile(FMU_DIR / f"{identifier}.fmu") as orig:
        names = set(copy.namelist()) - {"resources/start_values.txt", "resources/"}
        assert names == set(orig.namelist()) - {"resources/"}, f"{source}: {names ^ set(orig.namelist())}"
        for n in names - {"modelDescription.xml"}:
            assert copy.read(n) == orig.read(n), f"{source}: {n} differs from {FMU_DIR / identifier}.fmu (stale?)"
        mine, base = (ET.fromstring(z.read("modelDescription.xml")) for z in (copy, orig))
        starts = lambda root: {sv.get("name"): next(iter(sv)).get("start") for sv in root.iter("ScalarVariable")}
        a, b = starts(mine), starts(base)
        changed = {k for k in a if a[k] != b[k]}
        assert changed <= set(bound), f"{source}: unbound start values changed: {changed - set(bound)}"
        for k, v in bound.items():
            assert float(a[k]) == float(v), f"{source}: {k} starts at {a[k]}, the binding says {v}"
        # Nothing else differs: with the original start values put back, the same document.
        for sv in mine.iter("ScalarVariable"):
            next(iter(sv)).set("start", b[sv.get("name")]) if b[sv.get("name")] is not None else None
        assert ET.tostring(mine) == ET.tostring(base), f"{source}: the model description differs"
        lines = [line.split("=") for line in copy.read("resources/start_values.txt").decode().splitlines()
                 if line and not line.startswith("#")]
        assert {k.strip(): float(v) for k, v in lines} == {k: float(v) for k, v in bound.items()}

@pytest.mark.parametrize("name", SYSTEM_NAMES)
def test_archive_validates_against_the_ssp_1_0_schemas(name, tmp_path):
    schema = Path(__import__("fmpy").__file__).parent / "ssp" / "schema"
    with zipfile.ZipFile(ssp_path(name)) as z:
        z.extractall(tmp_path)
        names = z.namelist()
    assert "SystemStructure.ssd" in names
    checks = [("SystemStructureDescription.xsd", tmp_path / "SystemStructure.ssd")]
    checks += [("SystemStructureParameterValues.xsd", tmp_path / n) for n in names if n.endswith(".ssv")]
    for xsd, doc in checks:
        p = subprocess.run(["xmllint", "--noout", "--schema", str(schema / xsd), str(doc)],
                           capture_output=True, text=True)
        assert p.returncode == 0, f"{doc.name} fails {xsd}:\n{p.stderr}"
    from fmpy.ssp.ssd import read_ssd

    read_ssd(str(ssp_path(name)), validate=True)  # fmpy's own reading, with its validation


@pytest.mark.parametrize("name", SYSTEM_NAMES)
def test_archive_structure(name):
    root = ssd_root(name)
    assert root.get("version") == "1.0"
    system = root.find("ssd:System", NS)
    components = {c.get("name"): c for c in system.iterfind("ssd:Elements/ssd:Component", NS)}
    expected = {"heater": "SmaHeater", "robot": "OrigamiRobot"}
    if name.startswith("ClosedLoop"):
        expected["controller"] = "Steering"
    else:
        expected["currents"] = "CurrentProfile"
    assert set(components) == set(expected)
    values = ssv_values(name)
    with zipfile.ZipFile(ssp_path(name)) as z:
        for c, identifier in expected.items():
            source = components[c].get("source")
            bound = {v: text for (comp, v), (_, text) in values.items() if comp == c}
            check_configured_copy(z.read(source), identifier, bound, source)
    # The connectors fmpy records: Phi, T_A, T_B at system level.
    system_connectors = {k.get("name"): k.get("kind") for k in system.iterfind("ssd:Connectors/ssd:Connector", NS)}
    for k in ("Phi", "T_A", "T_B", "x_G", "y_G"):
        assert system_connectors.get(k) == "output"
    # Every declared component input is connected exactly once (fmpy pairs an unconnected
    # declared input with the previous input's source).
    ends = [(k.get("endElement"), k.get("endConnector")) for k in system.iterfind("ssd:Connections/ssd:Connection", NS)]
    for cname, c in components.items():
        for k in c.iterfind("ssd:Connectors/ssd:Connector", NS):
            if k.get("kind") == "input":
                assert ends.count((cname, k.get("name"))) == 1, f"{cname}.{k.get('name')}"
    # OMSimulator's annotation: a fixed-step master for this weakly coupled system.
    master = system.find("ssd:Annotations/ssc:Annotation[@type='org.openmodelica']/oms:Annotations/"
                         "oms:SimulationInformation/oms:FixedStepMaster", NS)
    assert master is not None and float(master.get("stepSize")) > 0
    # Speed-driven at 2 m/s.
    values = ssv_values(name)
    assert values[("robot", "drive_mode")] == ("Integer", "2")
    assert float(values[("robot", "v")][1]) == 2.0 and float(values[("robot", "v_ref")][1]) == 2.0


def test_fmucontainer_cli_builds_the_ssp(tmp_path):
    """The real CLI on the archive: it builds, and the container's interface is the SSD's
    system connectors (no parameters: the CLI ignores ParameterBindings)."""
    name = "ClosedLoopSquare"
    shutil.copy(ssp_path(name), tmp_path)
    cli = Path(sys.executable).parent / "fmucontainer"
    p = subprocess.run([str(cli), "-container", f"{name}.ssp:0.01", "-fmu-directory", str(tmp_path)],
                       capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode == 0, p.stdout + p.stderr
    from fmpy import read_model_description

    md = read_model_description(str(tmp_path / f"{name}.fmu"))
    exposed = {v.name: v.causality for v in md.modelVariables if v.causality in ("input", "output", "parameter")}
    system = ssd_root(name).find("ssd:System", NS)
    declared = {k.get("name"): k.get("kind") for k in system.iterfind("ssd:Connectors/ssd:Connector", NS)}
    assert exposed == declared
    # The configured copies inside make the container's robot drive at 2 m/s.
    from fmpy import simulate_fmu

    r = simulate_fmu(str(tmp_path / f"{name}.fmu"), fmi_type="CoSimulation", stop_time=2.0,
                     step_size=1 / 128, output_interval=1 / 128)
    assert r["x_G"][-1] - r["x_G"][0] > 3.5, r["x_G"][-1]


def with_policy(pset, component: str, code: int):
    """A copy of fmpy's parameter set with `component.invalid_inputs = code`."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    name = f"{component}.invalid_inputs"
    params = [p for p in pset.parameters if p.name != name]
    params.append(Parameter(name=name, type="Integer", value=str(code)))
    return ParameterSet(parameters=params)


def test_fmpy_runs_the_archives_as_released(tmp_path, capsys):
    """fmpy as released ignores the bindings (the configured copies carry them) and hands every
    connected input 0.0 for the first step. The copies' `invalid_inputs = hold` keeps each
    placeholder temperature's start value and reports it once in the log, every call returns
    fmi2OK, and the run equals a master that propagates the connections before the first step
    (fmpy itself with the connections applied once by hand before the first step, below; and
    the container, bit for bit, test_masters_agree). With `invalid_inputs = refuse` (given
    through fmpy's parameter_set) the robot refuses T_A = 0 K and fmpy raises."""
    import tempfile

    import fmpy.ssp.simulation as sim

    name, h = "ClosedLoopSquare", 1 / 32
    assert {p.name: p.value for p in parameter_set(name).parameters if p.name.endswith(".invalid_inputs")} == {
        "heater.invalid_inputs": "2", "robot.invalid_inputs": "2", "controller.invalid_inputs": "2"}
    saved, tempfile.tempdir = tempfile.tempdir, str(tmp_path)  # fmpy leaves its unzipped files
    try:
        with pytest.raises(Exception, match="fmi2SetReal"):
            sim.simulate_ssp(str(ssp_path(name)), stop_time=0.1, step_size=h,
                             parameter_set=with_policy(parameter_set(name), "robot", 1))
        capsys.readouterr()
        held = sim.simulate_ssp(str(ssp_path(name)), stop_time=2.0, step_size=h)
        log = capsys.readouterr().out
        # fmpy's own loop, with every output read after initialization and the connections
        # applied once before the first step: no input ever sees a placeholder.
        original = sim.instantiate_fmu, sim.do_step
        connections = sim.get_connections(sim.read_ssd(str(ssp_path(name))).system)
        pending = []

        def instantiate_fmu(component, *args, **kwargs):
            original[0](component, *args, **kwargs)
            for connector in component.connectors:
                if connector.kind == "output":
                    connector.value = sim.get_value(component, connector.name)
            pending.append(component)

        def do_step(component, t, step):
            if pending:
                by_path = {c.path: c for comp in pending for c in comp.connectors}
                for start, end in connections:
                    if start.parent.parent is not None and end.parent.parent is not None:
                        by_path[f"{end.parent.name}.{end.name}"].value = \
                            by_path[f"{start.parent.name}.{start.name}"].value
                pending.clear()
            original[1](component, t, step)

        sim.instantiate_fmu, sim.do_step = instantiate_fmu, do_step
        try:
            propagated = sim.simulate_ssp(str(ssp_path(name)), stop_time=2.0, step_size=h)
        finally:
            sim.instantiate_fmu, sim.do_step = original
        log_propagated = capsys.readouterr().out
    finally:
        tempfile.tempdir = saved
    # Robot and controller each hold T_A and T_B once; the heater is given nothing unusable.
    holds = [line for line in log.splitlines() if "invalid_inputs = hold" in line]
    assert len(holds) == 4, log
    assert sum("T_A keeps 288.0 K" in line for line in holds) == 2
    assert sum("T_B keeps 288.0 K" in line for line in holds) == 2
    assert "invalid_inputs = hold" not in log_propagated
    for c in SIGNALS + ("I_A", "I_B"):
        np.testing.assert_array_equal(held[c], propagated[c], err_msg=c)
    assert np.ptp(held["x_G"]) > 3.0, "the robot drove at 2 m/s (the bindings took effect)"


# ---------------------------------------------------------------------------------------------
# The two masters agree, and converge as the step shrinks.

# Largest differences allowed between the masters at the same step.
AGREE = {"OpenLoopFig11": {"x_G": 1e-3, "y_G": 1e-3, "Phi": 1e-4, "T_A": 1e-3, "T_B": 1e-3},
         # Identical stepping: anything above rounding would grow to metres (see docstring).
         "ClosedLoopSquare": dict.fromkeys(SIGNALS, 1e-6),
         "ClosedLoopSlalom": dict.fromkeys(SIGNALS, 1e-6)}


@pytest.mark.parametrize("h", STEPS)
@pytest.mark.parametrize("name", SYSTEM_NAMES)
def test_masters_agree(name, h):
    a, b = run(name, "fmpy", h), run(name, "container", h)
    for s in SIGNALS:
        diff = np.max(np.abs(a[s] - b[s]))
        assert diff <= AGREE[name][s], f"{name}, h = {h}: |{s} fmpy - container| = {diff:.3g}"


# Largest difference [m, rad] at h = 1/128 s to the run at 1/512 s. Measured (both masters):
# open loop 0.099 m, 0.0093 rad; square 0.16 m, 0.038 rad. The slalom is left out: its path
# does not converge with the step (module docstring, "The slalom").
CONVERGED = {"OpenLoopFig11": (0.2, 0.02), "ClosedLoopSquare": (0.5, 0.1)}


@pytest.mark.parametrize("master", ("fmpy", "container"))
@pytest.mark.parametrize("name", tuple(CONVERGED))
def test_converges_as_the_step_shrinks(name, master):
    """Difference to the run at the finest step: at least 3 times smaller for a 4 times
    smaller step (measured: 7-15 times), and at 1/128 s below CONVERGED."""
    fine = run(name, master, STEPS[-1])
    err = []
    for h in STEPS[:-1]:
        r = run(name, master, h)
        k = int(round(h / STEPS[-1]))
        err.append({s: np.max(np.abs(r[s] - fine[s][k - 1::k])) for s in SIGNALS})
    for s in ("x_G", "y_G", "Phi"):
        assert err[1][s] <= err[0][s] / 3, f"{name} ({master}) {s}: {err[0][s]:.3g} -> {err[1][s]:.3g}"
    position, heading = CONVERGED[name]
    assert max(err[1]["x_G"], err[1]["y_G"]) < position and err[1]["Phi"] < heading, err[1]


# ---------------------------------------------------------------------------------------------
# Behaviour.

def fig11_reference():
    """Heading of the robot alone driven by the temperatures of scenarios/fig11.toml."""
    from fmpy import simulate_fmu

    with open(ROOT / "scenarios" / "fig11.toml", "rb") as f:
        sc = tomllib.load(f)
    prof = sc["profile"]
    signal = np.array(list(zip(prof["time"], prof["T_A"], prof["T_B"])),
                      dtype=[("time", float), ("T_A", float), ("T_B", float)])
    start = dict(sc["parameters"]) | dict(sc["start"]) | dict(sc["inputs"])
    r = simulate_fmu(str(FMU_DIR / "OrigamiRobot.fmu"), fmi_type="CoSimulation", stop_time=sc["stop_time"],
                     output_interval=0.01, start_values=start, input=signal, output=["Phi"])
    return r["time"], r["Phi"]


@pytest.mark.parametrize("master", ("fmpy", "container"))
def test_open_loop_turns_as_fig11(master):
    """Left turn (A heated), straight, right turn (B held, A released), straight: the heading
    rises to the size of Fig. 11's (3.35 rad with prescribed temperatures), then comes back
    near 0, without any temperature above the controller's T_max (363 K)."""
    t_ref, phi_ref = fig11_reference()
    r = run("OpenLoopFig11", master, STEPS[1])
    t, phi = r["time"], r["Phi"]
    assert np.max(r["I_A"]) == 12.0 and np.max(r["I_B"]) == 12.0, "the profile drives the heater"
    k = int(np.argmax(phi))
    assert phi[k] == pytest.approx(phi_ref.max(), rel=0.15), (phi[k], phi_ref.max())
    assert np.min(phi[: k + 1]) > -0.05, "the first turn is to the left"
    assert 5.0 < t[k] < 20.0
    assert abs(phi[-1]) < 0.5 and abs(phi_ref[-1]) < 0.5, "the second turn undoes the first"
    assert phi[k] - phi[-1] > 0.8 * phi[k], "the right turn takes back most of the left turn"
    assert r["y_G"][k] > 0
    assert max(r["T_A"].max(), r["T_B"].max()) < 363.0
    assert min(r["T_A"].min(), r["T_B"].min()) >= 287.9


def waypoints(name):
    values = ssv_values(name)
    n = int(values[("controller", "n_wp")][1])
    return [(float(values[("controller", f"x_wp[{k}]")][1]), float(values[("controller", f"y_wp[{k}]")][1]))
            for k in range(1, n + 1)]


@pytest.mark.parametrize("master", ("fmpy", "container"))
@pytest.mark.parametrize("name", ("ClosedLoopSquare",))
def test_closed_loop_reaches_every_waypoint_below_T_max(name, master):
    """One lap of the square: every waypoint within WAYPOINT_DISTANCE of G (measured at
    1/128 s: 0.11, 1.19, 0.34, 1.03 m; lap 35.10 s), never above T_max (max 347.0 K), no
    flag raised, currents within I_max."""
    from fmpy import read_model_description

    r = run(name, master, STEPS[1])
    wps = waypoints(name)
    md = read_model_description(str(FMU_DIR / "Steering.fmu"))
    t_max = float(ssv_values(name).get(("controller", "T_max"),
                                       (None, next(v.start for v in md.modelVariables if v.name == "T_max")))[1])
    index = np.rint(r["waypoint"]).astype(int)
    assert index[-1] == len(wps), f"{name} ({master}): ended at waypoint {index[-1]} of {len(wps)}"
    done = r["time"][np.argmax(index == len(wps))]
    assert done < stop_time(name), "the DefaultExperiment must cover the whole manoeuvre"
    for k, (x, y) in enumerate(wps):
        since = np.argmax(index >= k)  # from the sample it became the target
        d = np.hypot(r["x_G"][since:] - x, r["y_G"][since:] - y).min()
        assert d <= WAYPOINT_DISTANCE, f"{name} ({master}): waypoint {k + 1} ({x}, {y}) missed by {d:.2f} m"
    assert max(r["T_A"].max(), r["T_B"].max()) <= t_max
    assert np.all(r["unreachable"] == 0) and np.all(r["current_too_low"] == 0)
    assert np.all(np.abs(r["I_A"]) <= 10.0 + 1e-9) and np.all(np.abs(r["I_B"]) <= 10.0 + 1e-9)


def test_wall_time_per_simulated_second():
    """Wall time per simulated second of the closed-loop square in each master, in one run
    (written to target/systems/runs/wall_time.json)."""
    name, h = "ClosedLoopSquare", STEPS[1]
    report = {}
    for master in ("fmpy", "container"):
        run(name, master, h)  # cached: the run the other tests checked
        report[master] = WALL[(name, master, h)] / stop_time(name)
    report["fmpy/container"] = report["fmpy"] / report["container"]
    RUNS.mkdir(parents=True, exist_ok=True)
    (RUNS / "wall_time.json").write_text(json.dumps({"system": name, "h": h, "wall_s_per_sim_s": report}, indent=2))
    assert all(np.isfinite(v) and v > 0 for v in report.values())


@pytest.mark.parametrize("master", ("fmpy", "container"))
def test_closed_loop_agrees_with_model_exchange_in_one_integrator(master):
    """The same closed loop through the three FMUs' Model Exchange interfaces in one
    error-controlled integrator (the project's Rust master, tests/closed_loop.rs, which cargo
    test runs before pytest and which writes target/systems/runs/ClosedLoopSquare-rust-me.csv):
    the third-party Co-Simulation masters follow the same path. Measured largest distance between
    the paths at the controller's sample instants over the 80 m lap, both masters alike: 0.93 m
    at 1/32 s, 0.41 m at 1/128 s, 0.24 m at 1/512 s (the heater gets each sample's currents one
    communication step late)."""
    ref_path = RUNS / "ClosedLoopSquare-rust-me.csv"
    assert ref_path.is_file(), f"{ref_path} missing: cargo test --release --test closed_loop writes it"
    ref = np.genfromtxt(ref_path, delimiter=",", names=True)
    gaps = []
    for h in STEPS[:2]:
        r = run("ClosedLoopSquare", master, h)
        # fmpy's rows and the container's are values at t_k = k h; the reference's at k T_s.
        x = np.interp(ref["time"], r["time"], r["x_G"])
        y = np.interp(ref["time"], r["time"], r["y_G"])
        keep = ref["time"] >= r["time"][0]
        gaps.append(float(np.max(np.hypot(x - ref["x_G"], y - ref["y_G"])[keep])))
    assert gaps[0] < 1.5 and gaps[1] < 0.7, f"{master}: largest gap to the ME run {gaps} m at steps {STEPS[:2]}"
    assert gaps[1] < gaps[0], f"{master}: the gap does not shrink with the step: {gaps}"


def runner_cs(name: str, h: float) -> dict:
    """The project's runner on the archive as released, Co-Simulation at step h, strict (any
    status other than fmi2OK ends the run): {column: values at t_k = k h, k = 1..N}."""
    runner = ROOT / "target" / "release" / "origami-robot"
    out = RUNS / f"runner-{name}-{h:.9f}"
    p = subprocess.run([str(runner), "run", "--no-build", "--strict", "--cs", "--step", repr(h),
                        "--out", str(out), str(ssp_path(name))], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-4000:]
    r = np.genfromtxt(out / f"{name}.csv", delimiter=",", names=True)
    # A row at every m-th communication point, m h the multiple of h nearest 0.01 s, and one
    # at the stop time.
    m = max(1, round(0.01 / h))
    rows = max(1, round(stop_time(name) / (m * h)))
    assert len(r) == rows + 1 and abs(r["time"][-1] - stop_time(name)) < 1e-9
    return m, {c: np.asarray(r[c][1:-1], dtype=float) for c in r.dtype.names}


def runner_gaps(name: str, h: float) -> dict:
    """Largest difference between fmpy's run and the runner's at the runner's rows."""
    m, b = runner_cs(name, h)
    a = run(name, "fmpy", h)
    k = len(b["time"])
    return {s: float(np.max(np.abs(a[s][m - 1::m][:k] - b[s]))) for s in SIGNALS}


# fmpy against the project's runner at the same step: the runner hands every input its
# source's value before the first step, fmpy hands 0.0 (held, for temperatures; taken, for the
# heater's speed and spring length): the first step differs, within the coupling error.
RUNNER_AGREE = {"x_G": 1e-5, "y_G": 1e-5, "Phi": 1e-5, "T_A": 1e-3, "T_B": 1e-3}


@pytest.mark.parametrize("name", SYSTEM_NAMES)
def test_the_project_runner_agrees_with_fmpy(name):
    """fmpy's SSP master and the project's (strict) on the archive as released, at the same
    binary step 1/128 s: the same Jacobi co-simulation of the same FMUs but for the first
    step's inputs (measured on the square: 5e-5 K in T_A, below 1e-6 m and rad)."""
    h = STEPS[1]
    gaps = runner_gaps(name, h)
    print(name, gaps)
    assert all(gaps[s] <= RUNNER_AGREE[s] for s in SIGNALS), f"{name}, h = {h}: fmpy - runner {gaps}"
