#!/usr/bin/python3
"""Figures and results tables of docs/tutorials/piezo.md from the out/piezo/* runs.

  piezo_plots.py OUT_DIR IMG_DIR [--phi70]   (tools/piezo-sweep calls it; --phi70: only
                                             piezo_footprint_phi70.png)
Reads each run's history.csv, summary.json, steps/*.vtp and time.txt; writes
piezo_profiles.png, piezo_footprint_vs_tension.png, piezo_monge.png (and piezo_phi70.png
when the 70 degree run has steps; piezo_footprint_phi70.png from the phi70_g* ramps)
into IMG_DIR and prints markdown tables.
"""
import csv
import glob
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from piezo_profile import Monge, radial_profile, read_vtp  # noqa: E402

A, KB = 11.0, 30.0
LIN = [("lin_g1.0", 1.0), ("lin_g0.1", 0.1), ("lin_g0.05", 0.05), ("lin_g0.01", 0.01)]



def save(fig, path):
    """Lays out, writes (PNG, 120 dpi) and closes a figure."""
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)

def load(run):
    if not os.path.exists(os.path.join(run, "history.csv")):
        return None
    with open(os.path.join(run, "history.csv")) as f:
        h = list(csv.DictReader(f))
    if not h:
        return None
    s = json.load(open(os.path.join(run, "summary.json")))
    vtps = sorted(glob.glob(os.path.join(run, "steps", "step_*.vtp")))
    try:
        t = float(open(os.path.join(run, "time.txt")).read())
    except (OSError, ValueError):
        t = float("nan")
    return {"h": h, "s": s, "vtps": vtps, "time": t}


def profile(vtp):
    pts = read_vtp(vtp)
    R = np.hypot(pts[:, 0], pts[:, 1]).max()
    r, u, lo, hi = radial_profile(pts, A, R)
    return R, r, u


def phi70_rows(out):
    """(tension, history row) of every step of the phi70_g<tension> ramps under out."""
    for run in sorted(glob.glob(os.path.join(out, "phi70_g*"))):
        d = load(run)
        if d is None:
            continue
        g = float(os.path.basename(run)[len("phi70_g"):])
        for row in d["h"]:
            yield g, row


def phi70_footprint(out, img):
    """Footprint and u(a) against tension at 10, 40, 70 degrees from the phi70_g* ramps
    (piezo_footprint_phi70.png), with the linear Monge footprint (phi-independent)."""
    pts = {}
    for g, row in phi70_rows(out):
        pts.setdefault(float(row["parameter"]), []).append(
            (g, float(row["footprint"]), -float(row["z_outer"])))
    if not pts:
        return
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for phi in (10.0, 40.0, 70.0):
        if phi not in pts:
            continue
        p = sorted(pts[phi])
        ax1.plot([x[0] for x in p], [x[1] for x in p], "o-", label="φ = %g°" % phi)
        ax2.plot([x[0] for x in p], [x[2] for x in p], "o-", label="φ = %g°" % phi)
    gg = np.geomspace(0.008, 1.2, 60)
    ax1.plot(gg, [Monge(A, 200.0, KB, x, 5.0).footprint() for x in gg], "k--", lw=1,
             label="linear Monge (R = 200 nm)")
    for ax in (ax1, ax2):
        ax.set_xscale("log")
        ax.set_xlabel("tension γ (pN/nm)")
        ax.legend(fontsize=8)
    ax1.set_ylabel("footprint radius (nm)")
    ax1.set_title("Footprint (u = 10 % of u(a)), augmented rim")
    ax2.set_ylabel("u(a) (nm)")
    ax2.set_title("Height of the dome edge above the reservoir")
    save(fig, os.path.join(img, "piezo_footprint_phi70.png"))


def main(out, img):
    os.makedirs(img, exist_ok=True)
    phi70_footprint(out, img)
    rows = []
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    fps = []
    for name, g in LIN:
        d = load(os.path.join(out, name))
        if d is None:
            continue
        last = d["h"][-1]
        phi = 5.0  # (the gamma = 0.05 row may come from the test's tension continuation)
        R, r, u = profile(d["vtps"][-1])
        m = Monge(A, R, KB, g, phi)
        lam = m.l
        line, = ax1.plot(r, u, ".", ms=2.5, label="γ = %g pN/nm (λ = %.1f nm, R = %.0f nm)" % (g, lam, R))
        rr = np.geomspace(A, R, 500)
        ax1.plot(rr, m.u(rr), "-", color=line.get_color(), lw=0.8)
        ax2.plot(r, 100 * (u - m.u(r)) / m.u(A), color=line.get_color(), label="γ = %g" % g)
        ua = -float(last["z_outer"])
        err = np.abs(u - m.u(r)).max() / m.u(A)
        fps.append((g, float(last["footprint"]), m.footprint()))
        rows.append((g, lam, R, d["s"]["mesh"]["vertices"], d["s"]["dofs"], ua, m.u(A),
                     float(last["footprint"]), m.footprint(), 100 * err,
                     float(last["rim_range"]), float(last["rim_m3"]),
                     int(last["newton_iterations"]), d["time"]))
    ax1.set_xscale("log")
    ax1.set_xlabel("projected radius r (nm)")
    ax1.set_ylabel("u = z − z_outer (nm)")
    ax1.set_title("φ = 5°: memshell (dots) and linear Monge (lines)")
    ax1.legend(fontsize=7)
    ax2.set_xscale("log")
    ax2.set_xlabel("r (nm)")
    ax2.set_ylabel("(u − u_Monge) / u_Monge(a)  (%)")
    ax2.set_title("Difference from the Monge solution")
    ax2.legend(fontsize=8)
    save(fig, os.path.join(img, "piezo_profiles.png"))

    if fps:
        fig, ax = plt.subplots(figsize=(5.5, 4))
        ax.plot([x[0] for x in fps], [x[1] for x in fps], "o", label="memshell, φ = 5°")
        gg = np.geomspace(0.005, 2, 60)
        ax.plot(gg, [Monge(A, 200.0, KB, x, 5.0).footprint() for x in gg], "k--", lw=1,
                label="linear Monge (R = 200 nm)")
        for g, row in phi70_rows(out):
            if float(row["parameter"]) in (30.0, 50.0, 70.0):
                ax.plot([g], [float(row["footprint"])], "s", ms=5, mfc="none",
                        label="memshell, φ = %g°" % float(row["parameter"]))
        ax.set_xscale("log")
        ax.set_xlabel("tension γ (pN/nm)")
        ax.set_ylabel("footprint radius (nm)")
        ax.set_title("Footprint (u = 10 % of u(a)) against tension")
        ax.legend(fontsize=7)
        save(fig, os.path.join(img, "piezo_footprint_vs_tension.png"))

    # One mesh refinement at gamma = 0.1.
    mrows = []
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for name, label in (("lin_g0.1_coarse", "h = 3 → 16 nm"), ("lin_g0.1", "h = 1.5 → 8 nm")):
        d = load(os.path.join(out, name))
        if d is None:
            continue
        last = d["h"][-1]
        R, r, u = profile(d["vtps"][-1])
        m = Monge(A, R, KB, 0.1, 5.0)
        err = (u - m.u(r)) / m.u(A)
        ax.plot(r, 100 * err, label=label)
        mrows.append((label, d["s"]["mesh"]["vertices"], d["s"]["dofs"], -float(last["z_outer"]),
                      m.u(A), float(last["footprint"]), m.footprint(), 100 * np.abs(err).max(),
                      int(last["newton_iterations"]), d["time"]))
    ax.set_xscale("log")
    ax.set_xlabel("r (nm)")
    ax.set_ylabel("(u − u_Monge) / u_Monge(a)  (%)")
    ax.set_title("γ = 0.1 pN/nm, φ = 5°: one mesh refinement")
    ax.legend(fontsize=8)
    save(fig, os.path.join(img, "piezo_monge.png"))

    # The 70 degree ramp (the first phi70_g* run with converged steps).
    prow = []
    d, g70 = None, None
    for run in sorted(glob.glob(os.path.join(out, "phi70_g*"))):
        if load(run) is not None:
            d, g70 = load(run), float(os.path.basename(run)[len("phi70_g"):])
            break
    if d is not None:
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
        for row, vtp in zip(d["h"], d["vtps"]):
            phi = float(row["parameter"])
            R, r, u = profile(vtp)
            m = Monge(A, R, KB, g70, phi)
            line, = ax1.plot(r, u, label="φ = %g°" % phi)
            ax2.plot(r - A, u / u[0], color=line.get_color(), label="φ = %g°" % phi)
            prow.append((phi, -float(row["z_outer"]), m.u(A), float(row["footprint"]),
                         float(row["rim_range"]), float(row["rim_m3"]),
                         int(row["newton_iterations"])))
        rr = np.geomspace(A, R, 400)
        ax2.plot(rr - A, m.u(rr) / m.u(A), "k--", lw=1, label="linear Monge")
        ax1.set_xscale("log")
        ax1.set_xlabel("r (nm)")
        ax1.set_ylabel("u (nm)")
        ax1.set_title("γ = %g pN/nm: slope ramp" % g70)
        ax1.legend(fontsize=8)
        ax2.set_xlim(0, 8 * m.l)
        ax2.set_xlabel("r − a (nm)")
        ax2.set_ylabel("u / u(a)")
        ax2.set_title("Shape against the linear profile")
        ax2.legend(fontsize=8)
        save(fig, os.path.join(img, "piezo_phi70.png"))

    print("| γ (pN/nm) | λ (nm) | R (nm) | vertices | dofs | u(a) (nm) | Monge u(a) | footprint (nm) | Monge footprint | max profile error / u(a) | rim range | m = 3 | Newton its | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for x in rows:
        print("| %g | %.1f | %.0f | %d | %d | %.4f | %.4f | %.2f | %.2f | %.2f %% | %.1e | %.1e | %d | %.0f |" % x)
    print()
    print("| mesh | vertices | dofs | u(a) | Monge u(a) | footprint | Monge footprint | max profile error / u(a) | Newton its | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for x in mrows:
        print("| %s | %d | %d | %.4f | %.4f | %.3f | %.3f | %.2f %% | %d | %.0f |" % x)
    print()
    print("φ ramp at γ = %s:" % g70)
    print("| φ | u(a) (nm) | Monge u(a) | footprint (nm) | rim range | m = 3 | Newton its |")
    print("|---|---|---|---|---|---|---|")
    for x in prow:
        print("| %g° | %.3f | %.3f | %.2f | %.1e | %.1e | %d |" % x)


if __name__ == "__main__":
    if len(sys.argv) > 3 and sys.argv[3] == "--phi70":  # only the 70-degree footprint figure
        os.makedirs(sys.argv[2], exist_ok=True)
        phi70_footprint(sys.argv[1], sys.argv[2])
    else:
        main(sys.argv[1], sys.argv[2])
