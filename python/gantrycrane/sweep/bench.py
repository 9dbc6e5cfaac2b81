"""Benchmark: cases per second, serial vs a local Dask cluster, for the same cases, and the
scheduler's overhead per case (docs/sweeps.md § Benchmark).

    python -m gantrycrane.sweep.bench [--study python/gantrycrane/sweep/studies/small.toml] [--workers 2] [--repeats 3]

- serial: the driver's serial loop in this process (the FMU extracted once, results written to
  a store as in a real study);
- cluster: the driver's Dask loop on a LocalCluster of `workers` single-threaded processes,
  started once (its start-up time is reported apart) and warmed up (the FMU plugin installed,
  one case run per worker) before the timed repeats;
- overhead per case, two ways: (a) a no-op task's round trip through the same cluster
  (submit, schedule, run, gather; wall time of many no-ops over their number: what the cluster
  spends per task, with the workers in parallel), and (b) from the study itself,
  (workers x wall - sum of the cases' own wall times) / cases: the worker time per case not
  spent inside the FMU run (scheduling, transfers, idle at the end, writing the table).

Each figure is the median of the repeats. The machine is shared: expect noise.
"""

import argparse
import json
import pathlib
import statistics
import tempfile
import time

from . import driver, runner, store

ROOT = pathlib.Path(__file__).resolve().parents[3]  # the repository (python/gantrycrane/sweep/..)
STUDIES = pathlib.Path(__file__).resolve().parent / "studies"


def noop(x):
    return x


def noop_roundtrip(client, n, window):
    from dask.distributed import as_completed

    began = time.perf_counter()
    futs = [client.submit(noop, i, pure=False) for i in range(min(window, n))]
    sent = len(futs)
    ac = as_completed(futs)
    for fut in ac:
        fut.release()
        if sent < n:
            ac.add(client.submit(noop, sent, pure=False))
            sent += 1
    return (time.perf_counter() - began) / n


def timed(prep, mode, client=None):
    with tempfile.TemporaryDirectory() as d:
        prep.store = store.Store(d)
        r = driver.Runner(prep, progress=False)
        began = time.perf_counter()
        if mode == "serial":
            r.serial(prep.cases)
        else:
            r.dask(prep.cases, client)
        wall = time.perf_counter() - began
        rows = prep.store.rows()
    assert len(rows) == len(prep.cases) and all(x["status"] == "ok" for x in rows), \
        "benchmark cases must all succeed"
    return wall, sum(x["wall_s"] for x in rows)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    from .cli import study_path

    ap.add_argument("--study", type=study_path, default=str(STUDIES / "small.toml"),
                    help="study file, or the name of a shipped one (small, paper, lhs)")
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "GantryCrane.fmu"))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--noops", type=int, default=400)
    ap.add_argument("--json", help="also write the figures to this file")
    ap.add_argument("--serial-only", action="store_true", help="no cluster: serial and the FMU's own time")
    args = ap.parse_args(argv)

    with tempfile.TemporaryDirectory() as d:
        prep = driver.Prepared(args.study, args.fmu, d)
    n = len(prep.cases)
    runner.install(prep.fmu_bytes, prep.fmu_sha)
    print(f"benchmark: study {prep.study.name!r}, {n} cases of {prep.study.stop_time:g} s, "
          f"{args.repeats} repeats, {driver.machine_cores()} cores")

    serial = [timed(prep, "serial") for _ in range(args.repeats)]
    s_wall = statistics.median(w for w, _ in serial)
    s_case = statistics.median(c for _, c in serial) / n
    # the FMU's own time per case: the same cases, a bare fmi2DoStep loop (no reads, no
    # recording, no summaries), the median over the repeats of the mean over the cases
    model = runner.loaded(prep.fmu_sha)
    fmu_case = statistics.median(
        sum(model.step_time(c.params, prep.study.stop_time, prep.study.step, logging_on=False)
            for c in prep.cases) / n for _ in range(args.repeats))
    print(f"  serial        : {n / s_wall:7.2f} cases/s  ({s_wall:.2f} s; {1e3 * s_case:.1f} ms "
          f"per case run and summarised; the FMU alone {1e3 * fmu_case:.1f} ms per case)")
    res = {
        "study": prep.study.name, "cases": n, "stop_time": prep.study.stop_time,
        "repeats": args.repeats,
        "serial_cases_per_s": n / s_wall, "serial_wall_s": s_wall, "serial_case_s": s_case,
        "fmu_case_s": fmu_case, "fmu_cases_per_s": 1 / fmu_case,
        "serial_walls": [w for w, _ in serial],
    }
    if args.serial_only:
        if args.json:
            pathlib.Path(args.json).write_text(json.dumps(res, indent=1))
        return res

    began = time.perf_counter()
    client, cluster = driver.connect(workers=args.workers, log=lambda *_: None)
    startup = time.perf_counter() - began
    try:
        prep.cases, allcases = prep.cases[:args.workers], prep.cases
        timed(prep, "cluster", client)  # warm-up: plugin installed, one case per worker
        prep.cases = allcases
        clus = [timed(prep, "cluster", client) for _ in range(args.repeats)]
        window = 4 * args.workers + 4
        noops = [noop_roundtrip(client, args.noops, window) for _ in range(args.repeats)]
    finally:
        client.close()
        cluster.close()
    c_wall = statistics.median(w for w, _ in clus)
    c_case = statistics.median(c for _, c in clus) / n
    over = statistics.median((args.workers * w - c) / n for w, c in clus)
    res.update({
        "workers": args.workers,
        "cluster_cases_per_s": n / c_wall, "cluster_wall_s": c_wall, "cluster_case_s": c_case,
        "speedup": s_wall / c_wall, "cluster_startup_s": startup,
        "noop_roundtrip_ms": 1e3 * statistics.median(noops),
        "overhead_per_case_ms": 1e3 * over,
        "cluster_walls": [w for w, _ in clus],
    })
    print(f"  LocalCluster {args.workers}: {res['cluster_cases_per_s']:7.2f} cases/s  "
          f"({c_wall:.2f} s; {1e3 * c_case:.0f} ms per case run and summarised); speed-up "
          f"{res['speedup']:.2f}x; cluster start-up {startup:.1f} s (not counted)")
    print(f"  overhead      : no-op task round trip {res['noop_roundtrip_ms']:.1f} ms; per case "
          f"(workers x wall - sum of case times) / cases = {res['overhead_per_case_ms']:.1f} ms")
    print(f"  walls [s]: serial {[round(w, 2) for w in res['serial_walls']]}, cluster "
          f"{[round(w, 2) for w in res['cluster_walls']]}")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(res, indent=1))
    return res


def cli(argv=None):
    """The command line (`gantrycrane-sweep-bench`): the figures printed, exit status 0."""
    main(argv)
    return 0


if __name__ == "__main__":
    main()
