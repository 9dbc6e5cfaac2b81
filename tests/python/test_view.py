"""gantrycrane.view (scripts/animate, docs/view.md) on a 2 s run of the packaged FMU: the
ParaView series read back with meshio against the run's outputs, the still against a
reference image, the video's frame count, and the same scene from a recording (--from)."""

import pathlib

import imageio.v2 as imageio
import numpy as np
import pytest
from PIL import Image, ImageFilter

from gantrycrane.view import cli, render, scene, series

STOP = 2.0
REFERENCE = pathlib.Path(__file__).parent / "reference" / "crane-2s.png"


@pytest.fixture(scope="module")
def run(model):
    view, res = scene.simulate(model, stop_time=STOP)
    return view, res


@pytest.fixture(scope="module")
def pieces(run, tmp_path_factory):
    """The series at every recorded time: [(time, mesh)]."""
    view, _ = run
    out = tmp_path_factory.mktemp("series")
    return series.read(series.write(view, out))


def test_series_times_are_the_runs(run, pieces):
    _, res = run
    assert len(res.t) == 201
    assert np.array_equal([t for t, _ in pieces], res.t)  # exact: written with repr
    for _, mesh in pieces:
        assert mesh.points.shape == (73, 3)
        assert [c.type for c in mesh.cells] == ["line", "vertex"]
        assert len(mesh.cells[0].data) == 71 and len(mesh.cells[1].data) == 2


def test_midspan_station_is_midspan_output(run, pieces):
    """Station 36's displacement is the FMU's midspan.x/y/z (the same computation in the FMU;
    measured: bit-equal)."""
    s = run[1].series()
    d = np.array([m.point_data["displacement"][scene.MIDSPAN - 1] for _, m in pieces])
    m = np.column_stack([s["midspan.x"], s["midspan.y"], s["midspan.z"]])
    assert np.abs(m).max() > 1e-4  # the run does deflect the beam
    assert np.all(np.abs(d - m) <= 1e-15 * np.abs(m))


def test_frame_points_are_the_undeformed_stations(run, pieces):
    view, res = run
    s, c = res.series(), res.calculated
    x0 = np.array([c[f"frame.x0[{k}]"] for k in range(1, 72)])
    z0 = np.array([c[f"frame.z0[{k}]"] for k in range(1, 72)])
    # the layout --from uses for recordings without frame.x0/z0
    lx, lz = scene.layout(c["frame.L"], c["frame.H"])
    assert np.abs(lx - x0).max() < 1e-12 and np.abs(lz - z0).max() < 1e-12
    for k, (_, mesh) in enumerate(pieces):
        p = mesh.points[:71]
        assert np.array_equal(p[:, 0], x0) and np.array_equal(p[:, 2], z0)
        assert np.all(p[:, 1] == s["gantry.y"][k])
        assert np.all(mesh.point_data["displacement"][71:] == 0)


def test_trolley_rides_the_deflected_beam(run, pieces):
    """The trolley point at x = trolley.s + ux, y = gantry.y + uy, z = frame.H + uz, u the
    beam's displacement interpolated linearly between the top-beam stations."""
    view, res = run
    s, H = res.series(), res.calculated["frame.H"]
    xb = view.x0[20:51]
    for k, (_, mesh) in enumerate(pieces):
        u = [np.interp(s["trolley.s"][k], xb, mesh.point_data["displacement"][20:51, j])
             for j in range(3)]
        expected = [s["trolley.s"][k] + u[0], s["gantry.y"][k] + u[1], H + u[2]]
        assert np.abs(mesh.points[71] - expected).max() < 1e-12
    assert s["trolley.s"][-1] > 1.9  # it did travel


def test_payload_point_is_the_payload(run, pieces):
    s = run[1].series()
    p = np.array([m.points[72] for _, m in pieces])
    assert np.array_equal(p, np.column_stack([s["payload.x"], s["payload.y"], s["payload.z"]]))


def pixels(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=float)


def frame_ink(img):
    """The pixels of the drawn frame (its colour, tab:blue, within 40 levels)."""
    return np.abs(img - [31, 119, 180]).max(axis=2) < 40


def grown(mask, r=2):
    return np.asarray(Image.fromarray(mask.astype(np.uint8) * 255)
                      .filter(ImageFilter.MaxFilter(2 * r + 1))) > 0


def test_still_shows_the_frame(run, tmp_path):
    """Not blank (pixel standard deviation, measured 25.5 levels, white 0); the frame drawn
    where the committed reference draws it: each image's frame pixels within 2 px of the
    other's, for 90 % of them (measured 100 %, also with all text in a serif font or at
    font size 8 or 12; 3 % at t = 1 s, the gantry elsewhere; 11 % with the deflection x 50
    instead of x 5; 0 without the frame); and a mean absolute difference below 2 % (the
    fonts changed: 0.35-0.53 %; a white image: 3.9 %)."""
    view, _ = run
    png = render.still(view, tmp_path / "crane.png", render.default_scale(view))
    img, ref = pixels(png), pixels(REFERENCE)
    assert img.shape == ref.shape == (600, 800, 3)
    assert img.std() > 20
    ink, ref_ink = frame_ink(img), frame_ink(ref)
    assert ink.sum() > 1000  # measured 2529
    assert (ink & grown(ref_ink)).sum() >= 0.9 * ink.sum()
    assert (ref_ink & grown(ink)).sum() >= 0.9 * ref_ink.sum()
    diff = np.abs(img - ref).mean() / 255
    assert diff < 0.02, f"mean absolute difference {diff:.4f} from {REFERENCE}"


def test_video_frame_count(run, tmp_path):
    view, _ = run
    idx = view.every(0.05)
    assert len(idx) == 41
    movie = render.video(view, tmp_path / "crane.mp4", 5.0, idx, 20)
    assert movie.suffix == ".mp4"
    with imageio.get_reader(movie) as r:
        assert r.count_frames() == 41
        assert r.get_data(0).shape == (600, 800, 3)


def test_from_recording(run, tmp_path):
    """A CSV of the outputs (fmpy's format: quoted names, as scripts/run-default writes)
    drawn with --from gives the run's scene; the command line writes the series and still."""
    view, res = run
    s = res.series()
    names = ["time", *s]
    csv = tmp_path / "run.csv"
    np.savetxt(csv, np.column_stack([res.t, *s.values()]), delimiter=",", comments="",
               header=",".join(f'"{n}"' for n in names), fmt="%.17g")
    again = scene.from_series(scene.read_recording(csv), {})
    assert again.deformed
    pa, da = series.points(again)
    pr, dr = series.points(view)
    assert np.abs(pa - pr).max() < 1e-12 and np.array_equal(da, dr)
    out = tmp_path / "view"
    cli.main(["--from", str(csv), "--out", str(out), "--no-video", "--interval", "0.1"])
    assert len(series.read(out / "crane.pvd")) == 21
    assert pixels(out / "crane.png").std() > 20


def test_from_a_sweep_case(run, fmu, tmp_path):
    """A sweep case that keeps its time series (timeseries = true, the frame.u* among its
    outputs) drawn with --from gives the same scene as the direct run of the same parameters
    (the default experiment, 2 s): both are the FMU's outputs at the same times."""
    view, _ = run
    outputs = ["trolley.s", "gantry.y", "payload.x", "payload.y", "payload.z"] + [
        f"frame.u{axis}[{k}]" for axis in "xyz" for k in range(1, 72)]
    study = tmp_path / "view.toml"
    study.write_text(
        f'name = "view"\nstop_time = {STOP}\nstep = 0.01\ntimeseries = true\n'
        f"outputs = {outputs!r}\n\n[base]\n\n[vary]\n\"payload.mass\" = [400.0]\n".replace("'", '"'))
    from gantrycrane.sweep import driver
    driver.run_study(study, fmu, tmp_path / "sweep", serial=True, progress=False,
                     log=lambda *a: None)
    (recording,) = (tmp_path / "sweep" / "timeseries").glob("*.parquet")
    again = scene.from_series(scene.read_recording(recording), {})
    assert again.deformed
    pa, da = series.points(again)
    pr, dr = series.points(view)
    assert np.abs(pa - pr).max() < 1e-12 and np.abs(da - dr).max() < 1e-15
