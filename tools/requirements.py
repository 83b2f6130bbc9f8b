"""Print requirement lists from pyproject.toml: build, runtime, or an optional extra."""

import sys

try:
    import tomllib
except ModuleNotFoundError:  # Python < 3.11
    import tomli as tomllib  # type: ignore[no-redef]

with open("pyproject.toml", "rb") as f:
    meta = tomllib.load(f)

out = []
for group in sys.argv[1:]:
    if group == "build":
        out += meta["build-system"]["requires"]
    elif group == "runtime":
        out += meta["project"]["dependencies"]
    else:
        out += meta["project"]["optional-dependencies"][group]
print(" ".join(out))
