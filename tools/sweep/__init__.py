"""Parameter sweeps of the robot on Dask: a grid or a sample of parameters, start values,
inputs and forcing terms, each point run by the project's runner
(`origami-robot run --summary`) on a dask.distributed cluster, one tidy table out.

    python -m tools.sweep SPEC.toml --out table.parquet [--workers N]
        [--scheduler tcp://host:port] [--serial] [--keep-failed] [--runner PATH]

The spec (TOML; paths relative to the spec file):

    base = "../scenarios/fig25.toml"       # the scenario every point starts from
    outputs = ["Phi", "y_G", "max:R_A"]   # a column's final value, or min:/max:/mean: of it
    timeout = 600                          # s per point (optional)
    [set]                                  # overrides for every point (optional)
    stop_time = 10.0
    [grid]                                 # cartesian product of the lists ...
    "forcing.delta2_A" = [0.5, 1.0, 1.5]
    parameters.m_G = [0.1, 0.2]            # (dotted keys are TOML tables: same thing)
    # ... or a sample: n points, uniform or Latin hypercube in [lo, hi] per key
    # [sample]
    # n = 16
    # seed = 1
    # method = "lhs"                       # or "uniform"
    # "forcing.rho" = [0.0, 6.283185307179586]

A key is `section.name` with section one of parameters, start, inputs (a constant input),
forcing, analysis, or a top-level key of the scenario (stop_time, rtol, ...).

Each point is the base scenario with its overrides, written as TOML into a temporary folder
and run by `origami-robot run --no-build --summary-only --summary`; a point that fails (a
parameter the FMU refuses, a Discard the integrator cannot get past, a runner that crashes
or times out) is a row with status "error" and the message, and the sweep goes on. Before
any point runs, the first point is run over one output interval: a name the FMU does not have
or an output the runs do not record stops the sweep there (exit 2), with the closest name.
The exit status is 1 when points failed (they are in the table), 0 when none did.

The table has one row per point, in the spec's order: `point` (a stable hash of the swept
values), `index`, one column per swept key, `status`, `message`, `regime`, `section_points`,
`exponent` (largest Lyapunov exponent when the scenario's [analysis] asks for it), one
column per requested output (for a failed point: where it stopped, at `t_end`), `t_end`,
`wall_time` (the runner's, s), `cpu_time` (the runner process's user + system time, s) and
`spec` (a hash of the base scenario, [set] and outputs). Parquet (pyarrow), or CSV when the
name ends in .csv.

Rerun: the existing table is read, and a point whose `point` and `spec` match a row with
status "ok" is not run again; failed points are run again (a failure can be the machine's:
a timeout, a killed worker), unless --keep-failed. The table is rewritten with the spec's
points only, and every 10 s while the sweep runs, so an interrupted sweep resumes. The
table does not know which build of the FMU made it: start a new one after changing the model.
"""

from __future__ import annotations

import argparse
import copy
import difflib
import hashlib
import itertools
import json
import logging
import os
import random
import subprocess
import sys
import tempfile
import threading
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import tomli_w

ROOT = Path(__file__).resolve().parents[2]
RUNNER = ROOT / "target" / "release" / "origami-robot"
SECTIONS = ("parameters", "start", "inputs", "forcing", "analysis")
STATS = ("min", "max", "mean")
CHECKPOINT_SECONDS = 10.0


class SpecError(ValueError):
    pass


def _flatten(table: dict) -> dict:
    """{"forcing": {"rho": v}} -> {"forcing.rho": v} (TOML dotted keys and subtables); a
    value below a section stays as it is (an input's inline table in [set])."""
    out = {}
    for k, v in table.items():
        if k in SECTIONS and isinstance(v, dict):
            out.update({f"{k}.{name}": value for name, value in v.items()})
        else:
            out[k] = v
    return out


def _number(key: str, v) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise SpecError(f"{key}: {v!r} is not a number")
    return float(v)


@dataclass
class Spec:
    base: dict
    outputs: list[str]
    keys: list[str]
    points: list[dict]
    fixed: dict = field(default_factory=dict)
    timeout: float = 600.0
    digest: str = ""

    @staticmethod
    def load(path: str | Path) -> "Spec":
        path = Path(path)
        raw = tomllib.loads(path.read_text())
        allowed = {"base", "outputs", "timeout", "set", "grid", "sample"}
        if unknown := set(raw) - allowed:
            raise SpecError(f"{path}: unknown keys {sorted(unknown)} (allowed: {sorted(allowed)})")
        if "base" not in raw:
            raise SpecError(f"{path}: needs base = \"scenario.toml\"")
        base_path = (path.parent / raw["base"]).resolve()
        base = tomllib.loads(base_path.read_text())
        if "sweep" in base:
            raise SpecError(f"{base_path}: the base scenario has a [sweep]; the spec sweeps")
        outputs = list(raw.get("outputs", []))
        for o in outputs:
            stat, _, col = o.rpartition(":")
            if stat and stat not in STATS:
                raise SpecError(f"output {o!r}: a column, or {'/'.join(STATS)}:column")
        fixed = _flatten(raw.get("set", {}))
        if ("grid" in raw) == ("sample" in raw):
            raise SpecError(f"{path}: needs a [grid] or a [sample] (one of them)")
        if "grid" in raw:
            grid = _flatten(raw["grid"])
            for k, vs in grid.items():
                if not isinstance(vs, list) or not vs:
                    raise SpecError(f"[grid] {k} needs a non-empty list of values")
            keys = list(grid)
            values = [[_number(k, v) for v in grid[k]] for k in keys]
            points = [dict(zip(keys, combo)) for combo in itertools.product(*values)]
        else:
            sample = dict(raw["sample"])
            n = sample.pop("n", None)
            seed = sample.pop("seed", 0)
            method = sample.pop("method", "lhs")
            if not isinstance(n, int) or n < 1:
                raise SpecError("[sample] needs n = a positive integer")
            ranges = _flatten(sample)
            keys = list(ranges)
            for k, r in ranges.items():
                if not (isinstance(r, list) and len(r) == 2):
                    raise SpecError(f"[sample] {k} needs [lo, hi]")
            points = _sample(ranges, n, seed, method)
        for k in list(fixed) + keys:
            _target(k)  # check the key's form
        if len({point_id(p) for p in points}) < len(points):
            raise SpecError(f"{path}: the same point twice (a value repeated in a list)")
        spec = Spec(base, outputs, keys, points, fixed, float(raw.get("timeout", 600.0)))
        spec.digest = _hash({"base": base, "set": fixed, "outputs": outputs})
        return spec

    def scenario(self, point: dict) -> dict:
        """The base scenario with the fixed and the point's overrides."""
        sc = copy.deepcopy(self.base)
        for k, v in {**self.fixed, **point}.items():
            section, name = _target(k)
            (sc.setdefault(section, {}) if section else sc)[name] = v
        return sc


def _target(key: str) -> tuple[str | None, str]:
    section, dot, name = key.partition(".")
    if not dot:
        return None, key
    if section not in SECTIONS or not name or "." in name:
        raise SpecError(f"{key!r}: a key is section.name with section in {SECTIONS}, or a top-level key")
    return section, name


def _sample(ranges: dict, n: int, seed: int, method: str) -> list[dict]:
    rng = random.Random(seed)
    cols = {}
    for k, (lo, hi) in ranges.items():
        lo, hi = _number(k, lo), _number(k, hi)
        if method == "uniform":
            u = [rng.random() for _ in range(n)]
        elif method == "lhs":
            strata = list(range(n))
            rng.shuffle(strata)
            u = [(s + rng.random()) / n for s in strata]
        else:
            raise SpecError(f"[sample] method = {method!r}: \"lhs\" or \"uniform\"")
        cols[k] = [lo + (hi - lo) * x for x in u]
    return [{k: cols[k][i] for k in ranges} for i in range(n)]


def _hash(obj) -> str:
    text = json.dumps(obj, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def point_id(point: dict) -> str:
    """A stable id of a point: a hash of its swept keys and values."""
    return _hash(point)


# --------------------------------------------------------------------------------------------
# One point (runs on a worker)


def _run(cmd: list[str], log_path: Path, timeout: float) -> tuple[int, str, float]:
    """Run cmd with its output in log_path: (exit code, output, CPU seconds of the process,
    user + system, from wait4: its own cost, whatever else the machine runs)."""
    timed_out = threading.Event()
    with open(log_path, "w+") as log:
        p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)

        def kill():
            timed_out.set()
            p.kill()

        timer = threading.Timer(timeout, kill)
        timer.start()
        try:
            _, status, usage = os.wait4(p.pid, 0)
        finally:
            timer.cancel()
        p.returncode = code = os.waitstatus_to_exitcode(status)  # reaped: Popen must not wait
        log.seek(0)
        text = log.read()
    if timed_out.is_set():
        raise subprocess.TimeoutExpired(cmd, timeout)
    return code, text, usage.ru_utime + usage.ru_stime


def run_point(point: dict, scenario: dict, outputs: list[str], runner: str, timeout: float) -> dict:
    """Run one scenario through the runner; one row of results (never raises)."""
    row = {"status": "error", "message": None, "regime": None, "section_points": None,
           "exponent": None, "t_end": None, "wall_time": None, "cpu_time": None}
    row.update({o: None for o in outputs})
    with tempfile.TemporaryDirectory(prefix="sweep-") as d:
        toml_path = Path(d) / "point.toml"
        summary = Path(d) / "summary.json"
        toml_path.write_text(tomli_w.dumps(scenario))
        cmd = [runner, "run", "--no-build", "--summary-only", "--summary", str(summary),
               str(toml_path)]
        try:
            code, log, cpu = _run(cmd, Path(d) / "log.txt", timeout)
        except subprocess.TimeoutExpired:
            row["message"] = f"timed out after {timeout} s"
            return row
        except OSError as e:
            row["message"] = f"cannot run {runner}: {e}"
            return row
        row["cpu_time"] = cpu
        if not summary.is_file():
            tail = log.strip().splitlines()[-3:]
            row["message"] = f"the runner wrote no summary (exit {code}): " + " | ".join(tail)
            return row
        runs = json.loads(summary.read_text())["runs"]
    rec = runs[0]
    row["status"] = rec["status"]
    row["message"] = rec.get("message")
    if rec["status"] != "ok":
        # The FMU's own words (its logged errors and discards) say why.
        logged = [ln for ln in log.splitlines()
                  if ln.startswith(("[fmi2Error]", "[fmi2Discard]", "[fmi2Fatal]"))]
        if logged:
            row["message"] = f"{row['message']} (FMU: {logged[-1]})"
    row["regime"] = rec.get("regime")
    row["section_points"] = rec.get("section_points")
    row["exponent"] = rec.get("lyapunov")
    row["t_end"] = rec.get("t_end")
    row["wall_time"] = rec.get("wall_time")
    missing = []
    for o in outputs:
        stat, _, col = o.rpartition(":")
        v = rec["stats"].get(col, {}).get(stat) if stat else rec["final"].get(col)
        if col not in rec["final"]:
            missing.append(col)
        row[o] = v
    if missing and row["status"] == "ok":
        row["status"] = "error"
        row["message"] = f"nothing recorded as {missing} (unknown outputs)"
    return row


# --------------------------------------------------------------------------------------------
# The table


def schema(spec: Spec):
    import pyarrow as pa

    return pa.schema(
        [("point", pa.string()), ("index", pa.int64())]
        + [(k, pa.float64()) for k in spec.keys]
        + [("status", pa.string()), ("message", pa.string()), ("regime", pa.string()),
           ("section_points", pa.int64()), ("exponent", pa.float64())]
        + [(o, pa.float64()) for o in spec.outputs]
        + [("t_end", pa.float64()), ("wall_time", pa.float64()), ("cpu_time", pa.float64()),
           ("spec", pa.string())]
    )


def read_table(path: Path, spec: Spec | None = None) -> list[dict]:
    """The rows of a table written by this tool ([] when there is none)."""
    if not path.is_file():
        return []
    if path.suffix == ".csv":
        import pyarrow.csv as pcsv

        opts = pcsv.ConvertOptions(
            column_types=schema(spec) if spec else None, strings_can_be_null=True)
        t = pcsv.read_csv(path, convert_options=opts)
    else:
        import pyarrow.parquet as pq

        t = pq.read_table(path)
    return t.to_pylist()


def write_table(path: Path, spec: Spec, rows: list[dict]) -> None:
    import pyarrow as pa

    t = pa.Table.from_pylist(sorted(rows, key=lambda r: r["index"]), schema=schema(spec))
    tmp = path.with_name(path.name + ".tmp")
    if path.suffix == ".csv":
        import pyarrow.csv as pcsv

        pcsv.write_csv(t, tmp)
    else:
        import pyarrow.parquet as pq

        pq.write_table(t, tmp)
    os.replace(tmp, path)


# --------------------------------------------------------------------------------------------
# The sweep


@dataclass
class Result:
    rows: list[dict]
    executed: list[str]  # ids of the points run this time
    reused: list[str]


def preflight(spec: Spec, runner: str) -> None:
    """The request checked before any point runs: the first point's scenario through the
    runner over one output interval. A name the FMU does not have, or an output that run does
    not record, is an error of the spec (SpecError); a point that fails otherwise (a value the
    FMU refuses, a discard) is left to be that point's row."""
    sc = spec.scenario(spec.points[0])
    dt = float(sc.get("output_interval", 0.01))
    with tempfile.TemporaryDirectory(prefix="sweep-check-") as d:
        toml_path = Path(d) / "check.toml"
        summary = Path(d) / "summary.json"
        toml_path.write_text(tomli_w.dumps(sc))
        cmd = [runner, "run", "--no-build", "--summary-only", "--summary", str(summary),
               "--stop-time", repr(dt), str(toml_path)]
        try:
            code, log, _ = _run(cmd, Path(d) / "log.txt", max(spec.timeout, 60.0))
        except (subprocess.TimeoutExpired, OSError) as e:
            raise SpecError(f"cannot check the spec with {runner}: {e}") from None
        if not summary.is_file():
            tail = " | ".join(log.strip().splitlines()[-3:])
            raise SpecError(f"the runner wrote no summary for the first point (exit {code}): {tail}")
        rec = json.loads(summary.read_text())["runs"][0]
    message = rec.get("message") or ""
    if rec["status"] != "ok" and "has no variable" in message:
        raise SpecError(f"the first point: {message}")
    if rec["status"] == "ok":
        columns = set(rec["final"])
        for o in spec.outputs:
            col = o.rpartition(":")[2]
            if col not in columns:
                near = difflib.get_close_matches(col, sorted(columns), n=1)
                hint = f" (did you mean {near[0]!r}?)" if near else ""
                raise SpecError(f"output {o!r}: the runs record no column {col!r}{hint}")


def run_sweep(spec: Spec, out: str | Path, *, workers: int = 2, scheduler: str | None = None,
              serial: bool = False, keep_failed: bool = False, runner: str | Path = RUNNER,
              progress_display: bool = True) -> Result:
    out = Path(out)
    runner = str(runner)
    preflight(spec, runner)
    old = {r["point"]: r for r in read_table(out, spec) if r.get("spec") == spec.digest}
    rows, todo, reused = {}, [], []
    for i, p in enumerate(spec.points):
        pid = point_id(p)
        prev = old.get(pid)
        if prev is not None and (prev["status"] == "ok" or keep_failed):
            rows[pid] = {**prev, "index": i}
            reused.append(pid)
        else:
            todo.append((i, pid, p))
    lock = threading.Lock()
    last_write = [time.monotonic()]

    def finish(i, pid, p, result):
        with lock:
            rows[pid] = {"point": pid, "index": i, **p, **result, "spec": spec.digest}
            if time.monotonic() - last_write[0] > CHECKPOINT_SECONDS:
                write_table(out, spec, list(rows.values()))
                last_write[0] = time.monotonic()

    def args(p):
        return (p, spec.scenario(p), spec.outputs, runner, spec.timeout)

    if serial or not todo:
        for k, (i, pid, p) in enumerate(todo):
            finish(i, pid, p, run_point(*args(p)))
            if progress_display:
                print(f"\rpoint {k + 1}/{len(todo)}", end="", flush=True)
        if progress_display and todo:
            print()
    else:
        import cloudpickle
        from dask.distributed import Client, LocalCluster, as_completed, progress

        # run_point travels by value: a scheduler and workers started elsewhere need dask
        # and tomli-w, not this module on their path. (dask pickles a task with pickle,
        # by reference, unless that fails: the lambda makes it use cloudpickle.)
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
        task = lambda *a: run_point(*a)  # noqa: E731

        cluster = None
        if scheduler:
            client = Client(scheduler)
        else:
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1,
                                   dashboard_address=None, processes=True)
            client = Client(cluster)
        try:
            # Unique keys: a long-lived scheduler may still know an earlier run's.
            points = {f"sweep-point-{pid}-{os.urandom(3).hex()}": (i, pid, p)
                      for i, pid, p in todo}
            futures = [client.submit(task, *args(p), key=key, pure=False)
                       for key, (_, _, p) in points.items()]

            def collect():
                # Results as they come (checkpoints), while dask's progress bar holds the
                # main thread; a point that dask itself lost (e.g. a worker killed too often)
                # is recorded as failed too.
                for f in as_completed(futures):
                    i, pid, p = points[f.key]
                    try:
                        res = f.result()
                    except Exception as e:  # noqa: BLE001 - any loss of the point
                        res = {"status": "error", "message": f"dask: {type(e).__name__}: {e}",
                               "regime": None}
                    finish(i, pid, p, res)

            collector = threading.Thread(target=collect)
            collector.start()
            if progress_display:
                progress(futures)
            collector.join()
        finally:
            # A clean shutdown: the workers' comms closing under them is not news.
            for name in ("distributed", "tornado"):
                logging.getLogger(name).setLevel(logging.CRITICAL)
            client.close()
            if cluster is not None:
                cluster.close()
    with lock:
        write_table(out, spec, list(rows.values()))
    table = read_table(out, spec)
    return Result(table, [t[1] for t in todo], reused)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tools.sweep", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("spec", help="the sweep spec (TOML)")
    ap.add_argument("--out", required=True, help="the table: .parquet, or .csv")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")
    ap.add_argument("--scheduler", help="a running scheduler, tcp://host:port, instead of a LocalCluster")
    ap.add_argument("--serial", action="store_true", help="run the points here, one by one, without dask")
    ap.add_argument("--keep-failed", action="store_true", help="on a rerun, do not run failed points again")
    ap.add_argument("--runner", default=str(RUNNER),
                    help="the origami-robot binary as the workers see it (default: this project's)")
    a = ap.parse_args(argv)
    t0 = time.perf_counter()
    try:
        spec = Spec.load(a.spec)
        r = run_sweep(spec, a.out, workers=a.workers, scheduler=a.scheduler, serial=a.serial,
                      keep_failed=a.keep_failed, runner=a.runner)
    except (SpecError, OSError, tomllib.TOMLDecodeError) as e:
        print(f"sweep: {e}", file=sys.stderr)
        return 2
    failed = sum(row["status"] != "ok" for row in r.rows)
    print(f"{len(r.rows)} points: ran {len(r.executed)}, reused {len(r.reused)} from {a.out}; "
          f"{failed} failed; {time.perf_counter() - t0:.2f} s")
    # Failed points are in the table with their messages; the exit status says there are some.
    return 1 if failed else 0
