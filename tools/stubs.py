"""Generate the type stubs of rvc._rvc with pybind11-stubgen, or check them for drift.

    python tools/stubs.py write   # regenerate python/rvc/_rvc/*.pyi
    python tools/stubs.py check   # fail if the committed stubs differ from the module
"""

import filecmp
import pathlib
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
COMMITTED = ROOT / "python" / "rvc" / "_rvc"


def generate(dest: pathlib.Path) -> pathlib.Path:
    subprocess.run(
        [sys.executable, "-m", "pybind11_stubgen", "rvc._rvc", "-o", str(dest), "--numpy-array-use-type-var"],
        check=True,
        cwd=dest,
    )
    return dest / "rvc" / "_rvc"


def files(d: pathlib.Path) -> list:
    return sorted(p.relative_to(d).as_posix() for p in d.rglob("*.pyi"))


def main() -> int:
    mode = sys.argv[1] if len(sys.argv) > 1 else "check"
    with tempfile.TemporaryDirectory() as tmp:
        fresh = generate(pathlib.Path(tmp))
        if mode == "write":
            if COMMITTED.exists():
                shutil.rmtree(COMMITTED)
            shutil.copytree(fresh, COMMITTED)
            print(f"stubs written to {COMMITTED.relative_to(ROOT)}: {', '.join(files(COMMITTED))}")
            return 0
        if not COMMITTED.exists():
            print("no committed stubs: run `make stubs`", file=sys.stderr)
            return 1
        drift = [f for f in set(files(fresh)) | set(files(COMMITTED))
                 if not (fresh / f).exists() or not (COMMITTED / f).exists()
                 or not filecmp.cmp(fresh / f, COMMITTED / f, shallow=False)]
        if drift:
            for f in sorted(drift):
                a, b = COMMITTED / f, fresh / f
                subprocess.run(["diff", "-u", str(a) if a.exists() else "/dev/null",
                                str(b) if b.exists() else "/dev/null"])
            print(f"stubs drifted from the module: {', '.join(sorted(drift))}; run `make stubs`",
                  file=sys.stderr)
            return 1
        print(f"stubs match the module ({len(files(fresh))} files)")
        return 0


if __name__ == "__main__":
    sys.exit(main())
