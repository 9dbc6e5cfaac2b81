"""The packaged FMU in libcosim (through libcosimpy), the master that reads every variable
in initialization mode, rounds times to nanoseconds and caches FMUs by guid."""

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import Slave, bits, read_outputs

H_NS = 10_000_000  # 0.01 s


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

    # fmpy with libcosim's time points: integer nanoseconds.
    slave = Slave(md, unzipdir)
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    slave.fmu.exitInitializationMode()
    for k in range(n):
        slave.fmu.doStep(currentCommunicationPoint=k * H_NS * 1e-9, communicationStepSize=H_NS * 1e-9)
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
