"""The ``rvc`` command line: ``rvc demo [--out DIR]`` writes the report."""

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
    args = parser.parse_args(argv)

    if args.command == "demo":
        from rvc.report import build_report

        path = build_report(args.out, only=args.only)
        print(f"report written to {os.path.abspath(path)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
