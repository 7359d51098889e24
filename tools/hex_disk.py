#!/usr/bin/python3
"""A disk mesh with the six-fold dihedral symmetry D6 of the triangular lattice, graded in r.

    tools/hex_disk.py --radius 400 --rings 14 --centre-edge 16 --out meshes/budding_hex_disk.obj

Ring k (k = 1 .. N) carries 6k vertices at the angles 2 pi j / (6k) on the circle of radius
f(k) = a k + b k^2 (a = the centre edge length, f(N) = radius), joined to ring k + 1 with the
triangles of the triangular lattice (each of the six sectors is a strip of 2k + 1 triangles),
so every interior vertex has valence 6 and the mesh maps to itself under rotations by 60
degrees and the mirrors through the vertices of ring 1.

Why: the generated disks (memshell's `disk` generator, CGAL-remeshed) have no symmetry, so on
them a symmetry-breaking bifurcation is always an imperfect one. On this mesh an axisymmetric
load keeps the D6 symmetry up to rounding, and a mode that breaks it crosses zero at a
bifurcation proper (docs/tutorials/budding.md, "A symmetric disk").
"""
import argparse
import math


def hex_disk(radius, rings, centre_edge):
    a = centre_edge
    b = (radius - a * rings) / rings**2
    if b < 0:
        raise SystemExit("radius too small for that many rings of the centre edge length")
    pts = [(0.0, 0.0)]
    start = [0]  # index of vertex j = 0 of ring k
    for k in range(1, rings + 1):
        start.append(len(pts))
        r = a * k + b * k * k
        for j in range(6 * k):
            t = 2.0 * math.pi * j / (6 * k)
            pts.append((r * math.cos(t), r * math.sin(t)))

    def v(k, j):
        return 0 if k == 0 else start[k] + j % (6 * k)

    tris = []
    for k in range(0, rings):
        for s in range(6):
            for i in range(k + 1):
                # ring k vertex s k + i, ring k + 1 vertices s (k + 1) + i and + i + 1
                tris.append((v(k, s * k + i), v(k + 1, s * (k + 1) + i), v(k + 1, s * (k + 1) + i + 1)))
                if i < k:
                    tris.append((v(k, s * k + i), v(k + 1, s * (k + 1) + i + 1), v(k, s * k + i + 1)))
    return pts, tris


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--radius", type=float, default=400.0)
    p.add_argument("--rings", type=int, default=14)
    p.add_argument("--centre-edge", type=float, default=16.0)
    p.add_argument("--out", required=True)
    a = p.parse_args()
    pts, tris = hex_disk(a.radius, a.rings, a.centre_edge)
    with open(a.out, "w") as f:
        f.write(f"# tools/hex_disk.py --radius {a.radius} --rings {a.rings} --centre-edge {a.centre_edge}\n")
        for x, y in pts:
            f.write(f"v {x:.12g} {y:.12g} 0\n")
        for t in tris:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))
    print(f"wrote {a.out}: {len(pts)} vertices, {len(tris)} triangles")


if __name__ == "__main__":
    main()
