"""A table of bad inputs: each gets the documented status and a log message naming the
variable, and the instance stays usable (or, for instantiation, is cleanly refused)."""

import math

import pytest
from fmpy.fmi1 import FMICallException

from conftest import Slave

ERROR = 3


def vref(md, name):
    return next(v.valueReference for v in md.modelVariables if v.name == name)


def in_init(slave):
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()


def stepping(slave):
    in_init(slave)
    slave.fmu.exitInitializationMode()


# (case, state to reach, call(fmu, ref), words the error message must contain)
CASES = [
    ("NaN input", stepping, lambda f, r: f.setReal([r("trolley.accelerationIn")], [math.nan]), ["trolley.accelerationIn", "finite"]),
    ("infinite input", stepping, lambda f, r: f.setReal([r("hoist.accelerationIn")], [math.inf]), ["hoist.accelerationIn"]),
    ("negative mass", in_init, lambda f, r: (f.setReal([r("payload.mass")], [-5.0]), f.exitInitializationMode()), ["payload.mass", "-5"]),
    ("zero elements", in_init, lambda f, r: (f.setInteger([r("frame.nTop")], [0]), f.exitInitializationMode()), ["frame.nTop"]),
    ("negative elements", in_init, lambda f, r: f.setInteger([r("frame.nLeg")], [-1]), ["frame.nLeg"]),
    ("out-of-range trolley mode", in_init, lambda f, r: f.setInteger([r("trolley.mode")], [9]), ["trolley.mode", "[0, 4]", "4 force"]),
    ("out-of-range payload model", in_init, lambda f, r: f.setInteger([r("payload.model")], [2]), ["payload.model", "[0, 1]", "1 linear"]),
    ("cable length 0", in_init, lambda f, r: (f.setReal([r("hoist.length0")], [0.0]), f.exitInitializationMode()), ["hoist.length0"]),
    ("zero brake deceleration", in_init, lambda f, r: (f.setReal([r("trolley.brakeDecel")], [0.0]), f.exitInitializationMode()), ["trolley.brakeDecel", "> 0"]),
    ("rope limit below the start length", in_init, lambda f, r: (f.setReal([r("hoist.maxLength")], [2.0]), f.exitInitializationMode()), ["hoist.maxLength", "hoist.length0"]),
    ("emergency stop set as a Real", stepping, lambda f, r: f.setReal([r("emergencyStop")], [1.0]), ["emergencyStop", "Boolean"]),
    ("parameter set after init", stepping, lambda f, r: f.setReal([r("frame.L")], [10.0]), ["frame.L", "fmi2ExitInitializationMode"]),
    ("wrong communication point", stepping, lambda f, r: f.doStep(currentCommunicationPoint=1.0, communicationStepSize=0.01), ["currentCommunicationPoint"]),
    ("negative step", stepping, lambda f, r: f.doStep(currentCommunicationPoint=0.0, communicationStepSize=-0.01), ["communicationStepSize"]),
    ("zero step", stepping, lambda f, r: f.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.0), ["communicationStepSize"]),
    ("set an output", stepping, lambda f, r: f.setReal([r("midspan.z")], [1.0]), ["midspan.z", "output"]),
    ("unknown value reference", stepping, lambda f, r: f.getReal([987654]), ["987654"]),
]


@pytest.mark.parametrize("case,reach,call,words", CASES, ids=[c[0] for c in CASES])
def test_bad_input_is_an_error_naming_the_variable(md, unzipdir, case, reach, call, words):
    slave = Slave(md, unzipdir, name=case)
    reach(slave)
    slave.errors()
    r = lambda name: vref(md, name)
    with pytest.raises(FMICallException) as failure:
        call(slave.fmu, r)
    assert failure.value.status == ERROR
    errors = slave.errors()
    assert len(errors) == 1, errors
    for w in words:
        assert w in errors[0], f"{errors[0]!r} does not mention {w!r}"
    # Still usable: a clean run from a reset reproduces a fresh instance's.
    slave.fmu.reset()
    stepping(slave)
    slave.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    assert slave.fmu.getReal([r("payload.mass")]) == [400.0]
    slave.fmu.terminate()
    slave.free()


def test_a_refused_step_leaves_the_instance_stepping_on(md, unzipdir):
    slave = Slave(md, unzipdir)
    stepping(slave)
    with pytest.raises(FMICallException):
        slave.fmu.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.01)
    slave.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    slave.free()


def test_a_step_the_model_refuses_is_an_error_and_the_instance_keeps_its_last_good_state(md, unzipdir):
    slave = Slave(md, unzipdir)
    in_init(slave)
    slave.fmu.setReal([vref(md, "solver.dt")], [1e-6])
    slave.fmu.exitInitializationMode()
    slave.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-4)
    z = slave.fmu.getReal([vref(md, "midspan.z")])
    slave.errors()
    with pytest.raises(FMICallException) as failure:
        slave.fmu.doStep(currentCommunicationPoint=1e-4, communicationStepSize=100.0)
    assert failure.value.status == ERROR
    (error,) = slave.errors()
    assert "internal steps" in error and "solver.dt" in error
    assert slave.fmu.getReal([vref(md, "midspan.z")]) == z
    slave.fmu.doStep(currentCommunicationPoint=1e-4, communicationStepSize=1e-4)
    slave.free()


def test_a_wrong_guid_is_refused_with_a_message(md, unzipdir):
    # Keep the object whose __init__ fails: its logger has recorded the refusal.
    recorder = Slave.__new__(Slave)
    with pytest.raises(Exception, match="Failed to instantiate"):
        recorder.__init__(md, unzipdir, guid="{00000000-0000-0000-0000-000000000000}")
    assert any("fmuGUID" in m and s == ERROR for (s, _, m) in recorder.messages), recorder.messages


@pytest.mark.parametrize("start", [0.0, 1000.0])
def test_the_communication_point_may_be_off_by_1e_9_s_plus_1e_9_of_the_time_since_the_start(md, unzipdir, start):
    """docs/fmi.md: the communication point must be within 1e-9 s (1 + |t - startTime|) of the
    FMU's time, the shell's check and the model's alike (before, the shell allowed 1e-9 |t|,
    1e-6 s at t = 1000 s, and the model then refused what the shell had let through); 0.9 of it
    is accepted, 1.1 refused, and the step runs from the point given."""
    slave = Slave(md, unzipdir)
    slave.fmu.setupExperiment(startTime=start)
    slave.fmu.enterInitializationMode()
    slave.fmu.exitInitializationMode()
    t = start
    for side in (1.0, -1.0):
        tolerance = 1e-9 + 1e-9 * abs(t - start)
        with pytest.raises(FMICallException):
            slave.fmu.doStep(currentCommunicationPoint=t + side * 1.1 * tolerance, communicationStepSize=0.01)
        (error,) = slave.errors()
        assert "currentCommunicationPoint" in error
        point = t + side * 0.9 * tolerance
        slave.fmu.doStep(currentCommunicationPoint=point, communicationStepSize=0.01)
        assert slave.errors() == []
        t = point + 0.01
    slave.free()
