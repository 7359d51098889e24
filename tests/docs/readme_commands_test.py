#!/usr/bin/python3
"""Runs every command of README.md's first-run section and checks the numbers it states.

Usage: readme_commands_test.py SOURCE_DIR MEMSHELL_EXE

The commands of each ```sh block from "## A first run" up to the next "## " heading are run
in order, in a scratch directory that links cases/, meshes/ and tools/ of the source tree
(so `out/...` lands there), with $B set to the memshell binary; each must exit 0. Then the
numbers the README quotes are compared with what the runs wrote: the demo's tip on both
meshes, the sphere's bifurcation pressure, the icosphere's bending energy and the torus's
genus. A README whose commands or numbers drift from the binary fails here.
"""
import csv
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile


def section_commands(readme):
    """Command lines of the ```sh blocks between '## A first run' and the next heading."""
    text = readme.split("## A first run", 1)[1].split("\n## ", 1)[0]
    commands = []
    for block in re.findall(r"```sh\n(.*?)```", text, re.S):
        for line in block.splitlines():
            line = re.sub(r"\s+#.*$", "", line).strip()
            if line and not re.match(r"^B=", line):
                commands.append(line)
    return commands


def last_row(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows[-1]


def number_after(readme, pattern):
    m = re.search(pattern, readme)
    if not m:
        sys.exit(f"README.md no longer states: {pattern}")
    return float(m.group(1).replace("−", "-"))


def main():
    source, exe = sys.argv[1], os.path.realpath(sys.argv[2])
    with open(os.path.join(source, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    commands = section_commands(readme)
    if len(commands) < 5:
        sys.exit(f"expected the first-run commands in README.md, found {commands}")
    failures = []
    with tempfile.TemporaryDirectory(prefix="memshell_readme_") as work:
        for name in ("cases", "meshes", "tools"):
            os.symlink(os.path.join(source, name), os.path.join(work, name))
        env = dict(os.environ, B=exe, MPLBACKEND="Agg")
        for command in commands:
            argv = [exe if a == "$B" else a for a in shlex.split(command)]
            p = subprocess.run(argv, cwd=work, env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, timeout=600)
            print(f"$ {command}\n  exit {p.returncode}")
            if p.returncode != 0:
                failures.append(f"`{command}` exited {p.returncode}:\n{p.stdout[-2000:]}")
        if failures:
            sys.exit("\n".join(failures))

        checks = []
        tip = float(last_row(os.path.join(work, "out/demo/history.csv"))["tip"])
        checks.append(("demo tip at 2 pN, 20 nm mesh (nm)", tip,
                       number_after(readme, r"tip rises to ([\d.]+) nm at 2 pN"), 6e-4))
        fine = float(last_row(os.path.join(work, "out/demo_fine/history.csv"))["tip"])
        checks.append(("demo tip at 2 pN, 10 nm mesh (nm)", fine,
                       number_after(readme, r"\(([\d.]+) nm on the 10 nm mesh\)"), 6e-4))
        rim = float(last_row(os.path.join(work, "out/demo/history.csv"))["rim_force"])
        checks.append(("demo rim force + applied force (pN)", rim + 2.0, 0.0, 1e-9))
        with open(os.path.join(work, "out/sphere_pressure_buckling/summary.json")) as f:
            critical = json.load(f)["critical_points"]
        p_c = critical[0]["parameter"] if critical else float("nan")
        checks.append(("sphere bifurcation pressure (pN/nm^2)", p_c,
                       number_after(readme, r"bifurcation at p = ([−\-\d.]+)"), 5e-6))
        energy = subprocess.run([exe, "energy", "icosphere:R=10,level=4", "--kB", "20",
                                 "--json"], stdout=subprocess.PIPE, text=True, check=True)
        checks.append(("icosphere bending energy (pN nm)", json.loads(energy.stdout)["bending"],
                       number_after(readme, r"bending ([\d.]+) pN nm"), 5e-3))
        info = subprocess.run([exe, "mesh", "info", "meshes/torus_clifford.obj", "--json"],
                              cwd=work, stdout=subprocess.PIPE, text=True, check=True)
        checks.append(("torus genus", json.loads(info.stdout)["genus"],
                       number_after(readme, r"topology \(genus (\d+)\)"), 0))
        for path in ("out/demo/history.png", "out/disk.stl", "out/disk_clean.obj"):
            if not os.path.isfile(os.path.join(work, path)):
                failures.append(f"{path} was not written")
    for what, got, stated, tol in checks:
        ok = abs(got - stated) <= tol
        print(f"{what}: {got:.6g} (README: {stated:g}) {'ok' if ok else 'DIFFERS'}")
        if not ok:
            failures.append(f"{what}: the binary gives {got:.6g}, README.md says {stated:g}")
    if failures:
        sys.exit("\n".join(failures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
