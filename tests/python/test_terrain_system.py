"""ClosedLoopPatches.ssp (written by `cargo run --release --bin build-systems`): heater + robot +
steering controller + Terrain.fmu, one lap of the 16 m square with a soil patch across its
first and third sides (src/ssp.rs, `closed_loop_patches`), the paper's soil force on a wheel
while its contact point is on a patch (delta1 = 10 N at 200 rad/s, delta2 = 1 N at 300 rad/s).

Checked here: the archive validates against the SSP 1.0 schemas and carries the terrain and its
parameters; the container master (fmucontainer) and fmpy's SSP master run it at the archive's
step of 1/4096 s (about a hundredth of the 300 rad/s period: a coarser step would sample the
force too sparsely); every waypoint is reached below T_max, and the terrain's forces act
exactly while a contact point is on a patch.

Timing in these Jacobi masters: the terrain's outputs after a step belong to the contact points
it was given at the step's start, i.e. the robot's outputs one step earlier. So F_A at t_k is
nonzero exactly when the contact point recorded at t_(k-1) is on a patch.

The helpers (`run`, `ssp_path`, `ssv_values`, ...) are those of test_systems.py.
"""

import numpy as np
import pytest

from test_systems import (IDENTIFIERS, NS, WAYPOINT_DISTANCE, check_configured_copy, run, ssd_root,
                          ssp_path, ssv_values, stop_time, waypoints)
from test_systems import test_archive_validates_against_the_ssp_1_0_schemas as validates

NAME = "ClosedLoopPatches"
H = 1 / 4096
WHEELS = ("A", "B")


def patches():
    """[(x_min, x_max, y_min, y_max)] of the terrain's .ssv."""
    v = ssv_values(NAME)
    n = int(v[("terrain", "n_patches")][1])
    return [tuple(float(v[("terrain", f"{b}[{k}]")][1]) for b in ("x_min", "x_max", "y_min", "y_max"))
            for k in range(1, n + 1)]


def on_patch(x, y):
    """Whether each point is on a patch (boundary included), vectorized."""
    inside = np.zeros(np.shape(x), dtype=bool)
    for x0, x1, y0, y1 in patches():
        inside |= (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)
    return inside


def test_archive_validates(tmp_path):
    validates(NAME, tmp_path)


def test_archive_carries_the_terrain_and_the_fig14_forcing():
    root = ssd_root(NAME)
    system = root.find("ssd:System", NS)
    components = {c.get("name"): c.get("source") for c in system.iterfind("ssd:Elements/ssd:Component", NS)}
    assert components == {c: f"resources/{c}/{IDENTIFIERS[c]}.fmu" for c in ("heater", "robot", "controller", "terrain")}
    import zipfile

    values = ssv_values(NAME)
    with zipfile.ZipFile(ssp_path(NAME)) as z:
        for c, source in components.items():
            bound = {v: text for (comp, v), (_, text) in values.items() if comp == c}
            check_configured_copy(z.read(source), IDENTIFIERS[c], bound, source)
        assert "resources/terrain.ssv" in z.namelist()
    connectors = {k.get("name"): k.get("kind") for k in system.iterfind("ssd:Connectors/ssd:Connector", NS)}
    for k in ("Phi", "T_A", "T_B", "x_G", "y_G", "F_A", "F_B", "x_contact_A", "y_contact_B"):
        assert connectors.get(k) == "output", k
    links = {(k.get("startElement"), k.get("startConnector"), k.get("endElement"), k.get("endConnector"))
             for k in system.iterfind("ssd:Connections/ssd:Connection", NS)}
    for w in WHEELS:
        assert ("terrain", f"F_{w}", "robot", f"F_{w}") in links
        for c in ("x", "y"):
            assert ("robot", f"{c}_contact_{w}", "terrain", f"{c}_contact_{w}") in links
    step = system.find("ssd:Annotations/ssc:Annotation/oms:Annotations/oms:SimulationInformation/"
                       "oms:FixedStepMaster", NS).get("stepSize")
    assert float(step) == H
    v = ssv_values(NAME)
    forcing = {k: float(v[("terrain", k)][1]) for k in ("delta1", "omega1", "omega2", "delta2_A", "delta2_B", "rho")}
    assert forcing == {"delta1": 10.0, "omega1": 200.0, "omega2": 300.0, "delta2_A": 1.0, "delta2_B": 1.0,
                       "rho": 0.0}
    assert patches() == [(3.0, 6.0, -1.5, 1.5), (17.0, 20.0, 2.0, 5.0)]
    assert v[("robot", "drive_mode")] == ("Integer", "2") and float(v[("robot", "v_ref")][1]) == 2.0
    assert stop_time(NAME) == 40.0


@pytest.mark.parametrize("master", ("container", "fmpy"))
def test_the_closed_loop_on_the_patches(master):
    """Every waypoint within WAYPOINT_DISTANCE of G after it became the target, below T_max
    (363 K), and each wheel's force nonzero exactly while its contact point (one step earlier,
    see the module docstring) is on a patch, for several seconds per wheel."""
    r = run(NAME, master, H)
    wps = waypoints(NAME)
    index = np.rint(r["waypoint"]).astype(int)
    assert index[-1] == len(wps), f"{master}: ended at waypoint {index[-1]} of {len(wps)}"
    closest = []
    for k, (x, y) in enumerate(wps):
        since = np.argmax(index >= k)
        closest.append(float(np.hypot(r["x_G"][since:] - x, r["y_G"][since:] - y).min()))
    print(f"{master}: closest approaches {np.round(closest, 3)} m, lap done at "
          f"{r['time'][np.argmax(index == len(wps))]:.2f} s, peak {max(r['T_A'].max(), r['T_B'].max()):.2f} K")
    assert max(closest) <= WAYPOINT_DISTANCE, closest
    assert max(r["T_A"].max(), r["T_B"].max()) < 363.0
    for w in WHEELS:
        f, flag = r[f"F_{w}"], r[f"on_patch_{w}"]
        assert np.array_equal(f != 0.0, flag == 1.0), w
        geometric = on_patch(r[f"x_contact_{w}"], r[f"y_contact_{w}"])
        assert np.array_equal(flag[1:] == 1.0, geometric[:-1]), w
        on_time = flag.sum() * H
        assert on_time > 2.5, f"wheel {w} on a patch for {on_time:.2f} s"  # two crossings of 3 m
        assert np.abs(f).max() > 10.0
        print(f"{master}: wheel {w} on a patch for {on_time:.2f} s, largest |F| {np.abs(f).max():.2f} N")


def test_the_masters_agree_on_the_patches():
    """Both Jacobi masters at the same binary step: the same run (measured: identical)."""
    a, b = run(NAME, "fmpy", H), run(NAME, "container", H)
    for s in ("x_G", "y_G", "T_A", "T_B", "F_A", "F_B"):
        assert np.max(np.abs(a[s] - b[s])) <= 1e-6, s


def test_the_project_runner_agrees_with_fmpy_on_the_patches():
    """The project's runner (strict) and fmpy's SSP master on the archive as released at the
    archive's step: the same run but for the first step's inputs (test_systems.py). On the
    patches the forcing amplifies that difference (a wheel near its snap temperature is
    knocked a little earlier or later: src/ssp.rs, SQUARE_PATCHES): measured 1.6 cm, 0.003 rad
    and 1.1 K apart over the lap, against below 1e-6 m without patches."""
    from test_systems import runner_gaps

    gaps = runner_gaps(NAME, H)
    print(gaps)
    assert max(gaps["x_G"], gaps["y_G"]) < 0.05 and gaps["Phi"] < 0.01, gaps
    assert max(gaps["T_A"], gaps["T_B"]) < 2.0, gaps
