"""The ``rvc`` command line: ``rvc demo [--out DIR]`` writes the report;
``rvc pick-and-place [--seed N] [--out DIR]`` runs the simulated cell;
``rvc reconstruct IMAGES_DIR --out DIR`` builds a 3D model from photos.

Every argument is checked before any work starts: a bad one ends the run with one line
on stderr and exit status 2. Ctrl-C ends it with one line and status 130; the files
finished so far stay. COLMAP's and PCL's logging is silenced unless ``--verbose``.
``rvc reconstruct`` exits with 1 when the dense stage failed (a one-line warning says
why; the sparse model is written), ``rvc pick-and-place`` when a cube was not placed.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
import warnings

# numpy's generators take seeds below 2**32; COLMAP's below 2**31.
SEED_LIMIT = 2**31


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (no usage block): ``rvc reconstruct: error: ...``."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n")


def _seed(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if not 0 <= value < SEED_LIMIT:
        raise argparse.ArgumentTypeError(f"{value} must lie in [0, 2**31)")
    return value


def _count(minimum: int):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"{value} is below the minimum {minimum}")
        return value

    return parse


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"{text} must be a finite number above 0")
    return value


def _intrinsics(text: str) -> tuple:
    parts = text.split(",")
    if len(parts) != 4:
        raise argparse.ArgumentTypeError(f"{text!r} must be four numbers FX,FY,CX,CY, got {len(parts)}")
    try:
        fx, fy, cx, cy = (float(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} must be four numbers FX,FY,CX,CY") from None
    if not all(math.isfinite(v) for v in (fx, fy, cx, cy)):
        raise argparse.ArgumentTypeError(f"{text!r}: every value must be finite")
    if not (fx > 0 and fy > 0):
        raise argparse.ArgumentTypeError(f"{text!r}: the focal lengths fx={fx:g}, fy={fy:g} must be above 0")
    return fx, fy, cx, cy


def _writable_dir(path: str) -> str | None:
    """Why `path` cannot be made into a folder one can write in, or None (it then exists).
    Tried, not inferred from permissions (which root ignores)."""
    try:
        os.makedirs(path, exist_ok=True)
        with tempfile.TemporaryFile(dir=path):
            pass
    except OSError as e:
        return f"{path!r} is not a writable folder ({e.strerror or e})"
    return None


def _parser() -> tuple[_Parser, dict[str, _Parser]]:
    parser = _Parser(prog="rvc", description="Robotics, Vision and Control")
    parser.add_argument("--version", action="version", version="%(prog)s " + _version())
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    demo = sub.add_parser("demo", help="run the whole report on embedded data and write DIR/index.html")
    demo.add_argument("--out", default="out", metavar="DIR", help="output directory (default: out)")
    demo.add_argument("--only", nargs="*", metavar="WORD", help="only sections whose title contains one of these words")
    demo.add_argument(
        "--jobs",
        type=int,
        default=os.cpu_count() or 1,
        metavar="N",
        help="draw the sections in N processes (default: one per core)",
    )
    pp = sub.add_parser("pick-and-place", help="scan the table and move four cubes in a headless MuJoCo cell")
    pp.add_argument("--seed", type=_seed, default=0, help="layout of the cubes and destinations, in [0, 2**31)")
    pp.add_argument(
        "--out", default="out/pick_and_place", metavar="DIR", help="output directory (default: out/pick_and_place)"
    )
    pp.add_argument(
        "--robot",
        default="ur5",
        choices=["ur5", "ur5e", "ur10", "ur10e", "ur16e"],
        help="the UR arm; the cell is scaled to its reach (default: ur5)",
    )
    pp.add_argument("--no-animation", action="store_true", help="skip the animation (faster)")
    pp.add_argument(
        "--timing",
        choices=("trapezoid", "double_s", "time_optimal"),
        default="trapezoid",
        help="how the moves are timed (default: trapezoid)",
    )
    rec = sub.add_parser("reconstruct", help="cameras, sparse and dense clouds and a mesh from photos (CPU)")
    rec.add_argument("images", metavar="IMAGES_DIR", help="folder of photos (png, jpg, tif, bmp)")
    rec.add_argument("--out", required=True, metavar="DIR", help="output directory")
    known = rec.add_mutually_exclusive_group()
    known.add_argument(
        "--K", type=_intrinsics, metavar="FX,FY,CX,CY", help="known pinhole intrinsics (OpenCV pixel convention)"
    )
    known.add_argument("--focal-35mm", type=_positive, metavar="MM", help="known focal length in 35 mm equivalent")
    rec.add_argument(
        "--camera-mode",
        choices=("single", "per_size", "per_image"),
        help="one camera for all photos, per image size or per photo (default: single if the sizes agree, "
        "else per_size)",
    )
    rec.add_argument(
        "--matcher",
        choices=("exhaustive", "sequential"),
        default="exhaustive",
        help="every pair, or each photo with the next --overlap ones in file-name order (default: exhaustive)",
    )
    rec.add_argument("--overlap", type=_count(1), default=10, metavar="K", help="sequential neighbours (default: 10)")
    rec.add_argument("--loop", action="store_true", help="sequential matching closes the loop (photos all around)")
    rec.add_argument("--max-features", type=_count(16), default=8192, metavar="N", help="SIFT features per image")
    rec.add_argument("--seed", type=_seed, default=0, help="seed of every random choice (default: 0)")
    rec.add_argument("--no-dense", action="store_true", help="stop after the sparse stage")
    rec.add_argument("--no-mesh", action="store_true", help="dense cloud without a mesh")
    rec.add_argument("--verbose", action="store_true", help="show COLMAP's and PCL's own logging")
    return parser, {"demo": demo, "pick-and-place": pp, "reconstruct": rec}


def _version() -> str:
    import rvc

    return rvc.__version__


def _check(sub: _Parser, args) -> None:
    """Every check that needs no work (argparse did the types): one-line errors, status 2."""
    if args.command == "demo":
        from rvc.errors import InvalidInputError
        from rvc.report import select_sections

        try:
            select_sections(args.only)
        except InvalidInputError as e:
            sub.error(f"argument --only: {e}")
        if args.jobs < 1:
            sub.error(f"argument --jobs: must be at least 1, got {args.jobs}")
    elif args.command == "reconstruct":
        from rvc.camera.reconstruction import IMAGE_SUFFIXES

        if not os.path.isdir(args.images):
            sub.error(f"argument IMAGES_DIR: {args.images!r} is not a folder")
        found = [f for f in os.listdir(args.images) if f.lower().endswith(IMAGE_SUFFIXES)]
        if len(found) < 3:
            sub.error(
                f"argument IMAGES_DIR: {args.images!r} holds {len(found)} photos ({', '.join(IMAGE_SUFFIXES)}); "
                "reconstruction needs at least 3"
            )
    problem = _writable_dir(args.out)  # last: it makes the folder
    if problem:
        sub.error(f"argument --out: {problem}")


def main(argv: list[str] | None = None) -> int:
    name, out = "rvc", None
    try:
        parser, subs = _parser()
        args = parser.parse_args(argv)
        name = f"rvc {args.command}"
        _check(subs[args.command], args)
        out = os.path.abspath(args.out)
        if args.command == "demo":
            return _demo(args)
        if args.command == "pick-and-place":
            return _pick_and_place(args)
        return _reconstruct(args, name)
    except KeyboardInterrupt:
        sys.stdout.flush()
        kept = f"; the files finished so far stay in {out}" if out else ""
        print(f"{name}: interrupted{kept}", file=sys.stderr)
        return 130


def _demo(args) -> int:
    from rvc.report import build_report

    path = build_report(args.out, only=args.only, jobs=args.jobs)
    print(f"report written to {os.path.abspath(path)}")
    return 0


def _pick_and_place(args) -> int:
    from rvc.tasks import outputs, pick_and_place

    config = pick_and_place.TaskConfig(seed=args.seed, robot=args.robot, timing=args.timing)
    if args.no_animation:
        config.animation_period = 0.0
    result = pick_and_place.run(config, progress=lambda _done, _total, msg: print(msg, flush=True))
    paths = outputs.write(result, args.out)
    for c in result.cubes:
        state = "placed" if c.placed else "NOT placed"
        detail = (
            f"{1000 * c.position_error_m:.1f} mm, {c.yaw_error_deg:.2f} deg"
            if c.position_error_m is not None
            else c.reason
        )
        print(f"cube {c.id}: {state} ({c.orientation} grasp; {detail})")
    print(
        f"{result.robot}: {result.cubes_placed}/{len(result.cubes)} cubes placed, {result.arm_contacts} arm contacts"
        f"{', ' + str(len(result.replanned)) + ' moves replanned' if result.replanned else ''}; "
        f"{result.timing} timing, cycle {result.cycle_time_s:.1f} s simulated "
        f"in {result.wall_time_s:.1f} s; outputs in {os.path.abspath(args.out)} ({len(paths)} files)"
    )
    return 0 if result.cubes_placed == len(result.cubes) and result.arm_contacts == 0 else 1


def _reconstruct(args, name: str) -> int:
    import rvc
    from rvc import vision
    from rvc.camera import reconstruction

    K = None
    try:
        if args.K:
            K = vision.Intrinsics(*args.K)
        elif args.focal_35mm:
            # One K per image size (photos of several sizes get one camera each).
            sizes = reconstruction._check_readable(reconstruction._list_images(args.images))
            K = {s: vision.intrinsics_from_35mm(args.focal_35mm, *s) for s in set(sizes)}
        with warnings.catch_warnings():
            # rvc's warnings as one line each, when they happen.
            warnings.simplefilter("always", rvc.ReconstructionWarning)
            warnings.showwarning = lambda message, *_args, **_kw: print(f"{name}: warning: {message}", file=sys.stderr)
            r = reconstruction.reconstruct(
                args.images,
                args.out,
                intrinsics=K,
                camera_mode=args.camera_mode,
                matcher=args.matcher,
                overlap=args.overlap,
                loop=args.loop,
                max_features=args.max_features,
                seed=args.seed,
                dense=not args.no_dense,
                mesh=not args.no_mesh,
                verbose=args.verbose,
            )
        print(
            f"{len(r.registered)}/{len(r.images)} images registered ({r.report['camera_mode']} camera mode, "
            f"{r.report['cameras']} camera{'s' if r.report['cameras'] != 1 else ''}), {len(r.points)} sparse points, "
            f"mean reprojection error {r.report['mean_reprojection_error_px']:.2f} px"
        )
        if r.dense_points is not None:
            mesh = f", mesh of {len(r.mesh.faces)} triangles" if r.mesh else ""
            print(f"{len(r.dense_points)} dense points{mesh}")
    except (rvc.InvalidInputError, ValueError, OSError) as e:
        print(f"{name}: {e}", file=sys.stderr)
        return 2
    print(f"written to {os.path.abspath(args.out)}")
    return 1 if "dense_failed" in r.report else 0  # the sparse model stands; the dense one is missing


if __name__ == "__main__":
    sys.exit(main())
