"""Runs a study's missing cases, serially in this process or on a Dask cluster: a LocalCluster
sized to the machine by default (one single-threaded worker process per core), or any running
Dask scheduler by address (`tcp://host:8786`).

- The FMU goes to every worker once, by a worker plugin that carries the .fmu's bytes and
  extracts them into the worker's local directory (workers need no copy of the build); the
  worker keeps the extraction and the loaded library for all its cases.
- On a cluster given by address, this package is uploaded to the workers too, so they need only
  the Python packages of requirements.txt.
- Cases go out in a sliding window (a few per worker thread) and come back with `as_completed`;
  each batch of finished cases is written to the store at once.
- A case whose task raised (a Python error, a lost worker) is submitted again, up to `retries`
  more times; its row records the attempts and the errors ("retry_log"), and a case still
  failing after them has status "error". A case the FMU refused has status "failed" with the
  FMU's message and is not retried (the same parameters fail the same way).
"""

import io
import json
import math
import os
import pathlib
import sys
import time
import traceback
import zipfile

from fmpy import read_model_description

from . import cases as cases_mod
from . import runner, studyfile
from .store import Store

PACKAGE = pathlib.Path(__file__).resolve().parent


def machine_cores():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


class Prepared:
    """A study ready to run: its cases, the run spec, the store and the FMU."""

    def __init__(self, study_path, fmu_path, out, fresh=False):
        self.fmu_path = pathlib.Path(fmu_path)
        if not self.fmu_path.is_file():
            raise FileNotFoundError(f"{fmu_path}: no FMU (build it: cargo run --release -p "
                                    f"packaging)")
        self.fmu_bytes = self.fmu_path.read_bytes()
        import hashlib

        self.fmu_sha = hashlib.sha256(self.fmu_bytes).hexdigest()
        self.md = read_model_description(str(self.fmu_path))
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.study = studyfile.load(study_path, self.variables)
        self.cases = cases_mod.generate(self.study, self.variables)
        self.spec = runner.RunSpec.of(self.study, self.fmu_sha)
        self.out = pathlib.Path(out)
        self.store = Store(self.out)
        self.store.check_manifest(self.manifest(), fresh=fresh)

    def manifest(self):
        s = self.study
        return {
            "study": s.name, "source": s.source, "description": s.description,
            "settings": s.settings(), "design": s.design, "samples": s.samples, "seed": s.seed,
            "base": s.base,
            "factors": [{"name": f.name, "kind": f.kind, "labels": f.labels,
                         "parameters": f.parameters(), "lo": None if math.isnan(f.lo) else f.lo,
                         "hi": None if math.isnan(f.hi) else f.hi}
                        for f in s.factors],
            "outputs": list(s.outputs), "summaries": list(s.summaries),
            "cases": len(self.cases),
            "fmu": str(self.fmu_path), "fmu_guid": self.md.guid, "fmu_sha256": self.fmu_sha,
        }

    def pending(self):
        done = self.store.done()
        return [c for c in self.cases if c.id not in done]


def case_columns(study, case):
    """The row's identification: index, id, each factor's value, and the parameters a levels
    factor sets."""
    row = {"case_index": case.index, "case_id": case.id}
    for f in study.factors:
        row[f.name] = case.labels[f.name]
        if f.kind == "levels":
            for p in f.parameters():
                row[p] = case.params.get(p, study.base.get(p))
    return row


def error_row(spec, case_id, attempts, log, flags, calculated):
    row = {"case_id": case_id, "status": "error", "message": log[-1] if log else "",
           "attempts": attempts}
    row.update({s: math.nan for s in spec.summaries})
    row.update({f: False for f in flags})
    row.update({c: math.nan for c in calculated})
    row.update({"warnings": 0, "wall_s": math.nan, "worker": ""})
    return row


def describe(exc):
    last = traceback.format_exception_only(type(exc), exc)[-1].strip()
    return last[:500]


class Runner:
    """Runs the pending cases of a Prepared study and stores every result as it comes."""

    def __init__(self, prep, retries=2, progress=True, task=None, log=print):
        self.prep, self.retries, self.progress = prep, int(retries), progress
        self.task = task or runner.run_case
        self.log = log
        flags = [v.name for v in prep.md.modelVariables
                 if v.causality == "output" and v.type == "Boolean"]
        self.flags = flags
        self.calculated = [c for c in runner.CALCULATED if c in prep.variables]
        self.by_id = {c.id: c for c in prep.cases}
        self.stats = {"ok": 0, "failed": 0, "error": 0, "retried": 0}

    def _bar(self, total):
        from tqdm import tqdm

        return tqdm(total=total, unit="case", desc=self.prep.study.name, disable=not self.progress,
                    file=sys.stderr, dynamic_ncols=True)

    def _finish(self, case, row, retry_log):
        full = case_columns(self.prep.study, case)
        full.update(row)
        full["retry_log"] = " | ".join(retry_log)
        self.stats[full["status"]] += 1
        return full

    # ---- serial ----------------------------------------------------------------------------
    def serial(self, pending):
        runner.install(self.prep.fmu_bytes, self.prep.fmu_sha)
        bar = self._bar(len(pending))
        try:
            for case in pending:
                retry_log = []
                for attempt in range(self.retries + 1):
                    try:
                        row = self.task(self.prep.spec, case.id, case.params, attempt)
                        break
                    except Exception as e:  # noqa: BLE001 - any task error is retried
                        retry_log.append(f"attempt {attempt + 1}: {describe(e)}")
                        if attempt < self.retries:
                            self.stats["retried"] += 1
                else:
                    row = error_row(self.prep.spec, case.id, self.retries + 1, retry_log,
                                    self.flags, self.calculated)
                self.prep.store.append([self._finish(case, row, retry_log)])
                bar.update(1)
                bar.set_postfix(failed=self.stats["failed"], error=self.stats["error"])
        finally:
            bar.close()

    # ---- Dask ------------------------------------------------------------------------------
    def dask(self, pending, client):
        from dask.distributed import as_completed

        from .plugin import FMUPlugin

        client.register_plugin(FMUPlugin(self.prep.fmu_bytes, self.prep.fmu_sha),
                               name=f"gantry-fmu-{self.prep.fmu_sha[:16]}")
        threads = max(sum(client.nthreads().values()), 1)
        window = 4 * threads + 4
        queue = list(reversed(pending))
        retry_logs = {c.id: [] for c in pending}
        meta = {}

        def submit(case, attempt):
            fut = client.submit(self.task, self.prep.spec, case.id, case.params, attempt,
                                key=f"case-{case.id}-{attempt}-{self.prep.store.session}",
                                pure=False, retries=0)
            meta[fut.key] = (case, attempt)
            return fut

        first = [submit(queue.pop(), 0) for _ in range(min(window, len(queue)))]
        ac = as_completed(first, with_results=False)
        bar = self._bar(len(pending))
        try:
            for batch in ac.batches():
                rows = []
                for fut in batch:
                    case, attempt = meta.pop(fut.key)
                    try:
                        row = fut.result()
                    except Exception as e:  # noqa: BLE001 - any task error is retried
                        retry_logs[case.id].append(f"attempt {attempt + 1}: {describe(e)}")
                        if attempt < self.retries:
                            self.stats["retried"] += 1
                            ac.add(submit(case, attempt + 1))
                            continue
                        row = error_row(self.prep.spec, case.id, attempt + 1,
                                        retry_logs[case.id], self.flags, self.calculated)
                    finally:
                        fut.release()
                    rows.append(self._finish(case, row, retry_logs[case.id]))
                    if queue:
                        ac.add(submit(queue.pop(), 0))
                self.prep.store.append(rows)
                bar.update(len(rows))
                bar.set_postfix(failed=self.stats["failed"], error=self.stats["error"])
        finally:
            bar.close()
            for fut in list(getattr(ac, "futures", ())):
                fut.cancel()


def package_zip():
    """What the workers of a remote cluster import, as a zip for Client.upload_file: this
    package (gantrycrane.sweep) and the FMU runner it uses (gantrycrane.fmu)."""
    buf = io.BytesIO()
    top = PACKAGE.parent
    with zipfile.ZipFile(buf, "w") as z:
        for p in [top / "__init__.py", top / "fmu.py"] + sorted(PACKAGE.glob("*.py")):
            z.write(p, p.relative_to(top.parent).as_posix())
    return buf.getvalue()


def connect(scheduler=None, workers=None, upload=True, log=print):
    """A Dask client: to `scheduler` if given (uploading this package to its workers), else to
    a new LocalCluster of `workers` single-threaded processes (default: the machine's cores).
    Returns (client, cluster or None)."""
    import logging

    from dask.distributed import Client, LocalCluster

    if scheduler:
        client = Client(scheduler, timeout="30s")
        if upload:
            import tempfile

            with tempfile.TemporaryDirectory() as d:
                z = pathlib.Path(d, "sweep_pkg.zip")
                z.write_bytes(package_zip())
                client.upload_file(str(z))
        n = len(client.scheduler_info()["workers"])
        log(f"connected to {scheduler}: {n} workers, "
            f"{sum(client.nthreads().values())} threads")
        return client, None
    n = workers or machine_cores()
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=logging.ERROR)
    client = Client(cluster)
    log(f"local Dask cluster: {n} worker processes, 1 thread each")
    return client, cluster


def run_study(study_path, fmu_path, out, scheduler=None, workers=None, serial=False, retries=2,
              progress=True, fresh=False, limit=None, task=None, upload=True, log=print):
    """Runs a study (the missing cases only) and compacts its table; returns the Prepared
    study and the stats."""
    prep = Prepared(study_path, fmu_path, out, fresh=fresh)
    pending = prep.pending()
    total = len(prep.cases)
    log(f"study {prep.study.name!r}: {total} cases, {total - len(pending)} already done, "
        f"{len(pending)} to run -> {prep.out}")
    if limit is not None:
        pending = pending[:limit]
    r = Runner(prep, retries=retries, progress=progress, task=task, log=log)
    began = time.perf_counter()
    if pending:
        if serial:
            r.serial(pending)
        else:
            t0 = time.perf_counter()
            client, cluster = connect(scheduler, workers, upload=upload, log=log)
            log(f"  (connected in {time.perf_counter() - t0:.1f} s)")
            try:
                r.dask(pending, client)
            finally:
                client.close()
                if cluster is not None:
                    cluster.close()
    wall = time.perf_counter() - began
    prep.store.compact(order=[c.id for c in prep.cases])
    stats = dict(r.stats, ran=len(pending), wall_s=wall, cases=total)
    (prep.out / "last_run.json").write_text(json.dumps(stats, indent=1))
    log(f"ran {len(pending)} cases in {wall:.1f} s (start-up included): {r.stats['ok']} ok, {r.stats['failed']} "
        f"failed (refused by the FMU), {r.stats['error']} errors after retries, "
        f"{r.stats['retried']} retries; table: {prep.out / 'results.parquet'}")
    return prep, stats
