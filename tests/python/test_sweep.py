"""The sweep tool (`python -m tools.sweep`) on a dask LocalCluster with 2 workers: the table
equals a serial run point for point, a failing point (a parameter the FMU refuses, a Discard
the integrator cannot get past) is a row with its message while the others succeed, and a
rerun runs nothing that is done. Points are short (0.3 s of the Fig. 25 forcing)."""

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT))
from tools import sweep  # noqa: E402

SPEC = f"""
base = "{ROOT / 'scenarios' / 'fig25.toml'}"
outputs = ["Phi", "y_G", "max:R_A", "mean:E_kin", "max:T_B"]
[set]
stop_time = 0.3
inputs.T_B = {{ offset = 288.0, sines = [[1.0, 6.0, 0.0]] }}
[grid]
"forcing.delta2_A" = [0.5, 1.0]
parameters.m_G = [0.1, 0.2, -1.0]
"""

# Not a parameter: the force that pushes the wheel out of the origami domain.
DISCARD_SPEC = f"""
base = "{ROOT / 'scenarios' / 'fig25.toml'}"
outputs = ["Phi"]
[set]
stop_time = 0.3
[grid]
"forcing.delta1" = [10.0, 300.0]
"""


def without_wall(rows):
    return [{k: v for k, v in r.items() if k not in ("wall_time", "cpu_time")} for r in rows]


@pytest.fixture(scope="module")
def spec_file(tmp_path_factory, rust_runner, fmu_path):
    d = tmp_path_factory.mktemp("sweep")
    p = d / "spec.toml"
    p.write_text(SPEC)
    return p


@pytest.fixture(scope="module")
def dask_run(spec_file):
    out = spec_file.parent / "dask.parquet"
    r = sweep.run_sweep(sweep.Spec.load(spec_file), out, workers=2, progress_display=False)
    return out, r


def test_dask_table_equals_serial_run(spec_file, dask_run):
    out, r = dask_run
    assert len(r.rows) == 6 and len(r.executed) == 6 and not r.reused
    serial = sweep.run_sweep(sweep.Spec.load(spec_file), spec_file.parent / "serial.csv",
                             serial=True, progress_display=False)
    # The runner is deterministic: equal to the last bit (the wall time aside), through
    # Parquet on one side and CSV on the other.
    assert without_wall(r.rows) == without_wall(serial.rows)
    assert [row["index"] for row in r.rows] == list(range(6))
    ok = [row for row in r.rows if row["status"] == "ok"]
    assert len(ok) == 4
    for row in ok:
        assert row["regime"] in {"chaotic", "quasi-periodic", "aperiodic", "unknown"} or \
            row["regime"].startswith("period-")
        assert row["exponent"] is not None and row["t_end"] == pytest.approx(0.3)
        assert 0.06 < row["max:R_A"] < 0.17 and row["mean:E_kin"] > 0
        assert row["max:T_B"] == pytest.approx(289.0, abs=0.01)
        assert row["message"] is None and row["wall_time"] > 0 and row["cpu_time"] > 0


def test_a_refused_parameter_is_recorded_and_the_rest_goes_on(dask_run):
    _, r = dask_run
    bad = [row for row in r.rows if row["parameters.m_G"] == -1.0]
    assert len(bad) == 2
    for row in bad:
        assert row["status"] == "error"
        assert "m_G" in row["message"] and "outside its physical range" in row["message"]
        assert row["regime"] == "unknown" and row["exponent"] is None
    assert all(row["status"] == "ok" for row in r.rows if row["parameters.m_G"] != -1.0)


def test_a_discard_is_recorded_with_its_message(tmp_path):
    spec = tmp_path / "discard.toml"
    spec.write_text(DISCARD_SPEC)
    r = sweep.run_sweep(sweep.Spec.load(spec), tmp_path / "t.parquet", workers=2,
                        progress_display=False)
    good, bad = r.rows
    assert good["status"] == "ok", good
    assert bad["status"] == "error" and "fmi2Discard" in bad["message"], bad
    assert bad["t_end"] < 0.3


def test_a_point_past_its_timeout_is_recorded(tmp_path):
    spec = tmp_path / "slow.toml"
    spec.write_text(DISCARD_SPEC.replace("stop_time = 0.3", "stop_time = 100.0")
                    .replace("[10.0, 300.0]", "[10.0]").replace('outputs = ["Phi"]',
                                                              'outputs = ["Phi"]\ntimeout = 0.5'))
    (row,) = sweep.run_sweep(sweep.Spec.load(spec), tmp_path / "t.csv", serial=True,
                             progress_display=False).rows
    assert row["status"] == "error" and row["message"] == "timed out after 0.5 s", row


def test_a_rerun_runs_only_what_is_not_done(spec_file, dask_run, tmp_path):
    out, first = dask_run
    table = tmp_path / "rerun.parquet"
    table.write_bytes(out.read_bytes())
    spec = sweep.Spec.load(spec_file)
    failed = {row["point"] for row in first.rows if row["status"] != "ok"}
    # Failed points are tried again; done ones are not.
    again = sweep.run_sweep(spec, table, workers=2, progress_display=False)
    assert set(again.executed) == failed and len(again.reused) == 4
    assert without_wall(again.rows) == without_wall(first.rows)
    # --keep-failed: nothing runs, the table stays what it was (wall times included).
    kept = sweep.run_sweep(spec, table, workers=2, keep_failed=True, progress_display=False)
    assert kept.executed == [] and len(kept.reused) == 6
    assert kept.rows == again.rows
    # A point added to the grid is the only one that runs.
    grown = spec_file.parent / "grown.toml"
    grown.write_text(SPEC.replace("[0.5, 1.0]", "[0.5, 1.0, 1.5]"))
    more = sweep.run_sweep(sweep.Spec.load(grown), table, serial=True, keep_failed=True,
                           progress_display=False)
    assert len(more.executed) == 3 and len(more.rows) == 9
    assert all(row["forcing.delta2_A"] == 1.5 for row in more.rows
               if row["point"] in more.executed)


def test_a_scheduler_and_a_worker_started_elsewhere(spec_file, dask_run, tmp_path):
    """--scheduler: `dask scheduler` and `dask worker` started in a folder where this project's
    Python code is not importable (the point function travels by value)."""
    dask = Path(sys.executable).parent / "dask"
    sched_file = tmp_path / "scheduler.json"
    quiet = {"cwd": tmp_path, "stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    procs = [subprocess.Popen([str(dask), "scheduler", "--scheduler-file", str(sched_file),
                               "--host", "127.0.0.1", "--port", "0", "--no-dashboard"], **quiet)]
    try:
        for _ in range(300):
            if sched_file.is_file() and sched_file.read_text().strip():
                break
            time.sleep(0.1)
        address = json.loads(sched_file.read_text())["address"]
        procs.append(subprocess.Popen([str(dask), "worker", address, "--nworkers", "1",
                                       "--nthreads", "1", "--no-dashboard"], **quiet))
        r = sweep.run_sweep(sweep.Spec.load(spec_file), tmp_path / "remote.parquet",
                            scheduler=address, progress_display=False)
    finally:
        for p in reversed(procs):
            p.terminate()
            p.wait(timeout=60)
    assert len(r.executed) == 6
    assert without_wall(r.rows) == without_wall(dask_run[1].rows)


def test_the_command_line_and_the_runner_summary(spec_file, tmp_path, rust_runner):
    out = tmp_path / "cli.csv"
    r = subprocess.run([sys.executable, "-m", "tools.sweep", str(spec_file), "--out", str(out),
                        "--serial"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    # Two points are refused by the FMU: in the table, and the exit status says so.
    assert r.returncode == 1, r.stdout + r.stderr
    assert "6 points: ran 6, reused 0" in r.stdout and "2 failed" in r.stdout
    assert out.read_text().splitlines()[0].startswith('"point","index","forcing.delta2_A"')
    # The runner's summary on its own: a sweep scenario gives one record per case.
    summary = tmp_path / "s.json"
    r = subprocess.run([str(rust_runner), "run", "--no-build", "--summary-only", "--summary",
                        str(summary), str(ROOT / "scenarios" / "fig23.toml"), "--cases", "2",
                        "--stop-time", "0.2"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    runs = json.loads(summary.read_text())["runs"]
    assert [run["case"] for run in runs] == [1, 2] and runs[0]["sweep_key"] == "rho"
    assert all(run["status"] == "ok" for run in runs)
    assert set(runs[0]["stats"]["R_A"]) == {"min", "max", "mean"}


@pytest.mark.parametrize("edit, why", [
    (('"max:T_B"', '"max:T_BB"'), "output 'max:T_BB': the runs record no column 'T_BB' (did you mean 'T_B'?)"),
    (("parameters.m_G", "parameters.m_GG"), 'has no variable "m_GG" (did you mean "m_G"?)'),
])
def test_a_misspelt_name_stops_the_sweep_before_any_point_runs(tmp_path, rust_runner, edit, why):
    spec = tmp_path / "typo.toml"
    spec.write_text(SPEC.replace(*edit))
    out = tmp_path / "typo.csv"
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "tools.sweep", str(spec), "--out", str(out)],
                       cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stdout + r.stderr
    assert why in r.stderr, r.stderr
    assert not out.exists() and "points: ran" not in r.stdout
    # No cluster was started for it.
    assert time.perf_counter() - t0 < 30 and "distributed" not in r.stderr


def test_a_clean_dask_run_exits_zero_and_quietly(tmp_path, rust_runner):
    spec = tmp_path / "clean.toml"
    spec.write_text(SPEC.replace("[0.1, 0.2, -1.0]", "[0.1]"))
    r = subprocess.run([sys.executable, "-m", "tools.sweep", str(spec), "--out", str(tmp_path / "c.csv")],
                       cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "2 points: ran 2, reused 0" in r.stdout and "0 failed" in r.stdout
    assert "Traceback" not in r.stderr and "Error" not in r.stderr, r.stderr


def test_spec_errors_are_named(tmp_path):
    for text, why in [
        (f'base = "{ROOT / "scenarios" / "fig25.toml"}"\n[grid]\na = [1.0]\n[sample]\nn = 2\n',
         "one of them"),
        (f'base = "{ROOT / "scenarios" / "fig25.toml"}"\nstop_time = 1.0\n[grid]\na = [1.0]\n',
         "unknown keys"),
        (f'base = "{ROOT / "scenarios" / "fig23.toml"}"\n[grid]\nstop_time = [1.0]\n', "[sweep]"),
        (f'base = "{ROOT / "scenarios" / "fig25.toml"}"\n[grid]\n"bogus.x" = [1.0]\n', "section"),
        (f'base = "{ROOT / "scenarios" / "fig25.toml"}"\noutputs = ["median:R_A"]\n[grid]\n'
         'stop_time = [1.0]\n', "median"),
        (f'base = "{ROOT / "scenarios" / "fig25.toml"}"\n[grid]\nstop_time = [1.0, 1]\n',
         "twice"),
    ]:
        p = tmp_path / "bad.toml"
        p.write_text(text)
        with pytest.raises(sweep.SpecError, match=None) as e:
            sweep.Spec.load(p)
        assert why in str(e.value), (text, e.value)


def test_samples_are_reproducible_latin_hypercubes(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text(f'base = "{ROOT / "scenarios" / "fig25.toml"}"\n[sample]\nn = 8\nseed = 3\n'
                 '"forcing.rho" = [0.0, 4.0]\nparameters.xi = [0.5, 1.5]\n')
    a, b = sweep.Spec.load(p), sweep.Spec.load(p)
    assert a.points == b.points and len(a.points) == 8
    # One point in each eighth of every range.
    assert sorted(int(pt["forcing.rho"] / 0.5) for pt in a.points) == list(range(8))
    assert sorted(int((pt["parameters.xi"] - 0.5) / 0.125) for pt in a.points) == list(range(8))
    assert len({sweep.point_id(pt) for pt in a.points}) == 8
