"""Runs: memshell.run(case) solves a case as ``memshell run`` does, into the same files."""
from __future__ import annotations

import os
from typing import Callable, Optional

from . import _core
from .case import Case
from .errors import ConvergenceError, Interrupted

__all__ = ["run", "Result"]


class Result:
    """The outcome of a run: summary.json as a dict.

    ``status`` is "converged", "failed" or "interrupted"; ``steps`` the converged steps
    (dicts with parameter, energy {bending, gaussian, tension, constraint, total}, area,
    volume, residual, newton_iterations, negative_eigenvalues, min_eigenvalue,
    smallest_eigenvalues, measures); ``final`` the last of them (or None); ``out`` the
    directory holding the run's files (None when run without ``out``)."""

    __slots__ = ("summary", "out")

    def __init__(self, summary: Optional[dict], out: Optional[str]):
        self.summary = summary or {"status": "failed", "steps": [], "final": None}
        self.out = out

    @property
    def status(self) -> str:
        return self.summary["status"]

    @property
    def converged(self) -> bool:
        return self.status == "converged"

    @property
    def reason(self) -> str:
        return self.summary.get("reason", "")

    @property
    def steps(self) -> list:
        return self.summary["steps"]

    @property
    def final(self) -> Optional[dict]:
        return self.summary["final"]

    @property
    def critical_points(self) -> list:
        return self.summary.get("critical_points", [])

    def dataframe(self):
        """The steps as a pandas DataFrame, one row per step, nested fields flattened
        ("energy.total", "measures.tip"); needs pandas."""
        import pandas

        return pandas.json_normalize(self.steps)

    def __repr__(self) -> str:
        return "Result(status=%r, %d steps, out=%r)" % (self.status, len(self.steps), self.out)


def run(case: Case | str | os.PathLike, out: Optional[str | os.PathLike] = None,
        threads: Optional[int] = None, progress: Optional[Callable[[dict], None]] = None, *,
        overwrite: bool = False, verbose: bool = False) -> Result:
    """Solve a case (a Case or a case file's path) and return its Result.

    ``out``: the run directory, written as ``memshell run --out`` writes it (staged,
    published at the end; earlier results move to ``out.old-<n>`` unless ``overwrite``);
    None: the files go to a temporary directory that is removed, only the Result stays.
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
        from .errors import InputError

        raise InputError("needs a number of threads >= 0 (0: all cores)", key="threads")
    r = _core.run(case._c, None if out is None else os.fspath(out),
                  0 if threads is None else threads, progress, overwrite, verbose, 0)
    result = Result(r["summary"], r["out"])
    if r["convergence_error"] is not None:
        e = r["convergence_error"]
        raise ConvergenceError(e["message"], e["step"], e["residual"], result)
    if r["keyboard_interrupt"]:
        raise Interrupted(result)
    return result
