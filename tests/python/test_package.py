"""The package as a whole: its version is the executable's, every public name is documented,
and `pip install .` of the checkout installs a package that imports on its own."""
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


def test_pip_install_of_the_checkout(tmp_path):
    # The module of this build tree (MEMSHELL_BUILD_DIR), so the test builds nothing new.
    env = dict(os.environ, MEMSHELL_BUILD_DIR=os.environ["MEMSHELL_BINARY_DIR"])
    env.pop("PYTHONPATH", None)
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps",
                    "--no-build-isolation", "--target", str(target), SOURCE_DIR],
                   check=True, env=env, capture_output=True)
    env["PYTHONPATH"] = str(target)
    out = subprocess.run([sys.executable, "-c", "import memshell; print(memshell.__version__);"
                          "print(memshell.__file__);"
                          "print(memshell.LoopSurface(memshell.icosphere(level=2)).energy()['area'])"],
                         check=True, env=env, capture_output=True, text=True, cwd=tmp_path).stdout
    version, path, area = out.split()
    assert version == memshell.__version__ and path.startswith(str(target))
    assert float(area) > 12.0


def test_the_api_reference_is_the_docstrings():
    # docs/reference/python-api.md is generated; a changed docstring must be regenerated.
    p = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "tools", "python-api-doc"),
                        "--check"], capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=os.environ.get("PYTHONPATH", "")))
    assert p.returncode == 0, p.stdout + p.stderr
