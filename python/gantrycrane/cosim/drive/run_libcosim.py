#!/usr/bin/env python3
"""The crane drive system (OspSystemStructure.xml beside this file) run by libcosim through
libcosimpy, as the Open Simulation Platform runs it. Same options as run_fmpy (no
--algorithm: libcosim's fixed-step algorithm is Jacobi). libcosimpy ends the Python process
on an fmi2Error during initialization: call this in a subprocess when that matters.
"""

import argparse
import json
import pathlib
import sys

from . import system
from .run_fmpy import parse_set


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--shaper", type=int, choices=[0, 1, 2])
    ap.add_argument("--step", type=float)
    ap.add_argument("--stop", type=float, default=30.0)
    ap.add_argument("--fmu-dir")
    ap.add_argument("--set", action="append", default=[], metavar="SIM.VAR=VALUE")
    ap.add_argument("--csv")
    ap.add_argument("--structure", default=str(system.OSP))
    args = ap.parse_args()
    overrides = parse_set(args.set, args.structure, args.fmu_dir)
    if args.shaper is not None:
        overrides[("drives", "shaper.type")] = ("Integer", args.shaper)
    run = system.run_libcosim(stop_time=args.stop, step=args.step, overrides=overrides,
                              fmu_dir=args.fmu_dir, structure=args.structure)
    if args.csv:
        system.write_csv(run, args.csv)
    print(json.dumps(system.metrics(run), indent=2))


if __name__ == "__main__":
    main()
