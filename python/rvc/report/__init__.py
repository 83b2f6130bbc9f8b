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


@dataclass
class Section:
    title: str
    intro: str
    figures: list[Figure] = field(default_factory=list)


def sections() -> list[Section]:
    """All sections of the report, in the report's order."""
    from rvc.report import (
        cartesian_section,
        image_section,
        pose_section,
        reconstruction_section,
        robot_section,
        task_section,
        traj_section,
        vision_section,
    )

    return [
        traj_section.polynomials(),
        traj_section.trapezoids(),
        traj_section.multipoint(),
        traj_section.splines(),
        traj_section.smoothing(),
        cartesian_section.section(),
        cartesian_section.sphere_section(),
        robot_section.section(),
        task_section.section(),
        reconstruction_section.section(),
        vision_section.clouds_and_meshes(),
        vision_section.canonical(),
        image_section.morphology(),
        vision_section.analysis(),
        pose_section.section(),
    ]


def _fmt(v: object) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    return str(v)


def build_report(out_dir: str, *, only: Sequence[str] | None = None, stream=None) -> str:
    """Render every figure into ``out_dir`` and write ``out_dir/index.html``; return its path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    stream = sys.stderr if stream is None else stream
    secs = sections()
    if only:
        secs = [s for s in secs if any(o.lower() in s.title.lower() for o in only)]
    fig_dir = os.path.join(out_dir, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    todo = [f for s in secs for f in s.figures]
    start = time.perf_counter()
    with Progress(len(todo), "rvc demo", stream=stream) as bar:
        for f in todo:
            bar.update(f"Figure {f.number}")
            fig = f.draw()
            f.file = f"figures/fig_{f.number.replace('.', '_')}.png"
            fig.savefig(os.path.join(out_dir, f.file), dpi=110)
            plt.close(fig)
            if f.media is not None:
                f.media_file = f.media(out_dir)
    elapsed = time.perf_counter() - start

    parts = [
        "<!doctype html><html><head><meta charset='utf-8'><title>rvc report</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
        "figure{display:inline-block;vertical-align:top;width:520px;margin:0.5em}"
        "figure img{width:100%}figcaption{font-size:0.9em}"
        "table.p{font-size:0.8em;border-collapse:collapse}table.p td{padding:0 0.6em 0 0}"
        "</style></head><body>",
        "<h1>rvc — Robotics, Vision and Control</h1>",
        f"<p>Every figure below was computed by rvc in this run ({len(todo)} figures, {elapsed:.1f} s).</p>",
    ]
    for s in secs:
        parts.append(f"<h2>{html.escape(s.title)}</h2><p>{html.escape(s.intro)}</p>")
        for f in s.figures:
            rows = "".join(
                f"<tr><td>{html.escape(k)}</td><td>{html.escape(_fmt(v))}</td></tr>" for k, v in f.params.items()
            )
            notes = f"<br>{html.escape(f.notes)}" if f.notes else ""
            if f.media_file:
                notes += f"<br><a href='{html.escape(f.media_file)}'>{html.escape(f.media_file)}</a>"
            parts.append(
                f"<figure><img src='{f.file}' alt='Figure {f.number}'><figcaption><b>Figure {f.number}.</b> "
                f"{html.escape(f.caption)}{notes}<table class='p'>{rows}</table></figcaption></figure>"
            )
    parts.append("</body></html>")
    path = os.path.join(out_dir, "index.html")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("\n".join(parts))
    return path
