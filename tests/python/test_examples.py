"""examples/python, run headless (MPLBACKEND=Agg): the tether sweep gives the numbers of
tools/tether-sweep bit for bit."""
import json
import os
import subprocess
import sys

from conftest import EXE, source

# A coarse, short sweep (two tensions, three displacement steps): the comparison, not the
# physics, is the point here; docs/cases/tube_pulling.md has the converged sweep.
SWEEP = ["--gammas", "1,2", "--threads", "1", "--set", "continuation.values=[0, 2, 4, 6]",
         "--set", "mesh.edge_length=2.5", "--set", "mesh.edge_length_outer=6"]


def test_tether_sweep_equals_tools_tether_sweep(in_tmp):
    env = dict(os.environ, MPLBACKEND="Agg")
    py = subprocess.run([sys.executable, source("examples", "python", "tether_sweep.py"),
                         "--out", "py", "--png", "sweep.png", *SWEEP],
                        capture_output=True, text=True, env=env)
    assert py.returncode == 0, py.stderr
    assert "gamma = 2 pN/nm: f/f0 = " in py.stdout
    assert os.path.getsize("sweep.png") > 1000
    tool = subprocess.run([sys.executable, source("tools", "tether-sweep"), "run", "--out", "cli",
                           "--jobs", "1", "--build", os.path.dirname(EXE), *SWEEP],
                          capture_output=True, text=True, env=env)
    assert tool.returncode == 0, tool.stderr
    for gamma in ("1", "2"):
        with open(f"py/gamma_{gamma}/history.csv") as a, open(f"cli/gamma_{gamma}/history.csv") as b:
            assert a.read() == b.read()
        with open(f"py/gamma_{gamma}/summary.json") as a, open(f"cli/gamma_{gamma}/summary.json") as b:
            sa, sb = json.load(a), json.load(b)
        assert sa["status"] == sb["status"] == "converged"
        assert sa["steps"] == sb["steps"] and len(sa["steps"]) == 4
        assert sa["overrides"] == sb["overrides"]
