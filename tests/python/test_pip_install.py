"""`pip install .` of the checkout: setup.py reuses this build tree (MEMSHELL_BUILD_DIR, so
nothing is rebuilt), and the installed package imports on its own in a fresh interpreter,
from the install directory, not from the build tree."""
import os
import subprocess
import sys

import memshell
from conftest import SOURCE_DIR


def pip_install(target, build_dir):
    env = dict(os.environ, MEMSHELL_BUILD_DIR=str(build_dir))
    env.pop("PYTHONPATH", None)
    # --target: Debian's pip refuses the system's site-packages (externally managed), not a
    # directory; --no-build-isolation: setuptools is Debian's, nothing is downloaded.
    return subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps",
                           "--no-build-isolation", "--target", str(target), SOURCE_DIR],
                          env=env, capture_output=True, text=True)


def test_pip_install_of_the_checkout_imports_from_its_target(tmp_path):
    target = tmp_path / "site"
    p = pip_install(target, os.environ["MEMSHELL_BINARY_DIR"])
    assert p.returncode == 0, p.stdout + p.stderr
    installed = sorted(os.listdir(target / "memshell"))
    assert any(f.startswith("_core") and f.endswith(".so") for f in installed), installed
    package = os.path.dirname(memshell.__file__)
    for f in os.listdir(package):
        if f.endswith(".py"):
            assert f in installed, f
    # A fresh interpreter that sees only the install directory (and Debian's packages).
    env = dict(os.environ, PYTHONPATH=str(target))
    out = subprocess.run([sys.executable, "-s", "-c",
                          "import memshell, memshell._core as c; print(memshell.__version__); "
                          "print(memshell.__file__); print(c.__file__); "
                          "print(memshell.LoopSurface(memshell.icosphere(level=2)).energy()['area'])"],
                         env=env, capture_output=True, text=True, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    version, path, core, area = out.stdout.split()
    print("installed memshell", version, "in", path)
    assert version == memshell.__version__
    assert path.startswith(str(target)) and core.startswith(str(target))
    # The icosphere of radius 1 on its level-2 mesh: the area of the limit surface.
    assert abs(float(area) - memshell.LoopSurface(memshell.icosphere(level=2)).energy()["area"]) == 0


def test_a_build_directory_that_is_not_configured_is_named(tmp_path):
    # setup.py's own check, without pip around it (pip would only pass its message on).
    empty = tmp_path / "nobuild"
    empty.mkdir()
    env = dict(os.environ, MEMSHELL_BUILD_DIR=str(empty))
    p = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "setup.py"), "-q", "build_ext",
                        "--build-lib", str(tmp_path / "lib"), "--build-temp", str(tmp_path / "tmp")],
                       cwd=SOURCE_DIR, env=env, capture_output=True, text=True)
    assert p.returncode != 0
    assert "is not a configured build directory" in p.stderr, p.stdout + p.stderr
    assert not (tmp_path / "lib" / "memshell").exists()
