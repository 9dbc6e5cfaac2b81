#!/usr/bin/env python3
"""Runs the drive system for docs/drive-system.md: the 12 m move unshaped, ZV- and
ZVD-shaped, and with a binding force limit, in libcosim (the OSP system structure); the same
system stepped by the fmpy master (Jacobi and Gauss-Seidel, two communication steps) for the
agreement. Writes CSVs and summary.json to OUT, figures to FIGURES, prints the numbers.

    python systems/drive/report.py [--fmu-dir DIR] [--out out/drive] [--figures docs/figures]
"""

import argparse
import json
import math
import pathlib
import subprocess
import sys
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import system  # noqa: E402

SHAPERS = {0: "unshaped", 1: "ZV", 2: "ZVD"}
LIMIT = 150.0  # N: half of what (m_T + m_P) amax needs


def libcosim(out, name, args):
    """One libcosim run in a subprocess (libcosimpy ends the process on an FMU error)."""
    csv = out / f"{name}.csv"
    started = time.perf_counter()
    subprocess.run([sys.executable, str(HERE / "run_libcosim.py"), "--csv", str(csv), *args],
                   check=True, stdout=subprocess.DEVNULL)
    print(f"  libcosim {name}: {time.perf_counter() - started:.1f} s")
    return load(csv)


def load(csv):
    data = np.genfromtxt(csv, delimiter=",", names=True, deletechars="")
    return {n: data[n] for n in data.dtype.names}


def max_diff(a, b, key):
    return float(np.nanmax(np.abs(a[key][1:] - b[key][1:])))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fmu-dir")
    ap.add_argument("--out", default="out/drive")
    ap.add_argument("--figures", default="docs/figures")
    args = ap.parse_args()
    out, figures = pathlib.Path(args.out), pathlib.Path(args.figures)
    out.mkdir(parents=True, exist_ok=True)
    figures.mkdir(parents=True, exist_ok=True)
    extra = ["--fmu-dir", args.fmu_dir] if args.fmu_dir else []

    runs, summary = {}, {}
    for code, name in SHAPERS.items():
        runs[name] = libcosim(out, f"libcosim-{name}", ["--shaper", str(code), *extra])
        summary[name] = system.metrics(runs[name])
    runs["limited"] = libcosim(out, "libcosim-limited",
                               ["--shaper", "0", "--set", f"drives.trolley.forceMax={LIMIT}", *extra])
    summary["limited"] = system.metrics(runs["limited"])
    summary["limited"].update(force_limit_check(runs["limited"]))

    # Agreement: the fmpy master with libcosim's algorithm (Jacobi) and time points, and the
    # coupling error (Jacobi against Gauss-Seidel) at two communication steps.
    ov = {("drives", "shaper.type"): ("Integer", 1)}
    agreement = {}
    for h in (0.01, 0.005):
        cosim = runs["ZV"] if h == 0.01 else libcosim(out, "libcosim-ZV-h0.005", ["--shaper", "1", "--step", str(h), *extra])
        jacobi = system.run_fmpy(step=h, overrides=ov, fmu_dir=args.fmu_dir)
        gs = system.run_fmpy(step=h, overrides=ov, fmu_dir=args.fmu_dir, algorithm="gauss-seidel")
        system.write_csv(gs, out / f"fmpy-gauss-seidel-ZV-h{h}.csv")
        agreement[str(h)] = {
            "libcosim_vs_fmpy_jacobi": {k: max_diff(cosim, jacobi, k) for k in ("crane.trolley.s", "crane.payload.thetaX", "crane.drive.trolleyForce")},
            "jacobi_vs_gauss_seidel": {k: max_diff(cosim, gs, k) for k in ("crane.trolley.s", "crane.payload.thetaX", "crane.drive.trolleyForce")},
        }
    summary["agreement"] = agreement
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    plot(runs, figures, summary)
    print_numbers(summary)


def force_limit_check(run):
    """While the limit binds: the crane's trolley force against the limit, and the system's
    acceleration (trolley and payload momentum rate over their mass) against limit / mass."""
    t = run["time"]
    limited = run["drives.trolley.limited"] > 0
    idx = np.nonzero(limited)[0]
    first = np.split(idx, np.nonzero(np.diff(idx) > 1)[0] + 1)[0]
    a, b = first[0] + 10, first[-1]  # skip the drive lag's 0.1 s rise
    m_t, m_p = 200.0, 400.0
    v_p = np.gradient(run["crane.payload.x"], t)
    momentum = m_t * run["crane.trolley.v"] + m_p * v_p
    slope = float(np.polyfit(t[a:b], momentum[a:b], 1)[0])
    v = run["crane.trolley.v"]
    return {
        "limited_from": float(t[a]), "limited_to": float(t[b]),
        "crane_force_mean_N": float(np.mean(run["crane.drive.trolleyForce"][a:b])),
        "crane_force_max_dev_N": float(np.max(np.abs(run["crane.drive.trolleyForce"][a:b] - LIMIT))),
        "momentum_rate_N": slope,
        "system_acceleration": slope / (m_t + m_p),
        "trolley_mean_acceleration": float((v[b] - v[a]) / (t[b] - t[a])),
        "limit_over_mass": LIMIT / (m_t + m_p),
    }


def print_numbers(s):
    print("\n12 m trolley move, 400 kg payload on 5 m, 200 kg trolley, vmax 1 m/s, amax 0.5 m/s2 (libcosim, h = 0.01 s)")
    print(f"{'':10} {'residual swing':>16} {'peak swing':>12} {'peak drive F':>13} {'reference':>10} {'settled':>9}")
    for name in ("unshaped", "ZV", "ZVD", "limited"):
        m = s[name]
        settled = "never" if math.isinf(m["settled_time"]) else f"{m['settled_time']:.2f} s"
        print(f"{name:10} {math.degrees(m['residual_swing_rad']):13.3f} deg {math.degrees(m['peak_swing_rad']):8.2f} deg "
              f"{m['peak_drive_force_N']:11.1f} N {m['reference_time']:8.2f} s {settled:>9}")
    u = s["unshaped"]["residual_swing_rad"]
    print(f"residual swing ratio: unshaped / ZV = {u / s['ZV']['residual_swing_rad']:.1f}, "
          f"unshaped / ZVD = {u / s['ZVD']['residual_swing_rad']:.1f}")
    lim = s["limited"]
    print(f"force limit {LIMIT:.0f} N binding {lim['limited_from']:.2f}-{lim['limited_to']:.2f} s: crane trolley force "
          f"mean {lim['crane_force_mean_N']:.1f} N (max deviation {lim['crane_force_max_dev_N']:.1f} N); "
          f"momentum rate {lim['momentum_rate_N']:.1f} N -> system acceleration {lim['system_acceleration']:.3f} m/s2 "
          f"(limit / mass {lim['limit_over_mass']:.3f}; profile 0.5)")
    for h, d in s["agreement"].items():
        j, g = d["libcosim_vs_fmpy_jacobi"], d["jacobi_vs_gauss_seidel"]
        print(f"h = {h} s: libcosim - fmpy Jacobi max |ds| {j['crane.trolley.s']:.1e} m, |dtheta| {j['crane.payload.thetaX']:.1e} rad; "
              f"Jacobi - Gauss-Seidel |ds| {g['crane.trolley.s']:.2e} m, |dtheta| {g['crane.payload.thetaX']:.2e} rad, "
              f"|dF| {g['crane.drive.trolleyForce']:.2f} N")


def plot(runs, figures, summary):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colors = {"unshaped": "tab:red", "ZV": "tab:blue", "ZVD": "tab:green", "limited": "tab:purple"}
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for name in ("unshaped", "ZV", "ZVD"):
        r = runs[name]
        ax1.plot(r["time"], r["crane.trolley.s"], color=colors[name], label=name)
        ax2.plot(r["time"], r["crane.trolley.v"], color=colors[name], label=f"{name}: trolley.v")
        ax2.plot(r["time"], r["drives.trolley.vReference"], color=colors[name], ls="--", lw=0.8)
    ax1.set_ylabel("trolley position s [m]")
    ax2.set_ylabel("trolley speed [m/s]")
    ax2.set_xlabel("time [s]")
    ax1.legend()
    ax2.legend(fontsize=8)
    ax1.set_title("12 m trolley move: position and speed (dashed: shaped reference)")
    fig.tight_layout()
    fig.savefig(figures / "drive-trolley.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4))
    for name in ("unshaped", "ZV", "ZVD"):
        r = runs[name]
        res = math.degrees(summary[name]["residual_swing_rad"])
        ax.plot(r["time"], np.degrees(r["crane.payload.thetaX"]), color=colors[name], label=f"{name} (residual {res:.2f}°)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("swing angle θX [deg]")
    ax.set_title("Payload swing with and without input shaping")
    ax.legend()
    fig.tight_layout()
    fig.savefig(figures / "drive-swing.png", dpi=110)
    plt.close(fig)

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for name in ("unshaped", "ZV", "ZVD"):
        r = runs[name]
        ax1.plot(r["time"], r["crane.drive.trolleyForce"], color=colors[name], label=f"{name}: crane drive.trolleyForce")
        ax1.plot(r["time"], r["drives.trolley.driveForce"], color=colors[name], ls="--", lw=0.8)
    ax1.set_ylabel("trolley drive force [N]")
    ax1.legend(fontsize=8)
    ax1.set_title("Drive force (solid: crane's output, dashed: drive's force)")
    r = runs["limited"]
    ax2.plot(r["time"], r["crane.drive.trolleyForce"], color=colors["limited"], label="crane drive.trolleyForce")
    ax2.plot(r["time"], r["drives.trolley.forceDemand"], color="gray", lw=0.8, label="speed controller's demand")
    ax2.axhline(LIMIT, color="k", ls=":", lw=0.8, label=f"force limit ±{LIMIT:.0f} N")
    ax2.axhline(-LIMIT, color="k", ls=":", lw=0.8)
    ax2.set_ylim(-3 * LIMIT, 3 * LIMIT)
    ax2.set_ylabel("force [N]")
    ax2.set_xlabel("time [s]")
    ax2.legend(fontsize=8)
    ax2.set_title("Unshaped move with a binding force limit")
    fig.tight_layout()
    fig.savefig(figures / "drive-force.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 3.5))
    for name in ("unshaped", "ZV", "ZVD"):
        r = runs[name]
        ax.plot(r["time"], 1e3 * r["crane.midspan.z"], color=colors[name], label=name)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("mid-span deflection z_C [mm]")
    ax.set_title("Top beam mid-span deflection")
    ax.legend()
    fig.tight_layout()
    fig.savefig(figures / "drive-deflection.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
