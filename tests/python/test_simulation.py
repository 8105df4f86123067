"""Simulations of the FMU in fmpy: Model Exchange with CVode and Euler (the Euler run compared
with the same fixed-step Euler done in Rust directly on the model, `origami-robot euler`), and
Co-Simulation (the FMU's own fmi2DoStep) against Model Exchange with CVode.

fmpy's simulate_fmu picks Co-Simulation whenever the FMU has a <CoSimulation> element, so every
run here names its fmi_type."""

import subprocess

import numpy as np
import pytest

from test_conformance import INPUTS, OUTPUTS, STATES

# The model's default inputs (src/model/robot.rs, `Inputs::default`), set explicitly in fmpy.
# lift_off = ignore (1): these tests compare integrators; the located lift-off events (extra
# rows in fmpy's Euler, restarts of CVode) are test_lift_off.py's subject.
DEFAULT_INPUTS = {"T_A": 288.0, "T_B": 288.0, "tau_A": 0.0, "tau_B": 0.0, "F_A": 0.0, "F_B": 0.0, "v_ref": 2.0,
                  "lift_off": 1}
# The operating point of Sec. 5 of the paper: 0.0141 N.m on each wheel.
TAU_PAPER = 0.0141

EULER_STEP = 1e-4
EULER_STOP = 0.2
RTOL = 1e-12
# Below this magnitude a state counts as ~0 and is compared absolutely.
ZERO = 1e-9


def simulate(fmu_path, solver, start_values, stop_time, fmi_type="ModelExchange", **kw):
    from fmpy import simulate_fmu

    if fmi_type == "ModelExchange" and solver == "CVode":
        # fmpy's CVode (CV_NORMAL, no CVodeSetStopTime) evaluates the model past the stop time
        # and the FMU now refuses fmi2SetTime past a defined stopTime; see
        # test_fmpy_cvode_with_its_default_settings. Do not tell the FMU the stop time here.
        kw.setdefault("set_stop_time", False)
    return simulate_fmu(
        str(fmu_path),
        fmi_type=fmi_type,
        solver=solver,
        stop_time=stop_time,
        start_values=start_values,
        output=kw.pop("output", STATES + OUTPUTS),
        **kw,
    )


def assert_finite(result, names):
    for name in names:
        col = result[name]
        assert np.all(np.isfinite(col)), f"{name} is not finite"


def rust_euler(rust_runner, tmp_path, name, drive_mode, v0=None, overrides=None):
    out = tmp_path / f"{name}.csv"
    cmd = [
        str(rust_runner),
        "euler",
        "--step",
        repr(EULER_STEP),
        "--stop",
        repr(EULER_STOP),
        "--drive-mode",
        str(drive_mode),
        "--out",
        str(out),
    ]
    if v0 is not None:
        cmd += ["--v0", repr(v0)]
    for k, v in (overrides or {}).items():
        cmd += ["--set", f"{k}={v!r}"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    data = np.genfromtxt(out, delimiter=",", names=True)
    assert list(data.dtype.names) == ["time"] + STATES
    return data


def compare(fmpy_result, rust):
    assert len(fmpy_result) == len(rust), (len(fmpy_result), len(rust))
    assert np.allclose(fmpy_result["time"], rust["time"], rtol=0, atol=1e-12)
    worst = {}
    for name in STATES:
        a, b = fmpy_result[name], rust[name]
        diff = np.abs(a - b)
        tol = np.where(np.abs(b) < ZERO, RTOL, RTOL * np.abs(b))
        bad = np.nonzero(diff > tol)[0]
        assert bad.size == 0, (
            f"{name}: first mismatch at t = {rust['time'][bad[0]]}: fmpy {a[bad[0]]!r} vs Rust {b[bad[0]]!r}"
        )
        worst[name] = float(diff.max())
    return worst


CASES = {
    # The brief's reference: torque mode (the FMU default), default inputs, default state.
    "default": dict(drive_mode=1, v0=None, overrides={}),
    # Speed mode from rest: the servo accelerates the robot to v_ref.
    "speed": dict(drive_mode=2, v0=None, overrides={}),
    # Torque mode with the paper's torques on both wheels and a hot wheel A.
    "torque": dict(drive_mode=1, v0=None, overrides={"tau_A": TAU_PAPER, "tau_B": TAU_PAPER, "T_A": 330.0}),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_euler_matches_rust_reference(fmu_path, rust_runner, tmp_path, case):
    c = CASES[case]
    start = dict(DEFAULT_INPUTS)
    start.update(c["overrides"])
    start["drive_mode"] = c["drive_mode"]
    if c["v0"] is not None:
        start["v"] = c["v0"]
    res = simulate(
        fmu_path, "Euler", start, EULER_STOP, step_size=EULER_STEP, output_interval=EULER_STEP
    )
    n = round(EULER_STOP / EULER_STEP) + 1
    assert len(res) == n, f"fmpy recorded {len(res)} rows, expected one per Euler step ({n})"
    assert_finite(res, STATES + OUTPUTS)
    rust = rust_euler(rust_runner, tmp_path, case, c["drive_mode"], c["v0"], c["overrides"])
    worst = compare(res, rust)
    print(f"{case}: largest |fmpy - Rust| per state: {worst}")


def test_cvode_speed_mode_holds_the_set_speed(fmu_path):
    res = simulate(fmu_path, "CVode", {"drive_mode": 2, "v": 2.0, "v_ref": 2.0}, 1.0, output_interval=0.01)
    assert_finite(res, STATES + OUTPUTS)
    assert res["time"][-1] == pytest.approx(1.0)
    assert np.all(np.abs(res["v"] - 2.0) < 1e-3), "the speed servo does not hold v_ref"
    # Equal wheels: straight along +x.
    assert np.max(np.abs(res["Phi"])) < 1e-9 and np.max(np.abs(res["y"])) < 1e-9
    assert res["x"][-1] == pytest.approx(2.0, rel=1e-3)


def test_cvode_with_the_papers_torques(fmu_path):
    start = {"drive_mode": 1, "tau_A": TAU_PAPER, "tau_B": TAU_PAPER}
    res = simulate(fmu_path, "CVode", start, 1.0, output_interval=0.01)
    assert_finite(res, STATES + OUTPUTS)
    assert res["v"][-1] > 0.0, "positive torques must drive the robot forward"
    assert np.allclose(res["tau_A_applied"], TAU_PAPER) and np.allclose(res["tau_B_applied"], TAU_PAPER)


def test_cvode_with_a_temperature_input_signal(fmu_path):
    """Inputs as an fmpy signal: wheel A heated to 360 K, speed mode; finite results."""
    signal = np.array(
        [(0.0, 288.0), (0.2, 288.0), (0.7, 360.0), (1.5, 360.0)],
        dtype=[("time", np.float64), ("T_A", np.float64)],
    )
    res = simulate(
        fmu_path, "CVode", {"drive_mode": 2, "v": 2.0}, 1.5, output_interval=0.01, input=signal
    )
    assert_finite(res, STATES + OUTPUTS)
    assert res["time"][-1] == pytest.approx(1.5)


def test_fmpy_cvode_with_its_default_settings(fmu_path):
    """fmpy's plain Model Exchange run: simulate_fmu tells the FMU the stop time
    (set_stop_time=True by default) and its CVode (CV_NORMAL, no CVodeSetStopTime) evaluates
    the right-hand side past it before interpolating back. An FMU that refuses fmi2SetTime past
    stopTime breaks this, the most common way to run an FMU in fmpy."""
    from fmpy import simulate_fmu
    from fmpy.fmi1 import FMICallException

    try:
        res = simulate_fmu(str(fmu_path), fmi_type="ModelExchange", stop_time=1.0, output=["R_A"])
    except FMICallException as e:
        pytest.fail(f"fmpy's default Model Exchange run with CVode fails: {e}")
    assert res["time"][-1] == pytest.approx(1.0)


def test_fmpy_cvode_cannot_follow_the_papers_forcing_as_an_input(fmu_path):
    """What the README says of fmpy 0.3.32: its CVode sets inputs at output points and in its
    root function (this FMU has event indicators), never in the right-hand side, so the Fig. 25
    soil forcing given as an input table jumps under CVode at its own step ends and CVode gives
    up within the first output interval; the same FMU with the forcing held constant runs, and
    so does Co-Simulation (the inputs held over each communication step, the FMU's own solver
    restarting at each)."""
    import fmpy.sundials
    from fmpy import simulate_fmu

    t = np.arange(0.0, 0.1 + 5e-5, 1e-4)
    force = lambda d2: 10.0 * np.sin(200.0 * t) + d2 * np.sin(300.0 * t)
    signal = np.array(list(zip(t, force(0.5), force(1.5))),
                      dtype=[("time", np.float64), ("F_A", np.float64), ("F_B", np.float64)])
    start = {"drive_mode": 2, "lift_off": 1, "v": 2.0, "v_ref": 2.0}
    run = lambda **kw: simulate_fmu(str(fmu_path), stop_time=0.1, output_interval=2e-3,
                                    relative_tolerance=1e-10, output=["R_A", "R_B"],
                                    set_stop_time=False, **kw)
    assert "self.input.apply(t)" in open(fmpy.sundials.__file__).read()
    with pytest.raises(Exception, match="mxstep"):
        run(fmi_type="ModelExchange", solver="CVode", start_values=start, input=signal)
    held = run(fmi_type="ModelExchange", solver="CVode", start_values={**start, "F_A": 3.0})
    assert held["time"][-1] == pytest.approx(0.1)
    # (fmpy 0.3.32 cannot pass the derivatives of two inputs: set_input_derivatives=True
    # raises "Can only assign sequence of same size"; they are held over each step here.)
    cs = run(fmi_type="CoSimulation", start_values=start, input=signal)
    # The forcing moves the radii by millimetres, differently on the two wheels (delta2).
    assert np.ptp(cs["R_A"]) > 1e-3 and np.max(np.abs(cs["R_A"] - cs["R_B"])) > 1e-6


# --- Fig. 11 through Co-Simulation -----------------------------------------------------------

FIG11_OUTPUT = ["Phi", "x_G", "y_G", "R_A", "R_B", "v"]


@pytest.fixture(scope="module")
def fig11():
    """scenarios/fig11.toml: speed-driven at 2 m/s, wheel A heated 288 -> 360 K over 2..3 s and
    cooled over 6..7 s, then wheel B over 10..11 and 14..15 s; 18 s."""
    import tomllib

    from conftest import ROOT

    sc = tomllib.loads((ROOT / "scenarios" / "fig11.toml").read_text())
    start = dict(sc["parameters"])
    start.update(sc["start"])
    start.update(sc["inputs"])
    start["lift_off"] = 1  # see DEFAULT_INPUTS
    prof = sc["profile"]
    return dict(stop=float(sc["stop_time"]), start=start, time=np.array(prof["time"], float),
                T_A=np.array(prof["T_A"], float), T_B=np.array(prof["T_B"], float))


def fig11_ramps(sc):
    """The temperature profile as an fmpy input signal (piecewise linear)."""
    return np.array(list(zip(sc["time"], sc["T_A"], sc["T_B"])),
                    dtype=[("time", np.float64), ("T_A", np.float64), ("T_B", np.float64)])


def fig11_sampled(sc, h):
    """The profile as fmpy's Co-Simulation master applies it with communication step h: sampled
    at t_k = k h and held until t_k+1; a step signal with a time event wherever the held value
    changes (fmpy: two rows with the same time)."""
    n = round(sc["stop"] / h)
    tk = np.array([k * h for k in range(n + 1)])
    a, b = np.interp(tk, sc["time"], sc["T_A"]), np.interp(tk, sc["time"], sc["T_B"])
    rows = [(0.0, a[0], b[0])]
    for k in range(1, n + 1):
        if a[k] != a[k - 1] or b[k] != b[k - 1]:
            rows += [(tk[k], a[k - 1], b[k - 1]), (tk[k], a[k], b[k])]
    rows.append((sc["stop"], a[-1], b[-1]))
    return np.array(rows, dtype=[("time", np.float64), ("T_A", np.float64), ("T_B", np.float64)])


def fig11_metrics(cs, me):
    """Differences between a CS run and an ME run at the CS communication points."""
    idx = np.searchsorted(me["time"], cs["time"], side="right") - 1
    assert np.all(np.abs(me["time"][idx] - cs["time"]) < 1e-9), "ME run lacks CS communication points"
    m = me[idx]
    return {
        "Phi": abs(cs["Phi"][-1] - m["Phi"][-1]),
        "x_G": abs(cs["x_G"][-1] - m["x_G"][-1]),
        "y_G": abs(cs["y_G"][-1] - m["y_G"][-1]),
        "min R_A": abs(cs["R_A"].min() - m["R_A"].min()),
        "min R_B": abs(cs["R_B"].min() - m["R_B"].min()),
        "path": float(np.hypot(cs["x_G"] - m["x_G"], cs["y_G"] - m["y_G"]).max()),
        "R": float(max(np.abs(cs["R_A"] - m["R_A"]).max(), np.abs(cs["R_B"] - m["R_B"]).max())),
    }


# Bounds on |CS - ME| per communication step h: final heading Phi [rad], final x_G, y_G [m],
# min over time of R_A, R_B [m], largest distance between the two paths (x_G, y_G) [m] and
# largest |R_A|, |R_B| difference [m] over the run, at the CS communication points.
# CS: fmpy's master, FMU tolerance 1e-6 (DefaultExperiment), inputs sampled at each
# communication point and held. ME: fmpy CVode at relative_tolerance 1e-8, output every 1 ms,
# with the same sampled-and-held input as explicit input events (fig11_sampled), so that both
# integrate exactly the same ODE; the ramps themselves are not what is compared (between
# h = 1e-3 and 0.1 s the final heading moves by 1.5e-3 rad and x_G by 2.5e-2 m, far above
# these bounds).
# Measured (fmpy 0.3.32, this machine):
#   h = 1e-3: Phi 3.3e-8, x_G 1.0e-6, y_G 2.9e-7, min R_A 7.0e-8, min R_B 7.1e-8,
#             path 5.4e-6, R 1.5e-6. Dominated by the ME reference: the 4000 input events
#             restart CVode each time; CS at 1e-6 is within 2e-7 of CS at 1e-10 on x_G, y_G,
#             ME at 1e-8 within 1.2e-6.
#   h = 1e-2: Phi 1.0e-9, x_G 2.7e-7, y_G 3.3e-7, min R_A 2.4e-9, min R_B 2.2e-9,
#             path 6.3e-7, R 2.5e-7 (dominated by the CS tolerance, see the next test).
#   h = 0.1:  Phi 3.6e-10, x_G 4.4e-7, y_G 7.9e-7, min R_A 1.4e-9, min R_B 2.1e-9,
#             path 1.1e-6, R 9.4e-8. Since the FMU has two event indicators (the normal
#             forces, constant with lift_off = ignore) fmpy runs CVode with root finding and
#             Phi differs by 4.0e-8 (the other metrics as before); at h = 1e-2 Phi
#             1.5e-8 since the closed-form origami chain changed the last bits.
FIG11_BOUNDS = {
    1e-3: {"Phi": 2e-7, "x_G": 5e-6, "y_G": 2e-6, "min R_A": 5e-7, "min R_B": 5e-7, "path": 3e-5, "R": 8e-6},
    1e-2: {"Phi": 5e-8, "x_G": 2e-6, "y_G": 2e-6, "min R_A": 2e-8, "min R_B": 2e-8, "path": 3e-6, "R": 1.5e-6},
    1e-1: {"Phi": 8e-8, "x_G": 3e-6, "y_G": 5e-6, "min R_A": 1e-8, "min R_B": 1e-8, "path": 6e-6, "R": 6e-7},
}


@pytest.mark.parametrize("h", sorted(FIG11_BOUNDS))
def test_fig11_co_simulation_matches_model_exchange(fmu_path, fig11, h):
    sc = fig11
    cs = simulate(fmu_path, None, sc["start"], sc["stop"], fmi_type="CoSimulation",
                  input=fig11_ramps(sc), output_interval=h, output=FIG11_OUTPUT)
    # fmpy's CS master ends a run quietly when fmi2DoStep discards: check it got to the end.
    n = round(sc["stop"] / h) + 1
    assert len(cs) == n and cs["time"][-1] == pytest.approx(sc["stop"]), (len(cs), cs["time"][-1])
    assert_finite(cs, FIG11_OUTPUT)
    # The scenario does something: the wheels close (R = 0.1418 m at 288 K) and the robot turns.
    assert cs["R_A"].min() < 0.115 and cs["R_B"].min() < 0.115, (cs["R_A"].min(), cs["R_B"].min())
    assert np.abs(cs["Phi"]).max() > 0.5, np.abs(cs["Phi"]).max()
    me = simulate(fmu_path, "CVode", sc["start"], sc["stop"], input=fig11_sampled(sc, h),
                  relative_tolerance=1e-8, output_interval=1e-3, output=FIG11_OUTPUT)
    assert me["time"][-1] == pytest.approx(sc["stop"])
    got = fig11_metrics(cs, me)
    bounds = FIG11_BOUNDS[h]
    report = ", ".join(f"{k} {v:.2g} (bound {bounds[k]:.1g})" for k, v in got.items())
    print(f"h = {h}: |CS - ME|: {report}")
    bad = {k: v for k, v in got.items() if not v <= bounds[k]}
    assert not bad, f"h = {h}: Co-Simulation vs Model Exchange (CVode rtol 1e-8): {report}"


def test_co_simulation_follows_the_tolerance_of_setup_experiment(fmu_path, fig11):
    """fmpy passes relative_tolerance to fmi2SetupExperiment; the error of fmi2DoStep against
    a run at 1e-11 must shrink with it. Measured (h = 1e-2, largest |x_G|, |y_G| difference
    over the run): 5.1e-7 at 1e-6, 6.6e-9 at 1e-8 (factor 77)."""
    sc = fig11

    def run(tol):
        return simulate(fmu_path, None, sc["start"], sc["stop"], fmi_type="CoSimulation",
                        input=fig11_ramps(sc), output_interval=1e-2, relative_tolerance=tol,
                        output=FIG11_OUTPUT)

    ref = run(1e-11)
    err = {}
    for tol in (1e-6, 1e-8):
        r = run(tol)
        assert len(r) == len(ref)
        err[tol] = max(np.abs(r[n] - ref[n]).max() for n in ("x_G", "y_G"))
    assert err[1e-6] < 3e-6, f"CS error at tolerance 1e-6: {err[1e-6]:.2g} m (measured 5.1e-7)"
    assert err[1e-8] < err[1e-6] / 20, f"CS error: {err[1e-6]:.2g} m at 1e-6, {err[1e-8]:.2g} m at 1e-8"


def test_euler_at_the_default_step_size_survives_the_default_experiment(fmu_path, md):
    """Fixed-step importers: fmpy's forward Euler at DefaultExperiment stepSize over the whole
    default experiment (0..30 s, default inputs and start values: the robot at rest) must not
    Discard. fmpy takes one Euler step per output interval: 300 000 steps, about 7.5 s here.
    The robot rests at an equilibrium, but not exactly one in floating point: a step the radial
    modes (-5 +- 279i 1/s) do not tolerate amplifies the round-off until the radius leaves its
    domain, which is checked too (at 10x the step: Discard after about 1 s)."""
    from fmpy.fmi1 import FMICallException

    ex = md.defaultExperiment
    h, t0, t1 = float(ex.stepSize), float(ex.startTime), float(ex.stopTime)
    assert (h, t0, t1) == (1e-4, 0.0, 30.0), (h, t0, t1)
    res = simulate(fmu_path, "Euler", {}, t1, start_time=t0, step_size=h, output_interval=h, output=STATES)
    assert len(res) == round((t1 - t0) / h) + 1 and res["time"][-1] == pytest.approx(t1)
    assert_finite(res, STATES)
    assert 0.0625 < res["R_A"].min() and res["R_A"].max() < 0.1633, (res["R_A"].min(), res["R_A"].max())
    # Not vacuous: ten times the step does not survive.
    with pytest.raises(FMICallException) as e:
        simulate(fmu_path, "Euler", {}, t1, start_time=t0, step_size=10 * h, output_interval=10 * h,
                 output=["R_A"])
    assert e.value.status == 2, f"Euler at {10 * h} s: {e.value}"
