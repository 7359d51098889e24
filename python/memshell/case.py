"""Cases: the scene of a run, read from a case file or built from a dict, validated by the
case file's own schema (every key is in docs/case-reference.md)."""
from __future__ import annotations

import copy
import json
import math
import os
from typing import Any, Iterable, Optional

from . import _core

__all__ = ["Case"]


def _toml_text(value: Any) -> str:
    """The value as `--set` would have been given it (recorded in summary.json overrides)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_text(v) for v in value) + "]"
    if isinstance(value, float) and not math.isfinite(value):
        return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
    if hasattr(value, "tolist"):
        return _toml_text(value.tolist())
    return repr(value)


class Case:
    """A validated case. Every mistake raises InputError naming the key path (``e.key``,
    e.g. "material.kB"), the file and, for files, the line: the messages of
    ``memshell run``."""

    __slots__ = ("_c",)

    def __init__(self, core: _core.Case):
        self._c = core

    @staticmethod
    def load(path: str | os.PathLike, set: Optional[Iterable[str]] = None) -> "Case":
        """Read a case file; ``set`` takes "key.path=value" overrides as ``--set`` does."""
        return Case(_core.Case.load(os.fspath(path), list(set or [])))

    @staticmethod
    def from_dict(data: dict, *, file: str | os.PathLike = "<dict>") -> "Case":
        """A case from the dict a case file would parse to, e.g.
        ``{"name": "demo", "mesh": {"generator": "disk", ...}, "material": {"kB": 20}}``.
        Lists of dicts are arrays of tables ([[boundary]], [[load]]). ``file`` names the
        case in messages; a relative mesh.file is found from its directory."""
        if not isinstance(data, dict):
            raise TypeError("Case.from_dict needs a dict, got %s" % type(data).__name__)
        return Case(_core.Case.from_dict(data, os.fspath(file)))

    def set(self, key: str, value: Any) -> None:
        """Set one key (dotted path, array entries by index: "boundary.0.kind") and validate
        the case again, as ``--set key=value``; on an error the case is left unchanged."""
        self._c.set([(key, value, _toml_text(value))])

    def update(self, values: dict) -> None:
        """Set several keys at once ({dotted key: value}, applied in order) and validate the
        case once, as several ``--set`` arguments: for changes that are only valid together
        (a mesh radius and its edge lengths). On an error the case is left unchanged."""
        self._c.set([(k, v, _toml_text(v)) for k, v in values.items()])

    def get(self, key: str) -> Any:
        """The value at a dotted key path as given (KeyError if absent; defaults are not
        filled in)."""
        return self._c.get(key)

    def copy(self) -> "Case":
        """An independent copy (set() on it leaves this case unchanged)."""
        return Case(copy.copy(self._c))

    def to_dict(self) -> dict:
        """The case's table (with every set() applied) as nested dicts and lists."""
        return self._c.to_dict()

    def to_toml(self) -> str:
        """The case as TOML text."""
        return self._c.to_toml()

    @property
    def name(self) -> str:
        """The case name ([case] name; the default run directory is out/<name>)."""
        return self._c.name

    @property
    def file(self) -> str:
        """The case file path as given ("<dict>" or the file= of from_dict)."""
        return self._c.file

    @property
    def description(self) -> str:
        """The [case] description."""
        return self._c.description

    @property
    def parameter(self) -> str:
        """The continuation parameter's key ("" = the load factor)."""
        return self._c.parameter

    @property
    def values(self) -> list:
        """The continuation parameter's values, one per step."""
        return self._c.values

    @property
    def overrides(self) -> list:
        """The (key, value text) pairs set so far, in order."""
        return self._c.overrides

    def __repr__(self) -> str:
        return "Case(%r, %d steps)" % (self.name, len(self.values))
