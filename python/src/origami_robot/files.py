"""Where the packaged FMUs and SSP archives are."""

from difflib import get_close_matches
from pathlib import Path

HERE = Path(__file__).resolve().parent
VERSIONS = ("2.0", "3.0")


def _pick(kind: str, name: str, folder: Path, suffix: str) -> Path:
    path = folder / f"{name}{suffix}"
    if path.is_file():
        return path
    known = sorted(p.stem for p in folder.glob(f"*{suffix}"))
    near = get_close_matches(name, known, n=1)
    hint = f" (did you mean {near[0]!r}?)" if near else ""
    raise ValueError(f"no {kind} named {name!r}{hint}; there are: {', '.join(known) or 'none'}")


def fmu_names(fmi_version: str = "2.0") -> list[str]:
    """The model identifiers of the packaged FMUs of one FMI version."""
    return sorted(p.stem for p in (HERE / "fmus" / _version(fmi_version)).glob("*.fmu"))


def system_names() -> list[str]:
    """The names of the packaged SSP archives."""
    return sorted(p.stem for p in (HERE / "systems").glob("*.ssp"))


def fmu_path(name: str = "OrigamiRobot", fmi_version: str = "2.0") -> Path:
    """The packaged FMU `name` (OrigamiRobot, SmaHeater, Steering, Terrain, CurrentProfile)
    of FMI version "2.0" or "3.0": a file fmpy, OMSimulator or any importer can load."""
    return _pick("FMU", name, HERE / "fmus" / _version(fmi_version), ".fmu")


def ssp_path(name: str) -> Path:
    """The packaged SSP 1.0 archive `name` (OpenLoopFig11, ClosedLoopSquare, ClosedLoopSlalom,
    ClosedLoopPatches)."""
    return _pick("SSP archive", name, HERE / "systems", ".ssp")


def _version(fmi_version) -> str:
    v = str(fmi_version)
    if v in ("2", "3"):
        v += ".0"
    if v not in VERSIONS:
        raise ValueError(f"fmi_version must be '2.0' or '3.0', not {fmi_version!r}")
    return v
