#!/usr/bin/python3
"""Every field memshell run writes is documented in docs/reference/output-files.md.

Usage: output_files_test.py SOURCE_DIR MEMSHELL_EXE

Runs two small cases (the demo, and the sphere under pressure at level 1, which has
constraints, eigenmodes and a critical point) into a scratch directory and collects the
keys of summary.json (top level, a step, a critical point), the history.csv columns that
are not the case's own [[measure]] names, the point-data names of the .vtp files and the
file names. Each must appear in backquotes on the reference page; a field added to the
output without a line in the reference fails here.
"""
import csv
import glob
import json
import os
import re
import subprocess
import sys
import tempfile
import tomllib

RUNS = [
    ("cases/demo.toml", []),
    ("cases/sphere_pressure_buckling.toml", ["--set", "mesh.level=1", "--set", "output.modes=true"]),
]


def case_measure_names(path):
    with open(path, "rb") as f:
        case = tomllib.load(f)
    return {m["name"] for m in case.get("measure", []) if "name" in m}


def main():
    source, exe = sys.argv[1], sys.argv[2]
    with open(os.path.join(source, "docs/reference/output-files.md"), encoding="utf-8") as f:
        page = f.read()
    documented = set(re.findall(r"`([^`\s]+)`", page))
    # "energy.bending" documents the nested key "bending" of "energy", and `mode_0`, `mode_1`
    # the whole family mode_k.
    documented |= {part for name in documented if "." in name for part in name.split(".", 1)}
    missing = []

    def need(kind, names):
        for name in sorted(names):
            plain = re.sub(r"_\d+$", "_0", name) if name.startswith("mode_") else name
            if plain not in documented and name not in documented:
                missing.append(f"{kind}: {name}")

    with tempfile.TemporaryDirectory(prefix="memshell_outputs_") as work:
        for i, (case, extra) in enumerate(RUNS):
            out = os.path.join(work, str(i))
            cmd = [exe, "run", os.path.join(source, case), "--out", out, "--quiet"] + extra
            subprocess.run(cmd, check=True, timeout=600)
            with open(os.path.join(out, "summary.json")) as f:
                summary = json.load(f)
            own = case_measure_names(os.path.join(source, case))
            need("summary.json", summary.keys())
            step = summary["steps"][-1]
            need("summary.json step", step.keys())
            need("summary.json step energy", step["energy"].keys())
            need("summary.json measure", set(step["measures"]) - own)
            for c in summary["critical_points"]:
                need("summary.json critical point", c.keys())
            with open(os.path.join(out, "history.csv"), newline="") as f:
                header = next(csv.reader(f))
            need("history.csv column", set(header) - own)
            for vtp in glob.glob(os.path.join(out, "steps", "*.vtp")):
                with open(vtp) as f:
                    text = f.read()
                point_data = text.split("<PointData", 1)[1].split("</PointData>", 1)[0]
                need(".vtp point data", set(re.findall(r'Name="([^"]+)"', point_data)))
            files = {os.path.basename(p) for p in glob.glob(os.path.join(out, "*"))}
            need("output file", {f for f in files if f != "steps"})
        if not summary["critical_points"]:
            missing.append("the sphere case found no critical point to check")
    if missing:
        print("not documented in docs/reference/output-files.md:\n  " + "\n  ".join(missing))
        return 1
    print("every output field is documented")
    return 0


if __name__ == "__main__":
    sys.exit(main())
