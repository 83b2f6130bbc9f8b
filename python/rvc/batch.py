"""Many independent calls, here or on a Dask cluster.

:func:`run_many` is the one place rvc hands work to ``dask.distributed`` (the optional
dependency ``rvc[dask]``): ``rvc.camera.densify(..., client=)``,
``rvc.image.analysis2d.analyze_many`` and ``rvc.vision.pipeline.analyze_many`` use it.
A client is anything ``distributed.Client`` gives: a ``LocalCluster`` on this machine, or
``Client("tcp://scheduler:8786")`` for workers elsewhere (they need rvc installed, the
same version). Each item becomes one task; its arguments travel to a worker pickled, its
result comes back pickled, so a task should carry what it needs (image bytes, not paths
the workers may not see). Results are returned in the order of the items, whatever the
order in which the tasks finish, and they are the serial run's: the functions are pure
and the workers run the same code.

rvc's own kernels use the cores of the machine they run on (RVC_NUM_THREADS caps them);
with several worker processes on one machine, ``RVC_NUM_THREADS=1`` in the workers'
environment avoids oversubscription.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

__all__ = ["run_many"]


def run_many(
    fn: Callable[..., Any],
    args: Sequence[tuple],
    *,
    client=None,
    done: Callable[[int], None] | None = None,
) -> list:
    """``[fn(*a) for a in args]``, in order: here, or one task per item on `client`.

    `done(i)` is called as item i finishes (in the order they finish on a cluster), for
    a progress bar. The first exception of a task is raised here (on a cluster, once all
    tasks before it in finishing order have come back); the others are cancelled."""
    if client is None:
        out = []
        for i, a in enumerate(args):
            out.append(fn(*a))
            if done:
                done(i)
        return out
    try:
        from distributed import as_completed
    except ImportError as e:  # pragma: no cover - the extra is installed in CI
        raise ImportError("client= needs dask.distributed: pip install 'rvc[dask]'") from e
    futures = [client.submit(fn, *a, pure=False) for a in args]
    index = {f.key: i for i, f in enumerate(futures)}
    out: list = [None] * len(futures)
    try:
        for f in as_completed(futures):
            i = index[f.key]
            out[i] = f.result()
            if done:
                done(i)
    except BaseException:
        client.cancel(futures)
        raise
    return out
