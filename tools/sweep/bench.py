"""How the cost of a sweep grows with work: `python -m tools.sweep.bench` prints two Markdown
tables (the README's):

1. one point of the Fig. 25 forcing (scenarios/fig25.toml, Lyapunov twin on) at 1, 10 and
   100 s simulated, on a LocalCluster with 1 worker: the runner's own wall time and the
   whole sweep's (cluster start, FMU load, the table);
2. a fixed sweep of 16 points (the forcing phase rho over [0, 2 pi), 20 s simulated each) on
   1, 2 and 4 workers and serially, in one run, as ratios to 1 worker.
"""

import math
import sys
import tempfile
import time
from pathlib import Path

from tools import sweep

BASE = sweep.ROOT / "scenarios" / "fig25.toml"


def spec(d: Path, name: str, grid: str, stop_time: float | None = None) -> sweep.Spec:
    p = d / f"{name}.toml"
    extra = f"[set]\nstop_time = {stop_time}\n" if stop_time else ""
    p.write_text(f'base = "{BASE}"\noutputs = ["Phi"]\n{extra}[grid]\n{grid}\n')
    return sweep.Spec.load(p)


def timed(s: sweep.Spec, out: Path, **kw) -> tuple[float, sweep.Result]:
    t0 = time.perf_counter()
    r = sweep.run_sweep(s, out, progress_display=False, **kw)
    return time.perf_counter() - t0, r


def main() -> int:
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        print("| simulated time | runner (one point) | its CPU time | whole sweep, 1 worker | "
              "regime | exponent [1/s] |")
        print("|---|---|---|---|---|---|")
        for T in (1.0, 10.0, 100.0):
            wall, r = timed(spec(d, f"t{T:g}", f"stop_time = [{T}]"), d / f"t{T:g}.parquet",
                            workers=1)
            row = r.rows[0]
            assert row["status"] == "ok", row
            print(f"| {T:g} s | {row['wall_time']:.2f} s | {row['cpu_time']:.2f} s | {wall:.2f} s | "
                  f"{row['regime']} | "
                  f"{row['exponent']:.2f} |")
        rhos = ", ".join(repr(2 * math.pi * k / 16) for k in range(16))
        s = spec(d, "rho16", f'"forcing.rho" = [{rhos}]', stop_time=20.0)
        results = {}
        for label, kw in [("1 worker", {"workers": 1}), ("2 workers", {"workers": 2}),
                          ("4 workers", {"workers": 4}), ("serial (no dask)", {"serial": True})]:
            wall, r = timed(s, d / f"{label[0]}.parquet", **kw)
            assert all(row["status"] == "ok" for row in r.rows)
            results[label] = (wall, sum(row["wall_time"] for row in r.rows),
                              sum(row["cpu_time"] for row in r.rows))
        base = results["1 worker"][0]
        print()
        print("| 16 points × 20 s | wall time | ratio to 1 worker | sum of the runners' wall "
              "times | their CPU time |")
        print("|---|---|---|---|---|")
        for label, (wall, work, cpu) in results.items():
            print(f"| {label} | {wall:.2f} s | {wall / base:.2f} | {work:.2f} s | {cpu:.2f} s |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
