#!/usr/bin/python3
"""tutorial_commands_test.py on made-up pages: it passes a page whose commands write what it
states, and fails a page whose number differs from the run, whose checked number is not in
its text, whose command fails, or that has a ```sh block no test runs.

Usage: tutorial_commands_selftest.py SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile

WRITE = "mkdir -p out/x && printf 'tip,force\\n0.5,1\\n9.455,2\\n' > out/x/history.csv"


def page(stated, prose, command=WRITE, extra=""):
    return (f"# A page\n\n```sh test\n{command}\n```\n"
            f"<!-- check out/x/history.csv tip[-1] = {stated} tol 1e-3 -->\n\n{prose}\n{extra}")


def main():
    script = os.path.join(sys.argv[1], "tests", "docs", "tutorial_commands_test.py")
    cases = [
        ("states what the run writes", page("9.455", "The tip rises to 9.455 nm."), 0),
        ("a number that differs from the run", page("9.6", "The tip rises to 9.6 nm."), 1),
        ("a checked number not in the text", page("9.455", "The tip rises."), 1),
        ("a failing command", page("9.455", "9.455", command="false"), 1),
        ("an untested ```sh block", page("9.455", "9.455", extra="```sh\nls\n```\n"), 1),
    ]
    failures = []
    with tempfile.TemporaryDirectory(prefix="memshell_tutorial_selftest_") as src:
        for name in ("cases", "meshes", "tools"):
            os.mkdir(os.path.join(src, name))
        for what, text, want in cases:
            with open(os.path.join(src, "page.md"), "w", encoding="utf-8") as f:
                f.write(text)
            rc = subprocess.run([sys.executable, script, src, "/bin/true", "page.md"],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT).returncode
            ok = (rc == 0) == (want == 0)
            print(f"{what}: exit {rc} {'ok' if ok else 'WRONG'}")
            if not ok:
                failures.append(what)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
