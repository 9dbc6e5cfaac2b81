"""The force-causal crane drive system of OspSystemStructure.xml beside this file, run by two
masters that read the same file:

- `run_libcosim`: libcosim through libcosimpy, which expands the variable-group connections
  from the `<modelName>_OspModelDescription.xml` files beside the FMUs and evaluates the
  linear-transformation functions itself.
- `run_fmpy`: the package's fmpy master (gantrycrane.cosim.master) doing what libcosim's
  fixed-step algorithm does (Jacobi: every FMU steps from t_k with the inputs of t_k, then the
  outputs are passed on), with the connections expanded here the same way (`read_structure`).

`metrics` gives the numbers of docs/drive-system.md.
"""

from __future__ import annotations

import pathlib
import xml.etree.ElementTree as ET

import numpy as np

from ..osp import NS, read_simulators, retarget

HERE = pathlib.Path(__file__).resolve().parent
OSP = HERE / "OspSystemStructure.xml"
MD_NS = "https://open-simulation-platform.com/OspModelDescription/1.0.0"

# What a run records: (simulator, variable).
RECORD = [
    ("crane", "trolley.s"), ("crane", "trolley.v"), ("crane", "trolley.forceIn"),
    ("crane", "gantry.y"), ("crane", "gantry.v"), ("crane", "hoist.length"),
    ("crane", "hoist.liftSpeed"), ("crane", "hoist.forceIn"), ("crane", "payload.thetaX"),
    ("crane", "payload.thetaY"), ("crane", "midspan.z"), ("crane", "cable.tension"),
    ("crane", "trolley.work"), ("crane", "gantry.work"), ("crane", "hoist.work"),
    ("train", "trolley.motorTorque"), ("train", "gantry.motorTorque"),
    ("train", "hoist.motorTorque"), ("train", "trolley.electricalPower"),
    ("train", "hoist.electricalPower"), ("train", "energy.drawn"),
    ("train", "energy.regenerated"), ("drives", "trolley.vReference"),
    ("drives", "hoist.sReference"),
    # what gantrycrane.view draws (--from a CSV of the run)
    ("crane", "payload.x"), ("crane", "payload.y"), ("crane", "payload.z"),
]


def _groups(path):
    """{group name: (variables in order, nested groups in order)} of an OSP model description."""
    out = {}

    def walk(el):
        variables = [v.get("ref") for v in el if v.tag.endswith("}Variable")]
        nested = [c for c in el if not c.tag.endswith("}Variable")]
        out[el.get("name")] = (variables, [c.get("name") for c in nested])
        for c in nested:
            walk(c)

    root = ET.parse(path).getroot()
    for group in root.find(f"{{{MD_NS}}}VariableGroups"):
        walk(group)
    return out


def _group_variables(groups, name):
    variables, nested = groups[name]
    out = list(variables)
    for n in nested:
        out += _group_variables(groups, n)
    return out


def read_structure(path=OSP):
    """Simulators {name: (source, {variable: value})}, the base step and the connections
    [(out sim, out var, in sim, in var, factor, offset)]: variable connections, variable-group
    connections expanded as libcosim does (nested groups in order, each pair directed from
    the output to the input) and linear transformations."""
    from fmpy import read_model_description

    root = ET.parse(path).getroot()
    sims, causality, groups = {}, {}, {}
    for name, (source, typed) in read_simulators(root, pathlib.Path(path).parent).items():
        sims[name] = (source, {var: value for var, (_, value) in typed.items()})
        md = read_model_description(str(source))
        causality[name] = {v.name: v.causality for v in md.modelVariables}
        osp = source.parent / f"{md.modelName}_OspModelDescription.xml"
        groups[name] = _groups(osp) if osp.exists() else {}

    def directed(a, b, factor=1.0, offset=0.0):
        if causality[a[0]][a[1]] == "output":
            return (*a, *b, factor, offset)
        return (*b, *a, factor, offset)

    conns = []
    connections = root.find("osp:Connections", NS)
    functions = {f.get("name"): (float(f.get("factor", 1)), float(f.get("offset", 0)))
                 for f in (root.find("osp:Functions", NS) or [])}
    signals = {}
    for c in connections:
        tag = c.tag.split("}")[1]
        if tag == "VariableConnection":
            a, b = [(v.get("simulator"), v.get("name")) for v in c.findall("osp:Variable", NS)]
            conns.append(directed(a, b))
        elif tag == "VariableGroupConnection":
            a, b = [(g.get("simulator"), g.get("name")) for g in c.findall("osp:VariableGroup", NS)]
            va, vb = _group_variables(groups[a[0]], a[1]), _group_variables(groups[b[0]], b[1])
            if len(va) != len(vb):
                raise ValueError(f"groups {a} and {b} differ in size")
            conns += [directed((a[0], x), (b[0], y)) for x, y in zip(va, vb)]
        elif tag == "SignalConnection":
            v, sig = c.find("osp:Variable", NS), c.find("osp:Signal", NS)
            signals.setdefault(sig.get("function"), {})[sig.get("name")] = (
                v.get("simulator"), v.get("name"))
    for name, ends in signals.items():
        factor, offset = functions[name]
        conns.append((*ends["in"], *ends["out"], factor, offset))
    step = float(root.find("osp:BaseStepSize", NS).text)
    return sims, conns, step


def run_fmpy(stop_time=30.0, step=None, structure=OSP, fmu_dir=None, values=None, record=RECORD):
    """Steps the system with the package's fmpy master (gantrycrane.cosim.master) as
    libcosim's fixed-step algorithm does, recording `record` [(simulator, variable)] at every
    step as libcosim's observers see it (before the new inputs are set); {column: array}."""
    import tempfile

    from .. import master

    with tempfile.TemporaryDirectory() as tmp:
        path = retarget(structure, pathlib.Path(tmp) / "OspSystemStructure.xml", fmu_dir=fmu_dir,
                        values=values)
        sims, conns, base = read_structure(path)
    rows = master.run_fmpy(sims, conns, step or base, stop_time, record,
                           observe="before transfer")
    return _columns(rows, record)


def run_libcosim(stop_time=30.0, step=None, structure=OSP, fmu_dir=None, values=None,
                 record=RECORD):
    """Runs the system in libcosim from the structure file, recording `record` at every step;
    {column: array} (row 0 is NaN but the time: libcosim's last-value observer has values
    only after a step)."""
    import tempfile

    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    with tempfile.TemporaryDirectory() as tmp:
        path = retarget(structure, pathlib.Path(tmp) / "OspSystemStructure.xml", step, fmu_dir,
                        values)
        sims, _, base = read_structure(path)
        h = step or base
        execution = CosimExecution.from_osp_config_file(osp_path=str(path))
        observer = CosimObserver.create_last_value()
        execution.add_observer(observer=observer)
        index = {s: execution.slave_index_from_instance_name(s) for s in sims}
        refs = {s: {v.name.decode(): v.reference for v in execution.slave_variables(slave_index=index[s])}
                for s in sims}
        # One observer call per simulator and step: its variables and their columns.
        batches = [(index[sim], [refs[sim][v] for s, v in record if s == sim],
                    [1 + j for j, (s, _) in enumerate(record) if s == sim]) for sim in sims]
        batches = [b for b in batches if b[1]]
        n = int(round(stop_time / h))
        rows = np.full((n + 1, len(record) + 1), np.nan)
        rows[:, 0] = np.arange(n + 1) * h
        for k in range(1, n + 1):
            if not execution.step(step_count=1):
                raise RuntimeError(f"libcosim failed the step to t = {k * h} s")
            for slave, references, columns in batches:
                rows[k, columns] = observer.last_real_values(
                    slave_index=slave, variable_references=references)
    return _columns(rows, record)


def _columns(rows, record):
    out = {"time": rows[:, 0]}
    for j, (s, v) in enumerate(record):
        out[f"{s}.{v}"] = rows[:, j + 1]
    return out
