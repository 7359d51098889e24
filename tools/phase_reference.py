"""The symmetric-branch reference of the budding phase diagram (tools/phase-diagram reference):
every run of the diagram solved by the axisymmetric solver (`memshell run CASE --axisymmetric`,
docs/axisymmetric.md) with the same overrides, so that each 3D point can be compared with the
symmetric shape at the same parameter. A 1D run ends where the symmetric branch does (the
neck closes: exit 3, its steps kept); the parameters beyond have no symmetric reference.

  OUT/<run>_1d/            the 1D run directories (summary.json, history.csv, steps/*.vtp)
  OUT/reference.json       the runs and their exit codes
  OUT/phase_reference.csv  one row per 1D step: case, run, run value, step, parameter, H0,
                           coat radius, bud height, max H, coat area, energy, neck status;
                           and one "end" row per run that stopped, with its reason
  OUT/phase_reference.png  bud height against the ramped parameter, 1D lines and, where the
                           3D runs are there (OUT/phase_diagram.csv), their points
"""
import csv
import json
import os
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor

FIELDS = ("bud_height", "max_H", "coat_area")


def run_reference(jobs, workers, out, exe, case_path):
    """Runs the 1D runs, `jobs` = [(case key, name, value, sets)], `workers` at a time;
    returns the exit codes (0, or 3 where the symmetric branch ends)."""
    os.makedirs(out, exist_ok=True)

    def one(job):
        key, name, value, sets = job
        d = os.path.join(out, name + "_1d")
        cmd = [exe, "run", case_path(key), "--axisymmetric", "--out", d, "--overwrite", "--quiet"]
        for s in sets:
            cmd += ["--set", s]
        t0 = time.time()
        r = subprocess.run(cmd, stderr=subprocess.PIPE, text=True)
        print(f"{name} (1D): exit {r.returncode} after {time.time() - t0:.1f} s"
              + (f": {r.stderr.strip()[:160]}" if r.returncode else ""), flush=True)
        return r.returncode

    with ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
        codes = list(pool.map(one, jobs))
    meta = {"runs": [{"case": k, "name": n, "value": v, "sets": s, "exit": c}
                     for (k, n, v, s), c in zip(jobs, codes)]}
    with open(os.path.join(out, "reference.json"), "w") as f:
        json.dump(meta, f, indent=1)
    return codes


def reference_rows(out):
    """The 1D steps of every reference run (and an "end" row where one stopped)."""
    path = os.path.join(out, "reference.json")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        meta = json.load(f)
    rows = []
    for r in meta["runs"]:
        sp = os.path.join(out, r["name"] + "_1d", "summary.json")
        if not os.path.exists(sp):
            continue
        with open(sp) as f:
            s = json.load(f)
        for i, st in enumerate(s.get("steps", [])):
            m = st["measures"]
            rc, h0 = ((st["parameter"], r["value"]) if r["case"] == "i"
                      else (r["value"], st["parameter"]))
            row = {"case": r["case"], "run": r["name"], "run_value": r["value"], "step": i,
                   "parameter": st["parameter"], "H0": h0, "coat_radius": rc,
                   "energy_total": st["energy"]["total"], "state": "symmetric", "reason": ""}
            row.update({k: m.get(k) for k in FIELDS})
            rows.append(row)
        if s.get("status") != "converged":
            rows.append({"case": r["case"], "run": r["name"], "run_value": r["value"],
                         "step": len(s.get("steps", [])), "state": "end",
                         "reason": s.get("reason", "")})
    return rows


def attach(rows, out):
    """Adds to each 3D row of the phase diagram the 1D values at the same parameter:
    bud_height_1d, max_H_1d, energy_total_1d and distance_1d = (h_3D - h_1D) / h_1D, the
    relative distance of the bud height from the symmetric branch; reference = "symmetric"
    where the 1D run has the step, "beyond_end" where the symmetric branch ended before it
    (the 1D run stopped), "" without a reference run."""
    ref = {}
    ended = set()
    for r in reference_rows(out):
        if r["state"] == "end":
            ended.add(r["run"])
        else:
            ref[(r["run"], round(float(r["parameter"]), 9))] = r
    for row in rows:
        if row.get("state") == "lost" or "parameter" not in row:
            continue
        r = ref.get((row["run"], round(float(row["parameter"]), 9)))
        if r is None:
            row["reference"] = "beyond_end" if row["run"] in ended else ""
            continue
        row["reference"] = "symmetric"
        row["bud_height_1d"] = r["bud_height"]
        row["max_H_1d"] = r["max_H"]
        row["energy_total_1d"] = r["energy_total"]
        h, h1 = row.get("bud_height"), r["bud_height"]
        if h is not None and h1 and abs(h1) > 1.0:
            row["distance_1d"] = (h - h1) / h1


def write_csv(rows, path):
    keys = []
    for r in rows:
        for k in r:
            if k not in keys:
                keys.append(k)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def plot_reference(out, png):
    """Bud height against the ramped parameter: the 1D reference (lines, an x where the
    symmetric branch ends) and the 3D steps where phase_diagram.csv has them (points)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = reference_rows(out)
    three_d = []
    p3 = os.path.join(out, "phase_diagram.csv")
    if os.path.exists(p3):
        three_d = [r for r in csv.DictReader(open(p3)) if r["state"] != "lost"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for ax, key in zip(axes, ("i", "ii")):
        runs = []
        for r in rows:
            if r["case"] == key and r["run"] not in runs:
                runs.append(r["run"])
        for n in runs:
            pts = [r for r in rows if r["run"] == n and r["state"] == "symmetric"]
            if not pts:
                continue
            v = pts[0]["run_value"]
            line, = ax.plot([r["parameter"] for r in pts], [r["bud_height"] for r in pts], "-",
                            label=(f"H0 = {v:g}" if key == "i" else f"r_c = {v:g} nm"))
            if any(r["run"] == n and r["state"] == "end" for r in rows):
                ax.plot(pts[-1]["parameter"], pts[-1]["bud_height"], "x", color=line.get_color())
            q = [r for r in three_d if r["run"] == n]
            if q:
                ax.plot([float(r["parameter"]) for r in q], [float(r["bud_height"]) for r in q],
                        "o", ms=3, mfc="none", color=line.get_color())
        ax.set_xlabel("coat radius r_c (nm)" if key == "i" else "coat H0 (nm⁻¹)")
        ax.set_ylabel("bud height z(0) (nm)")
        title = "(i) fixed H0, growing coat" if key == "i" else "(ii) fixed coat, growing H0"
        ax.set_title(title + ": 1D symmetric branch (lines; x: the 1D run ended), 3D (circles)",
                     fontsize=9)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print("wrote", png)
