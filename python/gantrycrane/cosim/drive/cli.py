"""The command line the drive system's two masters share (`run_fmpy`, `run_libcosim`):
options, typed `--set` overrides, the CSV and the printed metrics."""

import argparse
import json

from . import system


def parse_set(items, structure, fmu_dir=None):
    """{(sim, var): (type, value)} from SIM.VAR=VALUE items, each typed by the variable's
    declared type in the simulator's model description (Real, Integer or Boolean; Booleans as
    true/false/1/0). An unknown simulator, variable or a bad value is an error naming it."""
    from ...fmu import Model, VariableError

    sims = system.with_overrides(system.read_structure(structure)[0], {}, fmu_dir)
    overrides = {}
    for item in items:
        key, sep, value = item.partition("=")
        sim, _, var = key.partition(".")
        if not sep or not var:
            raise VariableError(f"--set {item!r}: expected SIM.VAR=VALUE")
        if sim not in sims:
            raise VariableError(f"--set {item!r}: no simulator {sim!r} (there are {', '.join(sims)})")
        v, x = Model.open(sims[sim][0]).coerce(var, value)
        overrides[(sim, var)] = (v.type, x)
    return overrides


def main(run, description, algorithms=False):
    """Parses the command line, runs the system with `run` (system.run_fmpy or
    system.run_libcosim), writes the CSV if asked and prints the metrics. `algorithms`: the
    master offers --algorithm (fmpy's Jacobi or Gauss-Seidel)."""
    ap = argparse.ArgumentParser(description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shaper", type=int, choices=[0, 1, 2], help="drives.shaper.type (default: the file's)")
    ap.add_argument("--step", type=float, help="communication step [s] (default: the file's BaseStepSize)")
    ap.add_argument("--stop", type=float, default=30.0)
    if algorithms:
        ap.add_argument("--algorithm", choices=["jacobi", "gauss-seidel"], default="jacobi")
    ap.add_argument("--fmu-dir", help="where GantryCrane.fmu and CraneDriveController.fmu are (default: the file's sources)")
    ap.add_argument("--set", action="append", default=[], metavar="SIM.VAR=VALUE")
    ap.add_argument("--csv", help="write the recorded signals here")
    ap.add_argument("--structure", default=str(system.OSP))
    args = ap.parse_args()
    overrides = parse_set(args.set, args.structure, args.fmu_dir)
    if args.shaper is not None:
        overrides[("drives", "shaper.type")] = ("Integer", args.shaper)
    options = {"algorithm": args.algorithm} if algorithms else {}
    result = run(stop_time=args.stop, step=args.step, overrides=overrides, fmu_dir=args.fmu_dir,
                 structure=args.structure, **options)
    if args.csv:
        system.write_csv(result, args.csv)
    print(json.dumps(system.metrics(result), indent=2))
