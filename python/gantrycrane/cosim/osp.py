"""What both drive systems read from an OSP system structure the same way."""

from __future__ import annotations

import pathlib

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
