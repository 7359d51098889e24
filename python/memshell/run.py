"""Runs: memshell.run(case) solves a case as ``memshell run`` does, into the same files."""
from __future__ import annotations

import os
import shutil
import tempfile
from typing import Callable, NamedTuple, Optional


from . import _core
from .case import Case
from .errors import ConvergenceError, InputError, Interrupted
from .mesh import Mesh
from .vtp import read_vtp

__all__ = ["run", "Result", "StepSurface"]


class StepSurface(NamedTuple):
    """The deformed limit surface of one converged step, as steps/step_NNNN.vtp holds it."""
    mesh: Mesh           #: the refined limit surface at the step (nm)
    fields: dict         #: point data by name: displacement (n, 3), H, K, H0, normal, ...
    cell_fields: dict    #: cell data by name


class Result:
    """The outcome of a run: summary.json as a dict.

    ``status`` is "converged", "failed" or "interrupted"; ``steps`` the converged steps, a
    pandas DataFrame (one row per step, nested fields flattened: "energy.total",
    "measures.tip") if pandas is installed, else ``records``, the dicts of summary.json
    (parameter, energy {bending, gaussian, tension, constraint, total}, area, volume,
    residual, newton_iterations, negative_eigenvalues, min_eigenvalue,
    smallest_eigenvalues, measures); ``final`` the last of them as a dict (or None); ``out``
    the directory holding the run's files (without ``out``: a temporary directory that
    lives as long as this Result)."""

    __slots__ = ("summary", "out", "_temporary")

    def __init__(self, summary: Optional[dict], out: Optional[str], temporary=None):
        self.summary = summary or {"status": "failed", "steps": [], "final": None}
        self.out = out
        self._temporary = temporary  # removed with the Result

    def _vtp(self, step: int) -> str:
        if not self.records:
            raise IndexError("the run has no converged step")
        record = self.records[step]  # IndexError past the end; -1 is the last
        path = os.path.join(self.out, "steps", "step_%04d.vtp" % record["step"])
        if not os.path.isfile(path):
            raise FileNotFoundError("%s: not written (output.every skips it, or the run's files "
                                    "were moved)" % path)
        return path

    def surface(self, step: int = -1) -> StepSurface:
        """The deformed limit surface of a converged step (index into ``steps``; -1: the
        last), read from the run's steps/*.vtp, with its point fields."""
        path = self._vtp(step)
        points, triangles, fields, cells = read_vtp(path)
        return StepSurface(Mesh.from_arrays(points, triangles, source=path), fields, cells)

    def write_vtp(self, path: str | os.PathLike, step: int = -1) -> None:
        """Copy a converged step's VTK file (ParaView) to ``path``."""
        shutil.copyfile(self._vtp(step), os.fspath(path))

    @property
    def status(self) -> str:
        """"converged", "failed" or "interrupted" (summary.json status)."""
        return self.summary["status"]

    @property
    def converged(self) -> bool:
        """Whether every step converged (status "converged")."""
        return self.status == "converged"

    @property
    def reason(self) -> str:
        """Why the run failed or stopped ("" when it converged)."""
        return self.summary.get("reason", "")

    @property
    def steps(self):
        """The converged steps, in order: a pandas DataFrame, one row per step with the
        nested fields flattened ("energy.total", "measures.tip", "smallest_eigenvalues" a
        list per row), if pandas imports; else the list of dicts of summary.json "steps"
        (``records``)."""
        try:
            import pandas
        except ImportError:
            return self.records
        return pandas.json_normalize(self.records)

    @property
    def records(self) -> list:
        """The converged steps, in order, as the dicts of summary.json "steps" (with or
        without pandas)."""
        return self.summary["steps"]

    @property
    def final(self) -> Optional[dict]:
        """The last converged step (summary.json "final"), or None."""
        return self.summary["final"]

    @property
    def critical_points(self) -> list:
        """Limit points and bifurcations found between steps (summary.json "critical_points")."""
        return self.summary.get("critical_points", [])

    def __repr__(self) -> str:
        return "Result(status=%r, %d steps, out=%r)" % (self.status, len(self.records), self.out)


def run(case: Case | str | os.PathLike, out: Optional[str | os.PathLike] = None,
        threads: Optional[int] = None, progress: Optional[Callable[[dict], None]] = None, *,
        overwrite: bool = False, verbose: bool = False) -> Result:
    """Solve a case (a Case or a case file's path) and return its Result.

    ``out``: the run directory, written as ``memshell run --out`` writes it (staged,
    published at the end; earlier results move to ``out.old-<n>`` unless ``overwrite``);
    None: a temporary directory, removed when the Result is.
    ``threads``: cores (None: the case's solver.threads, 0 = all). ``progress``: called
    after every Newton iteration and step with a dict (step, steps, parameter,
    newton_iteration, relative_residual, elapsed_s, eta_s, step_done); an exception it
    raises stops the run and is raised here. ``verbose``: the run's log on stderr.

    The solve releases the GIL. Ctrl-C stops it within the step being solved: the converged
    steps are kept and memshell.Interrupted is raised with them (``e.result``). A step that
    does not converge raises ConvergenceError (``e.result``: the steps before). A bad key
    or a mesh that does not fit the case raises InputError before anything is written."""
    if not isinstance(case, Case):
        case = Case.load(case)
    if threads is not None and threads < 0:
        raise InputError("needs a number of threads >= 0 (0: all cores)", key="threads")
    temporary = None
    if out is None:
        temporary = tempfile.TemporaryDirectory(prefix="memshell-run-")
        out = os.path.join(temporary.name, "run")
    try:
        r = _core.run(case._c, os.fspath(out), 0 if threads is None else threads, progress,
                      overwrite, verbose, 0)
    except BaseException:
        if temporary is not None:
            temporary.cleanup()
        raise
    result = Result(r["summary"], r["out"], temporary)
    if r["convergence_error"] is not None:
        e = r["convergence_error"]
        raise ConvergenceError(e["message"], e["step"], e["residual"], result)
    if r["keyboard_interrupt"]:
        raise Interrupted(result)
    return result
