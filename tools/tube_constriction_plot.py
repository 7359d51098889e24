# Tube constriction plots (docs/tutorials/constriction.md), both branches against the collar
# pressure: (a) neck radius, (b) neck axes ratio, (c) lateral shift of the neck centre,
# (d) energy of the broken-symmetry branch above the round one, (e) the eigenvalue of the
# m = 1 pair for three stabilisation moduli.
# usage: /usr/bin/python3 tools/tube_constriction_plot.py CASE_RUN REFINED_RUN MU01_RUN MU04_RUN
#        ARC_RUN out.png
# (run directories of `memshell run`; ARC_RUN: the imperfect tube under arc-length
# continuation, steps/*.vtp every step; the broken branch is drawn up to p = -0.5, beyond
# which the tube is bowed by more than R0 and leaves the measures' band.)
import json, os, re, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

R0 = 7.0710678
KT = 4.1  # pN nm at 25 °C


def summary(run):
    return json.load(open(os.path.join(run, "summary.json")))


def pair(ev):
    # the degenerate (m = 1) pair: two consecutive eigenvalues equal to 1e-3 relative
    for a, b in zip(ev, ev[1:]):
        if abs(a - b) <= 1e-3 * max(abs(a), abs(b)):
            return a
    return np.nan


def ring(run, step):
    """Centre shift and mean radius about the centre of the limit-surface ring at z = 25."""
    text = open(os.path.join(run, "steps", "step_%04d.vtp" % step)).read()
    m = re.search(r'Name="Points"[^>]*>(.*?)</DataArray>', text, re.S)
    X = np.array(m.group(1).split(), dtype=float).reshape(-1, 3)
    P = X[abs(X[:, 2] - 25.0) < 0.3, :2]
    c = P.mean(0)
    return np.hypot(*c), np.hypot(*(P - c).T).mean()


case, refined, mu01, mu04, arc, out = sys.argv[1:7]
fig, ax = plt.subplots(2, 3, figsize=(13, 7.2))
a, b, c, d, e, f = ax.flat
f.axis("off")
pc = summary(case)["critical_points"][0]["parameter"]

for run, label in [(case, "round, edge 2.5 nm (case)"), (refined, "round, edge 1.8 nm")]:
    s = summary(run)["steps"]
    p = [-x["parameter"] for x in s]
    a.plot(p, [x["measures"]["neck_radius"] / R0 for x in s], "o-", ms=3, label=label)
    b.plot(p, [x["measures"]["neck_axes"] for x in s], "o-", ms=3, label=label)

# the arc-length path of the imperfect tube: stable part (0 negative eigenvalues) and the
# broken-symmetry branch after the fold
s = summary(arc)
steps = s["steps"]
fold = next(cp for cp in s["critical_points"] if cp["type"] == "limit_point")
kf = fold["step"]
pa = np.array([-x["parameter"] for x in steps])
Ea = np.array([x["energy"]["total"] for x in steps])
broken = [k for k in range(kf, len(steps)) if pa[k] > 0.5 and all(pa[j] > 0.5 for j in range(kf, k + 1))]
stable = list(range(kf))
sh = {k: ring(arc, steps[k]["step"]) for k in stable + broken}
a.plot(pa[broken], [sh[k][1] / R0 for k in broken], "s--", ms=3, color="C3",
       label="broken branch (ring radius about its centre)")
a.axvline(-pc, ls=":", color="k")
a.set_xlabel("inward band pressure −p (pN/nm²)")
a.set_ylabel("neck radius / R0")
a.legend(fontsize=7)
b.plot(pa[broken], [steps[k]["measures"]["neck_axes"] for k in broken], "s--", ms=3, color="C3",
       label="broken branch")
b.axvline(-pc, ls=":", color="k")
b.set_xlabel("inward band pressure −p (pN/nm²)")
b.set_ylabel("neck axes ratio")
b.legend(fontsize=7)
c.plot(pa[stable], [sh[k][0] for k in stable], "o-", ms=3, label="stable (0 negative eigenvalues)")
c.plot(pa[broken], [sh[k][0] for k in broken], "s--", ms=3, color="C3",
       label="broken branch (1 negative)")
c.axvline(-pc, ls=":", color="k", label="p_c of the perfect tube")
c.axvline(-fold["parameter"], ls="--", color="grey", lw=0.8, label="fold")
c.set_yscale("log")
c.set_xlabel("inward band pressure −p (pN/nm²)")
c.set_ylabel("lateral shift of the neck centre (nm)")
c.set_title("0.01 pN lateral force on the band, arc length", fontsize=9)
c.legend(fontsize=7)


def E_round(p):
    i = np.argsort(abs(pa[:kf] - p))[:3]
    return np.polyval(np.polyfit(pa[i], Ea[i], 2), p)


dE = [(pa[k], Ea[k] - E_round(pa[k])) for k in broken]
dE = [(p, v) for p, v in dE if v > 1e-3]  # near the fold: below the interpolation error
d.plot([p for p, _ in dE], [v for _, v in dE], "s--", ms=3, color="C3",
       label="E(broken) − E(round) at the same p")
d.axhline(KT, color="grey", lw=0.8, ls="--", label="kT")
d.axvline(-pc, ls=":", color="k")
d.set_yscale("log")
d.set_xlabel("inward band pressure −p (pN/nm²)")
d.set_ylabel("energy barrier (pN nm)")
d.legend(fontsize=7)

for run, label in [(mu01, "μ = 0.1"), (case, "μ = 0.2 (case)"), (mu04, "μ = 0.4")]:
    s = summary(run)["steps"]
    e.plot([-x["parameter"] for x in s], [pair(x["smallest_eigenvalues"]) for x in s], "o-", ms=3,
           label=label)
e.axhline(0, color="k", lw=0.5)
e.set_xlabel("inward band pressure −p (pN/nm²)")
e.set_ylabel("eigenvalue of the m = 1 pair (pN/nm)")
e.legend(fontsize=7)
fig.tight_layout()
fig.savefig(out, dpi=100)
