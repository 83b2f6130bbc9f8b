"""Generate the type stubs of rvc's extension modules with pybind11-stubgen, or check them
for drift, and count what they leave untyped.

    python tools/stubs.py write   # regenerate python/rvc/_<domain>.pyi
    python tools/stubs.py check   # fail if the committed stubs differ from the modules
                                  # or hold more than MAX_ANY typing.Any
"""

import filecmp
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "python" / "rvc"
MODULES = ("_traj", "_robot", "_vision", "_image", "_camera")
# The typing.Any left in the stubs, each for a reason: the self of properties that return
# views kept alive by their owner, a plot's *args/**kwargs passed on to matplotlib, and the
# heterogeneous values of Path.segments' dicts.
MAX_ANY = 20


def generate(dest: pathlib.Path) -> pathlib.Path:
    for module in MODULES:
        subprocess.run(
            [sys.executable, "-m", "pybind11_stubgen", f"rvc.{module}", "-o", str(dest), "--numpy-array-use-type-var"],
            check=True,
            cwd=dest,
        )
    return dest / "rvc"


def count_any(d: pathlib.Path) -> dict:
    return {f"{m}.pyi": len(re.findall(r"\btyping\.Any\b", (d / f"{m}.pyi").read_text())) for m in MODULES}


def main() -> int:
    mode = sys.argv[1] if len(sys.argv) > 1 else "check"
    names = [f"{m}.pyi" for m in MODULES]
    with tempfile.TemporaryDirectory() as tmp:
        fresh = generate(pathlib.Path(tmp))
        if mode == "write":
            for n in names:
                shutil.copyfile(fresh / n, PACKAGE / n)
            print(f"stubs written: {', '.join(names)}; typing.Any per file: {count_any(PACKAGE)}")
            return 0
        drift = [
            n for n in names if not (PACKAGE / n).exists() or not filecmp.cmp(fresh / n, PACKAGE / n, shallow=False)
        ]
        if drift:
            for n in drift:
                a = PACKAGE / n
                subprocess.run(["diff", "-u", str(a) if a.exists() else "/dev/null", str(fresh / n)])
            print(f"stubs drifted from the modules: {', '.join(drift)}; run `make stubs`", file=sys.stderr)
            return 1
        counts = count_any(fresh)
        total = sum(counts.values())
        if total > MAX_ANY:
            print(f"the stubs hold {total} typing.Any (limit {MAX_ANY}): {counts}", file=sys.stderr)
            return 1
        print(f"stubs match the modules ({len(names)} files, {total} typing.Any: {counts})")
        return 0


if __name__ == "__main__":
    sys.exit(main())
