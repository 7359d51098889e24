#!/usr/bin/python3
"""Runs every command of a tutorial page and checks the numbers the page states.

Usage: tutorial_commands_test.py SOURCE_DIR MEMSHELL_EXE PAGE.md

A page's commands are the lines of its ```sh test blocks, run in order by bash in a scratch
directory that links cases/, meshes/ and tools/ of the source tree (so `out/...` lands
there), with $B set to the memshell binary; each must exit 0. A tutorial may hold no other
```sh block: a command the test does not run could rot.

Its checks are HTML comments (invisible on the rendered page) beside the number they guard:

    <!-- check out/demo/history.csv tip[-1] = 9.455 tol 6e-4 -->
    <!-- check out/x/summary.json critical_points[0].parameter = -0.12016 tol 5e-6 -->
    <!-- check out/x/mesh.json genus = 1 tol 0 -->
    <!-- check out/demo/history.png exists -->

A .csv file is read as columns (`column[row]`, negative rows from the end), a .json file by
a dotted path with [index]; the value must agree within tol, and the stated value must also
appear in the page's text outside the comments and command blocks, so prose and check
cannot drift apart.
"""
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

CHECK = re.compile(r"<!--\s*check\s+(\S+)\s+(?:(exists)|(\S+)\s*=\s*(\S+)\s+tol\s+(\S+))\s*-->")


def commands(text):
    """The command lines of the page's ```sh test blocks; refuses any other ```sh block."""
    found = []
    for info, block in re.findall(r"```(sh[^\n]*)\n(.*?)```", text, re.S):
        if info.split() != ["sh", "test"]:
            sys.exit(f"a ```{info} block that no test runs; mark it ```sh test")
        for line in block.splitlines():
            line = re.sub(r"\s+#.*$", "", line).strip()
            if line and not line.startswith("#"):
                found.append(line)
    return found


def value_at(path, key):
    if path.endswith(".csv"):
        column, row = re.fullmatch(r"(.+)\[(-?\d+)\]", key).groups()
        with open(path, newline="") as f:
            return float(list(csv.DictReader(f))[int(row)][column])
    with open(path) as f:
        node = json.load(f)
    for name, index in re.findall(r"([^.\[\]]+)|\[(-?\d+)\]", key):
        node = node[name] if name else node[int(index)]
    return float(node)


def visible(text):
    """The page's text as read: without the comments and the command blocks."""
    text = re.sub(r"```sh[^\n]*\n.*?```", "", text, flags=re.S)
    return re.sub(r"<!--.*?-->", "", text, flags=re.S).replace("−", "-")


def main():
    source, exe, page = sys.argv[1], os.path.realpath(sys.argv[2]), sys.argv[3]
    with open(os.path.join(source, page), encoding="utf-8") as f:
        text = f.read()
    lines, checks = commands(text), CHECK.findall(text)
    if not lines or not checks:
        sys.exit(f"{page}: no ```sh test commands or no checks")
    failures = []
    with tempfile.TemporaryDirectory(prefix="memshell_tutorial_") as work:
        for name in ("cases", "meshes", "tools"):
            os.symlink(os.path.join(source, name), os.path.join(work, name))
        os.mkdir(os.path.join(work, "out"))
        env = dict(os.environ, B=exe, MPLBACKEND="Agg")
        for line in lines:
            p = subprocess.run(["bash", "-c", line], cwd=work, env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, timeout=1200)
            print(f"$ {line}\n  exit {p.returncode}")
            if p.returncode != 0:
                sys.exit(f"`{line}` exited {p.returncode}:\n{p.stdout[-3000:]}")
        prose = visible(text)
        for path, exists, key, stated, tol in checks:
            full = os.path.join(work, path)
            if exists:
                ok = os.path.isfile(full)
                print(f"{path}: {'exists' if ok else 'MISSING'}")
                if not ok:
                    failures.append(f"{path} was not written")
                continue
            try:
                got = value_at(full, key)
            except (OSError, KeyError, IndexError, ValueError, AttributeError) as e:
                failures.append(f"{path} {key}: cannot be read ({e!r})")
                continue
            want = float(stated.replace("−", "-"))
            ok = abs(got - want) <= float(tol)
            print(f"{path} {key}: {got:.8g} (page: {stated}) {'ok' if ok else 'DIFFERS'}")
            if not ok:
                failures.append(f"{path} {key}: the binary gives {got:.8g}, the page {stated}")
            if stated.lstrip("-") not in prose:
                failures.append(f"{stated} is checked but not stated in the page's text")
    if failures:
        sys.exit(f"{page}:\n  " + "\n  ".join(failures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
