import os

os.environ.setdefault("MPLBACKEND", "Agg")
os.environ.setdefault("MUJOCO_GL", "egl")  # headless MuJoCo, before any test imports it

from hypothesis import settings  # noqa: E402

# Seeded, reproducible property campaigns; RVC_HYPOTHESIS=long for a deeper local run.
settings.register_profile("rvc", derandomize=True, deadline=None, max_examples=300)
settings.register_profile("long", derandomize=False, deadline=None, max_examples=5000)
settings.load_profile("long" if os.environ.get("RVC_HYPOTHESIS") == "long" else "rvc")
