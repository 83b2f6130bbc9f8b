"""The ``rvc`` command line: ``rvc demo [--out DIR]`` writes the report;
``rvc pick-and-place [--seed N] [--out DIR]`` runs the simulated cell."""

from __future__ import annotations

import argparse
import os
import sys
from typing import List, Optional


def main(argv: Optional[List[str]] = None) -> int:
    import rvc

    parser = argparse.ArgumentParser(prog="rvc", description="Robotics, Vision and Control")
    parser.add_argument("--version", action="version", version=f"rvc {rvc.__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="run the whole report on embedded data and write DIR/index.html")
    demo.add_argument("--out", default="out", metavar="DIR", help="output directory (default: out)")
    demo.add_argument("--only", nargs="*", metavar="SECTION", help="only sections whose title contains these words")
    pp = sub.add_parser("pick-and-place", help="scan the table and move four cubes in a headless MuJoCo cell")
    pp.add_argument("--seed", type=int, default=0, help="layout of the cubes and destinations (default: 0)")
    pp.add_argument("--out", default="out/pick_and_place", metavar="DIR",
                    help="output directory (default: out/pick_and_place)")
    pp.add_argument("--no-animation", action="store_true", help="skip the animation (faster)")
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
        result = pick_and_place.run(config, progress=lambda msg: print(msg, flush=True))
        paths = outputs.write(result, args.out)
        for c in result.cubes:
            state = "placed" if c.placed else "NOT placed"
            detail = (f"{1000 * c.position_error_m:.1f} mm, {c.yaw_error_deg:.2f} deg"
                      if c.position_error_m is not None else c.reason)
            print(f"cube {c.id}: {state} ({c.orientation} grasp; {detail})")
        print(f"{result.cubes_placed}/{len(result.cubes)} cubes placed; simulated {result.simulated_time_s:.1f} s "
              f"in {result.wall_time_s:.1f} s; outputs in {os.path.abspath(args.out)} ({len(paths)} files)")
        return 0 if result.cubes_placed == len(result.cubes) else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
