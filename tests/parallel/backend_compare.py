#!/usr/bin/env python3
"""The PETSc backend against the serial one on a case: `memshell run CASE --backend serial`
and `mpiexec -n N memshell run CASE --backend petsc` for each N given must agree in every
step's energies (each term relative to the total energy), area and volume, Newton
iterations and inertia (negative eigenvalues), and in the critical points found (type,
parameter to 1e-8); only rank 0 writes (one output directory, no other files). The PETSc
runs get PETSC_OPTIONS asking for PETSc's and MUMPS's diagnostics, which memshell must not
pass on: nothing of them may appear in the output.

usage: backend_compare.py EXE MPIEXEC CASE [--ranks 1 2] [--set KEY=VALUE]... [--rtol 1e-10]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


# Options that would print if PETSc read them (its log, -info lines, MUMPS's statistics).
LEAKING_OPTIONS = "-info -log_view -mat_mumps_icntl_4 3 -mat_mumps_icntl_13 0"
LEAK_MARKS = ("<sys>", "PETSc", "MUMPS", "Log Summary", "ICNTL")


def clean_env(petsc_options=None):
    """The environment of a fresh launch: one thread per process (two processes share two
    cores), OpenMPI allowed to run as root, nothing of an enclosing MPI job."""
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PETSC_OPTIONS"))}
    if petsc_options:
        env["PETSC_OPTIONS"] = petsc_options
    env["OMP_NUM_THREADS"] = "1"
    env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
    env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    return env


def run(cmd, cwd, petsc_options=None):
    p = subprocess.run(cmd, cwd=cwd, env=clean_env(petsc_options), capture_output=True,
                       text=True, timeout=1200)
    if p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode}\n{p.stdout}\n{p.stderr}")
    return p


def close(a, b, rtol):
    if a is None or b is None:
        return a is b
    return abs(a - b) <= rtol * max(abs(a), abs(b), 1e-300)


def compare(serial, petsc, label, rtol):
    errors = []
    if serial["status"] != petsc["status"]:
        errors.append(f"status {serial['status']} vs {petsc['status']}")
    if len(serial["steps"]) != len(petsc["steps"]):
        errors.append(f"{len(serial['steps'])} vs {len(petsc['steps'])} steps")
    worst = 0.0
    for i, (s, p) in enumerate(zip(serial["steps"], petsc["steps"])):
        for key in ("newton_iterations", "negative_eigenvalues"):
            if s.get(key) != p.get(key):
                errors.append(f"step {i} {key}: {s.get(key)} vs {p.get(key)}")
        # Each term relative to the total: the constraint term is a residual (~1e-9 of the
        # total at convergence), its own digits are round-off.
        scale = max(abs(s["energy"]["total"]), 1e-300)
        for term, value in s["energy"].items():
            other = p["energy"].get(term)
            if other is None or abs(value - other) > rtol * scale:
                errors.append(f"step {i} energy.{term}: {value!r} vs {other!r}")
            else:
                worst = max(worst, abs(value - other) / scale)
        for key in ("area", "volume"):
            if not close(s.get(key), p.get(key), rtol):
                errors.append(f"step {i} {key}: {s.get(key)!r} vs {p.get(key)!r}")
    sc, pc = serial.get("critical_points", []), petsc.get("critical_points", [])
    if [c.get("type") for c in sc] != [c.get("type") for c in pc]:
        errors.append(f"critical points {sc} vs {pc}")
    for c, d in zip(sc, pc):
        if not close(c.get("parameter"), d.get("parameter"), 1e-8):
            errors.append(f"critical point at {c.get('parameter')!r} vs {d.get('parameter')!r}")
    for e in errors:
        print(f"FAIL {label}: {e}")
    iterations = [s["newton_iterations"] for s in serial["steps"]]
    inertia = [s.get("negative_eigenvalues") for s in serial["steps"]]
    critical = [(c.get("type"), c.get("parameter")) for c in pc]
    print(f"{label}: {len(serial['steps'])} steps, newton {iterations}, negative {inertia}, "
          f"largest energy difference / total {worst:.2e}, critical points {critical}")
    return not errors


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("exe")
    ap.add_argument("mpiexec")
    ap.add_argument("case")
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--rtol", type=float, default=1e-10)
    a = ap.parse_args()
    sets = [x for kv in a.set for x in ("--set", kv)]
    ok = True
    with tempfile.TemporaryDirectory() as tmp:
        run([a.exe, "run", a.case, "--out", "serial", "--quiet", *sets], tmp)
        serial = json.load(open(os.path.join(tmp, "serial", "summary.json")))
        for n in a.ranks:
            out = f"petsc{n}"
            before = set(os.listdir(tmp))
            p = run([a.mpiexec, "--oversubscribe", "-n", str(n), a.exe, "run", a.case, "--out",
                     out, "--quiet", "--backend", "petsc", *sets], tmp, LEAKING_OPTIONS)
            leaked = [l for l in (p.stdout + p.stderr).splitlines()
                      if any(mark in l for mark in LEAK_MARKS)]
            if leaked:
                ok = False
                print(f"FAIL -n {n}: PETSC_OPTIONS reached PETSc:\n" + "\n".join(leaked[:5]))
            made = set(os.listdir(tmp)) - before
            if made != {out}:
                ok = False
                print(f"FAIL -n {n}: the run made {sorted(made)}, expected only {out}")
            petsc = json.load(open(os.path.join(tmp, out, "summary.json")))
            ok = compare(serial, petsc, f"petsc -n {n} vs serial", a.rtol) and ok
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
