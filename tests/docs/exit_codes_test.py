#!/usr/bin/python3
"""Runs every example of docs/reference/exit-codes.md and checks its exit code and message.

Usage: exit_codes_test.py SOURCE_DIR MEMSHELL_EXE

The page lists examples as `$ memshell ARGS   # exit N` followed by the lines the command
prints on stderr (`...` stands for the rest of a long line). Each runs in a scratch copy of
tests/docs/bad_inputs/ with cases/ linked from the source tree; the exit code must be N and
every listed line must be one of the lines printed. For exit 2 no file may be written.
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile


def examples(page):
    """(argv, exit code, expected lines) of each `$ memshell` line and the lines after it."""
    section = page.split("## Typical messages", 1)[1]
    found, current = [], None
    for line in section.splitlines():
        if not line.startswith("    "):
            current = None
            continue
        text = line[4:]
        m = re.match(r"^\$ memshell (.*?)\s+# exit (\d)$", text)
        if m:
            current = (shlex.split(m.group(1)), int(m.group(2)), [])
            found.append(current)
        elif current is not None:
            current[2].append(text.rstrip())
    return found


def matches(expected, actual):
    pattern = re.escape(expected).replace(re.escape("..."), ".*")
    return re.fullmatch(pattern, actual) is not None


def main():
    source, exe = os.path.realpath(sys.argv[1]), os.path.realpath(sys.argv[2])
    with open(os.path.join(source, "docs/reference/exit-codes.md"), encoding="utf-8") as f:
        cases = examples(f.read())
    if len(cases) < 10:
        sys.exit(f"expected the examples of docs/reference/exit-codes.md, found {len(cases)}")
    failures = []
    with tempfile.TemporaryDirectory(prefix="memshell_exit_codes_") as work:
        for name in os.listdir(os.path.join(source, "tests/docs/bad_inputs")):
            shutil.copy(os.path.join(source, "tests/docs/bad_inputs", name), work)
        os.symlink(os.path.join(source, "cases"), os.path.join(work, "cases"))
        for argv, code, lines in cases:
            shutil.rmtree(os.path.join(work, "out"), ignore_errors=True)
            p = subprocess.run([exe] + argv, cwd=work, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, timeout=300)
            printed = [l.rstrip() for l in p.stderr.splitlines()]
            shown = "memshell " + " ".join(argv)
            print(f"$ {shown}: exit {p.returncode}")
            if p.returncode != code:
                failures.append(f"{shown}: exit {p.returncode}, the page says {code}")
            for line in lines:
                if not any(matches(line, actual) for actual in printed):
                    failures.append(f"{shown}: the page's line\n    {line}\n  is not printed; "
                                    f"stderr:\n    " + "\n    ".join(printed))
            written = [os.path.join(d, f) for d, _, files in os.walk(os.path.join(work, "out"))
                       for f in files]
            if code == 2 and written:
                failures.append(f"{shown}: exit 2 but it wrote {written}")
    if failures:
        print("\n".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
