#!/usr/bin/python3
# %% [markdown]
# # Vesicle shapes over reduced volume
#
# A vesicle at fixed area is deflated from reduced volume v = 0.99 towards v = 0.6
# (cases/vesicle_reduced_volume.toml: v = V / (4π/3 R_A³), R_A = √(A/4π), a sphere has
# v = 1). With H0 = 0 the shapes follow the prolate branch, whose bending energy rises
# above the sphere's 4π kB = 8πκ (kB = 2κ) as v falls. Cells in percent format: open in
# Jupyter (jupytext) or run as a script:
#
#     PYTHONPATH=build/release/python /usr/bin/python3 examples/python/vesicle_shapes.py \
#         --png out/vesicle_shapes.png

# %%
import argparse
import math
import os

import memshell

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
p = argparse.ArgumentParser(description="bending energy of a vesicle against reduced volume")
p.add_argument("--level", type=int, default=3, help="icosphere level of the mesh")
p.add_argument("--stop", type=float, default=0.6, help="smallest reduced volume")
p.add_argument("--steps", type=int, default=13)
p.add_argument("--threads", type=int, default=None)
p.add_argument("--out", default=None, help="run directory to keep (default: none)")
p.add_argument("--png", help="plot of E / (8 pi kappa) against v and the last shape")
args, _ = p.parse_known_args()  # (Jupyter passes its own arguments)

# %% The case, deflated further than the file does
case = memshell.Case.load(os.path.join(root, "cases", "vesicle_reduced_volume.toml"))
case.update({"mesh.level": args.level, "continuation.stop": args.stop,
             "continuation.steps": args.steps, "output.formats": []})
kB = case.get("material.kB")

# %% Run (Ctrl-C stops it and keeps the converged steps)
try:
    result = memshell.run(case, out=args.out, threads=args.threads)
except memshell.Interrupted as e:
    result = e.result
# result.records: the steps as dicts (result.steps is the same as a DataFrame with pandas)
v = [s["parameter"] for s in result.records]
e = [s["energy"]["bending"] / (4 * math.pi * kB) for s in result.records]
for vi, ei, s in zip(v, e, result.records):
    print(f"v = {vi:.4f}  E_bending / (8 pi kappa) = {ei:.4f}  "
          f"negative eigenvalues {s['negative_eigenvalues']}")

# %% Plot: the energy curve and the side view of the last shape
if args.png:
    import matplotlib
    if not os.environ.get("DISPLAY"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(9, 3.5))
    ax.plot(v, e, "o-")
    ax.set_xlabel("reduced volume v")
    ax.set_ylabel("E_bending / (8 pi kappa)")
    ax.invert_xaxis()
    last = result.surface()
    x = last.mesh.vertices - last.mesh.vertices.mean(axis=0)  # (a free vesicle drifts)
    bx.scatter(x[:, 0], x[:, 2], c=last.fields["H"], s=2, cmap="viridis")
    bx.set_aspect("equal")
    bx.set_title(f"v = {v[-1]:.3f}, colour: H (1/nm)")
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
