"""The ``rvc`` command line: ``rvc demo [--out DIR]`` writes the report;
``rvc pick-and-place [--seed N] [--out DIR]`` runs the simulated cell;
``rvc reconstruct IMAGES_DIR --out DIR`` builds a 3D model from photos."""

from __future__ import annotations

import argparse
import os
import sys


def main(argv: list[str] | None = None) -> int:
    import rvc

    parser = argparse.ArgumentParser(prog="rvc", description="Robotics, Vision and Control")
    parser.add_argument("--version", action="version", version=f"rvc {rvc.__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="run the whole report on embedded data and write DIR/index.html")
    demo.add_argument("--out", default="out", metavar="DIR", help="output directory (default: out)")
    demo.add_argument("--only", nargs="*", metavar="SECTION", help="only sections whose title contains these words")
    pp = sub.add_parser("pick-and-place", help="scan the table and move four cubes in a headless MuJoCo cell")
    pp.add_argument("--seed", type=int, default=0, help="layout of the cubes and destinations (default: 0)")
    pp.add_argument(
        "--out", default="out/pick_and_place", metavar="DIR", help="output directory (default: out/pick_and_place)"
    )
    pp.add_argument("--no-animation", action="store_true", help="skip the animation (faster)")
    rec = sub.add_parser("reconstruct", help="cameras, sparse and dense clouds and a mesh from photos (CPU)")
    rec.add_argument("images", metavar="IMAGES_DIR", help="folder of photos (png, jpg, tif, bmp)")
    rec.add_argument("--out", required=True, metavar="DIR", help="output directory")
    rec.add_argument("--K", metavar="FX,FY,CX,CY", help="known pinhole intrinsics (OpenCV pixel convention)")
    rec.add_argument("--focal-35mm", type=float, metavar="MM", help="known focal length in 35 mm equivalent")
    rec.add_argument("--matcher", choices=("exhaustive", "sequential"), default="exhaustive")
    rec.add_argument("--max-features", type=int, default=8192, metavar="N", help="SIFT features per image")
    rec.add_argument("--no-dense", action="store_true", help="stop after the sparse stage")
    rec.add_argument("--no-mesh", action="store_true", help="dense cloud without a mesh")
    args = parser.parse_args(argv)

    if args.command == "demo":
        from rvc.report import build_report

        path = build_report(args.out, only=args.only)
        print(f"report written to {os.path.abspath(path)}")
    elif args.command == "pick-and-place":
        from rvc.tasks import outputs, pick_and_place

        config = pick_and_place.TaskConfig(seed=args.seed)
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
            f"{result.cubes_placed}/{len(result.cubes)} cubes placed; simulated {result.simulated_time_s:.1f} s "
            f"in {result.wall_time_s:.1f} s; outputs in {os.path.abspath(args.out)} ({len(paths)} files)"
        )
        return 0 if result.cubes_placed == len(result.cubes) else 1
    elif args.command == "reconstruct":
        return _reconstruct(args)
    return 0


def _reconstruct(args) -> int:
    import rvc
    from rvc import vision
    from rvc.camera import reconstruction

    K = None
    try:
        if args.K:
            fx, fy, cx, cy = (float(x) for x in args.K.split(","))
            K = vision.Intrinsics(fx, fy, cx, cy)
        elif args.focal_35mm:
            from PIL import Image

            first = sorted(f for f in os.listdir(args.images) if f.lower().endswith(reconstruction.IMAGE_SUFFIXES))
            with Image.open(os.path.join(args.images, first[0])) as im:
                K = vision.intrinsics_from_35mm(args.focal_35mm, *im.size)
        r = reconstruction.reconstruct(
            args.images, args.out, intrinsics=K, matcher=args.matcher, max_features=args.max_features, dense=False
        )
        print(
            f"{len(r.registered)}/{len(r.images)} images registered, {len(r.points)} sparse points, "
            f"mean reprojection error {r.report['mean_reprojection_error_px']:.2f} px"
        )
        if not args.no_dense:
            r = reconstruction.densify(r, mesh=not args.no_mesh)
            mesh = f", mesh of {len(r.mesh.faces)} triangles" if r.mesh else ""
            print(f"{len(r.dense_points)} dense points{mesh}")
    except (rvc.InvalidInputError, ValueError, OSError) as e:
        print(f"rvc reconstruct: {e}", file=sys.stderr)
        return 2
    print(f"written to {os.path.abspath(args.out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
