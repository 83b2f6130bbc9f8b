"""The documentation: every ```python block of its pages runs; the site builds with Sphinx
without a warning, with a reference page for every public name; headless Chromium opens
its pages without an error, a broken link or image, and sees its 3D views drawn."""

from __future__ import annotations

import importlib.util
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
DOCS = ROOT / "docs"


def _load(path: Path):
    """A helper module by its path (--import-mode=importlib puts no folder on sys.path)."""
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[path.stem] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


python_blocks = _load(Path(__file__).parents[1] / "markdown_snippets.py").python_blocks
PAGES = sorted(DOCS.glob("*.md")) + sorted((DOCS / "guides").glob("*.md"))
BLOCKS = [(page, block) for page in PAGES for block in python_blocks(page)]


def _id(page: Path, title: str) -> str:
    return f"{page.stem}-" + re.sub(r"[^a-z0-9]+", "-", title.lower()).strip("-")


def test_the_guides_have_their_blocks():
    assert len(PAGES) >= 12 and len(BLOCKS) >= 40, (len(PAGES), len(BLOCKS))
    assert len({_id(p, b.title) for p, b in BLOCKS}) == len(BLOCKS), "test ids must be unique"


@pytest.mark.parametrize(("page", "block"), [pytest.param(p, b, id=_id(p, b.title)) for p, b in BLOCKS])
def test_docs_block_runs(page, block, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    try:
        exec(compile(block.code, f"{page.relative_to(ROOT)}:{block.line}", "exec"), {"__name__": "__docs__"})
    finally:
        plt.close("all")


def _every_public_name_is_in_the_inventory(inventory: Path) -> None:
    """Walk the packages (not the docs' own list of modules): every public name of every
    module is documented, under its own name or, for a re-exported object, under another."""
    import importlib
    import inspect
    import pkgutil
    import types

    from sphinx.util.inventory import InventoryFile

    with open(inventory, "rb") as fh:
        inv = InventoryFile.load(fh, "", lambda base, uri: uri)
    documented = {name for kind, entries in inv.items() if kind.startswith("py:") for name in entries}
    objects = set()
    for name in documented:
        module, _, attr = name.rpartition(".")
        try:
            objects.add(id(getattr(importlib.import_module(module), attr)))
        except (ImportError, AttributeError, ValueError):
            pass  # a method or an attribute: its class is what counts here
    modules = ["rvc", "rvc.geometry"]
    for package in ("rvc.traj", "rvc.robot", "rvc.vision", "rvc.image", "rvc.camera"):
        modules.append(package)
        path = importlib.import_module(package).__path__
        modules += [f"{package}.{m.name}" for m in pkgutil.iter_modules(path) if not m.name.startswith("_")]
    missing = []
    for name in modules:
        module = importlib.import_module(name)
        public = getattr(module, "__all__", None)
        if public is None:
            public = [
                n
                for n, obj in vars(module).items()
                if not n.startswith("_")
                and (inspect.isfunction(obj) or inspect.isclass(obj))
                and obj.__module__ == name
            ]
        for n in public:
            obj = getattr(module, n)
            if isinstance(obj, types.ModuleType) or f"{name}.{n}" in documented:
                continue
            if (callable(obj) or inspect.isclass(obj)) and id(obj) in objects:
                continue
            missing.append(f"{name}.{n}")
    assert len(modules) > 30 and not missing, missing


def _unresolved_references(html_dir: Path) -> list[str]:
    """Cross-references of the guides, the examples and the index that Sphinx could not
    resolve: it renders them as code without a link around it."""
    pages = [
        *(html_dir / "guides").glob("*.html"),
        *(html_dir / "auto_examples").glob("*.html"),
        html_dir / "index.html",
    ]
    xref = re.compile(r'(<a class="reference[^>]*>)?<code class="xref py[^"]*">(.*?)</code>')
    return [
        f"{page.name}: {re.sub('<[^>]+>', '', m.group(2))}"
        for page in pages
        for m in xref.finditer(page.read_text(encoding="utf-8"))
        if m.group(1) is None
    ]


@pytest.mark.slow
def test_site_builds_without_warnings_and_renders_in_chromium(tmp_path):
    source = tmp_path / "docs"
    shutil.copytree(DOCS, source, ignore=shutil.ignore_patterns("_build", "reference", "auto_examples", "views"))
    out = tmp_path / "html"
    start = time.perf_counter()
    run = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html", str(source), str(out)],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    took = time.perf_counter() - start
    assert run.returncode == 0, run.stderr[-5000:]
    assert "WARNING" not in run.stderr and "ERROR" not in run.stderr, run.stderr[-5000:]

    # Every public name has its page, and every alias points to one.
    sys.path.insert(0, str(source))
    try:
        reference_pages = _load(source / "reference_pages.py")
    finally:
        sys.path.remove(str(source))
    pages = 0
    for module, (own, aliases) in reference_pages.entries().items():
        assert (out / "reference" / f"{module}.html").is_file(), module
        for name in own:
            page = out / "reference" / "generated" / f"{module}.{name}.html"
            assert page.is_file(), page
            assert f'id="{module}.{name}"' in page.read_text(encoding="utf-8"), page  # the entry itself
            pages += 1
        for name, target in aliases:
            assert (out / "reference" / "generated" / f"{target}.html").is_file(), (module, name, target)
    assert pages >= 250, pages
    _every_public_name_is_in_the_inventory(out / "objects.inv")
    assert len(list((out / "auto_examples").glob("plot_*.html"))) >= 8
    unresolved = _unresolved_references(out)
    assert not unresolved, unresolved  # every {func}`...` of the guides is a link
    print(f"docs: {pages} reference pages, built in {took:.0f} s")

    check = _load(ROOT / "tools" / "browser_check.py")
    targets = [
        out / "index.html",
        out / "guides" / "views.html",
        out / "guides" / "joint_space.html",
        out / "reference" / "generated" / "rvc.traj.trapezoidal.html",
        out / "auto_examples" / "index.html",
        out / "auto_examples" / "plot_trapezoid_vs_double_s.html",
    ]
    typeset = "document.querySelectorAll('.MathJax_SVG, .MathJax_SVG_Display').length"
    with check.Browser() as browser:
        reports = [browser.check(p, probe=typeset) for p in targets]
    for r in reports:
        assert r.ok, (r.url, r.errors, r.broken_images, r.broken_links, r.blank_views)
        assert check._drawn(r.screenshot), r.url  # the page itself is not blank
    views = reports[1]
    assert views.views == 4, views.views  # the four frames of the 3D views page, each drawn
    assert reports[2].probe > 20, reports[2].probe  # the guide's formulas typeset by MathJax, offline
    # Every page's links resolve (a static check: each local file and anchor exists).
    cache: dict = {}
    broken = {str(p.relative_to(out)): b for p in out.rglob("*.html") if (b := check.broken_links(p, cache))}
    assert not broken, broken
