"""10 s of the Fig. 25 forcing at rtol 1e-10, side by side in one run, the forcing given two
ways:

* as the inputs F_A, F_B (`via = "inputs"` in the scenario's [forcing]): the runner's Model
  Exchange master (forcing analytic, set at every evaluation) and the FMU's Co-Simulation
  interface (inputs ramped over each step);
* built into the FMU (its parameters delta1 .. rho, which the runner sets from the scenario's
  [forcing] by default): the runner's ME master (bit for bit the run above) and CS (exact
  within steps), and fmpy's CVode on the same FMU and tolerance, which then integrates the
  same ODE.

fmpy cannot follow the forcing as an input: it sets inputs at output points and inside
CVode's root function (the FMU has event indicators), never in the right-hand side, so the
forcing jumps at CVode's step ends and CVode stops with "mxstep steps taken" after about
0.1 ms at rtol 1e-10 (docs/FMI.md, "Using the FMUs in fmpy"); --fmpy-input H tries that too.
Prints wall times and the ratios. When the examples are built (`cargo build --release
--examples`), it also times the lower bound of every FMU path: the same DOP853 run on the
Rust model itself, no FMI and no master in between (`examples/alone.rs`; the same steps and
the same end state as the ME master's run, bit for bit).

    .venv/bin/python tools/bench_fig25.py [--repeat 3]

The runs use lift_off = ignore and record only a few columns (the contact forces are
costly outputs); the figures go into the README's Performance table.
"""

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
FMU = ROOT / "target" / "fmu" / "OrigamiRobot.fmu"
RUNNER = ROOT / "target" / "release" / "origami-robot"
ALONE = ROOT / "target" / "release" / "examples" / "alone"
STOP, RTOL = 10.0, 1e-10


# The Fig. 25 forcing as the FMU's parameters (omega1 = 200, omega2 = 300 rad/s and rho = 0
# are their defaults).
BUILT_IN = {"delta1": 10.0, "delta2_A": 0.5, "delta2_B": 1.5}


def scenario(folder: Path, built_in: bool = False) -> Path:
    text = (ROOT / "scenarios" / "fig25.toml").read_text()
    if not built_in:
        assert 'where = "always"\n' in text
        text = text.replace('where = "always"\n', 'where = "always"\nvia = "inputs"\n')
    for old, new in [("name = \"fig25\"", "name = \"fig25_10s\"\noutputs = [\"x_G\", \"y_G\", \"Phi\", \"R_A\", \"R_B\"]"),
                     ("stop_time = 60.0", f"stop_time = {STOP}"), ("rtol = 1e-8", f"rtol = {RTOL}"),
                     ("atol = 1e-10", f"atol = {RTOL * 1e-2}"), ("lyapunov = true", "lyapunov = false"),
                     ("drive_mode = 2", "drive_mode = 2\nlift_off = 1")]:
        assert old in text, old
        text = text.replace(old, new)
    path = folder / ("fig25_10s_built_in.toml" if built_in else "fig25_10s.toml")
    path.write_text(text)
    return path


def run_time(stdout: str) -> float:
    """The "run time = ... s" line the runner and `alone fig25` print."""
    line = next(l for l in stdout.splitlines() if "run time" in l)
    return float(line.split("=")[1].split()[0])


def runner(path: Path, folder: Path, *extra: str) -> float:
    """The run time the runner reports (the master's own clock, without writing files)."""
    p = subprocess.run([str(RUNNER), "run", str(path), "--no-build", "--out", str(folder), *extra],
                       capture_output=True, text=True, check=True, cwd=ROOT)
    return run_time(p.stdout)


def model_alone() -> float:
    """The model alone under the runner's DOP853 (`examples/alone.rs`, `alone fig25`)."""
    p = subprocess.run([str(ALONE), "fig25"], capture_output=True, text=True, check=True)
    return run_time(p.stdout)


def fmpy_cvode(h: float, built_in: bool) -> float:
    """fmpy's CVode at RTOL with outputs every h, the forcing built in or as an input table."""
    from fmpy import simulate_fmu

    start = {"drive_mode": 2, "lift_off": 1, "xi": 1.0, "v": 2.0, "v_ref": 2.0}
    signal = None
    if built_in:
        start.update(BUILT_IN)
    else:
        t = np.arange(0.0, STOP + 1e-4, 1e-4)
        force = lambda d2: 10.0 * np.sin(200.0 * t) + d2 * np.sin(300.0 * t)
        signal = np.array(list(zip(t, force(0.5), force(1.5))),
                          dtype=[("time", np.float64), ("F_A", np.float64), ("F_B", np.float64)])
    t0 = time.perf_counter()
    simulate_fmu(str(FMU), fmi_type="ModelExchange", solver="CVode", stop_time=STOP,
                 relative_tolerance=RTOL, output_interval=h, start_values=start, input=signal,
                 output=["x_G", "y_G", "Phi", "R_A", "R_B"], set_stop_time=False)
    return time.perf_counter() - t0


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--fmpy-output", type=float, default=2e-3,
                    help="output interval of fmpy's CVode run [s] (default: Fig. 25's 2 ms)")
    ap.add_argument("--fmpy-input", type=float, default=None,
                    help="also try fmpy's CVode with the forcing as an input table, outputs "
                         "every H s")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        sc, sc_b = scenario(folder), scenario(folder, built_in=True)
        runs = {
            "runner ME, forcing as inputs": lambda: runner(sc, folder),
            "runner CS, forcing as inputs": lambda: runner(sc, folder, "--cs"),
            "runner ME, forcing built in": lambda: runner(sc_b, folder),
            "runner CS, forcing built in": lambda: runner(sc_b, folder, "--cs"),
            "fmpy CVode, forcing built in": lambda: fmpy_cvode(args.fmpy_output, True),
        }
        if ALONE.exists():
            runs["model alone, DOP853, no FMI"] = model_alone
        else:
            print(f"{ALONE} is not built (cargo build --release --examples): no row for the model alone")
        times = {k: [] for k in runs}
        for _ in range(args.repeat):  # interleaved, best of each
            for k, f in runs.items():
                times[k].append(f())
        if args.fmpy_input:
            try:
                fmpy_cvode(args.fmpy_input, False)
                print("fmpy CVode with the forcing as an input ran")
            except RuntimeError as e:
                print(f"fmpy CVode with the forcing as an input failed: {e}")
    best = {k: min(v) for k, v in times.items()}
    cv = best["fmpy CVode, forcing built in"]
    print(f"10 s of Fig. 25 at rtol {RTOL}, best of {args.repeat} (interleaved):")
    for k, t in best.items():
        print(f"  {k:30s}: {t:7.3f} s   fmpy CVode / this = {cv / t:6.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
