"""Triangle meshes: files, arrays and the generators of ``memshell mesh info`` specs."""
from __future__ import annotations

import math
import os
from typing import Optional

import numpy as np

from . import _core

__all__ = ["Mesh", "generate", "icosphere", "cube_sphere", "torus", "tube", "disk", "annulus",
           "random_sphere"]


class Mesh:
    """A manifold, consistently oriented triangle mesh (lengths in nm).

    Make one with :meth:`Mesh.read`, :meth:`Mesh.from_arrays` or a generator
    (:func:`icosphere`, :func:`disk`, ...). ``vertices`` and ``faces`` are read-only NumPy
    views of the mesh's own storage (no copy)."""

    __slots__ = ("_m",)

    def __init__(self, core: _core.Mesh):
        self._m = core

    @staticmethod
    def read(path: str | os.PathLike, *, remove_degenerate: bool = False,
             check_self_intersections: bool = False) -> "Mesh":
        """Import an STL, OBJ, PLY or OFF file as ``memshell mesh info`` does: points welded,
        faces re-oriented (each repair a MemshellWarning). Raises MeshError naming the file
        and the first element of a problem that cannot be repaired (NaN, non-manifold, ...),
        InputError for an unknown format or a missing file."""
        return Mesh(_core.Mesh.read(os.fspath(path), remove_degenerate, check_self_intersections))

    @staticmethod
    def from_arrays(vertices, faces, *, source: str = "<arrays>") -> "Mesh":
        """A mesh from an (n, 3) array of positions (nm) and an (m, 3) integer array of
        vertex indices, counter-clockwise seen from outside. Checked like a file: NaN or
        infinite coordinates, indices out of range, non-manifold edges and vertices raise
        MeshError naming the element; ``source`` names the mesh in messages."""
        return Mesh(_core.Mesh.from_arrays(np.asarray(vertices), np.asarray(faces), source))

    @property
    def vertices(self) -> np.ndarray:
        """(n, 3) float64 positions (nm), a read-only view."""
        return self._m.vertices

    @property
    def faces(self) -> np.ndarray:
        """(m, 3) int32 vertex indices, a read-only view."""
        return self._m.faces

    @property
    def vertex_count(self) -> int:
        """Number of vertices."""
        return self._m.vertex_count

    @property
    def face_count(self) -> int:
        """Number of triangles."""
        return self._m.face_count

    @property
    def source(self) -> str:
        """The file it was read from, or the generator spec."""
        return self._m.source

    @property
    def named_loops(self) -> dict:
        """Named boundary loops ("outer", "inner", "bottom", "top"), each by one vertex."""
        return self._m.named_loops

    @property
    def group_names(self) -> list:
        """Names of the face groups (OBJ "g" groups), for region selectors; [] if none."""
        return self._m.group_names

    @property
    def face_groups(self) -> np.ndarray:
        """(m,) index into group_names per face (empty when the mesh has no groups)."""
        return self._m.face_groups

    def info(self) -> dict:
        """Topology, quality and import problems: the fields of ``memshell mesh info --json``
        (vertices, faces, edges, boundary_loops, components, genus, euler_characteristic,
        closed, oriented, valence_histogram, min_angle_deg, max_aspect_ratio, bbox, area,
        volume for closed meshes, loop_subdivision, problems)."""
        return self._m.info()

    def repair(self, remesh: Optional[float] = None) -> "Mesh":
        """A repaired copy as ``memshell mesh repair`` makes it: degenerate and duplicate faces
        and isolated vertices removed, orientation fixed; with ``remesh`` (nm) an isotropic
        remesh at that edge length, keeping the rims."""
        return Mesh(self._m.repair(remesh))

    def write(self, path: str | os.PathLike, *, binary: bool = False) -> None:
        """Write as OBJ, PLY or STL (from the extension), atomically."""
        self._m.write(os.fspath(path), binary)

    def __repr__(self) -> str:
        return "Mesh(%r, %d vertices, %d faces)" % (self.source, self.vertex_count, self.face_count)


def _number(v) -> str:
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float) and not math.isfinite(v):
        return str(v)
    return repr(v) if isinstance(v, (int, float)) else repr(float(v))


def generate(spec: str) -> Mesh:
    """A generated mesh from a spec as the command line takes it, e.g.
    ``"icosphere:R=10,level=4"`` or ``"disk:R=80,h=10"``."""
    return Mesh(_core.Mesh.generate(spec))


def _spec(name: str, **options) -> Mesh:
    given = ["%s=%s" % (k, _number(v)) for k, v in options.items() if v is not None]
    return generate(name + (":" + ",".join(given) if given else ""))


# The generators take the options of the specs (memshell/mesh/generator_spec.h); an option
# left at None takes the generator's default. jitter (fraction of the shortest edge), flips
# (fraction of interior edges) and seed perturb any of them.

def icosphere(R: Optional[float] = None, level: Optional[int] = None, *, jitter=None, flips=None, seed=None) -> Mesh:
    """Subdivided icosahedron on the sphere of radius R (default 1), 10*4^level + 2 vertices
    (default level 3)."""
    return _spec("icosphere", R=R, level=level, jitter=jitter, flips=flips, seed=seed)


def cube_sphere(R: Optional[float] = None, n: Optional[int] = None, *, jitter=None, flips=None, seed=None) -> Mesh:
    """Cube with an n x n grid per face (default 8) projected onto the sphere of radius R."""
    return _spec("cube_sphere", R=R, n=n, jitter=jitter, flips=flips, seed=seed)


def torus(R: Optional[float] = None, r: Optional[float] = None, n: Optional[int] = None, m: Optional[int] = None, *, jitter=None,
          flips=None, seed=None) -> Mesh:
    """Torus of major radius R (default sqrt 2) and minor radius r (default 1), n x m grid."""
    return _spec("torus", R=R, r=r, n=n, m=m, jitter=jitter, flips=flips, seed=seed)


def tube(R: Optional[float] = None, L: Optional[float] = None, h: Optional[float] = None, *, jitter=None, flips=None,
         seed=None) -> Mesh:
    """Open cylinder of radius R and length L, edge length h; loops "bottom" and "top"."""
    return _spec("tube", R=R, L=L, h=h, jitter=jitter, flips=flips, seed=seed)


def disk(R: Optional[float] = None, h: Optional[float] = None, h_outer: Optional[float] = None, regular_rims: Optional[bool] = None, *,
         jitter=None, flips=None, seed=None) -> Mesh:
    """Flat unstructured disk of radius R, edge length h (graded to h_outer at the rim);
    loop "outer"."""
    return _spec("disk", R=R, h=h, h_outer=h_outer, regular_rims=regular_rims, jitter=jitter,
                 flips=flips, seed=seed)


def annulus(r: Optional[float] = None, R: Optional[float] = None, h: Optional[float] = None, h_outer: Optional[float] = None,
            regular_rims: Optional[bool] = None, *, jitter=None, flips=None, seed=None) -> Mesh:
    """Flat annulus r <= |x| <= R, edge length h (graded to h_outer); loops "inner", "outer"."""
    return _spec("annulus", r=r, R=R, h=h, h_outer=h_outer, regular_rims=regular_rims,
                 jitter=jitter, flips=flips, seed=seed)


def random_sphere(R: Optional[float] = None, n: Optional[int] = None, separation: Optional[float] = None, *, jitter=None,
                  flips=None, seed=None) -> Mesh:
    """Delaunay triangulation of n random points on the sphere of radius R."""
    return _spec("random_sphere", R=R, n=n, separation=separation, jitter=jitter, flips=flips,
                 seed=seed)
