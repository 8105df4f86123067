"""10 s of the Fig. 25 forcing at rtol 1e-10, side by side in one run: the runner's Model
Exchange master (forcing analytic, inside the right-hand side), the same through the FMU's
Co-Simulation interface, and fmpy's CVode on the same FMU and tolerance. fmpy takes the
forcing as a table and sets inputs at output points and inside CVode's root function (the FMU
has event indicators), never in the right-hand side, so its forcing jumps at CVode's step
ends: measured, CVode stops with "mxstep steps taken" after about 0.1 ms at rtol 1e-10 (also
1e-9 and 1e-8), whatever the output interval (README, "Using the FMU in fmpy").
So fmpy runs only with --fmpy-output H. Prints wall times and the ratios.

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
STOP, RTOL = 10.0, 1e-10


def scenario(folder: Path) -> Path:
    text = (ROOT / "scenarios" / "fig25.toml").read_text()
    for old, new in [("name = \"fig25\"", "name = \"fig25_10s\"\noutputs = [\"x_G\", \"y_G\", \"Phi\", \"R_A\", \"R_B\"]"),
                     ("stop_time = 60.0", f"stop_time = {STOP}"), ("rtol = 1e-8", f"rtol = {RTOL}"),
                     ("atol = 1e-10", f"atol = {RTOL * 1e-2}"), ("lyapunov = true", "lyapunov = false"),
                     ("drive_mode = 2", "drive_mode = 2\nlift_off = 1")]:
        assert old in text, old
        text = text.replace(old, new)
    path = folder / "fig25_10s.toml"
    path.write_text(text)
    return path


def runner(path: Path, folder: Path, *extra: str) -> float:
    """The run time the runner reports (the master's own clock, without writing files)."""
    p = subprocess.run([str(RUNNER), "run", str(path), "--no-build", "--out", str(folder), *extra],
                       capture_output=True, text=True, check=True, cwd=ROOT)
    line = next(l for l in p.stdout.splitlines() if "run time" in l)
    return float(line.split("=")[1].split()[0])


def fmpy_cvode(h: float) -> float:
    from fmpy import simulate_fmu

    t = np.arange(0.0, STOP + 1e-4, 1e-4)
    force = lambda d2: 10.0 * np.sin(200.0 * t) + d2 * np.sin(300.0 * t)
    signal = np.array(list(zip(t, force(0.5), force(1.5))),
                      dtype=[("time", np.float64), ("F_A", np.float64), ("F_B", np.float64)])
    start = {"drive_mode": 2, "lift_off": 1, "xi": 1.0, "v": 2.0, "v_ref": 2.0}
    t0 = time.perf_counter()
    simulate_fmu(str(FMU), fmi_type="ModelExchange", solver="CVode", stop_time=STOP,
                 relative_tolerance=RTOL, output_interval=h, start_values=start, input=signal,
                 output=["x_G", "y_G", "Phi", "R_A", "R_B"], set_stop_time=False)
    return time.perf_counter() - t0


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--fmpy-output", type=float, default=None,
                    help="also run fmpy's CVode with this output interval [s]")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        sc = scenario(folder)
        best = lambda f: min(f() for _ in range(args.repeat))
        me = best(lambda: runner(sc, folder))
        cs = best(lambda: runner(sc, folder, "--cs"))
        cv = None
        if args.fmpy_output:
            try:
                cv = fmpy_cvode(args.fmpy_output)
            except RuntimeError as e:
                print(f"fmpy CVode failed: {e}")
    print(f"10 s of Fig. 25 at rtol {RTOL}, best of {args.repeat}:")
    print(f"  runner, Model Exchange master : {me:.3f} s")
    print(f"  runner, FMU's Co-Simulation   : {cs:.3f} s (ratio to ME {cs / me:.2f})")
    if cv is not None:
        print(f"  fmpy CVode (same FMU)         : {cv:.3f} s")
        print(f"  ratios: fmpy CVode / ME master = {cv / me:.1f}, fmpy CVode / CS = {cv / cs:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
