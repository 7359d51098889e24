"""The meshes and Surface Evolver files of tools/evolver-compare: the icosphere and torus grids
both tools start from, Evolver's .fe writer and log parser, and the shape measures of a run's
final vertices. Split from the tool so that each file stays small; it has no state."""
import math
import re

def icosphere(level):
    """Vertices and faces (outward, counter-clockwise) of the unit icosphere: the icosahedron,
    each triangle split in four `level` times, midpoints projected radially."""
    t = (1.0 + 5.0 ** 0.5) / 2.0
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
         (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    unit = lambda p: tuple(c / math.sqrt(sum(x * x for x in p)) for c in p)
    v = [unit(p) for p in v]
    for _ in range(level):
        mid = {}

        def m(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                v.append(unit(tuple((v[a][k] + v[b][k]) / 2 for k in range(3))))
                mid[key] = len(v) - 1
            return mid[key]
        nf = []
        for a, b, c in f:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    return v, f


def torus_grid(R, r, n, m):
    """n x m grid on the torus (axis z), each quad split along the same diagonal."""
    v = []
    for i in range(n):
        u = 2 * math.pi * i / n
        for j in range(m):
            w = 2 * math.pi * j / m
            v.append(((R + r * math.cos(w)) * math.cos(u), (R + r * math.cos(w)) * math.sin(u),
                      r * math.sin(w)))
    idx = lambda i, j: (i % n) * m + (j % m)
    f = []
    for i in range(n):
        for j in range(m):
            a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            f += [(a, b, c), (a, c, d)]
    return v, f


def mesh_area_volume(v, f):
    area = vol = 0.0
    for a, b, c in f:
        pa, pb, pc = v[a], v[b], v[c]
        e1 = [pb[k] - pa[k] for k in range(3)]
        e2 = [pc[k] - pa[k] for k in range(3)]
        cr = (e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0])
        area += 0.5 * math.sqrt(sum(x * x for x in cr))
        vol += sum(pa[k] * cr[k] for k in range(3)) / 6.0
    return area, vol


def write_fe(path, v, f, header, body_volume=None):
    """Evolver datafile: vertices, oriented edges, facets with surface tension 0 (`density 0`:
    the energy is the Willmore quantity only), optionally one body with a fixed volume."""
    edges, elist = {}, []

    def eid(a, b):
        if (a, b) in edges:
            return edges[(a, b)]
        if (b, a) in edges:
            return -edges[(b, a)]
        elist.append((a, b))
        edges[(a, b)] = len(elist)
        return len(elist)
    faces = [(eid(a, b), eid(b, c), eid(c, a)) for a, b, c in f]
    with open(path, "w") as out:
        out.write(header.rstrip() + "\n\nvertices:\n")
        for i, p in enumerate(v):
            out.write(f"{i + 1} {p[0]!r} {p[1]!r} {p[2]!r}\n")
        out.write("\nedges:\n")
        for i, (a, b) in enumerate(elist):
            out.write(f"{i + 1} {a + 1} {b + 1}\n")
        out.write("\nfaces:\n")
        for i, (a, b, c) in enumerate(faces):
            out.write(f"{i + 1} {a} {b} {c} density 0\n")
        if body_volume is not None:
            out.write("\nbodies:\n1 " + " ".join(str(i + 1) for i in range(len(faces)))
                      + f" volume {body_volume!r}\n")


WILLMORE_Q = "quantity willmore energy method star_perp_sq_mean_curvature global\n"


def parse_evolver(log):
    text = open(log, errors="replace").read()
    res = None
    for mt in re.finditer(r"^RESULT willmore (\S+) area (\S+) vertices (\d+) its (\d+)",
                          text, re.M):
        try:
            res = dict(willmore=float(mt.group(1)), area=float(mt.group(2)),
                       vertices=int(mt.group(3)), its=int(mt.group(4)))
        except ValueError:
            continue  # the echoed command line, not its output
    vol = re.findall(r"^VOLUME (\S+)", text, re.M)
    if res is not None and vol:
        res["volume"] = float(vol[-1])
    xyz = [[float(x) for x in ln.split()[1:4]] for ln in text.splitlines() if ln.startswith("XYZ ")]
    return res, xyz


def aspect_torus(xyz):
    """R/r of a torus around z from its vertex extremes (centre removed)."""
    import numpy as np
    p = np.asarray(xyz)
    p = p - p.mean(axis=0)
    rho = np.hypot(p[:, 0], p[:, 1])
    return (rho.max() + rho.min()) / (rho.max() - rho.min())


def aspect_vesicle(xyz):
    """Long / short axis of the vertex cloud (principal axes of the vertices)."""
    import numpy as np
    p = np.asarray(xyz)
    p = p - p.mean(axis=0)
    w, vec = np.linalg.eigh(p.T @ p)
    ext = [np.ptp(p @ vec[:, k]) for k in range(3)]
    return max(ext) / min(ext)


def reduced_volume(area, volume):
    return volume / (4.0 / 3.0 * math.pi * (area / (4.0 * math.pi)) ** 1.5)


def obj_vertices(path):
    return [[float(x) for x in ln.split()[1:4]] for ln in open(path) if ln.startswith("v ")]
