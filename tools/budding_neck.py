#!/usr/bin/python3
"""Neck and head radius of a bud, per written step of a memshell run (steps/*.vtp).

    tools/budding_neck.py RUN_DIR [--bin 4] [--rmax 200]

The profile R(z) = max of r = sqrt(x^2 + y^2) over the limit vertices with r < rmax in
slabs of `bin` nm (the bud's outer surface at that height; the flat membrane lies at z ~ 0
and is excluded by z > 2 bin). The head radius is max R over the upper half of the bud, the
neck radius min R below the head's equator: a neck (an Omega) exists where neck < head.
An axisymmetric reading: for a leaning bud it is the envelope, not a section.
"""
import argparse
import csv
import glob
import json
import os
import re

import numpy as np


def read_points(path):
    t = open(path).read()
    m = re.search(r"<Points>.*?<DataArray[^>]*>(.*?)</DataArray>", t, re.S)
    return np.array(m.group(1).split(), float).reshape(-1, 3)


def neck(pts, bin_nm, rmax):
    r = np.hypot(pts[:, 0], pts[:, 1])
    z = pts[:, 2]
    sel = (r < rmax) & (z > 2 * bin_nm)
    if not np.any(sel):
        return float("nan"), float("nan"), float("nan"), float("nan")
    zs, rs = z[sel], r[sel]
    h = zs.max()
    edges = np.arange(2 * bin_nm, h + bin_nm, bin_nm)
    prof = []
    for lo in edges:
        k = (zs >= lo) & (zs < lo + bin_nm)
        if np.any(k):
            prof.append((lo + 0.5 * bin_nm, rs[k].max()))
    if len(prof) < 2:
        return h, float("nan"), float("nan"), float("nan")
    prof = np.array(prof)
    upper = prof[prof[:, 0] >= 0.5 * h]
    i = np.argmax(upper[:, 1])
    z_eq, r_head = upper[i]
    below = prof[prof[:, 0] < z_eq]
    if len(below) == 0:
        return h, r_head, r_head, z_eq
    j = np.argmin(below[:, 1])
    return h, r_head, below[j, 1], below[j, 0]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--bin", type=float, default=4.0)
    ap.add_argument("--rmax", type=float, default=200.0)
    a = ap.parse_args()
    steps = {}
    with open(os.path.join(a.run, "summary.json")) as f:
        for s in json.load(f)["steps"]:
            steps[len(steps)] = s
    print("step  parameter  height_nm  head_radius_nm  neck_radius_nm  neck_z_nm")
    for p in sorted(glob.glob(os.path.join(a.run, "steps", "step_*.vtp"))):
        i = int(re.search(r"step_(\d+)", p).group(1))
        h, rh, rn, zn = neck(read_points(p), a.bin, a.rmax)
        par = steps[i]["parameter"] if i in steps else float("nan")
        print(f"{i:4d}  {par:.6f}  {h:8.1f}  {rh:8.1f}  {rn:8.1f}  {zn:8.1f}")


if __name__ == "__main__":
    main()
