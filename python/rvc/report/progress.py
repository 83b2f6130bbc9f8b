"""A dependency-free progress bar for long runs (one line, redrawn in place on a terminal)."""

from __future__ import annotations

import sys
import time


class Progress:
    def __init__(self, total: int, title: str, stream=None, width: int = 30):
        self.total, self.title, self.width = max(total, 1), title, width
        self.stream = sys.stderr if stream is None else stream
        self.done = 0
        self.start = time.perf_counter()
        self.tty = getattr(self.stream, "isatty", lambda: False)()

    def __enter__(self) -> "Progress":
        return self

    def _draw(self, label: str) -> None:
        frac = self.done / self.total
        bar = "#" * int(frac * self.width) + "-" * (self.width - int(frac * self.width))
        line = f"{self.title} [{bar}] {self.done}/{self.total} {time.perf_counter() - self.start:5.1f}s {label}"
        if self.tty:
            self.stream.write("\r\033[K" + line)
        else:
            self.stream.write(line + "\n")
        self.stream.flush()

    def update(self, label: str = "") -> None:
        """Announce the next item (drawn before it runs)."""
        self._draw(label)
        self.done += 1

    def __exit__(self, *exc) -> None:
        self.done = min(self.done, self.total)
        self._draw("done")
        if self.tty:
            self.stream.write("\n")
