# docs/stability.md, "Prolate to pear": up-down parity and axisymmetry of the modes in a steps/*.vtp written with
# output.modes = true (mirror z -> -z through the vertex permutation of the icosphere).
import re, numpy as np, sys
t=open(sys.argv[1]).read()
X=np.array(re.search(r'<Points>\s*<DataArray[^>]*>(.*?)</DataArray>', t, re.S).group(1).split(),float).reshape(-1,3)
c=X.mean(0); d=X-c
D=(((d*np.array([1,1,-1]))[:,None,:]-d[None,:,:])**2).sum(-1); perm=D.argmin(1)
for k in range(3):
    m=re.search(r'Name="mode_%d"[^>]*>(.*?)</DataArray>'%k, t, re.S)
    if not m: continue
    U=np.array(m.group(1).split(),float).reshape(-1,3)
    MU=U[perm]*np.array([1,1,-1])    # mirror image of the field
    odd=np.linalg.norm(U+MU)/2; even=np.linalg.norm(U-MU)/2   # even: |U - MU|, the antisymmetric part
    # axisymmetry: radial (in xy) component vs azimuthal
    r=d[:,:2]; rn=np.linalg.norm(r,axis=1)+1e-12; er=r/rn[:,None]; eph=np.c_[-er[:,1],er[:,0]]
    ur=(U[:,:2]*er).sum(1); uph=(U[:,:2]*eph).sum(1)
    print(sys.argv[1].split('/')[-1], 'mode_%d'%k, 'antisymmetric part %.4f symmetric part %.4f'%(even/np.hypot(odd,even), odd/np.hypot(odd,even)), ' |u_phi|/|u_r| %.3f'%(np.linalg.norm(uph)/np.linalg.norm(ur)), ' corr(u_r, z) %.3f'%(np.corrcoef(ur, d[:,2])[0,1]))
