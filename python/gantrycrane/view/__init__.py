"""See the crane move: a recorded run of GantryCrane.fmu as a ParaView time series
(`series`: crane.pvd and its .vtu pieces), a video and a still (`render`: crane.mp4 or
crane.gif, crane.png, drawn with matplotlib). `scene` turns the recorded outputs (an FMU run,
or a CSV / Parquet file of them) into the geometry both draw. `python -m gantrycrane.view
--help` (scripts/animate) runs it; docs/view.md describes the files."""
