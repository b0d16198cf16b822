import sys, math, collections
def load(f):
    P=[]
    for line in open(f):
        if line.startswith('#') or line.startswith('id'): continue
        a=line.strip().split(',')
        P.append((float(a[1]),float(a[2]),float(a[3]),float(a[4])))
    return P
for f in sys.argv[1:]:
    P=load(f); R=max(p[3] for p in P); h=2*R+0.5e-3
    g=collections.defaultdict(list)
    for i,p in enumerate(P): g[(int(p[0]/h),int(p[1]/h),int(p[2]/h))].append(i)
    touch=near=verl=0; ov=0.0
    for (cx,cy,cz),L in g.items():
        for dx in (-1,0,1):
            for dy in (-1,0,1):
                for dz in (-1,0,1):
                    M=g.get((cx+dx,cy+dy,cz+dz))
                    if not M: continue
                    for i in L:
                        pi=P[i]
                        for j in M:
                            if j<=i: continue
                            pj=P[j]; d=math.sqrt((pi[0]-pj[0])**2+(pi[1]-pj[1])**2+(pi[2]-pj[2])**2); s=pi[3]+pj[3]
                            if d<s: touch+=1; ov+=(s-d)/s
                            if d<s+0.05e-3: near+=1
                            if d<s+0.5e-3: verl+=1
    n=len(P); print(f.split('/')[-1], n, 'contacts/p %.2f near/p %.2f verlet/p %.2f overlap/d %.4f'%(2*touch/n,2*near/n,2*verl/n, ov/max(touch,1)))
