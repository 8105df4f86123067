"""The closed loop of the coupled-system issue from the FMI 3.0 FMUs: the SSP archive
ClosedLoopSquare.ssp with its three FMUs replaced by target/fmu3/*.fmu, built into an FMI 3.0
container FMU by fmu-manipulation-toolbox 2.0 (what `fmucontainer -fmi 3` does, through its
Python API so that the archive's parameter values can be given as start values, as
test_systems.py does for FMI 2.0), simulated by fmpy in Co-Simulation. The FMI 2.0 container
of the same archive is the reference: the same masters, the same embedded solvers, so the
runs agree bit for bit. The waypoints go in as the FMI 3.0 arrays x_wp, y_wp.

fmpy's SSP master (simulate_ssp) is not used for FMI 3.0: fmpy 0.3.32's SSP code instantiates
every component as an FMI 2.0 slave.
"""

import logging
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest

from test_systems import NS, ssd_root, ssp_path, ssv_values, waypoints

ROOT = Path(__file__).resolve().parents[2]
FMU3 = ROOT / "target" / "fmu3"
NAME = "ClosedLoopSquare"
H = 0.01


def container(version: int, work: Path) -> Path:
    from fmu_manipulation_toolbox.assembly import Assembly

    work.mkdir(parents=True, exist_ok=True)
    archive = work / f"{NAME}.ssp"
    if version == 2:
        shutil.copy(ssp_path(NAME), archive)
    else:
        with zipfile.ZipFile(ssp_path(NAME)) as zin, zipfile.ZipFile(archive, "w") as zout:
            for item in zin.infolist():
                data = zin.read(item)
                if item.filename.endswith(".fmu"):
                    fmu = FMU3 / Path(item.filename).name
                    if not fmu.is_file():
                        pytest.fail(f"{fmu} does not exist: run `cargo run --release --bin build-fmu`")
                    data = fmu.read_bytes()
                zout.writestr(item, data)
    sources = {c.get("name"): Path(c.get("source")).name
               for c in ssd_root(NAME).iterfind("ssd:System/ssd:Elements/ssd:Component", NS)}
    logging.getLogger("fmu_manipulation_toolbox").setLevel(logging.ERROR)
    assembly = Assembly(archive.name, default_step_size=H, fmu_directory=work)
    names = assembly.root.fmu_names_list
    arrays = {}
    for (component, variable), (_, value) in ssv_values(NAME).items():
        fmu_name = next(n for n in names if Path(n).name == sources[component])
        if version == 3 and "[" in variable:
            # FMI 3.0: the scalars x_wp[k] are elements of the array x_wp (32 of them).
            base, k = variable[:-1].split("[")
            arrays.setdefault((fmu_name, base), {})[int(k)] = value
            continue
        assembly.root.add_start_value(fmu_name, variable, value)
    for (fmu_name, base), elements in arrays.items():
        values = [elements.get(k, "0.0") for k in range(1, 33)]
        assembly.root.add_start_value(fmu_name, base, " ".join(values))
    assembly.make_fmu(fmi_version=version)
    out = work / f"{NAME}.fmu"
    assert out.is_file()
    return out


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    from fmpy import read_model_description, simulate_fmu

    out = {}
    for version in (2, 3):
        fmu = container(version, tmp_path_factory.mktemp(f"container{version}"))
        md = read_model_description(str(fmu))
        assert md.fmiVersion == f"{version}.0"
        with zipfile.ZipFile(fmu) as z:
            embedded = [n for n in z.namelist() if n.endswith("modelDescription.xml") and "/" in n]
            versions = {z.read(n).decode().split('fmiVersion="')[1][:3] for n in embedded}
        assert versions == {f"{version}.0"}, versions
        stop = float(ssd_root(NAME).find("ssd:DefaultExperiment", NS).get("stopTime"))
        out[version] = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=stop, step_size=H,
                                    output_interval=H)
    return out


def test_fmi3_container_equals_fmi2_container(runs):
    a, b = runs[2], runs[3]
    assert len(a) == len(b) == 4001
    assert a.dtype.names == b.dtype.names
    for c in a.dtype.names:
        assert np.array_equal(a[c], b[c]), (c, float(np.max(np.abs(a[c] - b[c]))))


def test_fmi3_closed_loop_reaches_every_waypoint(runs):
    r = runs[3]
    wps = waypoints(NAME)
    index = np.rint(r["waypoint"]).astype(int)
    assert index[-1] == len(wps) == 4
    for k, (x, y) in enumerate(wps):
        since = np.argmax(index >= k)
        d = np.hypot(r["x_G"][since:] - x, r["y_G"][since:] - y).min()
        assert d <= 2.0, f"waypoint {k + 1} ({x}, {y}) missed by {d:.2f} m"
    assert max(r["T_A"].max(), r["T_B"].max()) <= 363.0
    assert np.all(r["unreachable"] == 0) and np.all(r["current_too_low"] == 0)
