"""The steps/*.vtp files of a run (ASCII VTK PolyData, output/vtk_writer.h) as NumPy arrays."""
from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np


def _array(node) -> np.ndarray:
    kind = np.int64 if node.get("type", "").startswith(("Int", "UInt")) else np.float64
    values = np.array((node.text or "").split(), dtype=kind)
    n = int(node.get("NumberOfComponents", "1"))
    return values.reshape(-1, n) if n > 1 else values


def read_vtp(path: str):
    """(points (n, 3), triangles (m, 3), point fields {name: array}, cell fields {name: array})."""
    piece = ET.parse(path).getroot().find("PolyData/Piece")
    if piece is None:
        raise ValueError("%s: not a VTK PolyData file" % path)
    points = _array(piece.find("Points/DataArray"))
    polys = {a.get("Name"): _array(a) for a in piece.findall("Polys/DataArray")}
    offsets = polys["offsets"]
    if len(offsets) and not np.all(np.diff(np.concatenate([[0], offsets])) == 3):
        raise ValueError("%s: polygons other than triangles" % path)
    triangles = polys["connectivity"].reshape(-1, 3)
    point_fields = {a.get("Name"): _array(a) for a in piece.findall("PointData/DataArray")}
    cell_fields = {a.get("Name"): _array(a) for a in piece.findall("CellData/DataArray")}
    return points.reshape(-1, 3), triangles, point_fields, cell_fields
