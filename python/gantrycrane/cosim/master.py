"""The package's one fmpy co-simulation master, for every system of FMUs here (the
acceleration-driven drive system, the force-causal one): FMU2Slave instances from the package's
FMU runner (gantrycrane.fmu), stepped at a fixed communication step on libcosim's time points
(integer nanoseconds, as doubles), with libcosim's initialization (every connection passed once
in initialization mode).

- `algorithm="jacobi"` is libcosim's fixed-step algorithm: every FMU steps from t_k with the
  inputs it got at t_k, then every output is passed on. `"gauss-seidel"` steps the FMUs one
  after the other in `order`, each passing its outputs on before the next steps (an O(h)
  smaller coupling delay).
- `observe` says when the recorded values are read: `"after transfer"` (once the new inputs
  are set) or `"before transfer"` (as libcosim's observers see it: an output that depends on
  an input directly, such as the drive train's torque, shows the input of the step taken).
"""

from __future__ import annotations

import contextlib

import numpy as np

ALGORITHMS = ("jacobi", "gauss-seidel")
OBSERVE = ("after transfer", "before transfer")


def run_fmpy(sims, conns, h, stop_time, record, algorithm="jacobi", order=None,
             observe="after transfer"):
    """Steps the system to `stop_time` and returns the rows [t, record...] at every point.

    sims: {name: (FMU path, {variable: value})}; conns: [(out sim, out var, in sim, in var,
    factor, offset)], the value passed as is when factor is None, else as factor x + offset
    (OSP's linear transformation); record: [(sim, variable)]; order: the simulators in
    Gauss-Seidel's order (default: as in `sims`)."""
    from ..fmu import Model

    if algorithm not in ALGORITHMS:
        raise ValueError(f"unknown algorithm {algorithm!r} (one of {', '.join(ALGORITHMS)})")
    if observe not in OBSERVE:
        raise ValueError(f"observe {observe!r}: one of {', '.join(OBSERVE)}")
    if algorithm == "gauss-seidel" and observe != "after transfer":
        raise ValueError("Gauss-Seidel passes each output on as it steps: observe 'after transfer'")
    with contextlib.ExitStack() as stack:
        slaves, refs = {}, {}
        for name, (source, values) in sims.items():
            model = Model.open(source)
            slaves[name] = stack.enter_context(model.instance(
                values, name=name, logging_on=False, initialize=False))
            refs[name] = {v.name: (v.valueReference, v.type) for v in model.md.modelVariables}
            slaves[name].enterInitializationMode()
        system = _System(slaves, refs, conns)
        system.transfer()
        for f in slaves.values():
            f.exitInitializationMode()
        return system.run(h, stop_time, record, algorithm, order or list(sims), observe)


class _System:
    """The instances, their variables {sim: {name: (vr, type)}} and the connections."""

    def __init__(self, slaves, refs, conns):
        self.slaves, self.refs, self.conns = slaves, refs, conns

    def get(self, sim, var):
        vr, kind = self.refs[sim][var]
        f = self.slaves[sim]
        if kind == "Real":
            return f.getReal([vr])[0]
        if kind == "Integer":
            return float(f.getInteger([vr])[0])
        return float(f.getBoolean([vr])[0])

    def transfer(self, source=None):
        """Passes the outputs of `source` (every simulator's if None) to their inputs: all
        read first, then all set."""
        values = [(c, self.get(c[0], c[1])) for c in self.conns if source in (None, c[0])]
        for (_, _, sim, var, factor, offset), x in values:
            self.slaves[sim].setReal([self.refs[sim][var][0]],
                                     [x if factor is None else factor * x + offset])

    def run(self, h, stop_time, record, algorithm, order, observe):
        n = int(round(stop_time / h))
        rows = np.empty((n + 1, len(record) + 1))
        h_ns = int(round(h * 1e9))
        rows[0] = [0.0] + [self.get(s, v) for s, v in record]
        for k in range(n):
            t, t_next = k * h_ns / 1e9, (k + 1) * h_ns / 1e9
            if algorithm == "jacobi":
                for f in self.slaves.values():
                    f.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
                if observe == "before transfer":
                    rows[k + 1] = [t_next] + [self.get(s, v) for s, v in record]
                self.transfer()
            else:
                for sim in order:
                    self.slaves[sim].doStep(currentCommunicationPoint=t,
                                            communicationStepSize=t_next - t)
                    self.transfer(source=sim)
            if observe == "after transfer":
                rows[k + 1] = [t_next] + [self.get(s, v) for s, v in record]
        return rows
