#!/usr/bin/python3
"""Radial profiles of a piezo_footprint run and the linear Monge reference.

Used by tools/piezo-sweep (figures of docs/tutorials/piezo.md). Reads the ASCII .vtp
files that `memshell run` writes (points on the limit surface, current configuration),
bins the out-of-plane displacement u = z - z_outer by the projected radius, and solves the
linear Monge problem h = c1 + c2 ln r + c3 K0(r/l) + c4 I0(r/l), l = sqrt(kB/(2 gamma))
(kB = 2 kappa) with the case's boundary conditions: h(a) = 0, h'(a) = -tan(phi) at the dome
edge; zero moment (lap h = 0) and zero vertical shear (c2 = 0) at the outer roller rim
(tests/scene/monge_annulus.cpp is the same solution in C++).
"""
import math
import re
import sys

import numpy as np
from scipy.special import i0, i1, k0, k1


def read_vtp(path):
    text = open(path).read()

    def array(name):
        m = re.search(r'Name="%s"[^>]*>(.*?)</DataArray>' % name, text, re.S)
        return np.array(m.group(1).split(), dtype=float)

    points = array("Points").reshape(-1, 3)
    return points


def radial_profile(points, a, R, bins=120):
    """Mean, min and max of u = z - z_outer in radial bins (projected radius, current)."""
    rho = np.hypot(points[:, 0], points[:, 1])
    z_out = points[rho > R - 1e-6 * R - 1e-3, 2].mean() if np.any(rho > R - 1e-3) else \
        points[np.argsort(rho)[-50:], 2].mean()
    u = points[:, 2] - z_out
    edges = np.concatenate([np.geomspace(a, R, bins + 1)])
    centres, mean, lo, hi = [], [], [], []
    for k in range(bins):
        sel = (rho >= edges[k]) & (rho < edges[k + 1])
        if sel.sum() < 20:  # a few points only: the bin mean is noisy at steep slopes
            continue
        centres.append(rho[sel].mean())
        mean.append(u[sel].mean())
        lo.append(u[sel].min())
        hi.append(u[sel].max())
    return np.array(centres), np.array(mean), np.array(lo), np.array(hi)


def rim_value(points, a):
    rho = np.hypot(points[:, 0], points[:, 1])
    return points[rho < a + 1e-3, 2].mean()


class Monge:
    def __init__(self, a, R, kB, gamma, phi_deg):
        self.a, self.R = a, R
        self.l = l = math.sqrt(kB / (2 * gamma))
        s = -math.tan(math.radians(phi_deg))
        si = 1.0 / i0(R / l)
        A = np.array([
            [1, math.log(a), k0(a / l), i0(a / l) * si],
            [0, 1 / a, -k1(a / l) / l, i1(a / l) / l * si],
            [0, 0, k0(R / l) / l**2, i0(R / l) / l**2 * si],
            [0, 1, 0, 0],
        ])
        c = np.linalg.solve(A, np.array([0.0, s, 0.0, 0.0]))
        c[3] *= si
        self.c = c

    def h(self, r):
        c, l = self.c, self.l
        return c[0] + c[1] * np.log(r) + c[2] * k0(r / l) + c[3] * i0(r / l)

    def u(self, r):
        """Displacement from the outer rim."""
        return self.h(r) - self.h(self.R)

    def footprint(self, fraction=0.1):
        ua = self.u(self.a)
        lo, hi = self.a, self.R
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if self.u(mid) / ua > fraction:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)


if __name__ == "__main__":
    # piezo_profile.py STEP.vtp a R kB gamma phi: profile against Monge.
    path, a, R, kB, gamma, phi = sys.argv[1], *map(float, sys.argv[2:7])
    pts = read_vtp(path)
    r, u, lo, hi = radial_profile(pts, a, R)
    m = Monge(a, R, kB, gamma, phi)
    ua = m.u(a)
    print("lambda %.3f  Monge u(a) %.5f  footprint %.3f" % (m.l, ua, m.footprint()))
    z_out = pts[np.hypot(pts[:, 0], pts[:, 1]) > R - 1e-3, 2].mean()
    print("computed u(a) %.5f" % (rim_value(pts, a) - z_out))
    err = np.abs(u - m.u(r)) / abs(ua)
    for k in range(0, len(r), max(1, len(r) // 15)):
        print("r %8.3f  u %9.5f  monge %9.5f  err/u(a) %.4f  spread %.2e" %
              (r[k], u[k], m.u(r[k]), err[k], (hi[k] - lo[k]) / abs(ua)))
    print("max err/u(a) %.4f" % err.max())
