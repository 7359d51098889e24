# Azimuthal content of the eigenmodes written by `output.modes = true` (steps/*.vtp) on a tube
# along z (docs/tutorials/constriction.md): for each mode the fraction of its squared norm
# in the azimuthal orders m = 0..6 (Fourier series in the angle, ring by ring in z) and in
# the radial / azimuthal / axial components.
# usage: python3 tools/tube_constriction_modes.py steps/step_0010.vtp [z_bin_nm]
import math, re, sys
import numpy as np


def arrays(path):
    text = open(path).read()
    out = {}
    for m in re.finditer(r'<DataArray[^>]*Name="([^"]+)"[^>]*>(.*?)</DataArray>', text, re.S):
        out[m.group(1)] = np.array(m.group(2).split(), dtype=float)
    return out


def analyse(path, zbin=1.0, mmax=6):
    a = arrays(path)
    X = a["Points"].reshape(-1, 3)
    th = np.arctan2(X[:, 1], X[:, 0])
    er = np.stack([np.cos(th), np.sin(th), 0 * th], 1)
    et = np.stack([-np.sin(th), np.cos(th), 0 * th], 1)
    bins = np.floor(X[:, 2] / zbin).astype(int)
    res = []
    for k in range(32):
        name = "mode_%d" % k
        if name not in a:
            break
        U = a[name].reshape(-1, 3)
        comp = {"r": (U * er).sum(1), "t": (U * et).sum(1), "z": U[:, 2]}
        total = sum((c ** 2).sum() for c in comp.values())
        power = np.zeros(mmax + 1)
        for b in np.unique(bins):
            sel = bins == b
            n = sel.sum()
            for c in comp.values():
                for m in range(mmax + 1):
                    z = (c[sel] * np.exp(-1j * m * th[sel])).sum()
                    # Parseval on a ring of n equally spaced points: m = 0 weight 1/n, else 2/n
                    power[m] += abs(z) ** 2 * (1.0 if m == 0 else 2.0) / n
        frac = power / total
        cfrac = {key: (c ** 2).sum() / total for key, c in comp.items()}
        res.append((name, frac, cfrac))
    return res


if __name__ == "__main__":
    zbin = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
    for name, frac, cfrac in analyse(sys.argv[1], zbin):
        print("%s  m: %s  | r %.3f t %.3f z %.3f" % (
            name, " ".join("%d:%.3f" % (m, f) for m, f in enumerate(frac)),
            cfrac["r"], cfrac["t"], cfrac["z"]))
