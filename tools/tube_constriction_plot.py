# Neck radius and smallest eigenvalue against the collar pressure (docs/cases/tube_constriction.md).
import csv, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
R0 = 7.0710678
fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
for path, label in [(sys.argv[1], "edge 2.5 nm (case)"), (sys.argv[2], "edge 1.8 nm")]:
    rows = list(csv.DictReader(open(path)))
    p = [-float(r["parameter"]) for r in rows]
    a.plot(p, [float(r["neck_radius"]) / R0 for r in rows], "o-", label=label)
    b.plot(p, [float(r["min_eigenvalue"]) for r in rows], "o-", label=label)
a.set_xlabel("inward band pressure -p (pN/nm²)"); a.set_ylabel("neck radius / R0"); a.legend()
b.axhline(0, color="k", lw=0.5)
b.set_xlabel("inward band pressure -p (pN/nm²)"); b.set_ylabel("smallest eigenvalue (pN/nm)"); b.legend()
fig.tight_layout(); fig.savefig(sys.argv[3], dpi=110)
