"""Shared fixtures of the Python package's tests: the executable and the source tree (from
the environment ctest sets), and a helper that runs the command line for comparison."""
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("MEMSHELL_SOURCE_DIR",
                            os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
EXE = os.environ.get("MEMSHELL_EXE", os.path.join(SOURCE_DIR, "build", "release", "memshell"))


def source(*parts):
    """A path in the source tree."""
    return os.path.join(SOURCE_DIR, *parts)


def cli(*args, check=True):
    """Runs the executable; returns (exit code, stdout, stderr)."""
    p = subprocess.run([EXE, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError("memshell %s: exit %d\n%s" % (" ".join(args), p.returncode, p.stderr))
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    """The JSON a command prints with --json (floats parse back to the same doubles)."""
    return json.loads(cli(*args, "--json")[1])


@pytest.fixture
def in_tmp(tmp_path, monkeypatch):
    """Runs the test in a fresh directory."""
    monkeypatch.chdir(tmp_path)
    return tmp_path
