"""Every ```python block of README.md runs as it stands: each in a fresh namespace, in a
temporary working directory (the files a block writes land there), with matplotlib's Agg
backend and warnings as errors (the project's pytest settings)."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"


def _load_helper(name: str):
    """A module beside this file (--import-mode=importlib puts no test folder on sys.path)."""
    spec = importlib.util.spec_from_file_location(name, Path(__file__).with_name(f"{name}.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


python_blocks = _load_helper("markdown_snippets").python_blocks

BLOCKS = python_blocks(README)
TOUR_BLOCKS = 20  # "A short tour": one block per topic
# End-to-end runs (the project marks them slow; make test-fast skips them).
SLOW = {"The pick-and-place cell"}  # about 20 s: four cubes scanned, picked and placed in MuJoCo


def _id(title: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", title.lower()).strip("-")


def _params() -> list:
    params = []
    for title, code, line in BLOCKS:
        marks = []
        if title in SLOW:
            marks.append(pytest.mark.slow)
        params.append(pytest.param(code, line, id=_id(title), marks=marks))
    return params


def test_the_readme_has_its_blocks():
    titles = [title for title, _, _ in BLOCKS]
    assert len(titles) >= TOUR_BLOCKS, titles
    assert len({_id(t) for t in titles}) == len(titles), "test ids must be unique"
    assert SLOW <= set(titles), "SLOW names blocks of the README"


@pytest.mark.parametrize(("code", "line"), _params())
def test_readme_block_runs(code, line, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    try:
        exec(compile(code, f"README.md:{line}", "exec"), {"__name__": "__readme__"})
    finally:
        plt.close("all")
