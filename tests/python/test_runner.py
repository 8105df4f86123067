"""The Rust scenario runner (`origami-robot fig11`) as an importer: it must load the same FMU,
and its own DOPRI5 must agree with fmpy's CVode on the same scenario.

The scenario keeps its inputs constant (a hot wheel A from t = 0): fmpy's CVode right-hand
side does not apply inputs between output points (fmpy 0.3.32, `sundials.CVodeSolver.f`), so a
ramp would be compared against fmpy's zero-order hold, not against the model."""

import subprocess

import numpy as np
import pytest

from conftest import ROOT
from test_conformance import STATES

SCENARIO = """
name = "pytest_runner"
stop_time = 1.0
output_interval = 0.05
rtol = 1e-10
atol = 1e-12
[parameters]
drive_mode = 2
[start]
v = 2.0
[inputs]
v_ref = 2.0
[profile]
time = [0.0, 1.0]
T_A  = [330.0, 330.0]
T_B  = [288.0, 288.0]
"""


@pytest.fixture(scope="module")
def runner_csv(rust_runner, fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("runner")
    scenario = d / "pytest_runner.toml"
    scenario.write_text(SCENARIO)
    r = subprocess.run(
        [str(rust_runner), "fig11", "--no-build", "--scenario", str(scenario)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert "final heading" in r.stdout, r.stdout
    csv = rust_runner.parent.parent / "scenarios" / "pytest_runner.csv"
    svg = csv.with_suffix(".svg")
    assert csv.is_file() and svg.is_file()
    assert svg.read_text().rstrip().endswith("</svg>")
    return np.genfromtxt(csv, delimiter=",", names=True)


def test_runner_writes_inputs_states_and_outputs(runner_csv, md):
    names = set(runner_csv.dtype.names)
    for n in ["time", "T_A", "T_B", "v_ref", "x_G", "y_G", "theta"] + STATES:
        assert n in names, f"{n} missing from the runner's CSV"
    assert runner_csv["time"][-1] == pytest.approx(1.0, abs=1e-12)
    assert len(runner_csv) == 21
    for n in runner_csv.dtype.names:
        assert np.all(np.isfinite(runner_csv[n])), n
    assert np.all(runner_csv["T_A"] == 330.0) and np.all(runner_csv["T_B"] == 288.0)


def test_runner_agrees_with_fmpy_cvode(runner_csv, fmu_path):
    from fmpy import simulate_fmu

    # Model Exchange named explicitly (fmpy would pick Co-Simulation); no stop time given to the
    # FMU, which refuses fmi2SetTime past it while CVode overshoots (see test_simulation.py,
    # test_fmpy_cvode_with_its_default_settings).
    res = simulate_fmu(
        str(fmu_path),
        fmi_type="ModelExchange",
        set_stop_time=False,
        stop_time=1.0,
        relative_tolerance=1e-10,
        output_interval=0.05,
        start_values={"drive_mode": 2, "v": 2.0, "v_ref": 2.0, "T_A": 330.0, "T_B": 288.0},
        output=STATES,
    )
    last = res[-1]
    assert last["time"] == pytest.approx(1.0)
    for n in STATES:
        a, b = float(last[n]), float(runner_csv[n][-1])
        # CVode's global error at rtol 1e-10 is ~1e-6 on the oscillating radius rates; the
        # runner's DOPRI5 at rtol 1e-10 agrees with its own rtol 1e-12 run to ~1e-9. A wrong
        # input, state order or call sequence would differ by orders of magnitude more.
        assert abs(a - b) <= 1e-4 * abs(b) + 1e-6, f"{n}: fmpy CVode {a!r} vs runner DOPRI5 {b!r}"


RAMP_SCENARIO = """
name = "pytest_runner_ramp"
stop_time = 2.0
output_interval = 0.1
rtol = 1e-9
atol = 1e-11
[parameters]
drive_mode = 2
[start]
v = 2.0
[inputs]
v_ref = 2.0
[profile]
time = [0.0, 0.35, 1.25, 2.0]
T_A  = [288.0, 288.0, 360.0, 360.0]
T_B  = [288.0, 288.0, 288.0, 288.0]
"""


def _run(rust_runner, scenario, *flags):
    r = subprocess.run([str(rust_runner), "fig11", "--no-build", "--scenario", str(scenario), *flags],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    csv = rust_runner.parent.parent / "scenarios" / "pytest_runner_ramp.csv"
    return r.stdout, np.genfromtxt(csv, delimiter=",", names=True)


def test_runner_co_simulation_agrees_with_its_model_exchange(rust_runner, fmu_path, tmp_path):
    """The runner's two paths through the FMU (the project's own loader): Model Exchange under
    the runner's DOPRI5, and Co-Simulation (fmi2DoStep, the profile's ramps given with
    fmi2SetRealInputDerivatives, corners off the output grid) agree on a heating ramp."""
    scenario = tmp_path / "pytest_runner_ramp.toml"
    scenario.write_text(RAMP_SCENARIO)
    out_me, me = _run(rust_runner, scenario)
    out_cs, cs = _run(rust_runner, scenario, "--cs")
    assert "fmi2DoStep calls" in out_cs and "integrator (DOP" in out_me
    assert len(me) == len(cs) == 21
    assert np.array_equal(me["T_A"], cs["T_A"])
    for n in STATES + ["x_G", "y_G"]:
        # Both integrate at rtol 1e-9 (measured differences about 1e-8 of the scale).
        diff = np.max(np.abs(me[n] - cs[n]))
        assert diff <= 1e-6 * (np.max(np.abs(me[n])) + 1e-3), f"{n}: {diff}"
    # The ramp turns the robot left.
    assert cs["Phi"][-1] > 0.01


def _scenario_names():
    import tomllib

    files = sorted((ROOT / "scenarios").glob("*.toml"))
    return [(f, tomllib.loads(f.read_text())["name"]) for f in files]


def test_runner_runs_every_scenario_file(rust_runner, fmu_path, tmp_path):
    """Every file in scenarios/ (sweeps: their first case) runs through the README's runner,
    shortened to 0.1 s, through Model Exchange and Co-Simulation, and the two agree."""
    files = _scenario_names()
    assert len(files) >= 15, files
    out = {}
    for flag in ["--me", "--cs"]:
        d = tmp_path / flag.strip("-")
        r = subprocess.run(
            [str(rust_runner), "run", "--no-build", flag, "--stop-time", "0.1", "--cases", "1",
             "--out", str(d)] + [str(f) for f, _ in files],
            capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
        assert r.stdout.count("scenario finished at t = 0.1 s") == len(files), r.stdout
        out[flag] = d
    for f, name in files:
        # A sweep's first case is written as <name>_1.
        csv = [p for p in [out["--me"] / f"{name}.csv", out["--me"] / f"{name}_1.csv"] if p.is_file()]
        assert len(csv) == 1, (f, csv)
        me = np.genfromtxt(csv[0], delimiter=",", names=True)
        cs = np.genfromtxt(out["--cs"] / csv[0].name, delimiter=",", names=True)
        assert me["time"][-1] == pytest.approx(0.1) and len(me) == len(cs) >= 2, f
        for n in me.dtype.names:
            assert np.all(np.isfinite(me[n])), (f, n)
        # The forced scenarios are chaotic (differences grow like e^(40 t)): over 0.1 s the two
        # solvers stay within 0.3 mm: the CS ramps the 300 rad/s forcing linearly over
        # communication steps of 0.21 ms (an error of order (omega h)^2), measured 1e-4 m.
        for n in ["R_A", "R_B", "x_G", "y_G"]:
            d = np.max(np.abs(me[n] - cs[n]))
            assert d < 3e-4, (f, n, d)


def test_runner_runs_the_closed_loop_system_in_both_interfaces(rust_runner, tmp_path):
    """The SSP archive of the closed loop through the runner: Co-Simulation at 10 ms and
    Model Exchange in one integrator (the controller's samples as time events) follow the
    same path, and both turn onto the square."""
    ssp = ROOT / "target" / "systems" / "ClosedLoopSquare.ssp"
    runs = {}
    for flag in ["--cs", "--me"]:
        d = tmp_path / flag.strip("-")
        r = subprocess.run([str(rust_runner), "run", "--no-build", flag, "--stop-time", "12",
                            "--out", str(d), str(ssp)], capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stdout + r.stderr
        runs[flag] = np.genfromtxt(d / "ClosedLoopSquare.csv", delimiter=",", names=True)
    cs, me = runs["--cs"], runs["--me"]
    assert len(cs) == len(me) == 1201
    gap = np.max(np.hypot(cs["x_G"] - me["x_G"], cs["y_G"] - me["y_G"]))
    assert gap < 0.5, gap
    # By 12 s the robot has passed (16, 0) and turned left towards (16, 16).
    assert cs["y_G"][-1] > 2.0 and np.max(cs["x_G"]) > 12.0
    assert np.max(cs["T_A"]) < 363.0 and np.max(cs["T_B"]) < 363.0


SPECTRUM_SCENARIO = """
name = "pytest_spectrum"
stop_time = 6.0
output_interval = 0.5
rtol = 1e-8
atol = 1e-10
[parameters]
drive_mode = 2
m_G = 0.1
[start]
v = 2.0
[inputs]
v_ref = 2.0
[forcing]
where = "always"
delta1 = 10.0
omega1 = 200.0
omega2 = 300.0
delta2_A = 0.5
delta2_B = 0.5
rho = 0.0
[analysis]
transient = 3.0
lyapunov = true
spectrum = true
asymmetry = 1e-6
"""


def _kaplan_yorke(exponents):
    total = 0.0
    for j, lam in enumerate(exponents):
        if total + lam < 0.0:
            return j + total / abs(lam)
        total += lam
    return float(len(exponents))


def test_runner_reports_the_lyapunov_spectrum(rust_runner, fmu_path, tmp_path):
    """`spectrum = true` in [analysis]: the runner integrates the tangent dynamics beside its
    run and reports the six exponents of the dynamic states, which sum to the mean trace of
    the Jacobian (Liouville), in its output and in the --summary record."""
    import json

    scenario = tmp_path / "pytest_spectrum.toml"
    scenario.write_text(SPECTRUM_SCENARIO)
    summary = tmp_path / "summary.json"
    r = subprocess.run([str(rust_runner), "run", "--no-build", "--summary-only", "--summary",
                        str(summary), str(scenario)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "Lyapunov spectrum      = " in r.stdout, r.stdout
    rec = json.loads(summary.read_text())["runs"][0]
    spec = rec["spectrum"]
    assert len(spec) == 6 and spec == sorted(spec, reverse=True), spec
    # The sum of the exponents is the phase-space contraction rate (measured to 1e-9 1/s).
    assert abs(sum(spec) - rec["trace_mean"]) < 1e-6 * max(1.0, abs(rec["trace_mean"])), rec
    assert rec["trace_mean"] < 0.0  # the damped robot contracts phase space
    assert rec["kaplan_yorke"] == pytest.approx(_kaplan_yorke(spec), abs=1e-12)
    assert rec["spectrum_error"] is None and rec["lyapunov"] is not None
    # Inputs that depend on the position have no tangent dynamics of this kind: said, not run.
    patched = SPECTRUM_SCENARIO.replace('where = "always"', 'where = "patches"') + \
        "[terrain]\npatches = [[0.0, 100.0, -1.0, 1.0]]\n"
    scenario.write_text(patched)
    r = subprocess.run([str(rust_runner), "run", "--no-build", "--summary-only", "--summary",
                        str(summary), str(scenario)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    rec = json.loads(summary.read_text())["runs"][0]
    assert rec["spectrum"] is None and "soil patches" in rec["spectrum_error"], rec


@pytest.mark.parametrize("args", [["--help"], ["-h"], ["--version"], ["run", "--help"], ["fig11", "--help"],
                                  ["euler", "--help"], ["run", "--version"], ["help"]])
def test_help_and_version_exit_zero_after_any_command(rust_runner, args):
    r = subprocess.run([str(rust_runner), *args], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr
    if "--version" in args:
        assert r.stdout.startswith("origami-robot ") and r.stdout.split()[1][0].isdigit(), r.stdout
    else:
        assert "usage:" in r.stdout and "run FILE..." in r.stdout


def test_an_ssp_system_runs_in_co_simulation_unless_told_otherwise(rust_runner, tmp_path):
    """`run X.ssp` is Co-Simulation (as documented): the same CSV as `--cs`, not `--me`'s."""
    ssp = ROOT / "target" / "systems" / "OpenLoopFig11.ssp"
    csv = {}
    for flags in ([], ["--cs"], ["--me"]):
        d = tmp_path / ("default" if not flags else flags[0].strip("-"))
        r = subprocess.run([str(rust_runner), "run", "--no-build", *flags, "--stop-time", "3", "--out", str(d),
                            str(ssp)], capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stdout + r.stderr
        csv[d.name] = (d / "OpenLoopFig11.csv").read_bytes()
        if not flags:
            assert "Co-Simulation" in r.stdout and "Model Exchange" not in r.stdout, r.stdout
    assert csv["default"] == csv["cs"] != csv["me"]


@pytest.mark.parametrize("typo, expect", [
    ('outputs = ["x_G", "R_AA"]', '"R_AA" (did you mean "R_A"?)'),
    ('[parameters]\nm_Gg = 0.1', '"m_Gg" (did you mean "m_G"?)'),
    ('[inputs]\nT_AA = 300.0', '"T_AA" (did you mean "T_A"?)'),
    ('[start]\nvv = 2.0', '"vv"'),
    ('[parameters]\nm_G = -1.0', "m_G"),
])
def test_a_wrong_name_or_value_is_refused_before_anything_runs_or_is_written(rust_runner, tmp_path, typo, expect):
    """Every name and value of a scenario is checked against the FMU before the first case
    runs: nothing is written (an earlier result in the folder survives), the message names
    the culprit and suggests the closest name."""
    sc = tmp_path / "typo.toml"
    sc.write_text('name = "typo"\nstop_time = 1.0\noutput_interval = 0.1\nrtol = 1e-6\natol = 1e-8\n' + typo + "\n")
    out = tmp_path / "out"
    out.mkdir()
    (out / "typo.csv").write_text("earlier result\n")
    r = subprocess.run([str(rust_runner), "run", str(sc), "--out", str(out)], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode != 0
    assert expect in r.stderr, r.stderr
    assert "integrator" not in r.stdout and "wrote" not in r.stdout, r.stdout
    assert (out / "typo.csv").read_text() == "earlier result\n"
    assert sorted(p.name for p in out.iterdir()) == ["typo.csv"]


def test_an_ssp_run_has_its_summary_record_and_the_robot_radii(rust_runner, tmp_path):
    """`run X.ssp --summary` records the system run like a scenario's (it wrote `"runs": []`),
    the CSV and the plot carry the robot's radii beside the system's connectors, and
    `--summary-only` writes no CSV or SVG."""
    ssp = ROOT / "target" / "systems" / "OpenLoopFig11.ssp"
    summary = tmp_path / "s.json"
    r = subprocess.run([str(rust_runner), "run", str(ssp), "--stop-time", "5", "--summary", str(summary),
                        "--out", str(tmp_path / "out")], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    import json
    (rec,) = json.loads(summary.read_text())["runs"]
    assert rec["status"] == "ok" and rec["interface"] == "CoSimulation" and rec["t_end"] == pytest.approx(5.0)
    csv = np.genfromtxt(tmp_path / "out" / "OpenLoopFig11.csv", delimiter=",", names=True)
    for c in ("x_G", "y_G", "R_A", "R_B", "T_A", "I_A"):
        assert rec["final"][c] == pytest.approx(csv[c][-1], rel=1e-12, abs=1e-15), c
    # Wheel A closes while heated (Fig. 11): its radius drops by centimetres; B stays open.
    assert rec["stats"]["R_A"]["max"] - rec["stats"]["R_A"]["min"] > 0.02
    assert rec["stats"]["R_B"]["max"] - rec["stats"]["R_B"]["min"] < 1e-3
    only = tmp_path / "only"
    r = subprocess.run([str(rust_runner), "run", str(ssp), "--stop-time", "1", "--summary", str(tmp_path / "t.json"),
                        "--summary-only", "--out", str(only)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert not only.exists() or not any(only.iterdir())
