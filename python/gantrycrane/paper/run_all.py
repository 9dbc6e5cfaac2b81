"""Regenerates every figure of the paper study: python -m gantrycrane.paper.run_all FMU [OUT_DIR]
(default OUT_DIR: out/study). Prints one line per run with its wall time, writes
<OUT_DIR>/<figure>.csv, <OUT_DIR>/<figure>.png and <OUT_DIR>/summary.json (the report's numbers).
`--reduced` runs the short versions the tests use."""

import argparse
import importlib
import json
import pathlib
import time

import numpy as np

from . import FIGURES
from .common import Crane


def _plain(x):
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, (np.floating, np.integer, np.bool_)):
        return x.item()
    return x


def publish(src, dst):
    """A 256-colour copy of a figure (the line plots lose nothing visible; about a third of
    the size), for the report in docs/."""
    from PIL import Image

    dst.parent.mkdir(parents=True, exist_ok=True)
    with Image.open(src) as im:
        im.convert("RGB").quantize(colors=256, method=Image.Quantize.MEDIANCUT).save(dst, optimize=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("fmu")
    ap.add_argument("out", nargs="?", default="out/study")
    ap.add_argument("--reduced", action="store_true", help="short runs (as in the tests)")
    ap.add_argument("--publish", default=None, metavar="DIR",
                    help="also write compact (256-colour) copies of the PNGs to DIR (docs/figures)")
    ap.add_argument("--only", nargs="*", default=None, help="figure modules to run")
    args = ap.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    crane = Crane(args.fmu)
    began = time.monotonic()
    summary = {}
    names = args.only or FIGURES
    for i, name in enumerate(names, 1):
        print(f"[{i}/{len(names)}] {name}", flush=True)
        t0 = time.monotonic()
        module = importlib.import_module(f"{__package__}.{name}")
        summary[name] = module.run(crane, out, reduced=args.reduced)
        print(f"  -> {out / (name + '.png')} ({time.monotonic() - t0:.1f} s)", flush=True)
        if args.publish and not args.reduced:
            publish(out / f"{name}.png", pathlib.Path(args.publish) / f"{name}.png")
    path = out / "summary.json"
    old = json.loads(path.read_text()) if path.exists() and args.only else {}
    old.update(_plain(summary))
    path.write_text(json.dumps(old, indent=1))
    print(f"{crane.runs} runs, {crane.total_wall:.1f} s in the FMU runs, {time.monotonic() - began:.1f} s in all")
    print(f"figures and CSVs in {out.resolve()}; numbers in {path.resolve()}")


if __name__ == "__main__":
    main()
