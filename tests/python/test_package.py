"""The package as a whole: its version is the executable's, every public name is documented,
and the API reference is the docstrings (`pip install .`: test_pip_install.py)."""
import inspect
import os
import subprocess
import sys

import memshell
from conftest import SOURCE_DIR, cli


def test_version_is_the_executables():
    assert memshell.__version__ in cli("--version")[1]


def test_every_public_name_is_documented():
    for name in memshell.__all__:
        obj = getattr(memshell, name)
        if name == "__version__":
            continue
        assert inspect.getdoc(obj), name
        if inspect.isclass(obj):
            for member, value in vars(obj).items():
                if member.startswith("_"):
                    continue
                if callable(value) or isinstance(value, (staticmethod, property)):
                    assert inspect.getdoc(value if isinstance(value, property)
                                          else getattr(obj, member)), f"{name}.{member}"


def test_the_api_reference_is_the_docstrings():
    # docs/reference/python-api.md is generated; a changed docstring must be regenerated.
    p = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "tools", "python-api-doc"),
                        "--check"], capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=os.environ.get("PYTHONPATH", "")))
    assert p.returncode == 0, p.stdout + p.stderr
