"""Loss of contact in third-party masters: fmpy's CVode locates the FMU's event indicators
(the normal forces N_A, N_B), the FMU warns once per wheel with the time of the crossing, and
with lift_off = stop it ends the run there (terminateSimulation). The times agree with the
project's own master (the runner), which locates the same crossings on its own integrator's
dense output."""

import re
import subprocess
import tomllib

import numpy as np
import pytest

from conftest import ROOT

STOP_TIME = 8.0
# Both masters locate the crossing to far below this; what differs is the trajectory up to
# it: fmpy sets the inputs only at output points (a staircase of 1 ms steps of the 72 K/s
# ramp) where the runner evaluates the ramp itself. Measured: 2.4e-5 s (wheel A).
TIME_TOL = 1e-4


def fig11_inputs():
    sc = tomllib.loads((ROOT / "scenarios" / "fig11.toml").read_text())
    start = dict(sc["parameters"])
    start.update(sc["start"])
    start.update(sc["inputs"])
    prof = sc["profile"]
    signal = np.array(list(zip(prof["time"], prof["T_A"], prof["T_B"])),
                      dtype=[("time", np.float64), ("T_A", np.float64), ("T_B", np.float64)])
    return start, signal


def runner_times(rust_runner, tmp_path, lift_off):
    """Run Fig. 11 (cut at STOP_TIME) with the runner; the times in its messages."""
    text = (ROOT / "scenarios" / "fig11.toml").read_text()
    text = text.replace("stop_time = 18.0", f"stop_time = {STOP_TIME}")
    text = text.replace("drive_mode = 2", f"drive_mode = 2\nlift_off = {lift_off}")
    sc = tmp_path / f"fig11_lift_off_{lift_off}.toml"
    sc.write_text(text)
    p = subprocess.run([str(rust_runner), "run", str(sc), "--no-build", "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    return p.stdout + p.stderr


def times_of(pattern, text):
    return [float(t) for t in re.findall(pattern + r" at t = ([0-9.eE+-]+) s", text)]


# fmpy's logger proxy keeps the last custom logger in a global of its native library, so a
# custom logger must not outlive its process: each run with one is a subprocess.
SIMULATE = """
import json, sys
import numpy as np
from fmpy import simulate_fmu
fmu, stop, start, rows = json.loads(sys.argv[1])
signal = np.array([tuple(r) for r in rows],
                  dtype=[("time", np.float64), ("T_A", np.float64), ("T_B", np.float64)])
messages = []
def logger(component, instance, status, category, message):
    messages.append(message.decode() if isinstance(message, bytes) else str(message))
res = simulate_fmu(fmu, fmi_type="ModelExchange", solver="CVode", stop_time=stop,
                   start_values=start, input=signal, relative_tolerance=1e-8,
                   output_interval=1e-3, set_stop_time=False, output=["N_A", "N_B", "R_A"],
                   logger=logger)
print(json.dumps({"time": res["time"].tolist(), "N_A": res["N_A"].tolist(),
                  "messages": messages}))
"""


def simulate(fmu_path, lift_off, messages):
    import json
    import sys

    start, signal = fig11_inputs()
    start["lift_off"] = lift_off
    rows = [list(map(float, r)) for r in signal]
    arg = json.dumps([str(fmu_path), STOP_TIME, start, rows])
    p = subprocess.run([sys.executable, "-c", SIMULATE, arg], capture_output=True, text=True,
                       timeout=300)
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout.strip().splitlines()[-1])
    messages.extend(out["messages"])
    return {k: np.array(out[k]) for k in ("time", "N_A")}


def test_cvode_locates_the_lift_off_and_the_fmu_warns_once_per_wheel(fmu_path, rust_runner,
                                                                     tmp_path):
    messages = []
    res = simulate(fmu_path, 2, messages)
    assert res["time"][-1] == pytest.approx(STOP_TIME)
    text = "\n".join(messages)
    got = {w: times_of(f"wheel {w} would lift off", text) for w in "AB"}
    assert len(got["A"]) == 1 and len(got["B"]) == 1, messages
    ours = runner_times(rust_runner, tmp_path, 2)
    for w in "AB":
        want = times_of(f"wheel {w} would lift off", ours)
        assert len(want) == 1, ours
        print(f"wheel {w}: fmpy CVode {got[w][0]!r} s, runner {want[0]!r} s")
        assert abs(got[w][0] - want[0]) < TIME_TOL, (w, got[w], want)
    # The recorded force changes sign where the FMU said.
    k = int(np.argmax(res["N_A"] < 0))
    assert res["time"][k - 1] <= got["A"][0] <= res["time"][k]


def test_lift_off_stop_ends_the_cvode_run_at_the_crossing(fmu_path, rust_runner, tmp_path):
    messages = []
    res = simulate(fmu_path, 3, messages)
    # The runner prints the FMU's message and its own "stopped early" line with it.
    ours = sorted(set(times_of("wheel A lifts off", runner_times(rust_runner, tmp_path, 3))))
    assert len(ours) == 1, ours
    t_end = res["time"][-1]
    print(f"fmpy CVode stopped at {t_end!r} s, the runner at {ours[0]!r} s")
    assert abs(t_end - ours[0]) < TIME_TOL, (t_end, ours)
    assert any("wheel A lifts off" in m for m in messages), messages
    # fmpy's last row is its last output point before the crossing (every 1 ms): the wheel
    # still pushes there, a little (N_A falls at about 100 N/s; the weight is 1.6 N).
    assert 0.0 <= res["N_A"][-1] < 0.2, res["N_A"][-1]
    assert t_end <= ours[0] + TIME_TOL
