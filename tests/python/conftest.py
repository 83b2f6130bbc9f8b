import os

os.environ.setdefault("MPLBACKEND", "Agg")

from hypothesis import settings  # noqa: E402

# Seeded, reproducible property campaigns.
settings.register_profile("rvc", derandomize=True, deadline=None, max_examples=300)
settings.load_profile("rvc")
