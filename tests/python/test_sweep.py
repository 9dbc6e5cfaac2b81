"""Parametric studies on Dask (gantrycrane.sweep, docs/sweeps.md): study files, case generation,
summaries on hand-computable signals, and the small study (python/gantrycrane/sweep/studies/small.toml) through the
packaged FMU: a LocalCluster of 2 worker processes gives results bit-identical to the same cases
run one by one in this process; a study killed half-way resumes with only its missing cases; a
case with an invalid parameter is reported failed with the FMU's message while the others
complete; a transient error is retried up to the limit and reported."""

import functools
import math
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import faults
from conftest import ROOT
from gantrycrane.sweep import cases, driver, store, studyfile, summaries
from gantrycrane.sweep.runner import RunSpec

SMALL = ROOT / "python" / "gantrycrane" / "sweep" / "studies" / "small.toml"
VOLATILE = {"wall_s", "worker", "session"}


@pytest.fixture(scope="module")
def variables(md):
    return {v.name: v for v in md.modelVariables}


def same(a, b):
    """Bit-identical rows, NaN equal to NaN; volatile columns (wall time, worker) left out."""
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert set(x) == set(y)
        for k in x:
            if k in VOLATILE:
                continue
            u, v = x[k], y[k]
            if isinstance(u, float) and isinstance(v, float) and math.isnan(u) and math.isnan(v):
                continue
            assert u == v, f"case {x['case_id']}: {k}: {u!r} != {v!r}"


def write(tmp_path, text, name="study.toml"):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return p


# ---- summaries on signals computed by hand ---------------------------------------------------

def test_summaries_on_a_hand_computable_signal():
    h = 0.01
    t = np.arange(0, 10 + h / 2, h)
    # trolley: moves until t = 4 s, then at rest; gantry at rest throughout
    v_trolley = np.where(t < 4.0 - 1e-12, 1.0, 0.0)
    v_gantry = np.zeros_like(t)
    # swing: 10 deg amplitude while moving, then a 3 deg sine in X and 4 deg cosine in Y
    deg = math.pi / 180
    tx = np.where(t < 4.0, 10 * deg * np.sin(t), 3 * deg * np.sin(2 * t))
    ty = np.where(t < 4.0, 0.0, 4 * deg * np.cos(2 * t))
    z = -0.01 + 0.002 * np.sin(2 * math.pi * t)  # whole periods in any 1 s window
    sig = {"trolley.v": v_trolley, "gantry.v": v_gantry, "payload.thetaX": tx,
           "payload.thetaY": ty, "midspan.z": z,
           "max.midspanZ": np.maximum.accumulate(np.abs(z)), "max.swing": np.array([0.3]),
           "max.tension": np.array([4000.0]), "max.stress": np.array([2e7]),
           "static.midspanZ": np.array([-0.008])}
    names = list(summaries.NAMED) + ["peak:midspan.z", "max:midspan.z", "min:midspan.z",
                                     "final:midspan.z", "settle:midspan.z"]
    s = summaries.compute(names, t, sig, settle_window=1.0)
    assert s["peak_zC"] == pytest.approx(0.012, abs=1e-9)
    assert s["daf_zC"] == pytest.approx(0.012 / 0.008, rel=1e-9)
    assert s["peak_swing"] == pytest.approx(0.3 * 180 / math.pi)
    assert s["peak_tension"] == 4000.0 and s["peak_stress"] == 2e7
    assert s["t_rest"] == pytest.approx(4.0)
    # after rest: tan^2 of both deflections; with small angles the swing is at most
    # atan(sqrt(tan^2(3 deg) + tan^2(4 deg))) ~ 5 deg, reached where sin(2t)/cos(2t) balance
    expected = max(math.degrees(math.atan(math.hypot(math.tan(3 * deg * math.sin(2 * x)),
                                                     math.tan(4 * deg * math.cos(2 * x)))))
                   for x in t[t >= 4.0])
    assert s["residual_swing"] == pytest.approx(expected, rel=1e-12)
    assert 3.99 < s["residual_swing"] <= 4.0 + 1e-9  # the larger component's amplitude
    assert s["settling_zC"] == pytest.approx(-0.01, abs=1e-9)  # a whole sine period averages 0
    assert s["settle:midspan.z"] == s["settling_zC"]
    assert s["peak:midspan.z"] == pytest.approx(0.012, abs=1e-9)
    assert s["max:midspan.z"] == pytest.approx(-0.008, abs=1e-9)
    assert s["final:midspan.z"] == pytest.approx(z[-1])


def test_residual_swing_is_nan_while_a_drive_still_moves():
    t = np.linspace(0, 1, 101)
    sig = {"trolley.v": np.zeros_like(t), "gantry.v": np.ones_like(t),
           "payload.thetaX": 0 * t, "payload.thetaY": 0 * t}
    s = summaries.compute(["t_rest", "residual_swing"], t, sig, 0.5)
    assert math.isnan(s["t_rest"]) and math.isnan(s["residual_swing"])


def test_swing_angle_is_the_angle_from_the_vertical():
    e = np.array([0.3, -0.2, -0.9])
    e /= np.linalg.norm(e)
    tx, ty = math.atan2(e[0], -e[2]), math.atan2(e[1], -e[2])
    assert summaries.swing_angle(tx, ty) == pytest.approx(math.acos(-e[2]), rel=1e-14)


def test_window_mean_interpolates_the_window_start():
    t = np.array([0.0, 1.0, 2.0, 3.0])
    x = np.array([0.0, 1.0, 2.0, 3.0])
    assert summaries.window_mean(t, x, 1.5) == pytest.approx(2.25)  # mean of x = t on [1.5, 3]


# ---- study files and cases ---------------------------------------------------------------------

def test_small_study_file(variables):
    s = studyfile.load(SMALL, variables)
    assert [f.name for f in s.factors] == ["profile", "payload.mass", "payload.model"]
    c = cases.generate(s, variables)
    assert len(c) == 12 and len({x.id for x in c}) == 12
    assert c[0].params["trolley.vmax"] == 1.0 and c[0].params["payload.model"] == 0
    assert isinstance(c[0].params["payload.model"], int)


@pytest.mark.parametrize("text, message", [
    ('stop_time = 1\n[vary]\n"payload.mas" = [1, 2]', "did you mean payload.mass"),
    ('stop_time = 1\n[base]\n"midspan.z" = 1', "'midspan.z' is an output"),
    ('stop_time = 1\n[design]\nkind = "sobol"', "allowed: ['grid', 'lhs']"),
    ('stop_time = 1\nsummaries = ["peak_z"]', "unknown summary 'peak_z'; allowed:"),
    ('stop_time = 1\nsummaries = ["peak:midspan.zz"]', "did you mean midspan.z"),
    ('stop_time = 1\nstoptime = 2', "unknown key(s) ['stoptime']"),
    ('[base]\n"payload.mass" = 1', "stop_time: missing"),
    ('stop_time = 1\n[vary]\n"payload.model" = [0.5]', "'payload.model' is an Integer"),
    ('stop_time = 1\n[vary]\n"trolley.vmax" = { min = 1, max = 2 }', "needs design.kind = \"lhs\""),
    ('stop_time = 1\n[vary]\n"trolley.vmax" = { lo = 1 }', "a range is {min, max, num}"),
    ('stop_time = 1\n[design]\nkind = "lhs"\n[vary]\n"payload.mass" = [1, 2]',
     "design.samples: the number of cases"),
    ('stop_time = 1.005\nstep = 0.01', "not a whole number of steps"),
])
def test_invalid_study_files_name_the_key(tmp_path, variables, text, message):
    with pytest.raises(studyfile.StudyError) as e:
        studyfile.load(write(tmp_path, text), variables)
    assert message in str(e.value)


def test_yaml_study_file(tmp_path, variables):
    p = write(tmp_path, """\
        stop_time: 2.0
        base: {payload.mass: 300}
        vary:
          trolley.vmax: {start: 1.0, stop: 2.0, step: 0.5}
        """, "s.yaml")
    s = studyfile.load(p, variables)
    assert s.factors[0].values == (1.0, 1.5, 2.0) and s.base == {"payload.mass": 300.0}


def test_latin_hypercube_is_stratified_and_seeded(tmp_path, variables):
    text = """\
        stop_time = 1
        [design]
        kind = "lhs"
        samples = 10
        seed = {seed}
        [vary]
        "trolley.vmax" = {{ min = 1.0, max = 3.0 }}
        "payload.mass" = {{ min = 100, max = 1100 }}
        "payload.model" = [0, 1]
        """
    s = studyfile.load(write(tmp_path, text.format(seed=7)), variables)
    a, b = cases.generate(s, variables), cases.generate(s, variables)
    assert [c.id for c in a] == [c.id for c in b]
    v = np.array([c.params["trolley.vmax"] for c in a])
    assert sorted(np.floor((v - 1.0) / 0.2).astype(int)) == list(range(10))  # one per stratum
    assert sum(c.params["payload.model"] for c in a) == 5
    other = cases.generate(studyfile.load(write(tmp_path, text.format(seed=8)), variables),
                           variables)
    assert [c.id for c in other] != [c.id for c in a]


def test_case_id_is_a_stable_hash_of_the_parameters():
    settings = {"stop_time": 1.0, "step": 0.01, "summaries": ["peak_zC"], "settle_window": 2.0}
    a = cases.case_id({"payload.mass": 400.0, "payload.model": 1}, settings)
    b = cases.case_id({"payload.model": 1, "payload.mass": 400.0}, settings)
    assert a == b == "36e638035b89b875"  # fixed: ids must not change between versions
    assert cases.case_id({"payload.mass": 400.0, "payload.model": 0}, settings) != a
    assert cases.case_id({"payload.mass": 400.0, "payload.model": 1},
                         dict(settings, stop_time=2.0)) != a


# ---- the small study through the FMU -----------------------------------------------------------

@pytest.fixture(scope="module")
def serial_small(fmu, tmp_path_factory):
    out = tmp_path_factory.mktemp("small-serial")
    prep, stats = driver.run_study(SMALL, fmu, out, serial=True, progress=False)
    assert stats["ok"] == 12 and stats["ran"] == 12
    return store.read(out).to_pylist()


def test_local_cluster_gives_the_serial_results_bit_for_bit(fmu, tmp_path, serial_small):
    prep, stats = driver.run_study(SMALL, fmu, tmp_path, workers=2, progress=False)
    assert stats["ok"] == 12
    rows = store.read(tmp_path).to_pylist()
    same(rows, serial_small)
    assert len({r["worker"] for r in rows}) == 2  # both workers ran cases
    assert [r["case_index"] for r in rows] == list(range(12))
    assert (tmp_path / "results.csv").is_file() and not list((tmp_path / "parts").glob("*"))


def test_serial_results_equal_an_independent_fmpy_run(fmu, serial_small, variables):
    """One case against gantrycrane.paper.common's own fmpy loop (same stepping): bit-identical."""
    from gantrycrane.paper import common

    row = serial_small[5]
    s = studyfile.load(SMALL, variables)
    case = next(c for c in cases.generate(s, variables) if c.id == row["case_id"])
    run = common.Crane(fmu, verbose=False).run("x", case.params, s.stop_time, h=s.step)
    assert row["peak_swing"] == run["max.swing"][-1] * summaries.DEG
    assert row["min:midspan.z"] == float(np.min(run["midspan.z"]))
    assert row["settling_zC"] == summaries.window_mean(run.t, run["midspan.z"], s.settle_window)


@pytest.mark.deep  # 60 cases, 9 s: in the deep tier, which CI runs too (the first tier's 10 minutes)
def test_the_paper_study_shows_the_pendulums_physics(fmu, tmp_path):
    """The paper's parametric study (python/gantrycrane/sweep/studies/paper.toml, 60 cases of
    30 s, about 4 s serially) and the physics docs/sweeps.md reads from its table; the bounds
    are 2-3x the measured deviation from the physics (the FMU is deterministic: a rerun gives
    the same digits)."""
    prep, stats = driver.run_study(ROOT / "python" / "gantrycrane" / "sweep" / "studies" / "paper.toml",
                                   fmu, tmp_path, serial=True, progress=False)
    assert stats["ok"] == 60
    rows = store.read(tmp_path).to_pylist()
    for r in rows:  # no slack cable, no end stop, the coupling always converged
        assert not any(r[f] for f in ("flag.slackCable", "flag.endStop", "flag.notConverged", "flag.minLength")), r
    G, M_TROLLEY = 9.81, 10.0
    key = lambda r: (r["profile"], r["payload.mass"], r["gantry"])  # noqa: E731
    nl = {key(r): r for r in rows if r["payload.model"] == 0}
    lin = {key(r): r for r in rows if r["payload.model"] == 1}
    swing = [lin[k][x] / nl[k][x] - 1 for k in nl for x in ("peak_swing", "residual_swing")]
    tension_lin = [lin[k]["peak_tension"] / (k[1] * G) - 1 for k in lin]
    free = [nl[k]["peak_tension"] / (k[1] * G * (3 - 2 * math.cos(math.radians(nl[k]["peak_swing"])))) - 1
            for k in nl if k[0] in ("V1", "V2")]
    print(f"paper study: linear / nonlinear swing - 1 {min(swing):.4f} .. {max(swing):.4f}; linear peak "
          f"tension / m_P g - 1 up to {max(tension_lin):.2e}; V1, V2 nonlinear peak tension / "
          f"m_P g (3 - 2 cos theta) - 1 {min(free):.4f} .. {max(free):.4f}")
    # Swings up to 27 deg: the two payload models agree on the angle (measured within 1.56 %).
    assert max(abs(x) for x in swing) < 0.03
    # The linear model has no centripetal term: its tension stays at the weight (measured
    # within 0.16 %: the trolley's and the frame's accelerations), 3x.
    assert max(abs(x) for x in tension_lin) < 5e-3
    # V1 and V2 reach their peak swing after the stop, swinging freely: the nonlinear peak
    # tension is a pendulum's at the bottom, m_P g (3 - 2 cos theta0) (measured within 0.44 %,
    # the hoisting and the frame), 2x.
    assert max(abs(x) for x in free) < 0.01
    for k in nl:
        if k[0] == "V2":  # the braking adds in phase: the peak is the residual swing
            assert nl[k]["residual_swing"] == pytest.approx(nl[k]["peak_swing"], rel=1e-3)
        if k[0] == "V3":  # braking about one period after the start cancels part (measured 0.66-0.70)
            assert nl[k]["residual_swing"] < 0.8 * nl[k]["peak_swing"]
    for k in lin:  # without the tension's swing term z_C is quasi-static (measured DAF <= 1.0017)
        assert 1.0 < lin[k]["daf_zC"] < 1.005, k
    for k in nl:
        if k[0] == "V3":
            # the nonlinear peak z_C above static is the tension's excess, carried by the beam
            # with the trolley's mass: measured 0.86-0.92 of (T_max / m_P g - 1) m_P / (m_P + m_T)
            # (the tension peaks near, not at, mid-span); held within 0.7 .. 1.02
            m = k[1]
            excess = (nl[k]["peak_tension"] / (m * G) - 1) * m / (m + M_TROLLEY)
            assert 0.7 < (nl[k]["daf_zC"] - 1) / excess < 1.02, (k, nl[k]["daf_zC"], excess)
    # Linear statics: static.midspanZ proportional to m_T + m_P (measured to 1e-12, rounding)
    static = {r["payload.mass"]: r["static.midspanZ"] for r in rows}
    for m, z in static.items():
        assert z / static[100.0] == pytest.approx((m + M_TROLLEY) / (100.0 + M_TROLLEY), rel=1e-10)
    # The gantry's motion bends the top beam laterally: the peak stress rises (measured 1.19x at
    # least) and the mid-span sways along Y (measured 56 mm at least), which it does not at all
    # with the gantry at rest (no force out of the plane: 0).
    for r in rows:
        if r["gantry"] == "table2":
            rest = next(x for x in rows if x["gantry"] == "at_rest" and x["profile"] == r["profile"]
                        and x["payload.mass"] == r["payload.mass"] and x["payload.model"] == r["payload.model"])
            assert r["peak_stress"] > 1.1 * rest["peak_stress"]
            assert r["peak:midspan.y"] > 0.02 and rest["peak:midspan.y"] < 1e-9


def test_limit_then_resume_runs_only_the_missing_cases(fmu, tmp_path, serial_small):
    _, first = driver.run_study(SMALL, fmu, tmp_path, serial=True, progress=False, limit=5)
    assert first["ran"] == 5
    _, second = driver.run_study(SMALL, fmu, tmp_path, serial=True, progress=False)
    assert second["ran"] == 7
    _, third = driver.run_study(SMALL, fmu, tmp_path, serial=True, progress=False)
    assert third["ran"] == 0
    same(store.read(tmp_path).to_pylist(), serial_small)


def test_a_killed_study_resumes_where_it_stopped(fmu, tmp_path):
    """The command on a 2-worker LocalCluster, killed (SIGKILL, workers and all) once a few
    results are stored; the same command again runs only the missing cases, and the table equals
    an uninterrupted run."""
    study = write(tmp_path, """\
        name = "kill"
        stop_time = 12.0
        summaries = ["peak_zC", "peak_swing", "residual_swing", "settling_zC"]
        [base]
        "gantry.mode" = 0
        [vary]
        "trolley.vmax" = [1.0, 1.5, 2.0, 2.5]
        "payload.mass" = [100.0, 400.0, 700.0, 1000.0]
        "payload.model" = [0, 1]
        """)
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "gantrycrane.sweep", str(study), "--out", str(out), "--fmu", fmu,
           "--workers", "2", "--no-progress", "--no-plots"]
    proc = subprocess.Popen(cmd, cwd=ROOT, start_new_session=True, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    st = store.Store(out)
    deadline = time.monotonic() + 120
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            if (out / "parts").is_dir() and len(st.rows()) >= 6:
                break
            time.sleep(0.05)
        assert proc.poll() is None, f"the study ended before it was killed:\n{proc.stdout.read()}"
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    stored = st.rows()
    assert 6 <= len(stored) < 32, len(stored)
    done = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stdout
    assert f"32 cases, {len(stored)} already done, {32 - len(stored)} to run" in done.stdout
    rows = store.read(out).to_pylist()
    assert len(rows) == 32 and all(r["status"] == "ok" for r in rows)
    assert len({r["session"] for r in rows}) == 2
    rerun = [r for r in rows if r["session"] != stored[0]["session"]]
    assert len(rerun) == 32 - len(stored)
    assert not {r["case_id"] for r in rerun} & {r["case_id"] for r in stored}
    ref = tmp_path / "ref"
    driver.run_study(study, fmu, ref, serial=True, progress=False)
    same(rows, store.read(ref).to_pylist())


@pytest.fixture(scope="module")
def cluster():
    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as c:
        yield c.scheduler_address


def test_invalid_parameters_fail_with_the_fmu_message_and_the_study_goes_on(fmu, tmp_path,
                                                                            cluster):
    study = write(tmp_path, """\
        stop_time = 1.0
        summaries = ["peak_zC"]
        [vary]
        "payload.mass" = [100.0, -5.0, 400.0]
        "hoist.length0" = [3.0, 5.0]
        """)
    prep, stats = driver.run_study(study, fmu, tmp_path / "out", scheduler=cluster,
                                   progress=False)
    assert stats["ok"] == 4 and stats["failed"] == 2 and stats["retried"] == 0
    rows = store.read(tmp_path / "out").to_pylist()
    for r in rows:
        if r["payload.mass"] < 0:
            assert r["status"] == "failed" and r["attempts"] == 1
            assert "payload.mass = -5 is outside its range [0, unbounded]" in r["message"], r["message"]
            assert math.isnan(r["peak_zC"])
        else:
            assert r["status"] == "ok" and r["peak_zC"] > 0
    # failed cases are final: a rerun has nothing to do
    _, again = driver.run_study(study, fmu, tmp_path / "out", scheduler=cluster, progress=False)
    assert again["ran"] == 0


@pytest.mark.parametrize("where", ["serial", "cluster"])
def test_transient_errors_are_retried_up_to_the_limit_and_reported(fmu, tmp_path, cluster,
                                                                  where):
    prep = driver.Prepared(SMALL, fmu, tmp_path / "probe")
    ids = [c.id for c in prep.cases]
    fail = {ids[1]: 1, ids[4]: 2, ids[7]: 9}  # once, twice, always
    task = functools.partial(faults.flaky, fail=fail)
    kw = {"serial": True} if where == "serial" else {"scheduler": cluster}
    _, stats = driver.run_study(SMALL, fmu, tmp_path / "out", retries=2, task=task,
                                progress=False, **kw)
    assert stats["ok"] == 11 and stats["error"] == 1 and stats["retried"] == 1 + 2 + 2
    rows = {r["case_id"]: r for r in store.read(tmp_path / "out").to_pylist()}
    assert rows[ids[1]]["attempts"] == 2 and rows[ids[1]]["status"] == "ok"
    assert rows[ids[1]]["retry_log"] == "attempt 1: faults.InjectedFault: injected " \
                                         "transient fault (attempt 1)"
    assert rows[ids[4]]["attempts"] == 3 and rows[ids[4]]["status"] == "ok"
    bad = rows[ids[7]]
    assert bad["status"] == "error" and bad["attempts"] == 3
    assert bad["retry_log"].count("InjectedFault") == 3 and "attempt 3" in bad["message"]
    assert all(r["attempts"] == 1 for i, r in rows.items() if i not in fail)
    # an error (retries exhausted) is run again on resume; with no faults it completes
    _, again = driver.run_study(SMALL, fmu, tmp_path / "out", progress=False, **kw)
    assert again["ran"] == 1 and again["ok"] == 1


def test_command_line_reports_a_bad_study_file(fmu, tmp_path):
    p = write(tmp_path, 'stop_time = 1\n[vary]\n"trolley.vmx" = [1, 2]')
    done = subprocess.run([sys.executable, "-m", "gantrycrane.sweep", str(p), "--fmu", fmu, "--out",
                           str(tmp_path / "o")], cwd=ROOT, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    assert done.returncode == 2
    assert "vary.trolley.vmx: 'trolley.vmx' is not a variable of the FMU; did you mean " \
           "trolley.vmax" in done.stdout


def test_plots_of_the_small_study(fmu, tmp_path):
    driver.run_study(SMALL, fmu, tmp_path, serial=True, progress=False)
    from gantrycrane.sweep import plots

    made = plots.plot_all(tmp_path)
    names = {p.name for p in made}
    assert {"tornado.png", "linear-vs-nonlinear.png", "heatmap-peak_swing.png"} <= names
    for p in made:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    prep = driver.Prepared(SMALL, fmu, tmp_path)
    assert isinstance(prep.spec, RunSpec)


def test_store_merges_parts_keeps_the_latest_row_and_skips_an_unreadable_part(tmp_path):
    s = store.Store(tmp_path)
    s.append([{"case_id": "a", "status": "error", "x": 1.0},
              {"case_id": "b", "status": "ok", "x": 2.0}])
    s.append([{"case_id": "a", "status": "ok", "x": 3.0}])
    (s.parts / "part-zzzz-000001.parquet").write_bytes(b"not parquet")  # a torn write
    with pytest.warns(UserWarning, match="unreadable"):
        rows = {r["case_id"]: r for r in s.rows()}
    assert rows["a"]["x"] == 3.0 and rows["b"]["x"] == 2.0
    with pytest.warns(UserWarning):
        assert s.done() == {"a", "b"}


def test_time_series_are_kept_per_case_when_asked(fmu, tmp_path):
    import pyarrow.parquet as pq

    study = write(tmp_path, """\
        stop_time = 0.5
        outputs = ["midspan.z", "payload.thetaX"]
        timeseries = true
        summaries = ["peak_zC", "final:midspan.z"]
        [vary]
        "payload.mass" = [100.0, 400.0]
        """)
    driver.run_study(study, fmu, tmp_path / "out", serial=True, progress=False)
    for r in store.read(tmp_path / "out").to_pylist():
        ts = pq.read_table(tmp_path / "out" / "timeseries" / f"{r['case_id']}.parquet")
        assert ts.column_names == ["time", "midspan.z", "payload.thetaX"]
        assert ts.num_rows == 51 and ts["time"][-1].as_py() == pytest.approx(0.5)
        assert ts["midspan.z"][-1].as_py() == r["final:midspan.z"]
