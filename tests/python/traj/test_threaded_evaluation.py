"""Large evaluations run on several threads and, into given outputs, with streaming stores:
the results must be those of one thread, bit for bit, and errors must name the same time."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest
import rvc
from rvc import traj
from scipy.interpolate import CubicSpline

SCRIPT = textwrap.dedent(
    """
    import hashlib, numpy as np
    from rvc import traj
    rng = np.random.default_rng(3)
    t = np.cumsum(rng.uniform(0.5, 1.5, 20_000)); q = np.cumsum(rng.normal(size=(20_000, 2)), axis=0)
    sp = traj.cubic_spline(t, q)
    x = np.sort(rng.uniform(t[0] - 5, t[-1] + 5, 600_000))
    h = hashlib.sha256()
    for a in sp.evaluate(x, up_to=3):
        h.update(a.tobytes())
    path = traj.compose([traj.line([0, 0, 0], [1, 0, 0]), traj.line([1, 0, 0], [1, 1, 0])], blend_radius=0.2)
    ct = traj.cartesian(path, traj.trapezoidal(0.0, path.length, amax=1.0, vmax=0.5), orientation="frenet")
    s = ct.sample(np.linspace(ct.t0 - 1, ct.t1 + 1, 300_000))
    for a in (s.s, s.p, s.v, s.a, s.j, s.R):
        h.update(a.tobytes())
    print(h.hexdigest())
    """
)


def _digest(threads: str) -> str:
    env = dict(os.environ, RVC_NUM_THREADS=threads)
    out = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True, check=True)
    return out.stdout.strip()


def test_threads_give_the_one_thread_result_bit_for_bit():
    assert _digest("1") == _digest("2") == _digest("3")


def test_threaded_spline_matches_scipy_at_sorted_and_unsorted_times():
    rng = np.random.default_rng(4)
    t = np.cumsum(rng.uniform(0.5, 1.5, 50_000))
    q = np.cumsum(rng.normal(size=50_000))
    sp, ref = traj.cubic_spline(t, q), CubicSpline(t, q, bc_type="clamped")
    x = np.linspace(t[0], t[-1], 400_000)
    for times in (x, rng.permutation(x)):
        got = sp.evaluate(times, up_to=2)
        for k in range(3):
            np.testing.assert_allclose(got[k], ref(times, k), rtol=1e-9, atol=1e-7 * 10.0**k)


def test_streamed_outputs_equal_fresh_ones():
    # 3 x 3e6 doubles = 72 MB: past the size from which given outputs are written with
    # non-temporal stores.
    n = 3_000_000
    t = np.linspace(-0.1, 1.1, n)
    quintic = traj.polynomial(0.0, 1.0, duration=1.0, order=5)
    bufs = [np.full(n, np.nan) for _ in range(3)]
    quintic.evaluate(t, up_to=2, out=bufs)
    for a, b in zip(bufs, quintic.evaluate(t, up_to=2)):
        assert np.array_equal(a, b)
    # Unaligned outputs (offset by one double) take the scalar head of the streaming copy.
    raw = [np.full(n + 1, np.nan) for _ in range(3)]
    views = [r[1:] for r in raw]
    quintic.evaluate(t, up_to=2, out=views)
    for a, b in zip(views, bufs):
        assert np.array_equal(a, b)


@pytest.mark.parametrize("where", [5, 700_001, 999_999])
def test_a_non_finite_time_is_named_by_its_index_in_the_whole_call(where):
    t = np.linspace(0.0, 1.0, 1_000_000)
    t[where] = np.nan
    quintic = traj.polynomial(0.0, 1.0, duration=1.0, order=5)
    with pytest.raises(rvc.InvalidInputError, match=rf"t\[{where}\]=nan"):
        quintic.evaluate(t)
    path = traj.line([0, 0, 0], [1, 0, 0])
    ct = traj.cartesian(path, traj.trapezoidal(0.0, 1.0, amax=1.0, vmax=0.5))
    t2 = np.linspace(ct.t0, ct.t1, 1_000_000)
    t2[where] = np.inf
    with pytest.raises(rvc.InvalidInputError, match=rf"t\[{where}\]=inf"):
        ct.sample(t2)


def test_pooled_outputs_are_never_handed_out_while_alive():
    # Output blocks of dead arrays are reused (least recently returned evicted first): the
    # arrays still alive must keep their values whatever sizes are asked for in between.
    quintic = traj.polynomial(0.0, 1.0, duration=1.0, order=5)
    kept = []
    for n in (200_000, 3_000_000, 200_000, 5_000_000, 1_000_000, 3_000_000):
        t = np.linspace(0.0, 1.0, n)
        q = quintic.evaluate(t, up_to=1)
        if n != 1_000_000:  # some die at once, the others stay
            kept.append((t, q[0].copy(), q))
        for _ in range(2):
            quintic.evaluate(np.linspace(0.0, 1.0, n // 2), up_to=2)
    for t, expected, q in kept:
        assert np.array_equal(q[0], expected) and np.array_equal(q[0], quintic(t))
