"""Sphinx configuration of the rvc documentation (``make docs``; warnings are errors)."""

from __future__ import annotations

import inspect
import re
import shutil
import sys
from pathlib import Path

import rvc
import sphinx
import sphinx.ext.autosummary as autosummary_ext

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import reference_pages  # noqa: E402  (docs/reference_pages.py writes the API reference sources)
import views  # noqa: E402  (docs/views.py writes the interactive 3D views)

project = "rvc"
author = "the rvc developers"
copyright = "rvc developers"
release = rvc.__version__
version = ".".join(release.split(".")[:2])

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "sphinx_gallery.gen_gallery",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build", "examples/README.rst", "**.ipynb_checkpoints"]
templates_path = ["_templates"]

myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3

autosummary_generate = True
autosummary_imported_members = True
autodoc_default_options = {"members": True, "undoc-members": True, "member-order": "bysource"}
autodoc_typehints = "signature"
autodoc_docstring_signature = True
autodoc_inherit_docstrings = False
napoleon_numpy_docstring = True
napoleon_google_docstring = False
napoleon_use_ivar = True  # an Attributes section lists fields, which autodoc also documents
# Attribute docstrings read "(K, 2) int64: ...", whose type napoleon cross-references; short
# names such as K or t are attributes of several classes, which is no error in the text.
suppress_warnings = ["ref.python"]
add_module_names = False

# Formulas are typeset by MathJax 2 from Debian's libjs-mathjax (deps/apt.txt), copied into
# the site with its SVG output only, so the pages work without a network.
MATHJAX = Path("/usr/share/javascript/mathjax")
MATHJAX_PARTS = [
    "MathJax.js",
    "config/TeX-AMS_SVG-full.js",
    "extensions",
    "jax/element",
    "jax/input/TeX",
    "jax/output/PreviewHTML",
    "jax/output/SVG/jax.js",
    "jax/output/SVG/config.js",
    "jax/output/SVG/autoload",
    "jax/output/SVG/fonts/TeX",
    "localization/en",
]
mathjax_path = "mathjax/MathJax.js?config=TeX-AMS_SVG-full"
# MyST marks its pages' text as not math (so that a dollar sign stays a dollar) and Sphinx
# puts each formula in an element of class "math": MathJax 2 is told to typeset those only.
myst_update_mathjax = False
mathjax2_config = {
    "tex2jax": {
        "ignoreClass": "tex2jax_ignore|mathjax_ignore",
        "processClass": "math|tex2jax_process",
        "inlineMath": [["\\(", "\\)"]],
        "displayMath": [["\\[", "\\]"]],
        "processEscapes": True,
    }
}

sphinx_gallery_conf = {
    "examples_dirs": "examples",
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/plot_",
    "download_all_examples": False,
    "remove_config_comments": True,
    "within_subsection_order": "FileNameSortKey",
    "show_signature": False,
    "matplotlib_animations": False,
}

html_theme = "furo"
html_title = f"rvc {release}"
html_static_path = ["_static"]
html_css_files = ["rvc.css"]
html_show_sourcelink = False
html_last_updated_fmt = "%Y-%m-%d"

nitpicky = False
# `x` in a docstring is code, as in the rest of the scientific Python documentation.
default_role = "literal"

# The docstrings are written to read well in help() too: pybind11 puts the signature on
# their first line, and |x| means an absolute value. Both are made into reST here.
_SIGNATURE = re.compile(r"^\s*[A-Za-z_][\w.]*\(.*\)(\s*->\s*.+)?\s*$")
_BAR = re.compile(r"(?<![\\`|])\|(?=[^|`\n]*\|)([^|`\n]+)\|(?![`|])")
_STAR = re.compile(r"(?<![\\*\w`])(\*\*?)(?=[,)]|args\b|kwargs\b)")  # *, *args, **kwargs
# Inline literals, roles and interpreted text are left as they are: split them off first.
_PROTECTED = re.compile(r"(:[\w:.+-]+:`[^`]*`|``[^`]+``|`[^`]+`_{0,2})")
_DIRECTIVE = re.compile(r"^\.\.\s+([\w:-]+)::")
_CODE_DIRECTIVES = {"code-block", "code", "sourcecode", "literalinclude", "math", "highlight", "raw"}
_TRAILING_UNDERSCORE = re.compile(r"(?<=\w)_(?=[\s\"',.;:)]|$)")  # DICT_ is a word, not a link


# Most functions of the package are pybind11 functions behind a thin C wrapper of the type
# rvc.CheckedFunction (clearer keyword errors, no Python frame). autosummary would take them
# for data; they are documented as the functions they are, with the signature that pybind11
# writes on the first line of their docstring.
if not hasattr(autosummary_ext, "_best_object_type_for_member"):
    raise RuntimeError(
        f"Sphinx {sphinx.__version__}: autosummary no longer has _best_object_type_for_member; "
        "docs/conf.py needs the way this Sphinx classifies objects (the docs extra pins Sphinx 9.0.4)"
    )
_best_object_type = autosummary_ext._best_object_type_for_member


def _object_type(member, *args, **kwargs):
    if type(member).__name__ == "CheckedFunction":
        return "function"
    return _best_object_type(member, *args, **kwargs)


autosummary_ext._best_object_type_for_member = _object_type


def tidy_docstring(app, what, name, obj, options, lines):
    if lines and _SIGNATURE.match(lines[0]) and lines[0].lstrip().startswith(name.rsplit(".", 1)[-1] + "("):
        del lines[0]
        while lines and not lines[0].strip():
            del lines[0]
    if what in ("data", "attribute") and obj is not None and not callable(obj):
        own = type(obj).__doc__
        own = own.strip() if isinstance(own, str) else ""
        if own and "\n".join(lines).strip() == inspect.cleandoc(own):
            lines[:] = []  # the docstring of the value's type (dict, tuple), not of the name
    literal = None  # indentation of the literal block (or code directive) being read, if any
    for i, line in enumerate(lines):
        indent = len(line) - len(line.lstrip())
        if literal is not None and (not line.strip() or indent > literal):
            continue
        literal = None
        text = line.strip()
        directive = _DIRECTIVE.match(text)
        if directive:
            if directive.group(1) in _CODE_DIRECTIVES:
                literal = indent
            continue
        if text.endswith("::"):
            literal = indent  # a paragraph ending in "::" opens a literal block
        if text.startswith(("| ", "+-", "+=", ">>>")):
            continue  # a line block, a grid table or a doctest
        lines[i] = "".join(part if _PROTECTED.fullmatch(part) else _escape(part) for part in _PROTECTED.split(line))


def _escape(text: str) -> str:
    text = _BAR.sub(lambda m: "\\|" + m.group(1) + "\\|", text)
    text = _STAR.sub(lambda m: "\\*" * len(m.group(1)), text)
    return _TRAILING_UNDERSCORE.sub(r"\\_", text)


def copy_mathjax(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    if not MATHJAX.is_dir():
        raise RuntimeError(f"{MATHJAX} is missing: install Debian's libjs-mathjax (deps/apt.txt)")
    target = Path(app.outdir) / "_static" / "mathjax"
    for part in MATHJAX_PARTS:
        source, dest = MATHJAX / part, target / part
        if source.is_dir():
            shutil.copytree(source, dest, dirs_exist_ok=True)
        else:
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, dest)


def setup(app):
    app.connect("autodoc-process-docstring", tidy_docstring)
    app.connect("config-inited", lambda app, config: reference_pages.write(HERE / "reference"))
    app.connect("builder-inited", lambda app: views.write(HERE / "_static" / "views"))
    app.connect("build-finished", copy_mathjax)
