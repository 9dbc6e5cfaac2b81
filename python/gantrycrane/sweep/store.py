"""The result table of a study, written incrementally so that no finished case is lost.

Layout of an output folder:

    manifest.json              the study (its file, settings, factors) and the FMU (guid, sha256)
    parts/part-*.parquet       results as they arrive: each batch of finished cases is one
                               Parquet file, written to a temporary name and renamed, so a
                               part is either whole or absent, whenever the study is killed
    results.parquet            the compacted table (one row per case, in the study's order),
    results.csv                  rewritten at the end of a run from the parts
    timeseries/<case_id>.parquet  each case's recorded outputs, if the study keeps them

Reading merges results.parquet and the parts; a case that appears twice (a rerun) keeps its
latest row. Resuming skips every case whose id has a row with status "ok" or "failed" (the
FMU refused it: rerunning gives the same); rows with status "error" (retries exhausted on a
transient error) are run again.
"""

import json
import os
import pathlib
import time
import uuid
import warnings

import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq

FINAL = ("ok", "failed")


class StoreError(RuntimeError):
    pass


class Store:
    def __init__(self, out):
        self.out = pathlib.Path(out)
        self.parts = self.out / "parts"
        self.series = self.out / "timeseries"
        self.session = f"{time.strftime('%Y%m%dT%H%M%S')}-{uuid.uuid4().hex[:6]}"
        self._seq = 0

    # ---- manifest ------------------------------------------------------------------------
    def check_manifest(self, manifest, fresh=False):
        """Writes manifest.json, or checks that an existing one is for the same FMU; `fresh`
        discards earlier results."""
        self.out.mkdir(parents=True, exist_ok=True)
        path = self.out / "manifest.json"
        if fresh:
            for p in list(self.parts.glob("*.parquet")) + list(self.series.glob("*.parquet")):
                p.unlink()
            for name in ("results.parquet", "results.csv"):
                (self.out / name).unlink(missing_ok=True)
        elif path.is_file():
            old = json.loads(path.read_text())
            if old.get("fmu_sha256") != manifest["fmu_sha256"] and self.has_results():
                raise StoreError(
                    f"{self.out} holds results of another FMU (guid {old.get('fmu_guid')}, "
                    f"now {manifest['fmu_guid']}): use another --out, or --fresh to discard them")
        tmp = path.with_suffix(".json.tmp")
        tmp.write_text(json.dumps(manifest, indent=1, default=str))
        os.replace(tmp, path)

    def has_results(self):
        return (self.out / "results.parquet").is_file() or any(self.parts.glob("*.parquet"))

    # ---- writing ---------------------------------------------------------------------------
    def append(self, rows):
        """Writes finished rows as one new part file (atomically); returns its path."""
        if not rows:
            return None
        self.parts.mkdir(parents=True, exist_ok=True)
        plain = []
        for r in rows:
            r = dict(r)
            series = r.pop("_series", None)
            if series is not None:
                self.write_series(r["case_id"], series)
            r["session"] = self.session
            plain.append(r)
        self._seq += 1
        path = self.parts / f"part-{self.session}-{self._seq:06d}.parquet"
        tmp = path.with_name("." + path.name + ".tmp")
        pq.write_table(pa.Table.from_pylist(plain), tmp)
        os.replace(tmp, path)
        return path

    def write_series(self, case_id, series):
        self.series.mkdir(parents=True, exist_ok=True)
        path = self.series / f"{case_id}.parquet"
        tmp = path.with_name("." + path.name + ".tmp")
        pq.write_table(pa.table({k: pa.array(v) for k, v in series.items()}), tmp)
        os.replace(tmp, path)

    # ---- reading ---------------------------------------------------------------------------
    def _tables(self):
        files = []
        if (self.out / "results.parquet").is_file():
            files.append(self.out / "results.parquet")
        files += sorted(self.parts.glob("part-*.parquet"), key=lambda p: p.name)
        good, tables = [], []
        for f in files:
            try:
                tables.append(pq.read_table(f))
                good.append(f)
            except (OSError, pa.ArrowException) as e:
                # only a crash of the machine itself (not of the study) can leave a part
                # unreadable: its cases are simply run again
                warnings.warn(f"{f}: unreadable ({e}); its cases will be run again")
        return good, tables

    def rows(self):
        """Every stored row, one per case id (its latest), as a list of dicts."""
        _, tables = self._tables()
        latest = {}
        for t in tables:
            for r in t.to_pylist():
                latest[r["case_id"]] = r
        return list(latest.values())

    def done(self):
        """Case ids that need no rerun."""
        return {r["case_id"] for r in self.rows() if r["status"] in FINAL}

    def compact(self, order=None):
        """Rewrites results.parquet (and results.csv) from everything stored, in the order of
        the case ids `order` (others after), then removes the parts it includes."""
        files, _ = self._tables()
        rows = self.rows()
        if not rows:
            return None
        pos = {cid: i for i, cid in enumerate(order or [])}
        rows.sort(key=lambda r: (pos.get(r["case_id"], len(pos)), r.get("case_index", 0)))
        table = pa.Table.from_pylist(rows)
        path = self.out / "results.parquet"
        tmp = self.out / ".results.parquet.tmp"
        pq.write_table(table, tmp)
        os.replace(tmp, path)
        csv_tmp = self.out / ".results.csv.tmp"
        pacsv.write_csv(table, csv_tmp)
        os.replace(csv_tmp, self.out / "results.csv")
        for f in files:
            if f.parent == self.parts:
                f.unlink()
        return path


def read(out):
    """The results of an output folder as a pyarrow Table (compacted rows and parts)."""
    rows = Store(out).rows()
    return pa.Table.from_pylist(rows) if rows else None
