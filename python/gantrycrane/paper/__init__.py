"""The paper's study (docs/specification.md §9), reproduced through the packaged FMU (gantrycrane.fmu, on fmpy).

One module per paper figure (fig08 ... fig18, plus `threshold`, the amplitude sweep behind the
6 degree finding, and `damping3d`, the Rayleigh-damping consequence in 3D). Each module has
`run(crane, out_dir, reduced=False) -> dict` which simulates its runs, writes
`<out_dir>/<name>.csv` and `<out_dir>/<name>.png`, and returns the key numbers of the report.
`python -m gantrycrane.paper.run_all FMU [OUT_DIR]` regenerates everything.
"""

FIGURES = ["fig08", "fig09", "fig12", "fig13_14", "fig15", "threshold", "fig16", "fig17",
           "fig18", "damping3d"]
