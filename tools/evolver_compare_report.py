"""The tables and the plot of tools/evolver-compare: the run table, the CPU time each tool needs
to reach each error, the memshell / Evolver ratios, and the error-against-time figure.
Split from the tool so that each file stays small; it reads the rows and prints."""
import math
import os
import re

FOUR_PI = 4.0 * math.pi
CLIFFORD = 2.0 * math.pi ** 2


def print_table(rows, ext):
    print("\n| problem | tool | level | mesh | vertices | integral H^2 dA | rel. error | wall (s) | CPU (s) "
          "| iterations | in-plane | shape | status |")
    print("|---|---|---:|---|---:|---:|---:|---:|---:|---:|---|---|---|")
    for r in rows:
        print("| {problem} | {tool} | {level} | {mesh} | {vertices} | {v:.8f} | {e:.2e} | {w:.2f} | {c:.2f} "
              "| {iterations} | {ip} | {shape} | {status} |".format(
                  v=float(r["value"]), e=float(r["rel_error"]), w=float(r["wall_s"]), c=float(r["cpu_s"]),
                  ip=r.get("in_plane", ""), **r))
    for prob, ref in (("sphere", FOUR_PI), ("torus", CLIFFORD)):
        print(f"{prob}: exact {ref:.10f}")
    if ext:
        for t in ("memshell", "evolver"):
            e, p = ext[t]
            if not math.isfinite(e):
                continue
            n = sum(1 for r in rows if r["problem"] == "vesicle" and r["tool"] == t)
            how = f"observed order {p:.2f} in h" if n >= 3 else "order 2 assumed (two levels)"
            print(f"vesicle: Richardson extrapolation of {t}'s finest levels: {e:.8f} "
                  f"(E/4pi = {e / FOUR_PI:.6f}, {how})")
        ves = [r for r in rows if r["problem"] == "vesicle"]
        if ves and "uncertainty" in ext:
            ref = float(ves[0]["reference"])
            print(f"vesicle: reference (mean) {ref:.8f} (E/4pi = {ref / FOUR_PI:.6f}), relative "
                  f"uncertainty {ext['uncertainty'][0]:.1e}: smaller errors are not resolved")


def time_to_error(rows, key, target):
    """Run time (key: wall_s or cpu_s) to reach a relative error, interpolated log-log between
    the two levels that bracket it; None outside the measured range."""
    t, _ = time_to_error_bound(rows, key, target)
    return t


def time_to_error_bound(rows, key, target):
    """(time, upper): as time_to_error, and where the coarsest level is already below the
    error, that level's time with upper = True (the error is reached no later)."""
    pts = sorted([(int(r["vertices"]), float(r[key]), float(r["rel_error"])) for r in rows
                  if math.isfinite(float(r["rel_error"])) and float(r["rel_error"]) > 0])
    if pts and pts[0][2] <= target:
        return pts[0][1], True
    for (_, t1, e1), (_, t2, e2) in zip(pts, pts[1:]):
        if e1 >= target >= e2 and e1 > e2:
            s = (math.log(target) - math.log(e1)) / (math.log(e2) - math.log(e1))
            return math.exp(math.log(max(t1, 1e-3)) + s * (math.log(max(t2, 1e-3)) - math.log(max(t1, 1e-3)))), False
    return None, False


def fmt_time(t, upper):
    return "-" if t is None else ("<= " if upper else "") + "%.2g" % t


PROBLEMS = ("sphere", "sphere_relaxed", "torus", "vesicle")
TOOLS = ("memshell", "memshell-stabilisation", "memshell-normal", "evolver")
TARGETS = (1e-3, 5e-4, 3e-4, 2e-4, 1e-4, 5e-5)


def schemes(rs):
    """memshell's in-plane schemes (summary.json in_plane) over a tool's rows, e.g. "gauge"."""
    return "/".join(sorted({r.get("in_plane", "") for r in rs} - {""}))


def tool_label(rows, prob, tool):
    sch = schemes([r for r in rows if r["problem"] == prob and r["tool"] == tool])
    return f"{tool} ({sch})" if sch else tool


def print_time_to_error(rows):
    print("\nCPU time (s) to reach a relative error (log-log interpolation between levels; - = "
          "outside the measured range; memshell's in-plane scheme in parentheses)\n")
    print("| problem | tool | " + " | ".join("%.0e" % e for e in TARGETS) + " |")
    print("|---|---|" + "---:|" * len(TARGETS))
    for prob in PROBLEMS:
        for tool in TOOLS:
            rs = [r for r in rows if r["problem"] == prob and r["tool"] == tool]
            if not rs:
                continue
            cells = [fmt_time(*time_to_error_bound(rs, "cpu_s", e)) for e in TARGETS]
            print(f"| {prob} | {tool_label(rows, prob, tool)} | " + " | ".join(cells) + " |")


def print_ratios(rows):
    """memshell's CPU time against Evolver's at each error, and whether it is at most 1/10."""
    print("\nCPU time to reach a relative error: memshell against Evolver (ratio = memshell / Evolver; "
          "target <= 0.1)\n")
    print("| problem | tool | rel. error | memshell CPU (s) | Evolver CPU (s) | ratio | <= 1/10 |")
    print("|---|---|---:|---:|---:|---:|---|")
    for prob in PROBLEMS:
        evo = [r for r in rows if r["problem"] == prob and r["tool"] == "evolver"]
        for tool in TOOLS[:-1]:
            rs = [r for r in rows if r["problem"] == prob and r["tool"] == tool]
            if not rs or not evo:
                continue
            for e in TARGETS:
                (tm, um), (te, ue) = time_to_error_bound(rs, "cpu_s", e), time_to_error_bound(evo, "cpu_s", e)
                ratio, ok = None, "-"
                if tm is not None and te is not None and not ue:   # Evolver's bound bounds no ratio
                    ratio = tm / te
                    ok = "yes" if ratio <= 0.1 else ("no" if not um else "-")
                print(f"| {prob} | {tool_label(rows, prob, tool)} | {e:.0e} | {fmt_time(tm, um)} | "
                      f"{fmt_time(te, ue)} | {fmt_time(ratio, um)} | {ok} |")


def plot(rows, paths):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    probs = [p for p in PROBLEMS if any(r["problem"] == p for r in rows)]
    titles = {"sphere": "sphere: evaluate ∫H² dA (exact 4π)",
              "sphere_relaxed": "sphere: relaxed at fixed volume (exact 4π)",
              "torus": "torus 2.5 → Clifford, fixed area (exact 2π²)",
              "vesicle": "vesicle v = 0.9 (reference: Richardson)"}
    fig, axes = plt.subplots(len(probs), 2, figsize=(10, 3.3 * len(probs)), squeeze=False)
    style = {"memshell": ("o-", "C0", "memshell (Loop), defaults"),
             "memshell-stabilisation": ("v:", "C1", "memshell, shear stabilisation"),
             "memshell-normal": ("^-.", "C2", "memshell, normal-only update"),
             "evolver": ("s--", "C3", "Surface Evolver")}
    for i, prob in enumerate(probs):
        for j, (key, label) in enumerate((("wall_s", "wall time (s)"), ("cpu_s", "CPU time (s)"))):
            ax = axes[i][j]
            for tool, (ls, col, name) in style.items():
                rs = sorted([r for r in rows if r["problem"] == prob and r["tool"] == tool
                             and math.isfinite(float(r["rel_error"])) and float(r["rel_error"]) > 0],
                            key=lambda r: int(r["vertices"]))
                if not rs:
                    continue
                if tool == "memshell" and schemes(rs):
                    name = f"memshell (Loop), defaults: {schemes(rs)}"
                x = [max(float(r[key]), 1e-3) for r in rs]
                y = [float(r["rel_error"]) for r in rs]
                ax.loglog(x, y, ls, color=col, label=name)
                for xx, yy, r in zip(x, y, rs):
                    ax.annotate(str(r["vertices"]), (xx, yy), fontsize=6, xytext=(3, 3),
                                textcoords="offset points", color=col)
            if prob == "vesicle":
                kinds = [r["reference_kind"] for r in rows if r["problem"] == "vesicle"]
                mt = re.search(r"\+-(\S+)\)", kinds[0]) if kinds else None
                if mt:
                    ax.axhline(float(mt.group(1)), color="gray", lw=0.8, ls=":",
                               label="reference uncertainty")
            ax.set_xlabel(label)
            ax.set_ylabel("relative error")
            ax.set_title(titles[prob], fontsize=9)
            ax.grid(True, which="both", lw=0.3)
            ax.legend(fontsize=7)
    fig.suptitle("Error against run time (labels: vertices; one thread each)",
                 fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.98))
    for p in paths:
        os.makedirs(os.path.dirname(os.path.abspath(p)), exist_ok=True)
        fig.savefig(p, dpi=110)
        print("wrote", p)
