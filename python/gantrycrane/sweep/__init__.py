"""Parametric studies of GantryCrane.fmu on Dask (docs/sweeps.md).

One concept per module:

- `studyfile`: reads and validates a study file (TOML or YAML) into a `Study`;
- `cases`: the cases a study asks for (full grid, or a Latin-hypercube sample with a seed) and
  their stable ids;
- `runner`: simulates one case through the packaged FMU with the package's FMU runner,
  `gantrycrane.fmu` (one extraction per process, reused);
- `summaries`: the physical summaries of a run (peak |z_C|, peak swing, residual swing, ...);
- `store`: the result table, written incrementally as Parquet part files, read back to resume;
- `driver`: runs the missing cases serially or on a Dask cluster (local or by address), with
  limited retries and a progress bar;
- `plots`: response surfaces, tornado charts, linear vs nonlinear scatter;
- `bench`: cases per second serial vs a local cluster, and the scheduler's overhead per case;
- `cli`: the command line (`scripts/sweep STUDY.toml ...`).
"""
