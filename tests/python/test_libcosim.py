"""The packaged FMU in libcosim (through libcosimpy), the master that reads every variable
in initialization mode, rounds times to nanoseconds and caches FMUs by guid."""

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

from conftest import Slave, bits, read_outputs

H_NS = 10_000_000  # 0.01 s

log_output_level(CosimLogLevel.WARNING)


def libcosim_time(ns):
    """libcosim's double time point: std::chrono's nanoseconds to seconds, count / 1e9."""
    return ns / 1e9


def test_libcosim_runs_the_fmu_and_agrees_with_fmpy_stepping_the_same_way(fmu, md, unzipdir, outputs):
    n = 200
    execution = CosimExecution.from_step_size(step_size=H_NS)
    index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu, instance_name="crane"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    assert execution.step(step_count=n), "libcosim failed to step the FMU"
    reals, bools = outputs
    cosim = list(observer.last_real_values(slave_index=index, variable_references=[v.valueReference for v in reals]))
    cosim += [float(b) for b in observer.last_boolean_values(slave_index=index, variable_references=[v.valueReference for v in bools])]

    # fmpy with libcosim's time points (integer nanoseconds as doubles) and step sizes (the
    # difference of two such time points).
    slave = Slave(md, unzipdir)
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    slave.fmu.exitInitializationMode()
    for k in range(n):
        t, t_next = libcosim_time(k * H_NS), libcosim_time((k + 1) * H_NS)
        slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
    expected = read_outputs(slave.fmu, outputs)
    slave.free()
    assert [bits(x) for x in cosim] == [bits(x) for x in expected]


def test_libcosim_reads_and_sets_initial_values(fmu, md):
    execution = CosimExecution.from_step_size(step_size=H_NS)
    index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu, instance_name="crane"))
    mass = next(v.valueReference for v in md.modelVariables if v.name == "payload.mass")
    assert execution.real_initial_value(slave_index=index, variable_reference=mass, value=250.0)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    assert execution.step(step_count=3)
    assert list(observer.last_real_values(slave_index=index, variable_references=[mass])) == [250.0]
    variables = execution.slave_variables(slave_index=index)
    assert len(variables) == len(md.modelVariables)
