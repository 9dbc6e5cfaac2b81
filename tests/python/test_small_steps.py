"""The FMU under the communication steps real masters use, through fmpy and libcosim: the
issue's own reproduction (fmpy's FMU2Slave, the master accumulating t += h), the planar V3 case
that returned garbage, libcosim at 1 ms against fmpy, and every scenario of the paper study
(gantrycrane.paper) at a 1 ms step against its 10 ms run. The convergence order and the agreement of
three clocks to 4e-10 are checked through the C ABI in tests/communication_steps.rs; here the
point is that real importers reach the end of every run with no alarm the physics does not
raise, and that libcosim and fmpy agree as closely."""


import numpy as np
import pytest
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import Slave
from gantrycrane.paper import FIGURES, common

G, PAYLOAD = 9.81, 400.0
WATCHED = ["midspan.z", "midspan.x", "payload.thetaX", "payload.thetaY", "cable.tension",
           "contact.fz", "base.Rz", "drive.trolleyForce"]
ALARMS = ["flag.slackCable", "flag.notConverged"]


def run_accumulating(md, unzipdir, h, stop, start=None):
    """fmpy's FMU2Slave stepped as in the issue: t += h, a step of h each time. Returns the
    watched outputs at every step, the alarms ever raised and the warnings logged."""
    vr = {v.name: v for v in md.modelVariables}
    slave = Slave(md, unzipdir)
    fmu = slave.fmu
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for name, value in (start or {}).items():
        v = vr[name]
        if v.type == "Real":
            fmu.setReal([v.valueReference], [float(value)])
        elif v.type == "Integer":
            fmu.setInteger([v.valueReference], [int(value)])
        else:
            fmu.setBoolean([v.valueReference], [bool(value)])
    fmu.exitInitializationMode()
    refs = [vr[n].valueReference for n in WATCHED]
    alarm_refs = [vr[n].valueReference for n in ALARMS]
    rows, raised, t = [], set(), 0.0
    try:
        while t < stop - 1e-9:
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
            rows.append(fmu.getReal(refs))
            for name, flag in zip(ALARMS, fmu.getBoolean(alarm_refs)):
                if flag:
                    raised.add(name)
        warnings = [m for (s, _, m) in slave.messages if s >= 1]
        assert not slave.errors()
    finally:
        slave.free()
    return np.array(rows), raised, warnings


@pytest.mark.parametrize("h", [1e-3, 5e-4, 1e-4])
def test_the_default_scenario_runs_through_the_trolley_stop_at_small_steps(md, unzipdir, h):
    # The reproduction: at 1 ms the cable went "slack" at 8.000 s with -5e8 N and the
    # next step failed; 0.5 ms failed at 4.0 s and 0.1 ms at 2.2 s.
    rows, raised, warnings = run_accumulating(md, unzipdir, h, 9.0)
    assert not raised, raised
    assert not warnings, warnings[:3]
    tension = rows[:, WATCHED.index("cable.tension")]
    weight = PAYLOAD * G
    assert 0.8 * weight < tension.min() and tension.max() < 1.3 * weight, (tension.min(), tension.max())


def test_the_planar_frame_on_profile_v3_keeps_its_tension_in_range_at_half_a_millisecond(md, unzipdir):
    start = {"options.planar": True, "gantry.mode": 0, "trolley.vmax": 3.0, "trolley.accel": 1.5,
             "trolley.decel": 1.5}
    fine, raised, warnings = run_accumulating(md, unzipdir, 5e-4, 8.0, start)
    coarse, _, _ = run_accumulating(md, unzipdir, 1e-2, 8.0, start)
    assert not raised and not warnings, (raised, warnings[:3])
    i = WATCHED.index("cable.tension")
    # Before, the tension reached five orders of magnitude beyond its 10 ms range.
    assert abs(fine[:, i].max() - coarse[:, i].max()) < 0.01 * coarse[:, i].max()
    assert abs(fine[:, i].min() - coarse[:, i].min()) < 0.01 * coarse[:, i].max()


def test_libcosim_at_one_millisecond_agrees_with_fmpy(fmu, md, unzipdir):
    # libcosim names integer nanoseconds; fmpy here accumulates t += h. Same times up to
    # rounding: measured 1.7e-11 of the peaks at most over 9 s. Held to 1e-10, the coupling
    # iteration's tolerance (solver.tolerance), within which two runs started a rounding apart
    # may stop.
    n, h_ns = 9000, 1_000_000
    vr = {v.name: v.valueReference for v in md.modelVariables}
    execution = CosimExecution.from_step_size(step_size=h_ns)
    index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu, instance_name="crane"))
    observer = CosimObserver.create_time_series()
    execution.add_observer(observer=observer)
    refs = [vr[name] for name in WATCHED]
    for ref in refs:
        observer.start_time_series(index, value_reference=ref, variable_type=CosimVariableType.REAL)
    assert execution.step(step_count=n), "libcosim failed to step the FMU at 1 ms"
    rows, _, _ = run_accumulating(md, unzipdir, 1e-3, n * 1e-3)
    for k, (name, ref) in enumerate(zip(WATCHED, refs)):
        _, _, values = observer.time_series_real_samples(
            slave_index=index, value_reference=ref, from_step=1, sample_count=n)
        values = np.array(values)
        assert len(values) == n, name
        peak = np.abs(rows[:, k]).max()
        difference = np.abs(values - rows[:, k]).max() / peak
        print(f"libcosim vs fmpy at 1 ms, {name}: {difference:.1e} of the peak")
        assert difference < 1e-10, (name, difference)


class Recorder(common.Crane):
    """The study's FMU runner, recording every parameter set the figure modules simulate."""

    def __init__(self, fmu_path):
        super().__init__(fmu_path, verbose=False)
        self.scenarios = {}

    def run(self, label, start, stop, h=0.01, tag=""):
        self.scenarios.setdefault(tuple(sorted(start.items())), f"{tag} {label}")
        return super().run(label, start, stop, h=h, tag=tag)


def test_the_period_correction_keeps_the_free_sway_in_phase_through_fmpy(md, unzipdir):
    # Fig. 9's V3 case (planar, 500 kg trolley, no payload) at the master's 10 ms: after the
    # stop at 6 s the frame's sway swings free, and the plain step's period error puts the
    # drive force 2.6 % of its peak off a converged run (docs/model.md, "Period of the resolved
    # modes"); solver.periodCorrection, set through fmpy, takes it to 2.8e-3 (corner_forces.rs).
    start = {"options.planar": True, "gantry.mode": 0, "payload.mass": 0.0,
             "trolley.mass": 500.0, "trolley.s1": 12.0, "trolley.vmax": 3.0,
             "trolley.accel": 1.5, "trolley.decel": 1.5}
    force = WATCHED.index("drive.trolleyForce")
    fine, _, _ = run_accumulating(md, unzipdir, 0.01, 10.0, {**start, "solver.dt": 0.0005})
    peak = np.abs(fine[:, force]).max()
    errors = {}
    for corrected in (True, False):
        rows, raised, _ = run_accumulating(
            md, unzipdir, 0.01, 10.0, {**start, "solver.periodCorrection": corrected})
        assert not raised, raised
        errors[corrected] = np.abs(rows[:, force] - fine[:, force]).max() / peak
    print(f"drive force off the 0.5 ms run: {errors[True]:.2e} corrected, {errors[False]:.2e} plain")
    assert errors[False] > 2e-2, errors
    assert errors[True] < min(5e-3, errors[False] / 3.0), errors


def test_the_smooth_contact_field_leaves_the_cruise_quiet_through_fmpy(md, unzipdir):
    # The default move at the master's 10 ms: in the cruise (4.2-5.9 s) the trolley crosses a
    # node of the top beam every 0.2 s. With the element's linear axial functions
    # (options.smoothContact = false, set through fmpy) the axial share of the contact load
    # kinks at each node and the drive force rings after every crossing (docs/model.md, "The
    # contact interpolation"); the smooth field takes its period-2 content down to the 10 ms
    # step's own (tests/node_crossings.rs: 196 -> 2.3 times the reference's between crossings).
    # Measured over the whole cruise, crossings included: 4.84e-7 of the peak smooth, 1.71e-5
    # with the element's functions (35 times).
    force = WATCHED.index("drive.trolleyForce")
    content = {}
    for smooth in (True, False):
        rows, raised, _ = run_accumulating(
            md, unzipdir, 0.01, 6.0, {"options.smoothContact": smooth})
        assert not raised, raised
        cruise = rows[419:590, force]  # t = 4.2 ... 5.9 s (rows[k] at (k + 1) h)
        fourth = cruise[:-4] - 4 * cruise[1:-3] + 6 * cruise[2:-2] - 4 * cruise[3:-1] + cruise[4:]
        content[smooth] = np.sqrt(np.mean(fourth ** 2)) / np.abs(rows[:, force]).max()
    print(f"drive force's fourth differences in the cruise: {content[True]:.2e} smooth, "
          f"{content[False]:.2e} the element's functions")
    assert content[False] > 20 * content[True], content


@pytest.fixture(scope="module")
def study_scenarios(fmu, tmp_path_factory):
    """Every scenario of every figure module (the full sets of profiles and masses, simulated
    for 3 s each; the free-swing threshold study needs 10 s to count its periods)."""
    recorder = Recorder(fmu)
    out = tmp_path_factory.mktemp("study-scenarios")
    for name in FIGURES:
        module = __import__(f"gantrycrane.paper.{name}", fromlist=["run"])
        module.run(recorder, out, reduced=False, stop=10.0 if name == "threshold" else 3.0)
    return recorder


def away_from_jumps(run, settle=0.1, corner_settle=0.5):
    """The 10 ms samples of a run not within `settle` after a jump of its forcing, the trolley
    crossing a node of the top beam (30 elements of 0.4 m), or within `corner_settle` after a
    change of the trolley's acceleration or the gantry's (a profile corner, the start). Right
    after a node crossing the forces carry the integrator's decaying transient of the
    unresolved modes, which decays per step; after a corner the model's settling window
    (0.15 s at 10 and 5 ms, docs/model.md) follows what it excites at 1-2 ms steps and leaves
    the regular step the modes it stops following at 15 % of their transient, which take a few
    tenths of a second more to decay: there the coarse run gains most from the window, and the
    fall as the step halves is not yet of second order."""
    t = run.t
    s, a, v = run["trolley.s"], run["trolley.a"], run["gantry.v"]
    gantry_a = np.diff(v) / np.diff(t)
    corners = [t[0]]  # the start from rest
    corners += list(t[1:][np.abs(np.diff(a)) > 1e-9])
    corners += list(t[1:-1][np.abs(np.diff(gantry_a)) > 1e-6])
    crossings = list(t[1:][np.floor(s[1:] / 0.4) != np.floor(s[:-1] / 0.4)])
    keep = np.ones(len(t), dtype=bool)
    for jumps, after in ((corners, corner_settle), (crossings, settle)):
        for j in jumps:
            keep &= ~((t >= j - 0.01) & (t <= j + after))
    return keep


def test_every_study_scenario_runs_at_one_millisecond_and_converges_to_it(study_scenarios):
    # Through the trolley's stop at 8 s (V2) or later corners, each scenario at a 1 ms step must
    # end like its 10 ms and 5 ms runs: no alarm they do not raise, no difference beyond a tenth
    # of a peak anywhere, and away from the forcing's jumps the coarser runs approaching the
    # 1 ms run as the step halves, never moving away from it (the order itself is measured in
    # tests/communication_steps.rs and model/tests/reference_histories.rs).
    crane = study_scenarios
    print(f"{len(crane.scenarios)} study scenarios")
    assert len(crane.scenarios) >= 20, len(crane.scenarios)
    for key, label in crane.scenarios.items():
        start = dict(key)
        runs = {h: crane.run(f"{label} {h * 1e3:g} ms", start, 9.0, h=h) for h in (0.01, 0.005, 0.001)}
        fine = runs[0.001]
        for flag in common.FLAGS:
            assert fine.flag(flag) <= runs[0.01].flag(flag), (label, flag)
        keep = away_from_jumps(runs[0.01])
        for name in ["midspan.z", "midspan.x", "payload.thetaX", "cable.tension", "contact.fz"]:
            reference = fine[name][::10]
            assert np.all(np.isfinite(fine[name])), (label, name)
            peak = np.abs(reference).max()
            if peak < 1e-9:
                continue  # no payload, or no swing
            e10 = np.abs(runs[0.01][name] - reference) / peak
            e5 = np.abs(runs[0.005][name][::2] - reference) / peak
            assert e10.max() < 0.1, (label, name, e10.max())
            d10, d5 = e10[keep].max(), e5[keep].max()
            # Second order gives 4. Measured over the 47 scenarios with the period correction
            # of the resolved modes (docs/model.md): displacements and angles 2.78 to 7.8 (held
            # above 2.5 where the 10 ms error is above round-off, 1e-9); the forces 2.51 to 4.2
            # where their error is above 1e-4 of the peak (held above 2.0), and where it is
            # between 1e-5 and 1e-4 at least 1.72 (fig. 9 V1's contact force, 5.1e-5; held
            # above 1.5). The correction takes the sways' period error, the leading term at
            # 10 ms, out of the coarse runs, so what is left falls less regularly from 10 to
            # 5 ms (without it, 3.2 to 4.95 for displacements, 2.5 to 4.7 for forces). Before
            # the settling windows after corners the forces fell by 1.26 to 4: 1.26 for the
            # contact force after fig. 8's 900 m/s^2 braking pulse, 1.5 in fig. 9 and 12, the
            # ringing after corners that neither 10 nor 5 ms resolved.
            if name in ("contact.fz", "cable.tension"):
                if d10 >= 1e-4:
                    assert d5 < d10 / 2.0, (label, name, d10, d5)
                elif d10 >= 1e-5:
                    assert d5 < d10 / 1.5, (label, name, d10, d5)
            else:
                assert d10 < 1e-9 or d5 < d10 / 2.5, (label, name, d10, d5)
        warnings = [m for (s, _, m) in fine.messages if s >= 1 and "slack" in m]
        assert not warnings or runs[0.01].flag("flag.slackCable"), (label, warnings[:2])
