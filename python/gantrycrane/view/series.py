"""The ParaView time series: DIR/crane.pvd, a collection of one .vtu piece per written time
(DIR/crane/crane-NNNNN.vtu, VTK's XML unstructured grid through meshio, no VTK needed).

Each piece has 73 points, in the ground frame:
  0..70  the frame's stations at their undeformed positions (x0, gantry.y, z0);
  71     the trolley, on the deflected beam (true position);
  72     the payload (payload.x, payload.y, payload.z);
and the cells: 70 lines along the frame, one line trolley -> payload (the cable), one vertex
each for the trolley and the payload. Point data `displacement` [m] is the stations' elastic
displacement at true scale (ParaView's Warp By Vector exaggerates it), zero at the trolley and
the payload, whose positions are already true; cell data `part` is 0 frame, 1 cable,
2 trolley, 3 payload. No bending-moment field: the FMU gives the moment at mid-span only.
"""

import pathlib
from xml.sax.saxutils import quoteattr

import meshio
import numpy as np

from .scene import STATIONS

TROLLEY, PAYLOAD = STATIONS, STATIONS + 1
FRAME, CABLE, TROLLEY_PART, PAYLOAD_PART = 0, 1, 2, 3


def cells():
    lines = np.array([[k, k + 1] for k in range(STATIONS - 1)] + [[TROLLEY, PAYLOAD]])
    vertices = np.array([[TROLLEY], [PAYLOAD]])
    part = [np.array([FRAME] * (STATIONS - 1) + [CABLE]), np.array([TROLLEY_PART, PAYLOAD_PART])]
    return [("line", lines), ("vertex", vertices)], {"part": part}


def points(scene):
    """(points [n, 73, 3], displacement [n, 73, 3]) at every recorded time."""
    n = len(scene)
    p = np.empty((n, STATIONS + 2, 3))
    p[:, :STATIONS] = scene.stations()
    p[:, TROLLEY] = scene.trolley()
    p[:, PAYLOAD] = scene.payload
    d = np.zeros_like(p)
    d[:, :STATIONS] = scene.u
    return p, d


def write(scene, out, indices=None, name="crane"):
    """Writes out/<name>.pvd and its pieces out/<name>/<name>-NNNNN.vtu at the recorded times
    `indices` (default: all); removes the pieces of an earlier series of that name. Returns
    the .pvd's path."""
    out = pathlib.Path(out)
    pieces = out / name
    pieces.mkdir(parents=True, exist_ok=True)
    for old in pieces.glob(f"{name}-*.vtu"):
        old.unlink()
    idx = np.arange(len(scene)) if indices is None else np.asarray(indices)
    p, d = points(scene)
    blocks, cell_data = cells()
    entries = []
    for j, i in enumerate(idx):
        piece = pieces / f"{name}-{j:05d}.vtu"
        mesh = meshio.Mesh(p[i], blocks, point_data={"displacement": d[i]}, cell_data=cell_data)
        meshio.write(piece, mesh, file_format="vtu")
        rel = piece.relative_to(out).as_posix()
        entries.append(f'    <DataSet timestep="{float(scene.t[i])!r}" part="0" file={quoteattr(rel)}/>')
    pvd = out / f"{name}.pvd"
    pvd.write_text('<?xml version="1.0"?>\n'
                   '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">\n'
                   '  <Collection>\n' + "\n".join(entries) + "\n  </Collection>\n</VTKFile>\n")
    return pvd


def read(pvd):
    """[(time, meshio.Mesh)] of a written series, in its order."""
    import xml.etree.ElementTree as ET

    pvd = pathlib.Path(pvd)
    return [(float(e.get("timestep")), meshio.read(pvd.parent / e.get("file")))
            for e in ET.parse(pvd).getroot().iter("DataSet")]
