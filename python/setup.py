"""Build hooks of the `origami_robot` package (the metadata is in pyproject.toml).

The package data is built, not committed: `build_py` runs the project's FMU build
(`cargo run --release --bin build-fmu`, then `--bin build-systems`) in the repository this
folder sits in, and copies target/fmu/*.fmu, target/fmu3/*.fmu and target/systems/*.ssp into
the package. With ORIGAMI_ROBOT_NO_CARGO=1 it packs what target/ already holds (and refuses if
that is nothing). The version is the crate's (Cargo.toml).
"""

import os
import shutil
import subprocess
import tomllib
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
# What goes where in the package: (folder under target/, pattern, folder in the package).
DATA = (("fmu", "*.fmu", "fmus/2.0"), ("fmu3", "*.fmu", "fmus/3.0"), ("systems", "*.ssp", "systems"))
BUILDS = (["cargo", "run", "--release", "--bin", "build-fmu"],
          ["cargo", "run", "--release", "--bin", "build-systems"])


def crate_version() -> str:
    with open(REPO / "Cargo.toml", "rb") as f:
        return tomllib.load(f)["package"]["version"]


class BuildWithFmus(build_py):
    def run(self):
        if os.environ.get("ORIGAMI_ROBOT_NO_CARGO") != "1":
            if shutil.which("cargo") is None:
                raise SystemExit("origami_robot: building the FMUs needs cargo (a Rust toolchain, https://rustup.rs) on PATH")
            for cmd in BUILDS:
                print("origami_robot:", " ".join(cmd), flush=True)
                subprocess.run(cmd, cwd=REPO, check=True)
        super().run()
        package = Path(self.build_lib) / "origami_robot"
        target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
        for source, pattern, dest in DATA:
            files = sorted((target / source).glob(pattern))
            if not files:
                raise SystemExit(f"origami_robot: no {pattern} in {target / source}: the FMU build wrote nothing there")
            (package / dest).mkdir(parents=True, exist_ok=True)
            for f in files:
                shutil.copy2(f, package / dest / f.name)
        shutil.copy2(REPO / "LICENSE", package / "LICENSE")


setup(version=crate_version(), cmdclass={"build_py": BuildWithFmus})
