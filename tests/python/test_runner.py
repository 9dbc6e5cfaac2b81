

def test_the_lean_loop_equals_fmpys_own_calls_bit_for_bit(model, md, unzipdir, outputs):
    """The runner's loop (the C functions called directly, arrays built once) against fmpy's
    FMU2Slave wrappers stepping the same grid: the same bits, -0.0 and NaN included."""
    from conftest import Slave, bits, step_run

    params = {"trolley.mode": 1, "trolley.s1": 6.0, "trolley.vmax": 2.0, "trolley.accel": 1.0,
              "trolley.decel": 1.0, "payload.model": 0, "options.planar": False}
    reals, bools = outputs
    res = model.simulate(params, 2.0, 0.01, [v.name for v in reals + bools])
    assert res.error is None
    s = Slave(md, unzipdir)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        model.set(s.fmu, params)
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
        ref = step_run(s.fmu, outputs, 0.0, 0.01, 200)
    finally:
        s.free()
    got = [[bits(x) for x in row] for row in res.values[1:]]
    assert got == ref
