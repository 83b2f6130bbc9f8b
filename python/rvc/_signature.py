"""Clear errors for misspelt keywords of bound functions.

pybind11 answers a call it cannot match with the whole signature ("incompatible function
arguments ... Invoked with ..."). :func:`checked` wraps a bound function so that an unknown
keyword raises the usual Python message instead, with the nearest valid name:
``trapezoidal() got an unexpected keyword argument 'vmx' (did you mean 'vmax'?)``. The
wrapper is a C++ callable that forwards by vectorcall, so a successful call costs tens of
nanoseconds more, not a Python frame.
"""

from __future__ import annotations

import difflib
import functools
import re
import sys
from typing import Callable, TypeVar

from rvc._traj import _checked

F = TypeVar("F", bound=Callable)


def _parameters(f: Callable) -> list:
    first = (f.__doc__ or "").split("\n", 1)[0]
    inside = first[first.find("(") + 1 : first.rfind(")")]
    return re.findall(r"(?:^|,\s*)\**(\w+)(?=:|\s*=|,|$)", inside)


def _explain(f: Callable, keywords: tuple) -> None:
    """Raises a TypeError naming an unknown keyword of ``f`` (and the nearest valid one)."""
    names = _parameters(f)
    for key in keywords:
        if key not in names:
            near = difflib.get_close_matches(key, names, n=1)
            hint = f" (did you mean {near[0]!r}?)" if near else f"; it takes {', '.join(names)}"
            raise TypeError(f"{f.__name__}() got an unexpected keyword argument {key!r}{hint}") from None


def checked(f: F) -> F:
    """``f`` with a Python-style TypeError for unknown keyword arguments."""
    wrapper = _checked(f, _explain)
    functools.update_wrapper(wrapper, f)
    # The module that exports the wrapper, under the function's own name: pickle (Dask,
    # multiprocessing) finds it there by reference.
    wrapper.__module__ = sys._getframe(1).f_globals.get("__name__", f.__module__)
    wrapper.__qualname__ = f.__name__
    return wrapper  # type: ignore[return-value]
