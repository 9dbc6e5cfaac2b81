"""Plots of a study's table, to read at a glance (matplotlib, Agg backend), in <out>/plots/:

- `heatmap-<summary>.png`: the summary over the first two varied factors (a response surface on
  a grid: one cell per pair of values, annotated; over a Latin hypercube: the sample points
  coloured by value), one panel per combination of the other factors (their mean where those
  combinations are too many);
- `tornado.png`: for each summary, how far each factor moves it: the mean of the summary over
  the cases at each of the factor's values (quartile bins of a continuous factor), as a bar from
  the lowest to the highest of these means, in percent of the mean of all cases (the bar's ends
  name the values); widest bar on top;
- `linear-vs-nonlinear.png` (when payload.model is varied): each summary of the linear payload
  model against the nonlinear one, case by case (all other factors equal), with the 1:1 line.

Only cases with status "ok" are plotted.
"""

import itertools
import json
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import store, summaries  # noqa: E402

MAX_FACETS = 8
MODEL = "payload.model"
MODEL_NAMES = {0: "nonlinear", 1: "linear"}


def _label(summary):
    unit = summaries.UNITS.get(summary)
    return f"{summary} [{unit}]" if unit else summary


def _fmt(v):
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)


def _factor_label(name, v):
    if name == MODEL and v in MODEL_NAMES:
        return MODEL_NAMES[v]
    return _fmt(v)


def _is_numeric(values):
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


def _mean(xs):
    xs = [x for x in xs if x is not None and not (isinstance(x, float) and math.isnan(x))]
    return float(np.mean(xs)) if xs else math.nan


def load(out):
    out = pathlib.Path(out)
    manifest = json.loads((out / "manifest.json").read_text())
    table = store.read(out)
    rows = [r for r in (table.to_pylist() if table is not None else []) if r["status"] == "ok"]
    return manifest, rows


def _levels(manifest, rows, name):
    f = next(f for f in manifest["factors"] if f["name"] == name)
    if f["kind"] == "range":
        return None
    present = {r[name] for r in rows}
    return [v for v in f["labels"] if v in present]


def heatmaps(out, manifest, rows, plots):
    factors = [f["name"] for f in manifest["factors"] if len({r[f["name"]] for r in rows}) > 1]
    axes = [f for f in factors if f != MODEL][:2]
    if len(axes) < 2:
        axes = factors[:2]
    if len(axes) < 2:
        return []
    x, y = axes
    others = [f for f in factors if f not in axes]
    combos = list(itertools.product(*[_levels(manifest, rows, o) or [None] for o in others]))
    if len(combos) > MAX_FACETS or any(_levels(manifest, rows, o) is None for o in others):
        combos, others = [()], []
    made = []
    for s in manifest["summaries"]:
        ncol = min(len(combos), 4)
        nrow = math.ceil(len(combos) / ncol)
        fig, axs = plt.subplots(nrow, ncol, figsize=(3.6 * ncol + 1.2, 3.2 * nrow + 0.4),
                                squeeze=False, layout="constrained")
        values = [r[s] for r in rows if r[s] is not None and math.isfinite(r[s])]
        if not values:
            plt.close(fig)
            continue
        vmin, vmax = min(values), max(values)
        for ax, combo in zip(axs.flat, combos):
            sub = [r for r in rows if all(r[o] == c for o, c in zip(others, combo))]
            title = ", ".join(_factor_label(o, c) for o, c in zip(others, combo))
            xl, yl = _levels(manifest, rows, x), _levels(manifest, rows, y)
            if xl is None or yl is None:
                sc = ax.scatter([r[x] for r in sub], [r[y] for r in sub], c=[r[s] for r in sub],
                                vmin=vmin, vmax=vmax, cmap="viridis", s=40)
                ax.set_xlabel(x)
                ax.set_ylabel(y)
            else:
                grid = np.full((len(yl), len(xl)), math.nan)
                for i, yv in enumerate(yl):
                    for j, xv in enumerate(xl):
                        grid[i, j] = _mean([r[s] for r in sub if r[x] == xv and r[y] == yv])
                sc = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis", vmin=vmin,
                               vmax=vmax)
                ax.set_xticks(range(len(xl)), [_factor_label(x, v) for v in xl])
                ax.set_yticks(range(len(yl)), [_factor_label(y, v) for v in yl])
                ax.set_xlabel(x)
                if ax in axs[:, 0]:
                    ax.set_ylabel(y)
                mid = 0.5 * (vmin + vmax)
                for i in range(len(yl)):
                    for j in range(len(xl)):
                        if math.isfinite(grid[i, j]):
                            ax.text(j, i, f"{grid[i, j]:.4g}", ha="center", va="center",
                                    fontsize=8, color="white" if grid[i, j] < mid else "black")
            if not title and len(factors) > 2:
                title = ("each sample point (the other factors vary)" if xl is None or yl is None
                         else "mean over the other factors")
            ax.set_title(title, fontsize=9)
        for ax in list(axs.flat)[len(combos):]:
            ax.axis("off")
        fig.colorbar(sc, ax=axs.ravel().tolist(), label=_label(s), shrink=0.9)
        panels = f" (panels: {', '.join(others)})" if others else ""
        fig.suptitle(f"{manifest['study']}: {s}{panels}", fontsize=10)
        path = plots / f"heatmap-{s.replace(':', '_')}.png"
        fig.savefig(path, dpi=90)
        plt.close(fig)
        made.append(path)
    return made


def effects(manifest, rows, summary):
    """For each factor: (name, [(label, mean of the summary at that value)], mean of all)."""
    allv = _mean([r[summary] for r in rows])
    out = []
    for f in manifest["factors"]:
        name = f["name"]
        levels = _levels(manifest, rows, name)
        if levels is None:  # continuous: quartile bins
            xs = np.array([r[name] for r in rows], float)
            edges = np.quantile(xs, [0, 0.25, 0.5, 0.75, 1.0])
            groups = []
            for a, b in zip(edges[:-1], edges[1:]):
                sel = [r[summary] for r in rows if a <= r[name] <= b]
                groups.append((f"{a:.3g}-{b:.3g}", _mean(sel)))
        else:
            groups = [(_factor_label(name, v), _mean([r[summary] for r in rows if r[name] == v]))
                      for v in levels]
        groups = [g for g in groups if math.isfinite(g[1])]
        if len(groups) > 1:
            out.append((name, groups, allv))
    return out


def tornado(out, manifest, rows, plots):
    sums = manifest["summaries"]
    if not rows or not manifest["factors"]:
        return []
    ncol = 2 if len(sums) > 1 else 1
    nrow = math.ceil(len(sums) / ncol)
    fig, axs = plt.subplots(nrow, ncol, figsize=(6.4 * ncol, 0.5 + 0.55 * nrow *
                                                 max(len(manifest["factors"]), 2)),
                            squeeze=False)
    for ax, s in zip(axs.flat, sums):
        eff = effects(manifest, rows, s)
        eff.sort(key=lambda e: max(m for _, m in e[1]) - min(m for _, m in e[1]))
        ends = []
        for i, (name, groups, allv) in enumerate(eff):
            scale = 100.0 / abs(allv) if allv else 1.0
            lo = min(groups, key=lambda g: g[1])
            hi = max(groups, key=lambda g: g[1])
            a, b = (lo[1] - allv) * scale, (hi[1] - allv) * scale
            ends += [a, b]
            ax.barh(i, b - a, left=a, color="C0" if name != MODEL else "C3", height=0.6)
            ax.text(a, i, f"{lo[0]} ", ha="right", va="center", fontsize=7)
            ax.text(b, i, f" {hi[0]}", ha="left", va="center", fontsize=7)
        if eff:
            ax.axvline(0.0, color="k", lw=0.8)
            ax.set_yticks(range(len(eff)), [e[0] for e in eff])
            lo_x, hi_x = min(ends + [0.0]), max(ends + [0.0])
            pad = 0.3 * max(hi_x - lo_x, 1e-9)
            ax.set_xlim(lo_x - pad, hi_x + pad)
            ax.set_ylim(-0.6, len(eff) - 0.4)
            allv = eff[0][2]
        else:
            allv = math.nan
        unit = summaries.UNITS.get(s, "")
        ax.set_xlabel(f"change of the mean from {allv:.4g} {unit} [%]", fontsize=8)
        ax.grid(True, axis="x", alpha=0.4)
        ax.set_title(s, fontsize=10)
    for ax in list(axs.flat)[len(sums):]:
        ax.axis("off")
    fig.suptitle(f"{manifest['study']}: sensitivity: the mean of each summary at each factor's "
                 f"lowest- and highest-giving value, against the mean of all cases")
    fig.tight_layout()
    path = plots / "tornado.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return [path]


def model_pairs(manifest, rows):
    """[(nonlinear row, linear row)] of cases equal in every factor but payload.model."""
    others = [f["name"] for f in manifest["factors"] if f["name"] != MODEL]
    by = {}
    for r in rows:
        by.setdefault(tuple(r[o] for o in others), {})[r[MODEL]] = r
    return [(d[0], d[1]) for d in by.values() if 0 in d and 1 in d]


def linear_vs_nonlinear(out, manifest, rows, plots):
    if MODEL not in [f["name"] for f in manifest["factors"]]:
        return []
    pairs = model_pairs(manifest, rows)
    if not pairs:
        return []
    others = [f["name"] for f in manifest["factors"] if f["name"] != MODEL]
    colour_by = others[0] if others else None
    levels = _levels(manifest, rows, colour_by) if colour_by else None
    sums = manifest["summaries"]
    ncol = min(len(sums), 3)
    nrow = math.ceil(len(sums) / ncol)
    fig, axs = plt.subplots(nrow, ncol, figsize=(4.0 * ncol, 3.6 * nrow), squeeze=False)
    for ax, s in zip(axs.flat, sums):
        pts = [(a[s], b[s], a.get(colour_by)) for a, b in pairs
               if math.isfinite(a[s]) and math.isfinite(b[s])]
        if not pts:
            ax.axis("off")
            continue
        for k, lv in enumerate(levels or [None]):
            sel = [(p, q) for p, q, c in pts if levels is None or c == lv]
            if sel:
                ax.scatter(*zip(*sel), s=22, color=f"C{k}",
                           label=_factor_label(colour_by, lv) if levels else None)
        lo = min(min(p, q) for p, q, _ in pts)
        hi = max(max(p, q) for p, q, _ in pts)
        ax.plot([lo, hi], [lo, hi], "k--", lw=0.8)
        rel = max(abs(q - p) / max(abs(p), 1e-300) for p, q, _ in pts)
        ax.set_title(f"{s}: max |lin - nl| / |nl| = {rel:.2%}", fontsize=9)
        ax.set_xlabel(f"nonlinear {_label(s)}", fontsize=8)
        ax.set_ylabel(f"linear {_label(s)}", fontsize=8)
        ax.grid(True, alpha=0.4)
        if levels:
            ax.legend(fontsize=7, title=colour_by, title_fontsize=7)
    for ax in list(axs.flat)[len(sums):]:
        ax.axis("off")
    fig.suptitle(f"{manifest['study']}: linear vs nonlinear payload model, case by case")
    fig.tight_layout()
    path = plots / "linear-vs-nonlinear.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return [path]


def plot_all(out):
    out = pathlib.Path(out)
    manifest, rows = load(out)
    if not rows:
        return []
    plots = out / "plots"
    plots.mkdir(parents=True, exist_ok=True)
    made = []
    made += heatmaps(out, manifest, rows, plots)
    made += tornado(out, manifest, rows, plots)
    made += linear_vs_nonlinear(out, manifest, rows, plots)
    return made
