"""memshell's exceptions. The C++ library's errors arrive as these classes, with the fields
the command line prints (file, key, line; element; step, residual)."""


class Error(Exception):
    """Base of every memshell error; str(e) is the full message."""


class InputError(Error, ValueError):
    """Invalid input: a case key, a value out of range, an unknown generator option.

    Attributes: ``file`` (the case or mesh file, "" if none), ``key`` (the dotted key path,
    e.g. "material.kB", or the option name), ``line`` (1-based line in the file, 0 if
    unknown)."""

    def __init__(self, message, file="", key="", line=0):
        super().__init__(message)
        self.file = file
        self.key = key
        self.line = line


class MeshError(Error, ValueError):
    """A mesh that cannot be used (NaN coordinates, non-manifold edges or vertices, ...).

    Attributes: ``file`` (the mesh's source), ``element`` (the first offending element,
    e.g. "edge (3, 7)", "vertex 5")."""

    def __init__(self, message, file="", element=""):
        super().__init__(message)
        self.file = file
        self.element = element


class ConvergenceError(Error, RuntimeError):
    """A step of a run did not converge. ``step`` and ``residual`` say where; ``result``
    (a memshell.Result, or None) holds the steps that converged before."""

    def __init__(self, message, step=-1, residual=-1.0, result=None):
        super().__init__(message)
        self.step = step
        self.residual = residual
        self.result = result


class Interrupted(KeyboardInterrupt):
    """A run stopped by Ctrl-C (or a KeyboardInterrupt raised by its progress callback).
    The step being solved was dropped; ``result`` (a memshell.Result with status
    "interrupted") holds the converged steps, and their files are in ``result.out``."""

    def __init__(self, result):
        super().__init__("run interrupted after %d converged step(s)" % len(result.records))
        self.result = result


class MemshellWarning(UserWarning):
    """A problem memshell repaired or only reports (e.g. a re-oriented face)."""
