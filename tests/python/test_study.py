"""The paper study (gantrycrane.paper, docs/report.md) in reduced form: every scenario module runs a short
time window through the packaged FMU with fmpy, writes its CSV and PNG, and its key numbers are
finite and physically in range. Four checks at full length hold the report's figures: the 500 kg moving mass braked to
rest at mid-span settles on the FMU's static.midspanZ (11 s), fig. 9's table, the amplitude
sweep's 36 s, and figs. 12 and 13/14 (conclusion 2, the swing periods)."""

import math
import pathlib

import numpy as np
import pytest

from conftest import ROOT
from gantrycrane.paper import FIGURES, common, fig08, fig09, fig12, fig13_14, fig15, threshold
from gantrycrane.paper import fig16, fig17, fig18, damping3d

G = 9.81


@pytest.fixture(scope="module")
def crane(fmu):
    return common.Crane(fmu, verbose=False)


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    return tmp_path_factory.mktemp("study")


def outputs_exist(out, name):
    csv, png = pathlib.Path(out, f"{name}.csv"), pathlib.Path(out, f"{name}.png")
    assert csv.is_file() and csv.stat().st_size > 0
    assert png.is_file() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    data = np.genfromtxt(csv, delimiter=",", names=True)
    assert len(data) > 10
    for col in data.dtype.names:
        assert np.all(np.isfinite(data[col])), f"{name}.csv: {col} not finite"
    return data


def finite(x):
    if isinstance(x, dict):
        return all(finite(v) for v in x.values())
    if isinstance(x, (list, tuple)):
        return all(finite(v) for v in x)
    if isinstance(x, bool):
        return True
    return math.isfinite(float(x))


def test_every_figure_module_is_listed():
    found = sorted(p.stem for p in (ROOT / "python" / "gantrycrane" / "paper").glob("*.py")
                   if p.stem not in ("__init__", "common", "run_all"))
    assert sorted(FIGURES) == found


def test_fig08_braked_mass_settles_on_the_static_deflection(crane, out):
    # The fig. 8 case with 500 kg, simulated long enough (11 s) for the 5 Hz vertical vibration
    # left by the 900 m/s^2 stop to decay: z_C must equal the static deflection with the mass
    # at rest at mid-span, which the FMU calculates independently (static.midspanZ).
    s = fig08.run(crane, out, reduced=True, stop=11.0)
    data = outputs_exist(out, "fig08")
    m = s["m500"]
    last = data["m500midspanz"][data["time"] >= 10.0]
    print(f"fig08 500 kg: final/static-1 {m['final']/m['static']-1:.2e}, last-second mean "
          f"{last.mean()/m['static']-1:.2e}, DAF {m['DAF']:.5f}, x_peak {m['x_peak']:.4f} m")
    # Measured 1.2e-6 and 6.6e-7 (docs/report.md): the remainder of the 5 Hz ringing, decaying by
    # 0.58 per second; 4x and 3x, for a slightly different decay if the damping fit changes.
    assert abs(m["final"] / m["static"] - 1) < 5e-6
    assert abs(last.mean() / m["static"] - 1) < 2e-6
    # the static value itself: 500 kg at the centre of the portal's beam, about 6.6 mm down
    assert -7.5e-3 < m["static"] < -5.5e-3
    # braking from 9 m/s starts at (6 - 81/1800)/9 s and lasts 10 ms
    assert m["stop_time"] == pytest.approx((6 - 81 / 1800) / 9 + 0.01, abs=2e-3)
    # nearly quasi-static approach (six periods of the beam's vertical mode to mid-span):
    # measured peak / static 1.008; the bound is 4x the dynamic increment
    assert 1.0 < m["DAF"] < 1.03
    # the braking impulse m v sways the frame along X (docs/specification.md §5: about 0.2 m for 500 kg;
    # measured 0.217 m, within a factor 1.5 of docs/specification.md's estimate)
    assert 0.15 < m["x_peak"] < 0.3


def test_fig09_moving_mass_profiles(crane, out):
    # The full figure (three 16 s runs and the 49-point influence line, 0.5 s): its table.
    s = fig09.run(crane, out)
    outputs_exist(out, "fig09")
    assert finite(s)
    assert s["influence_min"] == pytest.approx(s["static"], rel=1e-9)  # worst position: mid-span
    dyn, dafs = [], []
    for v, accel in (("V1", 0.5), ("V2", 1.0), ("V3", 1.5)):
        p = s[v]
        print(f"fig09 {v}: peak/static {p['DAF']:.6f} at s = {p['s_at_min']:.2f} m, max dynamic part "
              f"{p['max_dyn']*1e6:.1f} um ({p['max_dyn']/abs(s['static']):.2%}), x_C {p['x_peak']*1e3:.2f} mm")
        # A slow crossing (speed parameter v/(2 f L) <= 0.025) follows the influence line, less
        # the centripetal relief m v^2 w'' of the mass riding the sagging beam (w'' about
        # 12 delta / L^2: 6e-5 to 5e-4 of its weight at 1 to 3 m/s) and plus its small dynamic
        # part: peak / static measured 1.000110, 0.999906, 0.99985 (converged at 0.2 ms steps:
        # 1.000111, 0.999893, 0.999878). Before the period correction took in the beam's
        # 8.79 Hz bending at 10 ms, V2 and V3 read 1.00009 and 1.00009, 2e-4 of numerical error.
        assert abs(p["DAF"] - 1) < 5e-4
        dafs.append(p["DAF"])
        assert p["max_dyn"] < 3 * 0.0074 * abs(s["static"])
        # x_C: the axial inertia force m a on the portal's sway stiffness (about 355 kN/m, fig.
        # 13/14's k_sway), doubled by its sudden onset; measured within 5 % of that
        assert p["x_peak"] == pytest.approx(2 * 500.0 * accel / 355e3, rel=0.1)
        dyn.append(p["max_dyn"])
    assert dyn[0] < dyn[1] < dyn[2]  # the corner kicks grow with the acceleration jumps
    assert dafs[0] > dafs[1] > dafs[2]  # the relief grows with v^2


def test_fig12_payload_to_midspan(crane, out):
    s = fig12.run(crane, out, reduced=True)
    data = outputs_exist(out, "fig12")
    m = s["m500"]
    assert finite(m)
    # at t = 0 the beam carries the weight of trolley and hanging payload; the accelerations are
    # equilibrated with the drive's initial 0.5 m/s^2 (docs/model.md), whose 5 N push on the
    # corner gives the contact point a vertical acceleration of about 6e-4 m/s^2 (0.3 N here)
    weight = -(500 + 10) * G
    assert data["m500_nonlinearcontactfz"][0] == pytest.approx(weight, rel=1e-4)
    # at 3 s the trolley is still on its way (at 2.25 m): z_C between 0 and the static value
    assert s["m500"]["static"] < m["min"] < 0
    assert 0 < m["max_swing_deg"] < 10  # 0.5 m/s^2 for 2 s: at most 2 a/g = 5.8 deg


def test_fig13_14_swing_and_deflection(crane, out):
    s = fig13_14.run(crane, out, reduced=True)
    outputs_exist(out, "fig13_14")
    assert finite({k: v for k, v in s.items() if k != "slack"})
    assert not s["slack"]
    assert -8e-3 < s["static"] < -4e-3
    assert 0 < s["theta_max_deg"] < 2 * 0.5 / G * 180 / math.pi * 1.05


def test_fig15_linear_and_nonlinear_agree_on_small_swings(crane, out):
    s = fig15.run(crane, out, reduced=True)
    outputs_exist(out, "fig15")
    v3 = s["V3"]
    assert finite(v3)
    # 3 s of V3: swing of about 2 a/g = 17.5 deg at most; linear and nonlinear within a few %
    assert 5 < v3["max_nl_deg"] < 20
    assert v3["rel_diff"] < 0.02  # measured 0.64 % (3 s of V3); 3x


def test_threshold_sweep_follows_the_elliptic_pendulum_and_parts_as_the_amplitude_cubed(crane, out):
    # the full 36 s (8 periods) of the report's table, five of its amplitudes (1 s)
    s = threshold.run(crane, out, reduced=True, stop=36.0, amplitudes=[2.0, 4.0, 6.0, 10.0, 20.0])
    outputs_exist(out, "threshold")
    rows = {r["A_deg"]: r for r in s["rows"]}
    for r in rows.values():
        print(f"threshold {r['A_deg']}: ratio-1 {r['ratio']-1:.4e} theory {r['ratio_theory']-1:.4e} "
              f"rel {(r['ratio']-1)/(r['ratio_theory']-1)-1:.2e} Tlin/series-1 {r['T_lin']/r['T_linear_series']-1:.2e} rel_diff {r['rel_diff']:.4f}")
        assert finite(r)
        # the nonlinear period lengthens as the elliptic integral says (rigid-support ratio;
        # the frame's compliance scales both periods alike)
        # (measured 0.6 % above it at every amplitude, the frame's part; 2.5x)
        assert r["ratio"] - 1 == pytest.approx(r["ratio_theory"] - 1, rel=0.015)
        # the linear period: 2 pi sqrt(r/g) lengthened by the frame's sway compliance (measured
        # 3.7e-6; 3x, the zero-crossing interpolation)
        assert r["T_lin"] == pytest.approx(r["T_linear_series"], rel=1e-5)
        # the difference is the phase drift of the two periods, A (cos w1 t - cos w2 t): its envelope
        # 2 A |sin(pi (t/T) (T_nl/T_lin - 1))|, whose last carrier peak falls within half a period
        # before the end (36 s)
        def drift(t):
            return 2 * abs(math.sin(math.pi * t / r["T_lin"] * (r["ratio"] - 1)))
        lo, hi = drift(36.0 - r["T_lin"] / 2), drift(36.0)
        print(f"  drift envelope {lo:.4f} .. {hi:.4f}, measured {r['rel_diff']:.4f}")
        assert lo * 0.99 < r["rel_diff"] < hi * 1.01
    # No threshold: the difference is the phase drift of the lengthened period, 2 pi N A^2 / 16
    # after N periods, times the amplitude A: max |theta_nl - theta_lin| grows as A^3 (relative
    # to A, as A^2) while the drift is small. The log-log slope of the relative difference over
    # 2 to 10 degrees must be 2.
    small = [a for a in rows if a <= 10.0]
    slope = np.polyfit(np.log(small), np.log([rows[a]["rel_diff"] for a in small]), 1)[0]
    print(f"linear-nonlinear difference / A against A, 2 to 10 deg: slope {slope:.3f}")
    # (measured 2.000; the envelope's sine bends it below 2 by less than 1e-3 at 10 deg)
    assert slope == pytest.approx(2.0, abs=0.01), slope
    assert rows[6.0]["rel_diff"] < rows[20.0]["rel_diff"]


def test_fig16_fig18_3d_swing_and_sway(crane, out):
    s16 = fig16.run(crane, out, reduced=True)
    outputs_exist(out, "fig16")
    s18 = fig18.run(crane, out, reduced=True)
    outputs_exist(out, "fig18")
    v2 = s16["V2"]
    assert finite(v2) and finite(s18)
    # 3 s of V2 (1 m/s^2 for 2 s) and the gantry's 0.3 m/s^2: swings of a few degrees
    assert 3 < v2["thetaX"]["max_nl_deg"] < 2 * 1.0 / G * 180 / math.pi * 1.05
    assert 1 < v2["thetaY"]["max_nl_deg"] < 2 * 0.3 / G * 180 / math.pi * 1.1
    assert v2["thetaX"]["rel_diff"] < 0.01  # measured 0.18 % (3 s); 5x
    # x_C: the cable's pull m_P g sin(theta) cos(theta) on the portal's sway stiffness (355 kN/m),
    # 2.2 mm at the 11.6 deg reached here; measured 1.49 mm
    assert 0 < s18["V2"]["max_abs"] < 3e-3


def test_fig17_damping3d_payload_masses(crane, out):
    s = fig17.run(crane, out, reduced=True)
    outputs_exist(out, "fig17")
    m = s["m1000"]
    assert finite(m)
    assert m["static"] == pytest.approx(-0.0133, rel=0.05)
    assert m["static"] < m["min_nl"] * 0.5 < 0  # at 3 s the trolley is short of mid-span
    d = damping3d.run(crane, out, reduced=True)
    outputs_exist(out, "damping3d")
    # docs/specification.md §2: the default 3D fit is on the out-of-plane sways, the in-plane fit has
    # alpha_M = 2 xi w1 w2 / (w1 + w2) with 3.874 and 8.791 Hz
    w1, w2 = 2 * math.pi * 3.874, 2 * math.pi * 8.791
    assert d["inplane"]["alphaM"] == pytest.approx(2 * 0.03 * w1 * w2 / (w1 + w2), rel=1e-9)
    assert d["inplane"]["betaK"] == pytest.approx(2 * 0.03 / (w1 + w2), rel=1e-9)
    assert d["default"]["alphaM"] < d["inplane"]["alphaM"]


def test_swinging_payload_leaves_the_mean_deflection_static(crane, out):
    # The physics behind the report's answer to the paper's conclusion 2, on the full fig. 12
    # (payloads 100 / 300 / 500 kg swinging about 13 deg under the trolley stopped at mid-span,
    # nonlinear and linear, 30 s; 0.7 s). The cable tension averages m g (1 + <theta^2>/2), but
    # its vertical component averages the weight exactly, so z_C averages the static deflection;
    # only its peaks exceed it, by about m_P theta0^2 / (m_P + m_T) (the 2-omega load oscillation).
    s = fig12.run(crane, out)
    for mass in (100.0, 300.0, 500.0):
        m = s[f"m{mass:.0f}"]
        c, lin = m["nonlinear"], m["linear"]
        excess = m["after_stop_min"] / m["static"] - 1
        theta0 = c["amplitude_deg"] / common.DEG
        print(f"fig12 {mass:.0f} kg: z mean/static-1 {c['z_mean_rel']:.1e} (linear {lin['z_mean_rel']:.1e}), "
              f"fz mean/weight-1 {c['fz_mean_rel']:.1e}, T mean/(m g)-1 {c['T_mean_rel']:.4%} vs "
              f"<theta^2>/2 {c['T_theory_rms_rel']:.4%}, identity {c['T_identity_resid']:.1e}, "
              f"peak excess {excess:.2%} vs {mass / (mass + 10) * theta0**2:.2%}")
        assert c["periods"] >= 4 and 11 < c["amplitude_deg"] < 15
        # Measured: mean vertical load at the weight to 1.3e-6, mean z_C at static to 2.7e-6
        # (whole periods of a swing whose amplitude still grows), the linear model's to 2e-9;
        # bounds 4x those.
        assert abs(c["fz_mean_rel"]) < 5e-6
        assert abs(c["z_mean_rel"]) < 1e-5
        assert abs(lin["z_mean_rel"]) < 1e-8
        # mean tension: measured 0.8 % below <theta^2>/2 (the second-order formula); 2.5x
        assert c["T_mean_rel"] == pytest.approx(c["T_theory_rms_rel"], rel=0.02)
        # tension = m (g cos(theta) + r theta_dot^2): measured to 9e-4 m g with theta_dot
        # differentiated from the 10 ms output (np.gradient); 2x
        assert c["T_identity_resid"] < 2e-3
        # peaks above static: measured 4.9 to 5.3 % against 4.6 to 4.9 %, the amplitude still
        # growing and the 1 % dynamic amplification; 2x that difference
        assert excess == pytest.approx(mass / (mass + 10) * theta0**2, rel=0.15)


def test_fig13_14_swing_period_follows_the_shortening_cable(crane, out):
    # The full figs. 13 and 14 (400 kg, V1, 50 s; 0.6 s): the nine free-swing periods after the
    # stop against 2 pi sqrt(r/g) times the elliptic amplitude factor and the frame's sway
    # compliance, and the amplitude against the adiabatic invariant.
    s = fig13_14.run(crane, out)
    periods = [T for _, T, _ in s["periods"]]
    print(f"fig13_14: periods {periods[0]:.3f} .. {periods[-1]:.3f} s, prediction max dev "
          f"{s['period_pred_max_dev']:.2e}, growth {s['amplitude_growth']:.4f} (adiabatic "
          f"{s['adiabatic_growth']:.4f}), span after the stop {s['z_after_stop_span']:.2e} m, "
          f"k_x {s['k_sway_at_end']:.0f} N/m")
    assert len(periods) == 9 and all(a > b for a, b in zip(periods, periods[1:]))
    # measured within 2.4e-4 of the prediction (both factors leading-order, the amplitude taken
    # per period); 2x
    assert s["period_pred_max_dev"] < 5e-4
    # theta0 ~ r^(-3/4): measured 1.346 against 1.337; 2x the 0.7 % difference
    assert s["amplitude_growth"] == pytest.approx(s["adiabatic_growth"], rel=0.015)
    # z_C over the right column once the trolley stands: measured span 2.4 um (the swing's
    # pull); 2x
    assert s["z_after_stop_span"] < 5e-6
