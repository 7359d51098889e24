"""examples/python, run headless (MPLBACKEND=Agg): the tether sweep gives the numbers of
tools/tether-sweep bit for bit."""
import json
import os
import subprocess
import sys

from conftest import EXE, source

# A coarse, short sweep (two tensions, three displacement steps, no stability analysis): the
# comparison, not the physics, is the point here; docs/tutorials/tether.md has the converged
# sweep.
SWEEP = ["--gammas", "1,2", "--threads", "1", "--set", "continuation.values=[0, 2, 4, 6]",
         "--set", "mesh.edge_length=2.5", "--set", "mesh.edge_length_outer=6",
         "--set", "solver.stability=false"]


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


def test_vesicle_shapes_equals_memshell_run(in_tmp):
    env = dict(os.environ, MPLBACKEND="Agg")
    short = ["--level", "2", "--stop", "0.9", "--steps", "3", "--threads", "1"]
    py = subprocess.run([sys.executable, source("examples", "python", "vesicle_shapes.py"),
                         *short, "--out", "py", "--png", "shapes.png"],
                        capture_output=True, text=True, env=env)
    assert py.returncode == 0, py.stderr
    assert os.path.getsize("shapes.png") > 1000
    lines = [l for l in py.stdout.splitlines() if l.startswith("v = ")]
    assert len(lines) == 4 and lines[0].startswith("v = 0.9900")
    energies = [float(l.split("=")[2].split()[0]) for l in lines]
    assert energies == sorted(energies) and 1.0 < energies[0] < 1.05  # above the sphere's
    subprocess.run([EXE, "run", source("cases", "vesicle_reduced_volume.toml"), "--out", "cli",
                    "--threads", "1", "--quiet", "--set", "mesh.level=2", "--set",
                    "continuation.stop=0.9", "--set", "continuation.steps=3", "--set",
                    "output.formats=[]"], check=True)
    with open("py/history.csv") as a, open("cli/history.csv") as b:
        assert a.read() == b.read()
