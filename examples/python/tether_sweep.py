#!/usr/bin/python3
"""Tether pulling at several tensions (Derenyi et al. 2002): the plateau force f and tube
radius R against f0 = 2 pi sqrt(kB gamma) and R0 = 1/2 sqrt(kB / gamma) (kB = 2 kappa).

Each gamma solves cases/tube_pulling_sweep.toml with every length scaled by R0(gamma) and
the stabilisation modulus by gamma, exactly as `tools/tether-sweep run` does, so both give
the same numbers (and the same run directories under --out):

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/tether_sweep.py \\
        --gammas 0.75,1,2,3 --png out/tether_sweep.png
"""
import argparse
import math
import os
import tomllib

import memshell

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
p.add_argument("--case", default=os.path.join(root, "cases", "tube_pulling_sweep.toml"))
p.add_argument("--gammas", default="0.75,1,2,3", help="tensions (pN/nm)")
p.add_argument("--kB", type=float, default=100.0, help="bending modulus kB = 2 kappa (pN nm)")
p.add_argument("--out", default="out/tether_sweep")
p.add_argument("--threads", type=int, default=1)
p.add_argument("--set", action="append", default=[], help="KEY=VALUE after the scaling")
p.add_argument("--png", help="plot of f/f0 and R/R0 against gamma")
args = p.parse_args()

base = memshell.Case.load(args.case)
c0 = base.to_dict()
g0, k0 = c0["constraints"]["tension"], c0["material"]["kB"]
rows = []
for gamma in [float(g) for g in args.gammas.split(",")]:
    f0, R0 = 2 * math.pi * math.sqrt(args.kB * gamma), 0.5 * math.sqrt(args.kB / gamma)
    s = R0 / (0.5 * math.sqrt(k0 / g0))  # every length scales with R0, mu with gamma
    case = base.copy()
    case.update({"material.kB": args.kB, "constraints.tension": gamma,
                 "material.stabilisation.mu": c0["material"]["stabilisation"]["mu"] * gamma / g0,
                 **{f"mesh.{k}": c0["mesh"][k] * s for k in ("radius", "edge_length",
                                                            "edge_length_outer")},
                 "load.0.radius": c0["load"][0]["radius"] * s,
                 "continuation.values": [v * s for v in c0["continuation"]["values"]],
                 **{f"measure.{i}.{k}": m[k] * s for i, m in enumerate(c0.get("measure", []))
                    for k in ("radius", "above_base", "below_tip") if k in m}})
    case.update({k: tomllib.loads("v = " + v)["v"] for k, v in (a.split("=", 1) for a in args.set)})
    final = memshell.run(case, out=os.path.join(args.out, f"gamma_{gamma:g}"), threads=args.threads,
                         overwrite=True).final["measures"]
    rows.append((gamma, -final["rim_force"] / f0, final["radius"] / R0))
    print(f"gamma = {gamma:g} pN/nm: f/f0 = {rows[-1][1]:.4f}, R/R0 = {rows[-1][2]:.4f}", flush=True)

if args.png:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot([r[0] for r in rows], [r[1] for r in rows], "o-", label="f / f0")
    ax.plot([r[0] for r in rows], [r[2] for r in rows], "s-", label="R / R0")
    ax.axhline(1.0, color="grey", lw=0.8)
    ax.set_xlabel("tension gamma (pN/nm)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
