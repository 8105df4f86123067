"""Every command and code block a user is told to run, run as a test: the fenced `sh` and
`python` blocks of README.md, docs/*.md and python/README.md.

A block that is not meant to be run says so on the line before its fence, with the reason:
`<!-- not run: REASON -->`; every other block runs, in order, one file after another, in the
clone's root (where the README's commands are typed; cargo would rebuild the workspace if the
same sources appeared under another path). What the blocks create there (`work/`, `v/`,
pictures) is removed afterwards. `sh` blocks run under `bash -e -o pipefail`; `python` blocks
in the interpreter of the venv that has the package installed (ORIGAMI_PACKAGE_PYTHON, set by
scripts/test), the one a user gets from the quick start."""

import os
import re
import subprocess
from pathlib import Path

import pytest

from conftest import ROOT

FILES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), ROOT / "python" / "README.md"]
FENCE = re.compile(r"^```(\w+)\s*$")
NOT_RUN = re.compile(r"^<!-- not run: (.+\S) -->$")
RUNNABLE = {"sh", "bash", "python"}


def blocks(path: Path):
    """(first line number, language, code, reason not run or None) of each fenced block."""
    lines = path.read_text().splitlines()
    out, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if m is None:
            i += 1
            continue
        j = i + 1
        while j < len(lines) and lines[j].strip() != "```":
            j += 1
        assert j < len(lines), f"{path}:{i + 1}: unclosed fence"
        before = lines[i - 1].strip() if i > 0 else ""
        reason = NOT_RUN.match(before)
        out.append((i + 1, m.group(1), "\n".join(lines[i + 1:j]) + "\n", reason.group(1) if reason else None))
        i = j + 1
    return out


SNIPPETS = [(f, line, lang, code) for f in FILES for line, lang, code, reason in blocks(f)
            if lang in RUNNABLE and reason is None]


def snippet_id(s):
    return f"{s[0].relative_to(ROOT)}:{s[1]}"


@pytest.fixture(scope="module")
def clone():
    """The clone's root; what the blocks add to it is removed after the last one."""
    import shutil

    before = {p.name for p in ROOT.iterdir()}
    yield ROOT
    for p in ROOT.iterdir():
        if p.name not in before:
            shutil.rmtree(p) if p.is_dir() and not p.is_symlink() else p.unlink()


@pytest.fixture(scope="module")
def package_python() -> str:
    p = os.environ.get("ORIGAMI_PACKAGE_PYTHON")
    if not p or not Path(p).is_file():
        pytest.fail("ORIGAMI_PACKAGE_PYTHON must name the interpreter of a venv with the package "
                    "installed (scripts/test sets it)")
    return p


def test_the_front_page_is_short_and_every_block_is_run_or_says_why_not():
    readme = (ROOT / "README.md").read_text().splitlines()
    assert len(readme) <= 300, len(readme)
    ran = skipped = 0
    for f in FILES:
        for line, lang, code, reason in blocks(f):
            if lang in RUNNABLE:
                ran += reason is None
                skipped += reason is not None
                # No placeholders in a block that runs.
                if reason is None:
                    assert not re.search(r"\b(SPEC|DIR|FILE|PATH)\b|\.\.\.|<[a-z_]+>", code), f"{f}:{line}"
    assert ran >= 10 and skipped <= 8, (ran, skipped)


@pytest.mark.parametrize("snippet", SNIPPETS, ids=snippet_id)
def test_the_block_runs(snippet, clone, package_python):
    path, line, lang, code = snippet
    if lang == "python":
        cmd = [package_python, "-c", code]
    else:
        cmd = ["bash", "-e", "-o", "pipefail", "-c", code]
    r = subprocess.run(cmd, cwd=clone, capture_output=True, text=True, timeout=1200)
    assert r.returncode == 0, f"{path.relative_to(ROOT)}:{line} failed ({r.returncode}):\n{code}\n" \
                              f"--- stdout\n{r.stdout[-3000:]}\n--- stderr\n{r.stderr[-3000:]}"
