"""Import cost of rvc's domains: wall time over `python -c "import numpy"` and the shared
libraries each import maps, measured in fresh interpreters (make bench).

Goal: `import rvc.traj` within 60 ms of numpy alone, with no PCL, VTK or OpenCV library mapped.
"""

from __future__ import annotations

import statistics
import subprocess
import sys

PROBE = """
import time, sys
t = time.perf_counter()
{stmt}
dt = time.perf_counter() - t
libs = set()
for line in open('/proc/self/maps'):
    path = line.split()[-1]
    if '.so' in path:
        libs.add(path)
heavy = sum(1 for p in libs if any(k in p.rsplit('/', 1)[-1] for k in ('libpcl', 'libvtk', 'libopencv')))
print(dt, len(libs), heavy)
"""


def measure(stmt: str, runs: int = 7) -> tuple:
    """Median import time (s), mapped shared libraries, of which PCL/VTK/OpenCV."""
    times, libs, heavy = [], 0, 0
    for _ in range(runs):
        out = subprocess.run(
            [sys.executable, "-c", PROBE.format(stmt=stmt)], check=True, capture_output=True, text=True
        ).stdout.split()
        times.append(float(out[0]))
        libs, heavy = int(out[1]), int(out[2])
    return statistics.median(times), libs, heavy


def imports_bench() -> None:
    base, base_libs, _ = measure("import numpy")
    print(f"{'import numpy (baseline)':<34} {base * 1e3:7.1f} ms  {base_libs:4d} shared libraries")
    for stmt in (
        "import rvc",
        "import rvc.traj",
        "import rvc.robot",
        "import rvc.image",
        "import rvc.vision",
        "import rvc.tasks.pick_and_place",
    ):
        t, libs, heavy = measure("import numpy\n" + stmt)
        print(
            f"{stmt:<34} {t * 1e3:7.1f} ms  {libs:4d} shared libraries ({heavy} PCL/VTK/OpenCV); "
            f"over numpy alone: {(t - base) * 1e3:+.1f} ms"
        )
    t, _, heavy = measure("import numpy\nimport rvc.traj")
    ok = (t - base) < 0.060 and heavy == 0
    print(f"goal `import rvc.traj` within 60 ms of numpy, no vision library: {'met' if ok else 'NOT met'}")


if __name__ == "__main__":
    imports_bench()
