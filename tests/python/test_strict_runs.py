"""Every scenario in scenarios/ and every SSP archive in target/systems/ run as the strictest
importers run them: the project's runner with `--strict` (any status other than fmi2OK from any
FMU call ends the run, as in fmusim and OMSimulator), in Model Exchange and in Co-Simulation;
and fmpy on the same scenarios (simulate_fmu, ME with CVode and CS) and on the archives as
released (simulate_ssp, no extra arguments: test_systems.py and test_terrain_system.py, which
this module compares with the runner). All reach their stop time and agree.

fmpy's runs of a scenario are set up from the scenario file: its parameters, start values and
constant inputs as start values, its temperature profile as fmpy's input table, the built-in
soil force of `where = "always"` as the FMU's parameters, the asymmetry added to R_A's start.
The first case of a sweep is the one run (a plateau sweep's first case moves the profile
points after the plateau, as the runner does). Scenarios on soil patches (fig14, fig19: a
terrain beside the robot, which simulate_fmu cannot couple) are run by the runner only; the
archive ClosedLoopPatches.ssp is the terrain's run through fmpy.

How close fmpy comes: fmpy holds every input between its output points (its CVode right-hand
side and its Co-Simulation loop set inputs at the output grid only), and its CVode runs at
fmpy's default tolerance; the runner ramps the profile inside its steps. Measured on fig11:
8 cm and 0.034 rad apart after the 36 m of the manoeuvre (ME), 2 cm and 0.004 rad (CS). The
forced scenarios are chaotic (largest Lyapunov exponent near 36 1/s): there the runs are
compared over their first 0.1 s (measured: 1e-5 m apart at fmpy's rtol 1e-6), and must
otherwise reach the stop time; fmpy's CVode gets output intervals of at most 1 ms there, since
it takes at most 500 steps per interval and fmpy offers no way to raise that.
"""

import json
import subprocess
import tomllib
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT

SCENARIOS = sorted((ROOT / "scenarios").glob("*.toml"))
SYSTEMS = sorted((ROOT / "target" / "systems").glob("*.ssp"))
# Not run through fmpy (module docstring).
RUNNER_ONLY = {"fig14", "fig19"}
# The 400 phases of fig23 in Co-Simulation: the first 20 (all 400 run in Model Exchange).
CS_CASES = {"fig23": 20}


def load(path: Path) -> dict:
    with open(path, "rb") as f:
        return tomllib.load(f)


def runner(rust_runner, *args, timeout=600):
    r = subprocess.run([str(rust_runner), "run", "--no-build", "--strict", *map(str, args)],
                       capture_output=True, text=True, timeout=timeout)
    return r


@pytest.fixture(scope="module")
def strict_summaries(rust_runner, tmp_path_factory):
    """The runner's records of every scenario (every case) in both interfaces, strict."""
    d = tmp_path_factory.mktemp("strict")
    out = {}
    for interface in ("--me", "--cs"):
        files = [f for f in SCENARIOS if f.stem not in CS_CASES or interface == "--me"]
        runs = [(files, [])] + ([([ROOT / "scenarios" / f"{n}.toml"], ["--cases", str(k)])
                                 for n, k in CS_CASES.items()] if interface == "--cs" else [])
        records = []
        for k, (fs, extra) in enumerate(runs):
            summary = d / f"summary{interface}{k}.json"
            r = runner(rust_runner, *fs, interface, "--summary", summary, "--summary-only", *extra)
            assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-4000:]
            records += json.loads(summary.read_text())["runs"]
        out[interface] = records
    return out


@pytest.mark.parametrize("interface", ("--me", "--cs"))
def test_every_scenario_runs_strictly_to_its_stop_time(strict_summaries, interface):
    records = strict_summaries[interface]
    seen = {Path(r["file"]).stem for r in records}
    assert seen == {f.stem for f in SCENARIOS}, seen ^ {f.stem for f in SCENARIOS}
    for r in records:
        name = Path(r["file"]).stem
        stop = load(ROOT / "scenarios" / f"{name}.toml")["stop_time"]
        assert r["status"] == "ok", (name, r.get("case"), r.get("message"))
        assert r["final"]["time"] == pytest.approx(stop, abs=1e-9), (name, r["final"]["time"])
    # Every case of every sweep in Model Exchange (fig23: 400 phases).
    if interface == "--me":
        assert sum(Path(r["file"]).stem == "fig23" for r in records) == 400


@pytest.mark.parametrize("interface", ("--me", "--cs"))
@pytest.mark.parametrize("system", SYSTEMS, ids=lambda p: p.stem)
def test_every_archive_runs_strictly_to_its_stop_time(rust_runner, system, interface, tmp_path):
    import xml.etree.ElementTree as ET
    import zipfile

    r = runner(rust_runner, system, interface, "--out", tmp_path)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-4000:]
    with zipfile.ZipFile(system) as z:
        ssd = ET.fromstring(z.read("SystemStructure.ssd"))
    stop = float(ssd.find("{http://ssp-standard.org/SSP1/SystemStructureDescription}DefaultExperiment").get("stopTime"))
    csv = np.genfromtxt(tmp_path / f"{system.stem}.csv", delimiter=",", names=True)
    assert csv["time"][-1] == pytest.approx(stop, abs=1e-9)
    for c in csv.dtype.names:
        assert np.all(np.isfinite(csv[c])), c


def fmpy_setup(sc: dict):
    """fmpy's start values and input table for scenario `sc` (module docstring)."""
    start = dict(sc.get("parameters", {})) | dict(sc.get("start", {})) | dict(sc.get("inputs", {}))
    forcing = sc.get("forcing")
    if forcing is not None:
        assert forcing.get("where") == "always"
        start |= {k: forcing[k] for k in ("delta1", "omega1", "omega2", "delta2_A", "delta2_B", "rho")
                  if k in forcing}
    sweep = sc.get("sweep")
    prof = dict(sc["profile"]) if "profile" in sc else None
    if sweep is not None:
        first = sweep["values"][0] if "values" in sweep else sweep["linspace"][0]
        if sweep["key"] == "plateau":
            # The plateau from point k to k + 1 gets the case's length; later points shift.
            k, t = sweep["plateau_index"], list(prof["time"])
            shift = first - (t[k + 1] - t[k])
            prof["time"] = t[:k + 1] + [x + shift for x in t[k + 1:]]
        else:
            keys = [k for k in ("delta2_A", "delta2_B") if sweep["key"] == "delta2"] or [sweep["key"]]
            for k in keys:
                start[k] = first
    asymmetry = sc.get("analysis", {}).get("asymmetry", 0.0)
    if asymmetry:
        from fmpy import read_model_description

        md = read_model_description(str(ROOT / "target" / "fmu" / "OrigamiRobot.fmu"))
        r_a = next(float(v.start) for v in md.modelVariables if v.name == "R_A")
        start["R_A"] = r_a + asymmetry
    signal = None
    if prof is not None:
        names = [k for k in prof if k != "time"]
        signal = np.array(list(zip(prof["time"], *(prof[k] for k in names))),
                          dtype=[("time", float)] + [(k, float) for k in names])
    return start, signal


FMPY_SCENARIOS = [f for f in SCENARIOS if f.stem not in RUNNER_ONLY]


@pytest.mark.parametrize("fmi_type", ("ModelExchange", "CoSimulation"))
@pytest.mark.parametrize("scenario", FMPY_SCENARIOS, ids=lambda p: p.stem)
def test_fmpy_runs_every_scenario_and_agrees_with_the_runner(rust_runner, scenario, fmi_type, tmp_path):
    from fmpy import simulate_fmu

    sc = load(scenario)
    start, signal = fmpy_setup(sc)
    stop, dt = sc["stop_time"], sc["output_interval"]
    forced = "forcing" in sc
    # The runner's run of the scenario's first case, through the same interface, strict.
    interface = "--me" if fmi_type == "ModelExchange" else "--cs"
    r = runner(rust_runner, scenario, interface, "--cases", "1", "--out", tmp_path)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-4000:]
    ref_csv = next(tmp_path.glob(f"{sc['name']}*.csv"))
    ref = np.genfromtxt(ref_csv, delimiter=",", names=True)
    signals = ("x_G", "y_G", "Phi", "R_A", "R_B")
    kw = {"input": signal} if signal is not None else {}
    if forced and fmi_type == "ModelExchange":
        # CVode takes at most 500 steps per output interval (fmpy sets no mxstep): give it
        # intervals the 300 rad/s forcing allows, and a tolerance that resolves it.
        kw |= {"relative_tolerance": 1e-6}
        dt = min(dt, 1e-3)
    res = simulate_fmu(str(ROOT / "target" / "fmu" / "OrigamiRobot.fmu"), fmi_type=fmi_type,
                       stop_time=stop, output_interval=dt, start_values=start, output=list(signals), **kw)
    assert res["time"][-1] == pytest.approx(stop, abs=1e-6 * stop), res["time"][-1]
    # fmpy adds rows at events: compare on the runner's grid. A forced run is chaotic (its
    # Lyapunov exponent near 36 1/s turns a difference of 1e-8 into centimetres within half a
    # second): compared over its first 0.1 s.
    t = ref["time"]
    window = t <= 0.1 if forced else np.ones_like(t, dtype=bool)
    gap = {s: float(np.max(np.abs(np.interp(t[window], res["time"], res[s]) - ref[s][window]))) for s in signals}
    position, heading, radius = (0.2, 0.05, 0.025) if not forced else (1e-4, 1e-4, 1e-4)
    assert max(gap["x_G"], gap["y_G"]) < position and gap["Phi"] < heading, gap
    assert max(gap["R_A"], gap["R_B"]) < radius, gap
