"""The Python tools of GantryCrane.fmu (pip install -e . at the repository root; scripts/python-env
does it):

- `fmu`: the one FMU runner (extraction once, typed sets, a recording logger, the fixed-grid loop);
- `paper`: the paper's figures (docs/report.md; scripts/study);
- `sweep`: parametric studies on Dask and their study files, sweep/studies/*.toml (docs/sweeps.md;
  scripts/sweep);
- `cosim.drive`: the crane drive-system co-simulation with CraneDriveController.fmu
  (docs/drive-system.md; scripts/drive-system);
- `default`: the FMU's default experiment to CSV and PNG (scripts/run-default).
"""
