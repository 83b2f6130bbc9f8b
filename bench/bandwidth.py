"""Evaluation against the machine's own limit (make bench): the bytes an evaluation moves
(the times read, every output written) per second, beside what numpy's copy moves on one
and on two threads in the same run, and beside a fresh-page fill on two threads (the
kernel zeroing pages a fresh output must pay; rvc's new arrays come from a pool of blocks
given back by arrays that died, so a loop of calls pays it once). Large calls run on every core
(RVC_NUM_THREADS caps them); outputs given with out= above 64 MB are written with
streaming stores."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
from rvc import traj


def _two(pool, fn, *arrays):
    """fn on the two halves of each array, one half on a pool thread (numpy releases the GIL)."""
    h = len(arrays[0]) // 2
    f = pool.submit(fn, *(a[:h] for a in arrays))
    fn(*(a[h:] for a in arrays))
    f.result()


def bandwidth_bench(best) -> None:
    pool = ThreadPoolExecutor(1)
    big = 30_000_000
    src, dst = np.ones(big), np.empty(big)
    copy1 = 2 * src.nbytes / best(lambda: np.copyto(dst, src), repeat=5)
    copy2 = 2 * src.nbytes / best(lambda: _two(pool, np.copyto, dst, src), repeat=5)

    def fresh_fill():
        a = np.empty(big)
        _two(pool, lambda x: x.fill(1.0), a)
        return a

    fill2 = src.nbytes / best(fresh_fill, repeat=5)
    print(
        f"memory: numpy copy {copy1 / 1e9:.1f} GB/s on one thread, {copy2 / 1e9:.1f} GB/s on two; "
        f"fresh 240 MB filled on two threads {fill2 / 1e9:.1f} GB/s (page zeroing included)"
    )
    quintic = traj.polynomial(0.0, 1.0, duration=1.0, order=5)
    for n in (200_000, 1_000_000, 10_000_000):
        t = np.linspace(0.0, 1.0, n)
        bufs = [np.empty(n) for _ in range(3)]
        moved = 4 * 8 * n  # t read, q qd qdd written
        reps = 25 if n < 5_000_000 else 5
        given = moved / best(lambda t=t, bufs=bufs: quintic.evaluate(t, up_to=2, out=bufs), repeat=reps)
        fresh = moved / best(lambda t=t: quintic.evaluate(t, up_to=2), repeat=reps)
        print(
            f"quintic q,qd,qdd at {n:>10,} times: out= {given / 1e9:5.1f} GB/s = {given / copy2:4.0%} of the "
            f"two-thread copy; new arrays {fresh / 1e9:5.1f} GB/s = {fresh / copy2:4.0%} of it, "
            f"{fresh / fill2:4.0%} of the fresh fill"
        )
    path = traj.compose([traj.line([0, 0, 0], [0.5, 0, 0]), traj.line([0.5, 0, 0], [0.5, 0.4, 0.1])], blend_radius=0.05)
    ct = traj.cartesian(path, traj.trapezoidal(0.0, path.length, amax=1.0, vmax=0.5))
    t = np.linspace(ct.t0, ct.t1, 1_000_000)
    seconds = best(lambda: ct.sample(t), repeat=5)
    moved = 8 * (1 + 1 + 4 * 3 + 2 * 9) * len(t)  # t; s, p, v, a, j, R, frame
    print(
        f"cartesian p,v,a,j,R,frame at 1,000,000 times: {seconds * 1e3:.2f} ms, {moved / seconds / 1e9:.1f} GB/s "
        f"= {moved / seconds / copy2:4.0%} of the two-thread copy, {moved / seconds / fill2:4.0%} of the fresh fill"
    )
    pool.shutdown()
