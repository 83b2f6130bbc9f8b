"""Open HTML pages in headless Chromium and report what a reader would see go wrong.

For each page: JavaScript errors and console errors (of the page and of its frames), resources
that failed to load, images that did not decode, links to local files or anchors that do not
exist, and whether each interactive 3D view (a plotly graph, in the page or in a frame) drew
something: its screenshot must not be blank. Chromium is driven over the DevTools protocol
(a websocket), so nothing but Debian's ``chromium`` and the ``websockets`` package is needed,
and no network: pages are opened from ``file://`` URLs.

    python tools/browser_check.py out/index.html docs/_build/html/index.html --screenshots out/shots
"""

from __future__ import annotations

import argparse
import base64
import html.parser
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.parse
from dataclasses import dataclass, field
from pathlib import Path

CHROMIUM = ("chromium", "chromium-browser", "google-chrome")


@dataclass
class PageReport:
    url: str
    errors: list[str] = field(default_factory=list)  # console errors, exceptions, failed loads
    broken_images: list[str] = field(default_factory=list)
    broken_links: list[str] = field(default_factory=list)
    views: int = 0  # interactive 3D views found
    blank_views: list[str] = field(default_factory=list)
    screenshot: bytes = b""
    probe: object = None  # the value of the expression given to Browser.check, if any
    view_screenshots: list[bytes] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not (self.errors or self.broken_images or self.broken_links or self.blank_views)


def find_chromium() -> str:
    for name in CHROMIUM:
        path = shutil.which(name)
        if path:
            return path
    raise FileNotFoundError("no Chromium found: install Debian's chromium (deps/apt.txt)")


class _Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs: list[str] = []
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name"):
            if a.get(key):
                self.ids.add(a[key])
        if tag == "a" and a.get("href"):
            self.refs.append(a["href"])
        if tag in ("img", "iframe", "script") and a.get("src"):
            self.refs.append(a["src"])
        if tag == "link" and a.get("href") and "stylesheet" in (a.get("rel") or ""):
            self.refs.append(a["href"])


def _ids(path: Path, cache: dict[Path, set[str]]) -> set[str]:
    if path not in cache:
        p = _Links()
        p.feed(path.read_text(encoding="utf-8", errors="replace"))
        cache[path] = p.ids
    return cache[path]


def broken_links(page: Path, cache: dict[Path, set[str]] | None = None) -> list[str]:
    """Links and sources of ``page`` to local files that do not exist, or to anchors that the
    target page does not define. Links to other sites are not followed (no network)."""
    cache = {} if cache is None else cache
    parser = _Links()
    parser.feed(page.read_text(encoding="utf-8", errors="replace"))
    bad = []
    for ref in parser.refs:
        parts = urllib.parse.urlsplit(ref)
        if parts.scheme in ("http", "https", "mailto", "data", "javascript") or parts.netloc:
            continue
        target = page if not parts.path else (page.parent / urllib.parse.unquote(parts.path)).resolve()
        if not target.exists():
            bad.append(ref)
        elif parts.fragment and target.suffix == ".html" and target.is_file():
            if urllib.parse.unquote(parts.fragment) not in _ids(target, cache):
                bad.append(ref)
    return bad


class Browser:
    """One headless Chromium, driven over the DevTools protocol."""

    def __init__(self, width: int = 1280, height: int = 900):
        from websockets.sync.client import connect

        self._profile = tempfile.mkdtemp(prefix="rvc-chromium-")
        args = [
            find_chromium(),
            "--headless=new",
            "--no-sandbox",  # CI runs as root
            "--disable-dev-shm-usage",
            "--no-first-run",
            "--no-default-browser-check",
            "--disable-extensions",
            "--disable-background-networking",
            "--allow-file-access-from-files",  # frames of file:// pages load their scripts
            "--enable-unsafe-swiftshader",  # WebGL in software: no GPU here
            "--use-angle=swiftshader",
            f"--window-size={width},{height}",
            f"--user-data-dir={self._profile}",
            "--remote-debugging-port=0",
            "about:blank",
        ]
        # Chromium's stderr goes to a file: it says where DevTools listens, and it keeps writing.
        self._log = tempfile.TemporaryFile(mode="w+")
        self._proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=self._log, start_new_session=True)
        try:
            url = self._devtools_url(timeout=60)
            self._connection = connect(url, max_size=None, open_timeout=30)
            self._ws = self._connection.__enter__()
        except BaseException:
            self._stop()
            raise
        self._id = 0
        self._events: list[dict] = []
        self.width, self.height = width, height

    def _devtools_url(self, timeout: float) -> str:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            self._log.seek(0)
            m = re.search(r"DevTools listening on (ws://\S+)", self._log.read())
            if m:
                return m.group(1)
            if self._proc.poll() is not None:
                raise RuntimeError(f"Chromium exited before it listened (exit {self._proc.returncode})")
            time.sleep(0.05)
        raise RuntimeError(f"Chromium did not start within {timeout:.0f} s")

    def _stop(self) -> None:
        """End Chromium and every process it started, and remove its profile."""
        import signal

        for sig, wait in ((signal.SIGTERM, 10), (signal.SIGKILL, 10)):
            try:
                os.killpg(self._proc.pid, sig)
            except ProcessLookupError:
                break
            try:
                self._proc.wait(wait)
                break
            except subprocess.TimeoutExpired:
                continue
        self._log.close()
        shutil.rmtree(self._profile, ignore_errors=True)

    def close(self) -> None:
        try:
            self._connection.__exit__(None, None, None)
        finally:
            self._stop()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def send(self, method: str, params: dict | None = None, session: str | None = None, timeout: float = 60):
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        self._ws.send(json.dumps(msg))
        end = time.monotonic() + timeout
        while True:
            reply = json.loads(self._ws.recv(timeout=max(0.1, end - time.monotonic())))
            if reply.get("id") == self._id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self._events.append(reply)

    def pump(self, seconds: float) -> None:
        """Collect events for ``seconds``."""
        end = time.monotonic() + seconds
        while (left := end - time.monotonic()) > 0:
            try:
                self._events.append(json.loads(self._ws.recv(timeout=left)))
            except TimeoutError:
                return

    def wait_for(self, method: str, session: str, timeout: float, since: int = 0) -> bool:
        """Whether the event ``method`` of ``session`` arrives (among the events from index
        ``since`` on) within ``timeout`` seconds."""
        end = time.monotonic() + timeout
        seen = since
        while True:
            for e in self._events[seen:]:
                if e.get("method") == method and e.get("sessionId") == session:
                    return True
            seen = len(self._events)
            left = end - time.monotonic()
            if left <= 0:
                return False
            try:
                self._events.append(json.loads(self._ws.recv(timeout=left)))
            except TimeoutError:
                return False

    def evaluate(self, expression: str, session: str):
        params = {"expression": expression, "returnByValue": True, "awaitPromise": True}
        r = self.send("Runtime.evaluate", params, session)
        if "exceptionDetails" in r:
            raise RuntimeError(f"evaluating {expression[:60]!r}: {r['exceptionDetails'].get('text')}")
        return r["result"].get("value")

    def check(self, page: Path, settle: float = 2.0, probe: str | None = None) -> PageReport:
        """Load ``page`` and report its errors, broken images and links and blank 3D views;
        with ``probe``, also the value of that JavaScript expression once the page settled."""
        page = Path(page).resolve()
        report = PageReport(page.as_uri(), broken_links=broken_links(page))
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        self._events.clear()
        try:
            # Frames of file:// pages (the report's 3D views) run in the page's process: their
            # console messages and exceptions arrive through the page's Runtime domain.
            for domain in ("Page", "Runtime", "Log", "Network"):
                self.send(f"{domain}.enable", {}, session)
            self.send(
                "Emulation.setDeviceMetricsOverride",
                {"width": self.width, "height": self.height, "deviceScaleFactor": 1, "mobile": False},
                session,
            )
            self.pump(0.2)
            self._events.clear()  # about:blank's own events are not the page's
            self.send("Page.navigate", {"url": report.url}, session)
            if not self.wait_for("Page.loadEventFired", session, 120):
                report.errors.append("the page did not finish loading within 120 s")
            self.pump(settle)
            if probe is not None:
                report.probe = self.evaluate(probe, session)
            report.broken_images = self.evaluate(
                "[...document.images].filter(i => !i.complete || i.naturalWidth === 0).map(i => i.src)", session
            )
            report.views, report.blank_views, report.view_screenshots = self._check_views(session)
            shot = self.send("Page.captureScreenshot", {"format": "png"}, session)
            report.screenshot = base64.b64decode(shot["data"])
            self.pump(0.2)
            report.errors += self._errors(session)
        finally:
            self.send("Target.closeTarget", {"targetId": target})
        return report

    def _errors(self, session: str) -> list[str]:
        out = []
        for e in self._events:
            if e.get("sessionId") != session:
                continue
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                d = p["exceptionDetails"]
                out.append(f"exception: {d.get('exception', {}).get('description') or d.get('text')}")
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console: " + " ".join(str(a.get("value", a.get("description", ""))) for a in p["args"]))
            elif m == "Log.entryAdded" and p["entry"].get("level") == "error":
                out.append(f"log: {p['entry'].get('text')} {p['entry'].get('url', '')}".strip())
            elif m == "Network.loadingFailed" and not p.get("canceled"):
                out.append(f"failed to load: {p.get('errorText')} (request {p.get('requestId')})")
        return out

    def _check_views(self, session: str) -> tuple[int, list[str], list[bytes]]:
        """Scroll to every 3D view (a plotly graph in the page or in a frame) and check that its
        screenshot is not one flat colour."""
        boxes = self.evaluate(
            """(() => {
                const out = [];
                const add = (el, name) => { el.scrollIntoView({block: 'center'});
                    const r = el.getBoundingClientRect();
                    out.push({name, x: r.x + window.scrollX, y: r.y + window.scrollY, w: r.width, h: r.height}); };
                document.querySelectorAll('.js-plotly-plot').forEach((el, i) => add(el, 'plot ' + i));
                document.querySelectorAll('iframe').forEach(el => add(el, el.getAttribute('src')));
                return out;
            })()""",
            session,
        )
        blank, shots = [], []
        for b in boxes:
            if b["w"] < 10 or b["h"] < 10:
                blank.append(f"{b['name']}: {b['w']:.0f} x {b['h']:.0f} px")
                continue
            self.evaluate(f"window.scrollTo(0, {max(0.0, b['y'] - 50)})", session)
            self.pump(1.0)  # let WebGL draw after the scroll
            shot = self.send(
                "Page.captureScreenshot",
                {
                    "format": "png",
                    "captureBeyondViewport": True,
                    "clip": {"x": b["x"], "y": b["y"], "width": b["w"], "height": b["h"], "scale": 1},
                },
                session,
            )
            shots.append(base64.b64decode(shot["data"]))
            if not _drawn(shots[-1]):
                blank.append(f"{b['name']}: blank")
        # Every graph, in the page or in a frame, must have made its WebGL scene (plotly keeps it
        # as _fullLayout.scene._scene.glplot) and must not show plotly's "WebGL is not supported".
        counts = self.evaluate(
            """(() => {
                const count = d => {
                    const plots = [...d.querySelectorAll('.js-plotly-plot')];
                    const gl = plots.filter(p => p._fullLayout && p._fullLayout.scene &&
                        p._fullLayout.scene._scene && p._fullLayout.scene._scene.glplot).length;
                    const refused = /WebGL is not supported/i.test(d.body ? d.body.innerText : '');
                    return [plots.length, gl, refused];
                };
                const out = {page: count(document)};
                document.querySelectorAll('iframe').forEach(f => {
                    out[f.getAttribute('src')] = f.contentDocument ? count(f.contentDocument) : null; });
                return out;
            })()""",
            session,
        )
        for name, c in counts.items():
            if c is None:
                blank.append(f"{name}: the frame's document is not readable")
                continue
            plots, gl, refused = c
            if refused:
                blank.append(f"{name}: plotly says WebGL is not supported")
            if name != "page" and plots < 1:
                blank.append(f"{name}: no plotly graph")
            if gl < plots:
                blank.append(f"{name}: {plots} plotly graphs, {gl} with a WebGL scene")
        return len(boxes), blank, shots


def _drawn(png: bytes) -> bool:
    """Whether a screenshot shows more than one flat colour (at least 1 % of its pixels differ
    from the most common colour)."""
    import numpy as np
    from PIL import Image

    a = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).reshape(-1, 3)
    colours, counts = np.unique(a, axis=0, return_counts=True)
    return counts.max() < 0.99 * len(a)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("pages", nargs="+", type=Path)
    ap.add_argument("--screenshots", type=Path, help="write a screenshot of each page into this folder")
    args = ap.parse_args(argv)
    failed = 0
    with Browser() as browser:
        for page in args.pages:
            r = browser.check(page)
            status = "ok" if r.ok else "FAILED"
            print(f"{status}: {page} ({r.views} 3D views)")
            for kind in ("errors", "broken_images", "broken_links", "blank_views"):
                for x in getattr(r, kind):
                    print(f"  {kind.replace('_', ' ')}: {x}")
            if args.screenshots:
                args.screenshots.mkdir(parents=True, exist_ok=True)
                name = re.sub(r"[^\w.-]+", "_", str(page.resolve()).strip("/"))
                (args.screenshots / f"{name}.png").write_bytes(r.screenshot)
                for k, shot in enumerate(r.view_screenshots):
                    (args.screenshots / f"{name}.view{k}.png").write_bytes(shot)
            failed += not r.ok
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
