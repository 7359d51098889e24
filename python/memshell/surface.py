"""Loop subdivision limit surfaces of meshes: energies and fields."""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import _core
from .mesh import Mesh

__all__ = ["LoopSurface", "LimitMesh"]


class LimitMesh(NamedTuple):
    """A refined triangulation of the limit surface with its fields per vertex."""
    mesh: Mesh
    normals: np.ndarray      #: (n, 3) unit normals, outward on closed surfaces
    H: np.ndarray            #: (n,) mean curvature (1/nm; sphere: +1/R)
    K: np.ndarray            #: (n,) Gaussian curvature (1/nm^2)
    source_face: np.ndarray  #: (m,) input face of each face


class LoopSurface:
    """The Loop limit surface of a mesh, its control points fitted per ``fit``: "normal"
    (default, as ``memshell energy``), "interpolate", "control" or "quasi". ``quadrature``
    is the triangle rule's number of points (0: the default rule)."""

    __slots__ = ("_s",)

    def __init__(self, mesh: Mesh, fit: str = "normal", quadrature: int = 0):
        if not isinstance(mesh, Mesh):
            raise TypeError("LoopSurface needs a memshell.Mesh, got %s" % type(mesh).__name__)
        self._s = _core.LoopSurface(mesh._m, fit, quadrature)

    def energy(self, kB: float = 1.0, H0: float = 0.0, kG: float = 0.0) -> dict:
        """The integrals of ``memshell energy --json`` with the same numbers: area, volume
        (closed only, else None), willmore (int H^2 dA), gaussian (int K dA), bending
        (int kB (H - H0)^2 dA + kG int K dA, pN nm, **kB = 2 kappa**), total, and the
        discretisation's facts. Raises InputError (key "kB", "H0" or "kG") for a
        non-finite modulus or kB < 0."""
        return self._s.energy(kB, H0, kG)

    def limit_points(self) -> np.ndarray:
        """(n, 3) limit positions at the input vertices (nm)."""
        return self._s.limit_points()

    def normals(self) -> np.ndarray:
        """(n, 3) unit limit normals at the input vertices."""
        return self._s.normals()

    def H(self) -> np.ndarray:
        """(n,) mean curvature at the input vertices (1/nm; sphere of radius R: 1/R)."""
        return self._s.curvatures()[0]

    def K(self) -> np.ndarray:
        """(n,) Gaussian curvature at the input vertices (1/nm^2)."""
        return self._s.curvatures()[1]

    def refined(self, levels: int = 2) -> LimitMesh:
        """The limit surface on 2^levels segments per input edge (levels 0..6)."""
        d = self._s.refined(levels)
        return LimitMesh(Mesh(d["mesh"]), d["normals"], d["H"], d["K"], d["source_face"])

    @property
    def control_points(self) -> np.ndarray:
        """(n_control, 3) control points, ghosts included (nm)."""
        return self._s.control_points

    @property
    def closed(self) -> bool:
        """Whether the surface is closed (no boundary)."""
        return self._s.closed

    @property
    def fit(self) -> str:
        """The fit mode: "normal", "interpolate", "control" or "quasi"."""
        return self._s.fit

    @property
    def fit_residual(self) -> float:
        """max over input vertices of the distance the fit leaves (nm)."""
        return self._s.fit_residual

    def __repr__(self) -> str:
        return "LoopSurface(%r, %d control points, fit=%s)" % (self._s.source,
                                                             self._s.control_count, self.fit)
