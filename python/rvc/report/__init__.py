"""The rvc report: every capability's figures, with captions and parameters, in one HTML page.

Each area contributes a section builder (a function returning a :class:`Section`);
:func:`build_report` runs them all, shows a progress bar, and writes ``index.html`` with
the figures beside it.
"""

from __future__ import annotations

import html
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Callable

from rvc.progress import Progress


@dataclass
class Figure:
    number: str
    caption: str
    params: dict[str, object]
    draw: Callable[[], object]  # returns a matplotlib Figure
    notes: str = ""
    file: str = ""
    # Optional extra file (an animation, say): called with the output directory, writes the
    # file and returns its path relative to it; the caption links to it.
    media: Callable[[str], str] | None = None
    media_file: str = ""
    # Optional interactive 3D view (a plotly figure, as rvc.vision.show makes), written as its
    # own page beside the figures and shown in the report in a frame.
    view: Callable[[], object] | None = None
    view_file: str = ""


@dataclass
class Section:
    title: str
    intro: str
    figures: list[Figure] = field(default_factory=list)


# The report's sections in order: (title, module, builder). The titles are here so that a
# selection (``rvc demo --only``) is checked and made before any section runs its work;
# :func:`sections` checks them against the built sections.
SECTIONS = [
    ("Polynomial trajectories", "traj_section", "polynomials"),
    ("Trapezoidal velocity profiles", "traj_section", "trapezoids"),
    ("Multipoint trapezoidal trajectories", "traj_section", "multipoint"),
    ("Cubic splines", "traj_section", "splines"),
    ("Smoothing cubic splines", "traj_section", "smoothing"),
    ("Operational-space trajectories", "cartesian_section", "section"),
    ("Geodesics on a sphere", "cartesian_section", "sphere_section"),
    ("Jerk-limited and time-optimal motion", "jerk_section", "section"),
    ("B-splines and blends through via points", "bspline_section", "section"),
    ("Orientation through waypoint rotations", "orientation_section", "section"),
    ("Robot kinematics", "robot_section", "section"),
    ("Scan, then pick and place four cubes", "task_section", "section"),
    ("3D model creation from photos", "reconstruction_section", "section"),
    ("RGB-D to point cloud and mesh", "vision_section", "clouds_and_meshes"),
    ("Canonical orientation", "vision_section", "canonical"),
    ("Image analysis with morphological operators", "image_section", "morphology"),
    ("3D analysis pipeline", "vision_section", "analysis"),
    ("Object-to-camera pose with Fiore's method", "pose_section", "section"),
]


def select_sections(only: Sequence[str] | None = None) -> list[str]:
    """The titles of the sections whose title contains one of the words of `only` (case
    insensitive; all without). InvalidInputError for a word that matches no section."""
    from rvc.errors import InvalidInputError

    titles = [t for t, _, _ in SECTIONS]
    if not only:
        return titles
    for o in only:
        if not any(o.lower() in t.lower() for t in titles):
            raise InvalidInputError(f"{o!r} matches no section title; the sections are: {'; '.join(titles)}")
    return [t for t in titles if any(o.lower() in t.lower() for o in only)]


def sections(only: Sequence[str] | None = None) -> list[Section]:
    """The sections of the report (those :func:`select_sections` picks), in its order."""
    return [_build(t) for t in select_sections(only)]


def _build(title: str) -> Section:
    """The section titled `title` (one of SECTIONS), built by its module's builder."""
    import importlib

    module, builder = next((m, b) for t, m, b in SECTIONS if t == title)
    sec = getattr(importlib.import_module(f"rvc.report.{module}"), builder)()
    if sec.title != title:
        raise RuntimeError(f"rvc.report.SECTIONS lists {title!r}, but {module}.{builder} builds {sec.title!r}")
    return sec


# The sections that take longest (seconds on this project's 2-core machine, roughly), handed
# out first when the report is drawn in several processes; the others take a few seconds.
_COST: dict[str, float] = {
    "3D model creation from photos": 110.0,
    "Jerk-limited and time-optimal motion": 60.0,
    "Scan, then pick and place four cubes": 50.0,
}


def _fmt(v: object) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    return str(v)


def _render(title: str, out_dir: str) -> tuple[Section, float]:
    """Build the section `title`, draw its figures into ``out_dir/figures`` and return it
    with its figures' files set and their drawing functions dropped (so that it pickles),
    and the seconds it took."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    start = time.perf_counter()
    sec = _build(title)
    for f in sec.figures:
        fig = f.draw()
        f.file = f"figures/fig_{f.number.replace('.', '_')}.png"
        fig.savefig(os.path.join(out_dir, f.file), dpi=110)
        plt.close(fig)
        if f.media is not None:
            f.media_file = f.media(out_dir)
        if f.view is not None:
            f.view_file = _write_view(f.view(), out_dir, f.number)
        f.draw, f.media, f.view = None, None, None
    return sec, time.perf_counter() - start


def _write_view(fig, out_dir: str, number: str) -> str:
    """Write an interactive view as ``figures/view_<number>.html``, loading plotly's JavaScript
    (from the installed package, so no network is needed) from ``figures/plotly.min.js``."""
    from plotly.offline import get_plotlyjs

    js = os.path.join(out_dir, "figures", "plotly.min.js")
    code = get_plotlyjs()
    # Written when missing or from another plotly, atomically: sections run in several processes.
    if not os.path.exists(js) or os.path.getsize(js) != len(code.encode("utf-8")):
        tmp = f"{js}.{os.getpid()}"
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(code)
        os.replace(tmp, js)
    rel = f"figures/view_{number.replace('.', '_')}.html"
    fig.write_html(
        os.path.join(out_dir, rel),
        include_plotlyjs="plotly.min.js",
        full_html=True,
        config={"displaylogo": False, "responsive": True},
        default_height="100%",
    )
    return rel


def _commit() -> str:
    """The build's commit as " (commit ...)" when it was built from a git checkout, else ""."""
    try:
        from rvc._build_info import commit
    except ImportError:
        return ""
    return f" (commit {html.escape(commit)})" if commit else ""


def _png_width(path: str) -> int:
    """The width in pixels from a PNG's header (0 for another file): figures of several panels
    side by side are shown at the page's full width."""
    try:
        with open(path, "rb") as fh:
            head = fh.read(24)
    except OSError:
        return 0
    return int.from_bytes(head[16:20], "big") if head[:8] == b"\x89PNG\r\n\x1a\n" else 0


def build_report(out_dir: str, *, only: Sequence[str] | None = None, stream=None, jobs: int = 1) -> str:
    """Render every figure into ``out_dir`` and write ``out_dir/index.html``; return its path.
    With `only`, the sections whose title contains one of its words (InvalidInputError for
    a word that matches none, before any work). With ``jobs`` > 1 the sections are drawn
    in that many worker processes; every section is seeded, so the figures are the same. The
    workers are spawned: a script that calls this with jobs > 1 must do so under
    ``if __name__ == "__main__":``."""
    from rvc.errors import InvalidInputError

    if not isinstance(jobs, int) or jobs < 1:
        raise InvalidInputError(f"jobs must be a positive integer, got {jobs!r}")
    stream = sys.stderr if stream is None else stream
    titles = select_sections(only)
    os.makedirs(os.path.join(out_dir, "figures"), exist_ok=True)
    start = time.perf_counter()
    done: dict[str, Section] = {}
    workers = min(jobs, len(titles))
    with Progress(len(titles), "rvc demo", stream=stream) as bar:
        if workers == 1:
            for t in titles:
                bar.update(t)
                done[t], _ = _render(t, out_dir)
        else:
            import multiprocessing
            from concurrent.futures import ProcessPoolExecutor, as_completed

            # The costliest sections first, so that no worker is left with a long one at the end.
            order = sorted(titles, key=lambda t: -_COST.get(t, 0.0))
            ctx = multiprocessing.get_context("spawn")
            with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
                running = {pool.submit(_render, t, out_dir): t for t in order}
                for fut in as_completed(running):
                    sec, took = fut.result()
                    done[running[fut]] = sec
                    bar.update(f"{sec.title}: {len(sec.figures)} figures in {took:.1f} s")
    secs = [done[t] for t in titles]
    todo = [f for s in secs for f in s.figures]
    elapsed = time.perf_counter() - start

    import rvc

    stamp = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'><title>rvc report</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
        "figure{display:inline-block;vertical-align:top;width:520px;margin:0.5em}"
        "figure.wide{display:block;width:auto}"
        "figure img{width:100%}figcaption{font-size:0.9em}"
        "table.p{font-size:0.8em;border-collapse:collapse}table.p td{padding:0 0.6em 0 0}"
        "nav ul{columns:2}"
        "iframe.view{display:block;width:100%;height:440px;border:1px solid #ccc;margin-top:0.3em}"
        "</style></head><body>",
        "<h1>rvc — Robotics, Vision and Control</h1>",
        f"<p class='run'>rvc {html.escape(rvc.__version__)}{_commit()}, {stamp}: every figure below was computed by "
        f"rvc in this run ({len(todo)} figures, {elapsed:.1f} s). Click a figure for its full size.</p>",
        # The contents are not numbered: figures keep the numbers of the document they reproduce.
        "<nav><h2>Contents</h2><ul>"
        + "".join(f"<li><a href='#section-{i}'>{html.escape(s.title)}</a></li>" for i, s in enumerate(secs, 1))
        + "</ul></nav>",
    ]
    for i, s in enumerate(secs, 1):
        parts.append(f"<h2 id='section-{i}'>{html.escape(s.title)}</h2><p>{html.escape(s.intro)}</p>")
        for f in s.figures:
            rows = "".join(
                f"<tr><td>{html.escape(k)}</td><td>{html.escape(_fmt(v))}</td></tr>" for k, v in f.params.items()
            )
            notes = f"<br>{html.escape(f.notes)}" if f.notes else ""
            if f.media_file:
                notes += f"<br><a href='{html.escape(f.media_file)}'>{html.escape(f.media_file)}</a>"
            wide = " class='wide'" if _png_width(os.path.join(out_dir, f.file)) > 1000 else ""
            view = ""
            if f.view_file:
                view = (
                    f"<iframe class='view' src='{html.escape(f.view_file)}' title='Figure {f.number} in 3D'></iframe>"
                )
                notes += (
                    f"<br>Above the caption, the same in 3D: drag to turn, scroll to zoom, double-click to reset "
                    f"(<a href='{html.escape(f.view_file)}'>full page</a>)."
                )
            parts.append(
                f"<figure id='figure-{html.escape(f.number)}'{wide}><a href='{f.file}'>"
                f"<img src='{f.file}' alt='Figure {f.number}'></a>{view}<figcaption><b>Figure {f.number}.</b> "
                f"{html.escape(f.caption)}{notes}<table class='p'>{rows}</table></figcaption></figure>"
            )
    parts.append("</body></html>")
    path = os.path.join(out_dir, "index.html")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("\n".join(parts))
    return path
