#!/usr/bin/env python3
"""Runs the drive system for docs/drive-system.md: the 12 m move unshaped, ZV- and
ZVD-shaped, and with a binding force limit, in libcosim (the OSP system structure); the same
system stepped by the fmpy master (Jacobi and Gauss-Seidel, two communication steps) for the
agreement; the combined move (the 12 m trolley move while the hoist lowers the payload by
2 m) unshaped, ZV and ZVD with the shaper following the cable length and with it fixed at the
initial length; a 2 m hoisting move with and without a binding hoist force limit. Writes CSVs
and summary.json to OUT, figures to FIGURES, prints the numbers.

    python -m gantrycrane.cosim.drive.report [--fmu-dir DIR] [--out out/drive] [--figures docs/figures]
"""

import argparse
import json
import math
import pathlib
import subprocess
import sys
import time

import numpy as np

from . import system

SHAPERS = {0: "unshaped", 1: "ZV", 2: "ZVD"}
LIMIT = 150.0  # N: half of what (m_T + m_P) amax needs
# The combined move: lowering 2 m (5 -> 7 m) at 0.2 m/s, 0.2 m/s^2 from t = 1 s (the file's
# hoist.vmax, amax, tStart) while the trolley moves 12 m; 40 s so that at least 1.7 swing
# periods (5.3 s at 7 m) follow the ZVD move.
COMBINED = ["--set", "drives.hoist.distance=2", "--stop", "40"]
M_PAYLOAD, G = 400.0, 9.81
# Hoisting up 2 m at 0.5 m/s^2 with the trolley still: m_P (g + 0.5) = 4124 N needed, the
# limit leaves 100 N above the weight: (limit - m_P g) / m_P = 0.25 m/s^2 upwards.
HOIST_LIMIT = M_PAYLOAD * G + 100.0
HOISTING = ["--shaper", "0", "--set", "drives.trolley.distance=0", "--set", "drives.hoist.distance=-2",
            "--set", "drives.hoist.vmax=0.5", "--set", "drives.hoist.amax=0.5", "--stop", "15"]


def libcosim(out, name, args):
    """One libcosim run in a subprocess (libcosimpy ends the process on an FMU error)."""
    csv = out / f"{name}.csv"
    started = time.perf_counter()
    subprocess.run([sys.executable, "-m", "gantrycrane.cosim.drive.run_libcosim", "--csv", str(csv), *args],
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

    # The combined trolley and lowering move; the shaper following the cable length
    # (shaper.tracking = 1, the default) and fixed at the initial 5 m (0).
    for code, name in SHAPERS.items():
        for tracking in ((1, 0) if code else (1,)):
            key = f"combined-{name}" + ("" if tracking else "-fixed")
            runs[key] = libcosim(out, f"libcosim-{key}", ["--shaper", str(code), *COMBINED,
                                 "--set", f"drives.shaper.tracking={tracking}", *extra])
            summary[key] = system.metrics(runs[key])
    runs["hoisting"] = libcosim(out, "libcosim-hoisting", [*HOISTING, *extra])
    summary["hoisting"] = system.metrics(runs["hoisting"])
    summary["hoisting"].update(hoist_acceleration(runs["hoisting"], 1.2, 1.9))
    runs["hoist-limited"] = libcosim(out, "libcosim-hoist-limited",
                                     [*HOISTING, "--set", f"drives.hoist.forceMax={HOIST_LIMIT}", *extra])
    summary["hoist-limited"] = system.metrics(runs["hoist-limited"])
    summary["hoist-limited"].update(hoist_limit_check(runs["hoist-limited"]))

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


def hoist_acceleration(run, t0, t1):
    """The cable's mean acceleration over [t0, t1] (slope of the crane's hoist.rate)."""
    t = run["time"]
    w = (t >= t0) & (t <= t1)
    return {"hoist_acceleration": float(np.polyfit(t[w], run["crane.hoist.rate"][w], 1)[0]),
            "hoist_acceleration_window": [t0, t1]}


def hoist_limit_check(run):
    """While the hoist's limit binds (first stretch, past the lag's rise): the crane's hoist
    drive force (the cable tension) against the limit, the cable's acceleration against
    (m_P g - limit) / m_P."""
    t = run["time"]
    idx = np.nonzero(run["drives.hoist.limited"] > 0)[0]
    first = np.split(idx, np.nonzero(np.diff(idx) > 1)[0] + 1)[0]
    a, b = first[0] + 10, first[-1]
    force = run["crane.drive.hoistForce"][a:b]
    out = {
        "limited_from": float(t[a]), "limited_to": float(t[b]),
        "crane_hoist_force_mean_N": float(force.mean()),
        "crane_hoist_force_max_dev_N": float(np.max(np.abs(force - HOIST_LIMIT))),
        "expected_acceleration": (M_PAYLOAD * G - HOIST_LIMIT) / M_PAYLOAD,
    }
    out.update(hoist_acceleration(run, float(t[a]), float(t[b])))
    return out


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
    print("\ncombined: the 12 m trolley move while lowering 2 m (5 -> 7 m, 0.2 m/s, 0.2 m/s2), 40 s")
    print(f"{'':20} {'residual swing':>16} {'peak swing':>12} {'reference':>10} {'final s':>9} {'final r':>9}")
    for name in ("combined-unshaped", "combined-ZV", "combined-ZVD", "combined-ZV-fixed", "combined-ZVD-fixed"):
        m = s[name]
        print(f"{name:20} {math.degrees(m['residual_swing_rad']):13.3f} deg {math.degrees(m['peak_swing_rad']):8.2f} deg "
              f"{m['reference_time']:8.2f} s {m['final_position_m']:8.4f} {m['hoist_final_length_m']:9.5f}")
    u = s["combined-unshaped"]["residual_swing_rad"]
    print("residual swing ratio: " + ", ".join(
        f"unshaped / {n[9:]} = {u / s[n]['residual_swing_rad']:.1f}"
        for n in ("combined-ZV", "combined-ZVD", "combined-ZV-fixed", "combined-ZVD-fixed")))
    m = s["combined-ZVD"]
    print(f"hoist (combined ZVD): final length {m['hoist_final_length_m']:.6f} m (target {m['hoist_reference_final_m']:.1f}), "
          f"max |r - r_ref| {m['hoist_max_length_error_m'] * 1e3:.2f} mm, max |r' - v_ref| {m['hoist_max_speed_error']:.4f} m/s, "
          f"drive.hoistForce {m['hoist_force_min_N']:.0f}..{m['hoist_force_max_N']:.0f} N, at the end {m['hoist_force_final_N']:.2f} N "
          f"(m_P g = {M_PAYLOAD * G:.1f} N)")
    h, hl = s["hoisting"], s["hoist-limited"]
    print(f"hoisting up 2 m at 0.5 m/s2: acceleration {h['hoist_acceleration']:.3f} m/s2 over 1.2-1.9 s, final length "
          f"{h['hoist_final_length_m']:.4f} m; with hoist.forceMax = {HOIST_LIMIT:.0f} N binding "
          f"{hl['limited_from']:.2f}-{hl['limited_to']:.2f} s: crane drive.hoistForce mean {hl['crane_hoist_force_mean_N']:.1f} N "
          f"(max deviation {hl['crane_hoist_force_max_dev_N']:.1f} N), acceleration {hl['hoist_acceleration']:.4f} m/s2 "
          f"(expected {hl['expected_acceleration']:.3f}), final length {hl['hoist_final_length_m']:.3f} m")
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

    fig, axes = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    styles = {"combined-unshaped": ("tab:red", "-"), "combined-ZV": ("tab:blue", "-"),
              "combined-ZVD": ("tab:green", "-"), "combined-ZV-fixed": ("tab:blue", ":"),
              "combined-ZVD-fixed": ("tab:green", ":")}
    for name, (color, ls) in styles.items():
        r = runs[name]
        res = math.degrees(summary[name]["residual_swing_rad"])
        label = name[9:].replace("-fixed", " fixed at 5 m") + f" (residual {res:.2f}°)"
        axes[0].plot(r["time"], np.degrees(r["crane.payload.thetaX"]), color=color, ls=ls, label=label)
    r = runs["combined-ZVD"]
    axes[1].plot(r["time"], r["crane.hoist.length"], color="k", label="crane hoist.length")
    axes[1].plot(r["time"], r["drives.hoist.sReference"], color="tab:orange", ls="--", lw=0.8, label="reference")
    axes[2].plot(r["time"], r["crane.hoist.rate"], color="k", label="crane hoist.rate")
    axes[2].plot(r["time"], r["drives.hoist.vReference"], color="tab:orange", ls="--", lw=0.8, label="reference")
    axes[3].plot(r["time"], r["crane.drive.hoistForce"], color="k", label="crane drive.hoistForce (cable tension)")
    axes[3].plot(r["time"], r["drives.hoist.driveForce"], color="tab:orange", ls="--", lw=0.8, label="drive's rope force")
    axes[3].axhline(M_PAYLOAD * G, color="gray", ls=":", lw=0.8, label="m_P g")
    axes[0].set_ylabel("swing θX [deg]")
    axes[0].set_ylim(-3.5, 3.5)
    axes[0].set_title("12 m trolley move while lowering 2 m (unshaped off scale: ±11.8°)")
    axes[1].set_ylabel("cable length r [m]")
    axes[2].set_ylabel("hoist speed r' [m/s]")
    axes[3].set_ylabel("hoist force [N]")
    axes[3].set_xlabel("time [s]")
    for ax in axes:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(figures / "drive-hoist.png", dpi=110)
    plt.close(fig)

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    for name, color in (("hoisting", "tab:blue"), ("hoist-limited", "tab:purple")):
        r = runs[name]
        ax1.plot(r["time"], r["crane.hoist.rate"], color=color, label=f"{name}: crane hoist.rate")
        ax2.plot(r["time"], r["crane.drive.hoistForce"], color=color, label=f"{name}: crane drive.hoistForce")
    ax2.plot(runs["hoist-limited"]["time"], runs["hoist-limited"]["drives.hoist.forceDemand"], color="gray", lw=0.8,
             label="limited: speed controller's demand")
    ax2.axhline(HOIST_LIMIT, color="k", ls=":", lw=0.8, label=f"hoist.forceMax = {HOIST_LIMIT:.0f} N")
    ax1.set_ylabel("hoist speed r' [m/s]")
    ax2.set_ylabel("hoist force [N]")
    ax2.set_xlabel("time [s]")
    ax1.set_title("Hoisting up 2 m at 0.5 m/s², with and without a binding hoist force limit")
    ax1.legend(fontsize=8)
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figures / "drive-hoist-limit.png", dpi=110)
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
