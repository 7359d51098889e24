# docs/stability.md, "Prolate to pear": the up-down (z -> -z) odd amplitude of
# every step of a run of cases/vesicle_pear_arc.toml (or vesicle_pear.toml): the RMS over the
# limit vertices of the antisymmetric part (d - M d) / 2 of the centred positions d, with the
# mirror M taken from step 0 (z -> -z is a vertex permutation of the mirror-symmetrised
# icosphere). Why not `up_down` (axial skewness) alone: it mixes the pole force's local dent
# with the pear mode and is not monotone along the branch, the odd amplitude is.
# Usage: python3 tools/vesicle_pear_odd_amplitude.py RUN_DIR   (needs output.every = 1)
import csv, glob, re, sys
import numpy as np

run = sys.argv[1]


def points(f):
    t = open(f).read()
    s = re.search(r'<Points>\s*<DataArray[^>]*>(.*?)</DataArray>', t, re.S).group(1)
    return np.array(s.split(), float).reshape(-1, 3)


files = sorted(glob.glob(run + '/steps/step_*.vtp'))
d0 = points(files[0]); d0 -= d0.mean(0)
perm = (((d0 * [1, 1, -1])[:, None, :] - d0[None, :, :]) ** 2).sum(-1).argmin(1)
rows = list(csv.DictReader(open(run + '/history.csv')))
print('step H0 E_total up_down odd_rms_nm negative min_eigenvalue dp_ds')
for f, r in zip(files, rows):
    d = points(f); d -= d.mean(0)
    odd = np.sqrt((((d - d[perm] * [1, 1, -1]) / 2) ** 2).sum(1).mean())
    print(r['step'], r['parameter'], r['energy_total'], r.get('up_down', ''), '%.4f' % odd,
          r['negative_eigenvalues'], r['min_eigenvalue'], r.get('arc_dp_ds', ''))
