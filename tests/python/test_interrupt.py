"""Ctrl-C from outside: SIGINT sent to a Python process while memshell.run solves a long
step (the case of tests/cli/run_robustness_cli_test.cpp: a fine clamped disk whose second
step, a point force of five times the tether force, runs for minutes) stops the run inside
that step and raises memshell.Interrupted with the converged first step."""
import glob
import json
import os
import signal
import subprocess
import sys
import time

CASE = """[case]
name = "slow"
description = "a fine disk whose second step takes minutes"
[mesh]
generator = "disk"
radius = 80.0
edge_length = 5.0
[material]
kB = 40.0
[material.stabilisation]
mu = 0.05
[constraints]
tension = 0.01
[[boundary]]
loop = "outer"
condition = "clamped"
[[load]]
type = "point_force"
point = [0.0, 0.0, 0.0]
value = 0.0
[continuation]
parameter = "load.0.value"
values = [0.0, 20.0]
[solver]
stability = false  # it would only lengthen the first step
[output]
formats = []
"""

SCRIPT = """
import json, memshell
try:
    memshell.run(memshell.Case.load("slow.toml"), out="o", threads=1)
    print(json.dumps({"outcome": "finished"}))
except memshell.Interrupted as e:
    print(json.dumps({"outcome": "interrupted", "status": e.result.status,
                      "steps": len(e.result.records), "out": e.result.out}))
"""


def wait_for(predicate, limit_s):
    end = time.monotonic() + limit_s
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.05)
    return False


def first_step_written():
    for h in glob.glob(".o.staging-*/history.csv"):
        with open(h) as f:
            if sum(1 for line in f if line.strip()) >= 2:
                return True
    return False


def test_sigint_stops_the_step_being_solved(in_tmp):
    (in_tmp / "slow.toml").write_text(CASE)
    child = subprocess.Popen([sys.executable, "-c", SCRIPT], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    try:
        assert wait_for(first_step_written, 600), "step 0 never converged"
        time.sleep(1.0)  # inside step 1's Newton solve
        assert child.poll() is None, child.communicate()
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=600)
    finally:
        if child.poll() is None:
            child.kill()
    assert child.returncode == 0, err
    report = json.loads(out.strip().splitlines()[-1])
    assert report == {"outcome": "interrupted", "status": "interrupted", "steps": 1, "out": "o"}
    with open(os.path.join("o", "summary.json")) as f:
        assert json.load(f)["status"] == "interrupted"
    assert "interrupted by signal 2 during step 1" in err
