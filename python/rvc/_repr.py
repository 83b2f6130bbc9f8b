"""One-line reprs for result classes: numbers as values, arrays by shape and dtype, long
sequences and mappings by their length; never the arrays' contents."""

from __future__ import annotations

import dataclasses

import numpy as np

_LIMIT = 200


def brief(value: object) -> str:
    """A short description of a field's value."""
    if isinstance(value, np.ndarray):
        return f"<{' x '.join(map(str, value.shape)) or 'scalar'} {value.dtype}>"
    if isinstance(value, (bool, np.bool_)) or value is None:
        return repr(value)
    if isinstance(value, (int, float, np.number)):
        return f"{value:.6g}" if isinstance(value, (float, np.floating)) else repr(value)
    if isinstance(value, str):
        return repr(value) if len(value) <= 40 else repr(value[:37] + "...")
    if isinstance(value, (list, tuple)) and (len(value) > 4 or any(isinstance(v, np.ndarray) for v in value)):
        return f"<{len(value)} items>"
    if isinstance(value, dict):
        return f"<{len(value)} entries>"
    text = repr(value)
    if len(text) <= 60 and "\n" not in text:
        return text
    return f"<{len(value)} items>" if isinstance(value, (list, tuple)) else f"<{type(value).__name__}>"


def short_repr(cls):
    """Class decorator (above ``@dataclass``): a one-line repr of the dataclass's fields."""

    def __repr__(self) -> str:
        fields = [f for f in dataclasses.fields(self) if f.repr]
        text = f"{type(self).__name__}({', '.join(f'{f.name}={brief(getattr(self, f.name))}' for f in fields)})"
        return text if len(text) <= _LIMIT else text[: _LIMIT - 4] + "...)"

    cls.__repr__ = __repr__
    return cls
