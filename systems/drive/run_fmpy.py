#!/usr/bin/env python3
"""The crane drive system (OspSystemStructure.xml beside this file) stepped by a plain fmpy
master, for users without the Open Simulation Platform.

    python systems/drive/run_fmpy.py [--shaper 0|1|2] [--step 0.01] [--stop 30]
                                     [--algorithm jacobi|gauss-seidel] [--fmu-dir DIR]
                                     [--set drives.trolley.forceMax=150 ...] [--csv out.csv]

Jacobi (the default) is what libcosim's fixed-step algorithm does: both FMUs step from t_k
with the inputs they were given at t_k, then every output is passed on. It reproduces
libcosim's result bit for bit (same time points: integer nanoseconds). Gauss-Seidel steps the
crane first and passes its outputs to the drives before they step.
"""

import argparse
import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import system  # noqa: E402


def parse_set(items, structure):
    sims, _, _ = system.read_structure(structure)
    overrides = {}
    for item in items:
        key, value = item.split("=", 1)
        sim, var = key.split(".", 1)
        kind = "Real"
        if var in sims.get(sim, (None, {}))[1]:
            kind = sims[sim][1][var][0]
        elif var.endswith((".mode", ".type", ".tracking", "nTop", "nLeg")):
            kind = "Integer"
        overrides[(sim, var)] = (kind, {"Real": float, "Integer": int}.get(kind, lambda v: v == "true")(value))
    return overrides


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shaper", type=int, choices=[0, 1, 2], help="drives.shaper.type (default: the file's)")
    ap.add_argument("--step", type=float, help="communication step [s] (default: the file's BaseStepSize)")
    ap.add_argument("--stop", type=float, default=30.0)
    ap.add_argument("--algorithm", choices=["jacobi", "gauss-seidel"], default="jacobi")
    ap.add_argument("--fmu-dir", help="where GantryCrane.fmu and CraneDriveController.fmu are (default: the file's sources)")
    ap.add_argument("--set", action="append", default=[], metavar="SIM.VAR=VALUE")
    ap.add_argument("--csv", help="write the recorded signals here")
    ap.add_argument("--structure", default=str(system.OSP))
    args = ap.parse_args()
    overrides = parse_set(args.set, args.structure)
    if args.shaper is not None:
        overrides[("drives", "shaper.type")] = ("Integer", args.shaper)
    run = system.run_fmpy(stop_time=args.stop, step=args.step, overrides=overrides,
                          fmu_dir=args.fmu_dir, algorithm=args.algorithm, structure=args.structure)
    if args.csv:
        system.write_csv(run, args.csv)
    print(json.dumps(system.metrics(run), indent=2))


if __name__ == "__main__":
    main()
