"""`rvc demo` writes every figure of the report with its caption and parameters."""

import importlib.util
import io
import os
import re
import subprocess
import sys
from pathlib import Path

from rvc.cli import main
from rvc.report import SECTIONS, build_report


def test_report_has_every_trajectory_figure(tmp_path):
    log = io.StringIO()
    path = build_report(str(tmp_path), stream=log, jobs=2)
    with open(path, encoding="utf-8") as fh:
        page = fh.read()
    numbers = re.findall(r"<b>Figure ([0-9A-Z]\.\d+)\.</b>", page)
    assert numbers == (
        [f"1.{i}" for i in range(1, 28)]
        + [f"J.{i}" for i in range(1, 8)]
        + ["B.1", "B.2", "B.3"]
        + ["O.1", "O.2"]
        + ["K.1", "K.2", "K.3", "K.4", "K.5", "K.6"]
        + ["1.28", "1.29", "1.30", "1.31", "1.32", "T.1", "T.2", "T.3"]
        + ["2.1", "R.1", "R.2", "R.3"]
        + ["V.1", "V.2", "V.3"]
        + ["2.2", "2.3", "2.4", "I.1", "2.5", "I.2", "I.3"]
        + [f"2.{i}" for i in range(6, 20)]
        + ["2.20", "2.21", "2.22", "P.1", "P.2", "P.3"]
    )
    for n in numbers:
        png = tmp_path / "figures" / f"fig_{n.replace('.', '_')}.png"
        assert png.stat().st_size > 10_000, png
    assert "amax" in page and "duration [s]" in page
    assert (tmp_path / "figures" / "pick_and_place.gif").stat().st_size > 100_000
    assert (tmp_path / "figures" / "ur5_line.gif").stat().st_size > 50_000  # robot.animate
    assert (tmp_path / "pick_and_place" / "result.json").exists()  # the task's files next to the report
    assert (tmp_path / "pick_and_place" / "run.mcap").exists() and (
        tmp_path / "pick_and_place" / "program.script"
    ).exists()
    assert (tmp_path / "reconstruction" / "mesh.ply").stat().st_size > 100_000
    n = len(SECTIONS)
    assert f"{n}/{n}" in log.getvalue()  # the progress bar reached the end

    # Interactive 3D views, each a page of its own beside the figures, shown in frames.
    views = sorted(p.name for p in (tmp_path / "figures").glob("view_*.html"))
    assert views == ["view_2_1.html", "view_K_2.html", "view_V_2.html", "view_V_3.html"], views
    assert (tmp_path / "figures" / "plotly.min.js").stat().st_size > 1_000_000  # offline: no CDN
    assert all("cdn.plot.ly" not in (tmp_path / "figures" / v).read_text(encoding="utf-8") for v in views)
    # Headless Chromium opens the page: no console error, every image and link resolves, and
    # each of the four 3D views drew into its WebGL canvas.
    check = _browser_check()
    with check.Browser() as browser:
        r = browser.check(Path(path), settle=3.0)
    assert r.ok, (r.errors, r.broken_images, r.broken_links, r.blank_views)
    assert r.views == 4 and check._drawn(r.screenshot)


def _browser_check():
    path = Path(__file__).resolve().parents[3] / "tools" / "browser_check.py"
    spec = importlib.util.spec_from_file_location("browser_check", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules["browser_check"] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def test_cli_demo_only_one_section(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path), "--only", "polynomial"]) == 0
    assert "report written to" in capsys.readouterr().out
    assert sorted(os.listdir(tmp_path / "figures")) == [f"fig_1_{i}.png" for i in range(1, 5)]


def test_sections_drawn_in_processes_equal_those_drawn_in_one(tmp_path):
    only = ["polynomial", "multipoint trapezoidal", "geodesics"]
    pages, pngs = [], []
    for jobs in (1, 2):
        out = tmp_path / f"jobs{jobs}"
        with open(build_report(str(out), only=only, stream=io.StringIO(), jobs=jobs), encoding="utf-8") as fh:
            pages.append(re.sub(r"<p class='run'>.*?</p>", "", fh.read()))
        pngs.append({p.name: p.read_bytes() for p in sorted((out / "figures").iterdir())})
    assert pages[0] == pages[1] and pngs[0] == pngs[1]
    assert len(pngs[0]) == 4 + 2 + 1


def test_page_has_contents_anchors_and_full_size_links(tmp_path):
    only = ["polynomial", "multipoint trapezoidal"]
    with open(build_report(str(tmp_path), only=only, stream=io.StringIO()), encoding="utf-8") as fh:
        page = fh.read()
    import rvc

    assert " UTC: every figure" in page
    # The version, and the commit of the build when it was made from a git checkout, as git tells it.
    root = Path(__file__).resolve().parents[3]
    describe = ["git", "-C", str(root), "describe", "--always", "--dirty", "--abbrev=12"]
    git = subprocess.run(describe, capture_output=True)
    commit = f" (commit {git.stdout.decode().strip()})" if git.returncode == 0 else ""
    assert f"rvc {rvc.__version__}{commit}, " in page
    links = re.findall(r"<li><a href='#(section-\d+)'>", page)
    assert links == ["section-1", "section-2"]
    for a in links:  # every contents entry has its one heading
        assert page.count(f"id='{a}'") == 1
    assert "<h2 id='section-1'>Polynomial trajectories</h2>" in page
    images = re.findall(r"<a href='([^']+)'><img src='([^']+)'", page)
    assert len(images) == page.count("<img ") == 6 and all(a == b for a, b in images)
    for _, src in images:
        assert (tmp_path / src).stat().st_size > 10_000


def test_demo_refuses_zero_jobs(tmp_path, capsys):
    import pytest

    with pytest.raises(SystemExit) as e:
        main(["demo", "--out", str(tmp_path), "--jobs", "0"])
    assert e.value.code == 2 and "--jobs: must be at least 1, got 0" in capsys.readouterr().err
