# docs/img/vesicle_pear.png (docs/stability.md, "Prolate to pear"): the Ritz pear-mode eigenvalues
# against c0 and the energy of the symmetric branch, beside a memshell run.
# Usage: /usr/bin/python3 tools/vesicle_pear_plot.py RUN_DIR RITZ_DIR [OUT_PNG]
#   RUN_DIR   a `memshell run cases/vesicle_pear.toml` output directory (summary.json)
#   RITZ_DIR  the outputs of tools/vesicle_pear_ritz.py: hess_09.txt, hess_09_lo.txt,
#             hess_08.txt, hess_08f.txt, hess_07.txt (lines "c0 .. E_sym .. [eigenvalues]")
import os, re, sys, numpy as np, json, math, matplotlib
run_dir, ritz_dir = sys.argv[1], sys.argv[2]
out_png = sys.argv[3] if len(sys.argv) > 3 else 'docs/img/vesicle_pear.png'
matplotlib.use('Agg'); import matplotlib.pyplot as plt
def read(f):
    out=[]
    for l in open(os.path.join(ritz_dir, f)):
        m=re.match(r'c0 ([\d.]+) E_sym ([\d.]+).*\[([^\]]*)\]', l)
        if m: out.append((float(m.group(1)), float(m.group(2)), [float(x) for x in m.group(3).split()]))
    return out
fig,ax=plt.subplots(1,2,figsize=(11,4.2))
for f,v,c in [('hess_09.txt',0.9,'C0'),('hess_08.txt',0.8,'C1'),('hess_07.txt',0.7,'C2')]:
    d=read(f)
    if v==0.9: d=[(c0,E,w) for c0,E,w in read('hess_09_lo.txt')]+d
    if v==0.8: d=sorted(d+read('hess_08f.txt'))
    c0=[x[0] for x in d]
    if v==0.9: lam=[w[1] if 0<w[0]<0.01 else w[0] for _,_,w in d]; ax[0].plot(c0,lam,'o-',color=c,label='Ritz, v = 0.9 (pear mode)')
    else:
        ax[0].plot(c0,[w[0] for _,_,w in d],'o-',color=c,label='Ritz, v = %.1f (lowest two odd)'%v)
        ax[0].plot(c0,[w[1] for _,_,w in d],'o--',color=c,ms=3)
s=json.load(open(os.path.join(run_dir, 'summary.json'))); R0=math.sqrt(s['steps'][0]['area']/4/math.pi)
cp=s['critical_points'][0]['parameter']*2*R0
ax[0].axhline(0,color='k',lw=0.5); ax[0].axvline(cp,color='C1',ls='--',label='memshell level 2, v = 0.8: c0* = %.3f'%cp)
ax[0].set_xlabel('c0 = 2 H0 R0'); ax[0].set_ylabel('lowest up-down-odd eigenvalue (Ritz metric)'); ax[0].set_ylim(-1,2.2); ax[0].legend(fontsize=8)
ax[0].set_title('pear-mode stability of the symmetric prolate')
d=sorted(read('hess_08.txt')+read('hess_08f.txt'))
ax[1].plot([x[0] for x in d],[x[1] for x in d],'-',color='C1',label='Ritz (axisymmetric), v = 0.8')
c0m=[2*st['parameter']*R0 for st in s['steps']]; Em=[st['energy']['bending']/(80*math.pi) for st in s['steps']]
neg=[st['negative_eigenvalues'] for st in s['steps']]
ax[1].scatter(c0m,Em,c=['C2' if n==0 else 'C3' for n in neg],zorder=3,label='memshell level 2 (green: inertia 0, red: 1)')
ax[1].set_xlabel('c0'); ax[1].set_ylabel('E / 8πκ'); ax[1].legend(fontsize=8); ax[1].set_title('symmetric branch energy, v = 0.8')
plt.tight_layout(); plt.savefig(out_png,dpi=110)
print(cp)
