"""scripts/sweep STUDY.toml [--out DIR] [--scheduler ADDR] [--workers N] [--serial] [--retries N]

Runs a parametric study of GantryCrane.fmu (docs/sweeps.md): every case of the study file that
the output folder does not hold yet, on a local Dask cluster sized to the machine (default), on
a running Dask cluster (--scheduler tcp://host:8786) or serially in this process (--serial);
then writes the table (results.parquet, results.csv) and the plots (plots/*.png).
"""

import argparse
import pathlib
import sys

from . import driver, plots, store, studyfile

ROOT = pathlib.Path(__file__).resolve().parents[3]  # the repository (python/gantrycrane/sweep/..)
STUDIES = pathlib.Path(__file__).resolve().parent / "studies"
DEFAULT_FMU = ROOT / "target" / "fmu" / "GantryCrane.fmu"


def study_path(arg):
    """A study file's path; a bare name that is not a file (small, paper, lhs) names one of the
    shipped study files, python/gantrycrane/sweep/studies/<name>.toml."""
    p = pathlib.Path(arg)
    if not p.exists() and not p.suffix and (STUDIES / f"{arg}.toml").is_file():
        return STUDIES / f"{arg}.toml"
    return p


def main(argv=None):
    ap = argparse.ArgumentParser(prog="scripts/sweep", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    shipped = ", ".join(sorted(q.stem for q in STUDIES.glob("*.toml")))
    ap.add_argument("study", type=study_path,
                    help=f"study file (.toml, .yaml), or the name of a shipped one ({shipped}: "
                         f"python/gantrycrane/sweep/studies/)")
    ap.add_argument("--out", help="output folder (default: out/sweeps/<study name>)")
    ap.add_argument("--fmu", default=str(DEFAULT_FMU), help="the FMU (default: %(default)s)")
    ap.add_argument("--scheduler", metavar="ADDR",
                    help="address of a running Dask scheduler, e.g. tcp://10.0.0.5:8786")
    ap.add_argument("--workers", type=int, metavar="N",
                    help="worker processes of the local cluster (default: the machine's cores)")
    ap.add_argument("--serial", action="store_true", help="no Dask: run the cases one by one here")
    ap.add_argument("--retries", type=int, default=2, metavar="N",
                    help="re-runs of a case whose task raised (default: %(default)s)")
    ap.add_argument("--limit", type=int, metavar="N", help="run at most N of the missing cases")
    ap.add_argument("--fresh", action="store_true", help="discard earlier results in --out")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    ap.add_argument("--no-plots", action="store_true", help="skip the plots")
    ap.add_argument("--publish", metavar="DIR",
                    help="also write compact copies of the plots to DIR as "
                         "sweep-<study>-<plot>.png (docs/figures)")
    ap.add_argument("--no-upload", action="store_true",
                    help="with --scheduler: do not upload this package to the workers")
    args = ap.parse_args(argv)
    if args.serial and (args.scheduler or args.workers):
        ap.error("--serial runs without Dask: drop --scheduler/--workers")
    if args.retries < 0 or (args.workers is not None and args.workers < 1):
        ap.error("--retries must be >= 0 and --workers >= 1")
    try:
        if args.out:
            out = pathlib.Path(args.out)
        else:
            out = ROOT / "out" / "sweeps" / studyfile.load(args.study).name
        prep, stats = driver.run_study(
            args.study, args.fmu, out, scheduler=args.scheduler, workers=args.workers,
            serial=args.serial, retries=args.retries, progress=not args.no_progress,
            fresh=args.fresh, limit=args.limit, upload=not args.no_upload)
    except (studyfile.StudyError, store.StoreError, FileNotFoundError) as e:
        print(f"sweep: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("sweep: interrupted; finished cases are stored: run the same command again to "
              "resume", file=sys.stderr)
        return 130
    if not args.no_plots:
        made = plots.plot_all(out)
        for p in made:
            print(f"  plot {p}")
        if args.publish:
            from study.run_all import publish

            for p in made:
                dst = pathlib.Path(args.publish) / f"sweep-{prep.study.name}-{p.name}"
                publish(p, dst)
                print(f"  published {dst}")
    return 0 if stats["error"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
