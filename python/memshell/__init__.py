"""memshell: equilibrium shapes of lipid membranes (Kirchhoff-Love shells with the Helfrich
energy w = kB (H - H0)^2 + kG K, **kB = 2 kappa**, on Loop subdivision surfaces).

A typed layer over memshell's C++ stages (the same code as the ``memshell`` command):

    import memshell
    mesh = memshell.icosphere(R=10, level=4)
    memshell.LoopSurface(mesh).energy(kB=20)["bending"]     # 4 pi kB = 251.33
    case = memshell.Case.load("cases/demo.toml")
    case.set("material.kB", 40)
    result = memshell.run(case)                             # result.steps, result.final

Units: nm, pN, pN nm, pN/nm. See docs/python.md.
"""
from ._core import __version__
from .case import Case
from .errors import (ConvergenceError, Error, InputError, Interrupted, MemshellWarning,
                     MeshError)
from .mesh import (Mesh, annulus, cube_sphere, disk, generate, icosphere, random_sphere, torus,
                   tube)
from .run import Result, run
from .surface import LimitMesh, LoopSurface

__all__ = ["__version__", "Case", "ConvergenceError", "Error", "InputError", "Interrupted",
           "MemshellWarning", "MeshError", "Mesh", "annulus", "cube_sphere", "disk", "generate",
           "icosphere", "random_sphere", "torus", "tube", "Result", "run", "LimitMesh",
           "LoopSurface"]
