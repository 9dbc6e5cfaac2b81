"""The command line (python -m gantrycrane.view, scripts/animate): runs a scenario with the
FMU (default: its default experiment) or reads a recording (--from), then writes
OUT/crane.pvd with its pieces, OUT/crane.mp4 (or .gif) and OUT/crane.png."""

import argparse
import pathlib
import time

from . import render, scene, series

INTERVAL = 0.05  # [s] between the series' pieces and the video's frames, by default


def parse_set(items):
    """{name: "value"} of NAME=VALUE items (typed by the FMU's model description when set)."""
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name:
            raise SystemExit(f"--set {item!r}: expected NAME=VALUE")
        out[name.strip()] = value.strip()
    return out


def load(args, params):
    """The Scene of the command line: a run of the FMU, or the recording --from FILE."""
    if args.from_file:
        rec = scene.read_recording(args.from_file)
        if args.stop is not None:
            keep = rec["time"] <= args.stop + 1e-12
            rec = {n: v[keep] for n, v in rec.items()}
        view = scene.from_series(rec, {n: float(v) for n, v in params.items()
                                       if n in scene.DEFAULTS})
        if view.trolley_s.max() > view.L + 1e-9:
            print(f"  warning: the trolley goes to s = {view.trolley_s.max():g} m, past the span "
                  f"frame.L = {view.L:g} m: give the run's --set frame.L=... (the drive "
                  "systems': 14)")
        if not view.deformed:
            print(f"  {args.from_file}: no frame.u*[k] columns, the frame is drawn undeformed")
        return view
    if not args.fmu:
        raise SystemExit("give --fmu FMU (scripts/animate builds it) or --from FILE")
    from ..fmu import Model

    view, _ = scene.simulate(Model.open(args.fmu), params, args.stop, args.step)
    return view


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m gantrycrane.view", description=__doc__)
    ap.add_argument("--fmu", help="GantryCrane.fmu to run (scripts/animate builds and passes it)")
    ap.add_argument("--from", dest="from_file", metavar="FILE",
                    help="draw this recording (CSV or Parquet, the FMU's output names as "
                         "columns) instead of running the FMU")
    ap.add_argument("--out", default="out/view", help="output folder (default: out/view)")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="an FMU parameter (repeatable); with --from only frame.L and frame.H "
                         "are used")
    ap.add_argument("--stop", type=float, help="stop time [s] (default: the default experiment's)")
    ap.add_argument("--step", type=float, help="communication step [s] of the run (default: "
                                               "the default experiment's, 0.01)")
    ap.add_argument("--interval", type=float, default=INTERVAL,
                    help=f"time between written pieces and video frames [s] (default {INTERVAL}; "
                         "0 writes every recorded time)")
    ap.add_argument("--scale", type=float,
                    help="deflection exaggeration in the video and still (default: the largest "
                         "deflection shown as 5 %% of the span)")
    ap.add_argument("--fps", type=float, help="video frames per second (default: 1/interval, "
                                              "real time)")
    ap.add_argument("--no-series", action="store_true", help="skip the ParaView series")
    ap.add_argument("--no-video", action="store_true", help="skip the video")
    args = ap.parse_args(argv)

    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    began = time.perf_counter()
    view = load(args, parse_set(args.set))
    print(f"  recording: {len(view)} times to t = {view.t[-1]:g} s "
          f"({time.perf_counter() - began:.1f} s)")
    idx = view.every(args.interval or None)
    scale = args.scale or render.default_scale(view)
    fps = args.fps or (1.0 / (view.t[idx[1]] - view.t[idx[0]]) if len(idx) > 1 else 1.0)
    if not args.no_series:
        began = time.perf_counter()
        pvd = series.write(view, out, idx)
        print(f"  {pvd}: {len(idx)} pieces ({time.perf_counter() - began:.1f} s)")
    if not args.no_video:
        began = time.perf_counter()
        movie = render.video(view, out / "crane.mp4", scale, idx, fps)
        print(f"  {movie}: {len(idx)} frames at {fps:g} fps, deflection x {scale:g} "
              f"({time.perf_counter() - began:.1f} s)")
    png = render.still(view, out / "crane.png", scale)
    i = view.largest()
    what = f"the largest deflection, x {scale:g}" if view.deformed else "the largest swing"
    print(f"  {png}: t = {view.t[i]:g} s, {what}")
