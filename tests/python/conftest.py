"""Shared fixtures: the FMU under test, its extracted files and its model description.

Everything is read from target/fmu/OrigamiRobot.fmu as built by `cargo run --release --bin
build-fmu` (scripts/test does that first). Value references always come from the extracted
modelDescription.xml, never from this code. A missing FMU is a failure, not a skip.
"""

import os
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "OrigamiRobot.fmu"
MODEL_IDENTIFIER = "OrigamiRobot"
RUST_RUNNER = ROOT / "target" / "release" / "origami-robot"


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    if not FMU.is_file():
        pytest.fail(f"{FMU} does not exist: run `cargo run --release --bin build-fmu` first")
    return FMU


@pytest.fixture(scope="session")
def extracted(fmu_path, tmp_path_factory) -> Path:
    """The FMU unzipped into a fresh directory."""
    d = tmp_path_factory.mktemp("fmu")
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(d)
    return d


@pytest.fixture(scope="session")
def model_xml(extracted) -> Path:
    p = extracted / "modelDescription.xml"
    assert p.is_file(), "the FMU has no modelDescription.xml at its root"
    return p


@pytest.fixture(scope="session")
def shared_library(extracted) -> Path:
    p = extracted / "binaries" / "linux64" / f"{MODEL_IDENTIFIER}.so"
    assert p.is_file(), f"the FMU has no binaries/linux64/{MODEL_IDENTIFIER}.so"
    return p


@pytest.fixture(scope="session")
def md(model_xml):
    """fmpy's reading of the extracted modelDescription.xml."""
    from fmpy import read_model_description

    return read_model_description(str(model_xml), validate=False)


@pytest.fixture(scope="session")
def variables(md):
    """name -> fmpy ScalarVariable."""
    return {v.name: v for v in md.modelVariables}


@pytest.fixture(scope="session")
def rust_runner() -> Path:
    if not (RUST_RUNNER.is_file() and os.access(RUST_RUNNER, os.X_OK)):
        pytest.fail(f"{RUST_RUNNER} is missing: run `cargo build --release --bin origami-robot`")
    return RUST_RUNNER
