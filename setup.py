"""`pip install .` of the checkout: builds the Python package memshell (python/) with the
project's own CMake build (target memshell_python, in build/pip) and installs
python/memshell with the extension module it builds. Debian's setuptools drives it; no
download is needed (without a pyproject.toml pip builds in the current environment), e.g.

    /usr/bin/python3 -m venv --system-site-packages env && env/bin/pip install .
    MEMSHELL_BUILD_DIR=build/release /usr/bin/python3 -m pip install --target DIR .

MEMSHELL_BUILD_DIR names a build directory that is already configured (e.g. build/release
after tools/demo): only its target memshell_python is brought up to date (nothing to do
when it is), instead of configuring and building the project anew in build/pip.
"""
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        return re.search(r"project\(memshell VERSION ([0-9.]+)", f.read()).group(1)


class CMakeBuild(build_ext):
    """Configures and builds the module with CMake, then copies it where setuptools wants it."""

    def build_extension(self, ext):
        # MEMSHELL_BUILD_DIR: a configured build tree (e.g. build/release after tools/demo),
        # reused with its own settings; only the module's target is built there.
        build = os.environ.get("MEMSHELL_BUILD_DIR")
        if build:
            build = os.path.abspath(build)
            if not os.path.isfile(os.path.join(build, "CMakeCache.txt")):
                raise RuntimeError("MEMSHELL_BUILD_DIR=" + build + " is not a configured build "
                                   "directory (no CMakeCache.txt): cmake --preset release")
        else:
            build = os.path.join(ROOT, "build", "pip")
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-G", "Ninja",
                                   "-DCMAKE_BUILD_TYPE=Release", "-DMEMSHELL_PYTHON=ON",
                                   "-DMEMSHELL_BUILD_TESTS=OFF",
                                   "-DMEMSHELL_BUILD_BENCHMARKS=OFF",
                                   "-DPython_EXECUTABLE=" + sys.executable])
        subprocess.check_call(["cmake", "--build", build, "--target", "memshell_python",
                               "-j", str(os.cpu_count() or 1)])
        package = os.path.join(build, "python", "memshell")
        built = [f for f in os.listdir(package) if f.startswith("_core") and f.endswith(".so")]
        if not built:
            raise RuntimeError("no memshell/_core module in " + package + ": build it first "
                               "(cmake --build " + build + " --target memshell_python)")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(package, built[0]), target)


setup(
    name="memshell",
    version=version(),
    description="Equilibrium shapes of lipid membranes: Kirchhoff-Love shells with the "
                "Helfrich energy on Loop subdivision surfaces",
    packages=["memshell"],
    package_dir={"memshell": "python/memshell"},
    ext_modules=[Extension("memshell._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    install_requires=["numpy"],
    python_requires=">=3.11",
    zip_safe=False,
)
