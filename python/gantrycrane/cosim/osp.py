"""What both drive systems read from an OSP system structure the same way."""

from __future__ import annotations

import pathlib
import xml.etree.ElementTree as ET

NS = {"osp": "http://opensimulationplatform.com/MSMI/OSPSystemStructure"}

_PARSE = {"Real": float, "Integer": int, "Boolean": lambda t: t in ("true", "1")}


def read_simulators(root, base):
    """{name: (source path resolved against `base`, {variable: (type, value)})} of the
    structure's root element."""
    sims = {}
    for s in root.find("osp:Simulators", NS):
        values = {}
        iv = s.find("osp:InitialValues", NS)
        for v in (iv if iv is not None else []):
            (typed,) = list(v)
            kind = typed.tag.split("}")[1]
            values[v.get("variable")] = (kind, _PARSE[kind](typed.get("value")))
        sims[s.get("name")] = ((pathlib.Path(base) / s.get("source")).resolve(), values)
    return sims


def retarget(path, out, step=None, fmu_dir=None, values=None):
    """A copy of the structure at `path` written to `out` (what libcosim then loads): with base
    step `step` if given, its sources absolute, taken from `fmu_dir` if given (another build
    of the FMUs, with any OSP model descriptions beside them), and the initial values
    `values` set: {simulator: {variable: value or (type, value)}}; an untyped value keeps the
    type of the one it replaces, or is Real."""
    ET.register_namespace("", NS["osp"])
    tree = ET.parse(path)
    root = tree.getroot()
    if step is not None:
        root.find("osp:BaseStepSize", NS).text = repr(step)
    for s in root.find("osp:Simulators", NS):
        source = (pathlib.Path(path).parent / s.get("source")).resolve()
        if fmu_dir is not None:
            source = pathlib.Path(fmu_dir).resolve() / source.name
        s.set("source", str(source))
        _set_initial_values(s, (values or {}).get(s.get("name"), {}))
    tree.write(out, encoding="utf-8", xml_declaration=True)
    return out


def _set_initial_values(simulator, values):
    if not values:
        return
    q = f"{{{NS['osp']}}}"
    block = simulator.find("osp:InitialValues", NS)
    if block is None:
        block = ET.SubElement(simulator, q + "InitialValues")
    existing = {v.get("variable"): v for v in block}
    for name, value in values.items():
        element = existing.get(name)
        if element is None:
            element = ET.SubElement(block, q + "InitialValue", variable=name)
            kind = "Real"
        else:
            (old,) = list(element)
            kind = old.tag.split("}")[1]
            element.remove(old)
        if isinstance(value, tuple):
            kind, value = value
        text = ("true" if value else "false") if kind == "Boolean" else repr(value)
        ET.SubElement(element, q + kind, value=text)
