"""The command line refuses bad arguments before any work (one line on stderr, status 2)
and ends on Ctrl-C with one line and status 130, leaving the finished files."""

import os
import re
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import rvc
from PIL import Image
from rvc.cli import main


@pytest.fixture(scope="module")
def photos(tmp_path_factory):
    folder = tmp_path_factory.mktemp("photos")
    rng = np.random.default_rng(0)
    for k in range(3):
        Image.fromarray(rng.integers(0, 255, (48, 64), dtype=np.uint8)).save(folder / f"p{k}.png")
    return folder


@pytest.fixture(scope="module")
def a_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("files") / "plain.txt"
    path.write_text("not a folder")
    return path


def run(argv, capsys):
    start = time.perf_counter()
    try:
        code = main([str(a) for a in argv])
    except SystemExit as e:
        code = e.code
    out, err = capsys.readouterr()
    return code, out, err, time.perf_counter() - start


BAD = {
    "no command": ([], "required"),
    "unknown command": (["fly"], "invalid choice"),
    "demo --only nosuchsection": (["demo", "--out", "{out}", "--only", "nosuchsection"], "'nosuchsection' matches no"),
    "demo --out a file": (["demo", "--out", "{file}"], "argument --out: .* is not a writable folder"),
    "pick-and-place --seed -1": (["pick-and-place", "--seed", "-1", "--out", "{out}"], r"--seed: -1 must lie in"),
    "pick-and-place --seed x": (["pick-and-place", "--seed", "x", "--out", "{out}"], "--seed: 'x' is not an integer"),
    "pick-and-place --seed 2**31": (["pick-and-place", "--seed", str(2**31), "--out", "{out}"], "--seed"),
    "pick-and-place --timing x": (["pick-and-place", "--timing", "x", "--out", "{out}"], "--timing: invalid choice"),
    "pick-and-place --out under a file": (["pick-and-place", "--out", "{file}/out"], "Not a directory"),
    "reconstruct --K 1,2,3": (["reconstruct", "{photos}", "--out", "{out}", "--K", "1,2,3"], "four numbers .* got 3"),
    "reconstruct --K words": (["reconstruct", "{photos}", "--out", "{out}", "--K", "a,b,c,d"], "--K: 'a,b,c,d'"),
    "reconstruct --K nan": (["reconstruct", "{photos}", "--out", "{out}", "--K", "nan,1,2,3"], "finite"),
    "reconstruct --K fx=0": (["reconstruct", "{photos}", "--out", "{out}", "--K", "0,1,2,3"], "fx=0"),
    "reconstruct --K outside": (
        ["reconstruct", "{photos}", "--out", "{out}", "--K", "50,50,500,20"],
        "principal point .* outside the 64 x 48 image",
    ),
    "reconstruct --K and --focal-35mm": (
        ["reconstruct", "{photos}", "--out", "{out}", "--K", "50,50,30,20", "--focal-35mm", "35"],
        "not allowed with",
    ),
    "reconstruct --focal-35mm -5": (["reconstruct", "{photos}", "--out", "{out}", "--focal-35mm", "-5"], "above 0"),
    "reconstruct --max-features 3": (["reconstruct", "{photos}", "--out", "{out}", "--max-features", "3"], "minimum"),
    "reconstruct --seed -2": (["reconstruct", "{photos}", "--out", "{out}", "--seed", "-2"], "--seed: -2"),
    "reconstruct --camera-mode": (["reconstruct", "{photos}", "--out", "{out}", "--camera-mode", "x"], "choice"),
    "reconstruct --matcher": (["reconstruct", "{photos}", "--out", "{out}", "--matcher", "x"], "invalid choice"),
    "reconstruct --overlap 0": (["reconstruct", "{photos}", "--out", "{out}", "--overlap", "0"], "minimum 1"),
    "reconstruct no --out": (["reconstruct", "{photos}"], "--out"),
    "reconstruct no folder": (["reconstruct", "{file}", "--out", "{out}"], "is not a folder"),
    "reconstruct too few photos": (["reconstruct", "{out}", "--out", "{out}"], "holds 0 photos"),
    "reconstruct --out a file": (["reconstruct", "{photos}", "--out", "{file}"], "--out: .* is not a writable folder"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_a_bad_argument_is_one_line_and_status_2_before_any_work(case, photos, a_file, tmp_path, capsys):
    argv, message = BAD[case]
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    argv = [a.format(out=out_dir, file=a_file, photos=photos) for a in argv]
    code, out, err, elapsed = run(argv, capsys)
    assert code == 2, err
    assert err.count("\n") == 1 and err.endswith("\n") and err.startswith("rvc"), err
    assert re.search(message, err), err
    assert out == ""
    assert os.listdir(out_dir) == []  # nothing written
    assert elapsed < 3.0


def test_ctrl_c_is_one_line_and_status_130_keeping_the_finished_files(photos, tmp_path, capsys, monkeypatch):
    def interrupted(*_args, **_kw):
        (tmp_path / "out" / "finished.txt").write_text("done before the interrupt")
        raise KeyboardInterrupt

    monkeypatch.setattr("rvc.report.build_report", interrupted)
    monkeypatch.setattr("rvc.tasks.pick_and_place.run", interrupted)
    monkeypatch.setattr("rvc.camera.reconstruction.reconstruct", interrupted)
    for argv in (["demo"], ["pick-and-place"], ["reconstruct", str(photos)]):
        out_dir = tmp_path / "out"
        code, out, err, _ = run([*argv, "--out", out_dir], capsys)
        assert code == 130
        assert err.count("\n") == 1 and f"rvc {argv[0]}: interrupted" in err, err
        assert (out_dir / "finished.txt").exists()
        (out_dir / "finished.txt").unlink()


def test_sigint_to_a_running_command(tmp_path):
    """A real Ctrl-C: SIGINT to `rvc pick-and-place` once it has started its work."""
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(rvc.__file__)))
    proc = subprocess.Popen(
        [sys.executable, "-m", "rvc.cli", "pick-and-place", "--no-animation", "--out", str(tmp_path / "run")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        # As a shell starts it: Ctrl-C at its default, whatever this test process inherited (a
        # library run earlier in the same pytest worker may have set it to be ignored).
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    try:
        first = proc.stdout.readline()  # the first step's progress line: the work runs
        assert first.strip(), proc.stderr.read()
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 130, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "rvc pick-and-place: interrupted" in lines[0], err


@pytest.mark.slow
def test_reconstruct_keeps_the_sparse_model_when_the_dense_stage_fails(tmp_path, capfd, monkeypatch):
    from rvc import vision
    from rvc.synthetic import models

    poses = models.orbit_poses(8, distance=0.45, elevation_deg=(30, 40), azimuth_range_deg=(0, 120), seed=0)
    K = vision.intrinsics_from_35mm(35.0, 320, 240)
    scene = models.with_floor(models.textured_box(subdivisions=4))
    (tmp_path / "photos").mkdir()
    for k, p in enumerate(poses):
        view = models.render(scene, K, p, 320, 240, background=(60, 60, 60))
        Image.fromarray(view.image).save(tmp_path / "photos" / f"v{k}.png")

    def broken(*_args, **_kw):
        raise RuntimeError("out of memory in the fusion")

    monkeypatch.setattr("rvc.camera.dense.densify", broken)
    code = main(["reconstruct", str(tmp_path / "photos"), "--out", str(tmp_path / "model"), "--max-features", "1024"])
    out, err = capfd.readouterr()
    assert code == 1
    warned = [line for line in err.splitlines() if "warning" in line]
    assert len(warned) == 1 and "rvc reconstruct: warning: the dense stage failed" in warned[0], err
    assert "out of memory in the fusion" in warned[0]
    assert not re.search(r"^[IWEF]\d{8} ", err, re.MULTILINE)  # no COLMAP log lines, only rvc's progress
    assert "8/8 images registered" in out and (tmp_path / "model" / "cameras.json").exists()


def test_a_progress_bar_ended_by_an_error_says_so():
    import io

    from rvc.progress import Progress

    for error, label in ((KeyboardInterrupt, "interrupted"), (RuntimeError, "failed")):
        log = io.StringIO()
        with pytest.raises(error), Progress(3, "work", stream=log) as bar:
            bar.update("step 1")
            raise error
        assert log.getvalue().splitlines()[-1].endswith(label)
    log = io.StringIO()
    with Progress(1, "work", stream=log) as bar:
        bar.update("step 1")
    assert log.getvalue().splitlines()[-1].endswith("done")
