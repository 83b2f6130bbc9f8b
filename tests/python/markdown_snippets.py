"""The ```python blocks of a Markdown file, for tests that run a document's examples."""

from __future__ import annotations

import re
from pathlib import Path
from typing import NamedTuple

_FENCE = re.compile(r"^(?P<indent> *)(?P<fence>`{3,}|~{3,})\s*(?P<info>.*?)\s*$")  # indented too: in list items
_HEADING = re.compile(r"^ {0,3}#{1,6}\s+(?P<text>.*?)(?:\s+#+)?\s*$")


class Block(NamedTuple):
    """One fenced block: its title, its code, and the file line (1-based) of its first code line."""

    title: str
    code: str
    line: int


def python_blocks(path: str | Path) -> list[Block]:
    """Every fenced block of `path` whose info string starts with "python", in order.

    The title is the nearest heading above the block (Markdown marks removed; the file's name
    when there is none), made unique by a suffix " (2)", " (3)", ... for further blocks under
    the same heading. Unpack a block as ``title, code, line = block``.
    """
    lines = Path(path).read_text(encoding="utf-8").splitlines()
    blocks: list[Block] = []
    title = Path(path).name
    i = 0
    while i < len(lines):
        opening = _FENCE.match(lines[i])
        if opening is None:
            heading = _HEADING.match(lines[i])
            if heading:
                title = heading.group("text")
            i += 1
            continue
        fence, indent = opening.group("fence"), len(opening.group("indent"))
        closing = re.compile(rf"^ *{re.escape(fence[0])}{{{len(fence)},}}\s*$")
        start = i = i + 1
        while i < len(lines) and not closing.match(lines[i]):
            i += 1
        if opening.group("info").split()[:1] == ["python"]:
            # as CommonMark: the content loses up to as many leading spaces as the fence has
            body = [line[min(indent, len(line) - len(line.lstrip(" "))) :] for line in lines[start:i]]
            blocks.append(Block(_tidy(title), "\n".join(body) + "\n", start + 1))
        i += 1
    seen: dict[str, int] = {}
    for k, block in enumerate(blocks):
        seen[block.title] = seen.get(block.title, 0) + 1
        if seen[block.title] > 1:
            blocks[k] = block._replace(title=f"{block.title} ({seen[block.title]})")
    return blocks


def _tidy(text: str) -> str:
    """Markdown emphasis and code marks removed, the final colon or full stop dropped."""
    return re.sub(r"[`*]|\[|\]\([^)]*\)", "", text).strip().rstrip(":.").strip()
