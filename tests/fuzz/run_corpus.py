#!/usr/bin/python3
"""Runs memshell on every input of the fuzz corpus (tools/make-fuzz-corpus writes it).

usage: run_corpus.py MEMSHELL CORPUS_DIR [NAME_SUBSTRING]

Each input runs in a fresh copy of its directory with a limit of 10 s; it passes when the
exit code is the expected one, stderr holds the expected substring (the key, flag or
element the message must name), the process was not killed by a signal and its peak
resident memory stayed below 2 GiB. Inputs whose expect.json has "known" (a reason) are
reported apart and do not fail the run. Prints one line per failure and a summary; exits 1
if any other input failed.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

TIME_LIMIT_S = 10.0
MEMORY_LIMIT_KIB = 2 * 1024 * 1024


def run_one(exe, case_dir, work):
    with open(os.path.join(case_dir, "expect.json")) as f:
        expect = json.load(f)
    shutil.copytree(case_dir, work)
    t0 = time.monotonic()
    with open(os.path.join(work, ".stderr"), "wb") as err, open(os.devnull, "wb") as out:
        proc = subprocess.Popen([exe] + expect["args"], cwd=work, stdout=out, stderr=err,
                                stdin=subprocess.DEVNULL)
        status, rusage, timed_out = None, None, False
        while True:
            pid, status, rusage = os.wait4(proc.pid, os.WNOHANG)
            if pid == proc.pid:
                break
            if time.monotonic() - t0 > TIME_LIMIT_S:
                proc.kill()
                _, status, rusage = os.wait4(proc.pid, 0)
                timed_out = True
                break
            time.sleep(0.01)
    seconds = time.monotonic() - t0
    with open(os.path.join(work, ".stderr"), "rb") as f:
        stderr = f.read().decode("utf-8", "replace")
    problems = []
    if timed_out:
        problems.append("took more than %g s" % TIME_LIMIT_S)
    elif os.WIFSIGNALED(status):
        problems.append("killed by signal %d" % os.WTERMSIG(status))
    else:
        code = os.WEXITSTATUS(status)
        if code != expect["code"]:
            problems.append("exit %d, expected %d" % (code, expect["code"]))
    if expect["expect"] not in stderr:
        problems.append("stderr does not name '%s'" % expect["expect"])
    if "error:" in stderr and "internal failure" in stderr:
        problems.append("a library's exception reached the user")
    if rusage.ru_maxrss > MEMORY_LIMIT_KIB:
        problems.append("peak memory %d MiB" % (rusage.ru_maxrss // 1024))
    last = stderr.strip().splitlines()[-1:] if stderr.strip() else []
    return problems, last, seconds, rusage.ru_maxrss, expect.get("known")


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    exe, corpus = os.path.abspath(sys.argv[1]), sys.argv[2]
    only = sys.argv[3] if len(sys.argv) > 3 else ""
    names = sorted(n for n in os.listdir(corpus) if only in n and
                   os.path.isfile(os.path.join(corpus, n, "expect.json")))
    failed, known_count, slowest, largest = 0, 0, (0.0, ""), (0, "")
    with tempfile.TemporaryDirectory(prefix="memshell_fuzz_") as tmp:
        for i, name in enumerate(names):
            problems, last, seconds, rss, known = run_one(exe, os.path.join(corpus, name),
                                                          os.path.join(tmp, "%04d" % i))
            if known:
                known_count += 1
                print("%s %s: %s (%s)" % ("KNOWN" if problems else "NOW PASSES, drop 'known':",
                                          name, "; ".join(problems) or "as expected", known))
                continue
            slowest = max(slowest, (seconds, name))
            largest = max(largest, (rss, name))
            if problems:
                failed += 1
                print("FAIL %s: %s | %s" % (name, "; ".join(problems), " ".join(last)))
    checked = len(names) - known_count
    print("%d of %d inputs as expected (%d known exceptions apart); slowest %.2f s (%s), "
          "largest %d MiB (%s)" % (checked - failed, checked, known_count, slowest[0], slowest[1],
                                   largest[0] // 1024, largest[1]))
    return 1 if failed or not names else 0


if __name__ == "__main__":
    sys.exit(main())
