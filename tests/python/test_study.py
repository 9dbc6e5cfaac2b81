"""The paper study (gantrycrane.paper, docs/report.md) in reduced form: every scenario module runs a short
time window through the packaged FMU with fmpy, writes its CSV and PNG, and its key numbers are
finite and physically in range. One long-enough check: the 500 kg moving mass braked to rest at
mid-span settles on the FMU's static.midspanZ."""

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
    outputs_exist(out, "fig08")
    m = s["m500"]
    assert abs(m["final"] / m["static"] - 1) < 1e-3
    # the static value itself: 500 kg at the centre of the portal's beam, about 6.6 mm down
    assert -7.5e-3 < m["static"] < -5.5e-3
    # braking from 9 m/s starts at (6 - 81/1800)/9 s and lasts 10 ms
    assert m["stop_time"] == pytest.approx((6 - 81 / 1800) / 9 + 0.01, abs=2e-3)
    assert 1.0 < m["DAF"] < 1.5
    # the braking impulse m v sways the frame along X (MODEL.md §5: about 0.2 m for 500 kg)
    assert 0.1 < m["x_peak"] < 0.4


def test_fig09_moving_mass_profiles(crane, out):
    s = fig09.run(crane, out, reduced=True)
    outputs_exist(out, "fig09")
    assert finite(s)
    assert s["influence_min"] == pytest.approx(s["static"], rel=1e-9)  # worst position: mid-span
    v3 = s["V3"]
    # by 3 s the V3 mass (1.5 m/s^2 for 2 s, then 3 m/s) has reached s = 6 m: z_C near static
    assert 0.9 < v3["min"] / s["static"] < 1.2
    assert v3["max_dyn"] < 0.1 * abs(s["static"])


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
    assert v3["rel_diff"] < 0.05


def test_threshold_sweep_follows_the_elliptic_pendulum_and_parts_as_the_amplitude_cubed(crane, out):
    s = threshold.run(crane, out, reduced=True, amplitudes=[2.0, 4.0, 6.0, 10.0, 20.0])
    outputs_exist(out, "threshold")
    rows = {r["A_deg"]: r for r in s["rows"]}
    for r in rows.values():
        assert finite(r)
        # the nonlinear period lengthens as the elliptic integral says (rigid-support ratio;
        # the frame's compliance scales both periods alike)
        assert r["ratio"] - 1 == pytest.approx(r["ratio_theory"] - 1, rel=0.05)
        # the linear period: 2 pi sqrt(r/g) lengthened by the frame's sway compliance
        assert r["T_lin"] == pytest.approx(r["T_linear_series"], rel=1e-4)
    # No threshold: the difference is the phase drift of the lengthened period, 2 pi N A^2 / 16
    # after N periods, times the amplitude A: max |theta_nl - theta_lin| grows as A^3 (relative
    # to A, as A^2) while the drift is small. The log-log slope of the relative difference over
    # 2 to 10 degrees must be 2.
    small = [a for a in rows if a <= 10.0]
    slope = np.polyfit(np.log(small), np.log([rows[a]["rel_diff"] for a in small]), 1)[0]
    print(f"linear-nonlinear difference / A against A, 2 to 10 deg: slope {slope:.3f}")
    assert slope == pytest.approx(2.0, abs=0.05), slope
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
    assert v2["thetaX"]["rel_diff"] < 0.05
    assert 0 < s18["V2"]["max_abs"] < 0.05


def test_fig17_damping3d_payload_masses(crane, out):
    s = fig17.run(crane, out, reduced=True)
    outputs_exist(out, "fig17")
    m = s["m1000"]
    assert finite(m)
    assert m["static"] == pytest.approx(-0.0133, rel=0.05)
    assert m["static"] < m["min_nl"] * 0.5 < 0  # at 3 s the trolley is short of mid-span
    d = damping3d.run(crane, out, reduced=True)
    outputs_exist(out, "damping3d")
    # MODEL.md §2: the default 3D fit is on the out-of-plane sways, the in-plane fit has
    # alpha_M = 2 xi w1 w2 / (w1 + w2) with 3.874 and 8.791 Hz
    w1, w2 = 2 * math.pi * 3.874, 2 * math.pi * 8.791
    assert d["inplane"]["alphaM"] == pytest.approx(2 * 0.03 * w1 * w2 / (w1 + w2), rel=1e-9)
    assert d["inplane"]["betaK"] == pytest.approx(2 * 0.03 / (w1 + w2), rel=1e-9)
    assert d["default"]["alphaM"] < d["inplane"]["alphaM"]


def test_swinging_payload_leaves_the_mean_deflection_static(crane):
    # The physics behind the report's answer to the paper's conclusion 2: a 500 kg payload
    # swinging (about 11 deg) under the trolley stopped at mid-span (fig. 12 case, 20 s). The
    # cable tension averages m g (1 + <theta^2>/2), but its vertical component averages the
    # weight exactly, so z_C averages the static deflection; only its peaks exceed it, by about
    # m_P theta0^2 / (m_P + m_T) (the 2-omega load oscillation).
    r = crane.run("m500 nonlinear", fig12.params(500.0), 20.0)
    c = common.conclusion2(r, 8.0, 500.0, 10.0)
    assert c["periods"] >= 2 and 8 < c["amplitude_deg"] < 15
    assert abs(c["fz_mean_rel"]) < 1e-4
    assert abs(c["z_mean_rel"]) < 1e-4
    assert c["T_mean_rel"] == pytest.approx(c["T_theory_rms_rel"], rel=0.05)
    assert c["T_identity_resid"] < 5e-3  # tension = m (g cos(theta) + r theta_dot^2)
    w = common.window(r, *c["window"])
    excess = r["midspan.z"][w].min() / c["z_static"] - 1
    theta0 = c["amplitude_deg"] / common.DEG
    assert excess == pytest.approx(500.0 / 510.0 * theta0**2, rel=0.2)
