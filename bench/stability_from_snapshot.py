#!/usr/bin/env python3
"""The step against the stiffest contacts, from a Tumble snapshot's bead positions (all
contacts found by a cell grid; walls approximated as the faceted shell's inscribed cylinder
and the two panels): dt x omega for the stiffest single contact (normal and tangential
modes), for a bead's rotation against fixed neighbours, and the Gershgorin bound (2 x the
engine's `contact_stability`, which computes the same bound from the real contact lists).
Materials: the paper's CA (class 0) and PP (class 1) beads, steel walls.
Usage: bench/stability_from_snapshot.py SNAPSHOT.txt DT_S [SHELL_RADIUS_M HALF_DEPTH_M]
(defaults 0.15 and 0.021, the paper's drum; drum100: 0.05 0.0075). docs/performance.md.
"""
import os, sys, math
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from snapshot_beads import read_beads
from collections import defaultdict
fn=sys.argv[1]; dt=float(sys.argv[2]); RS=float(sys.argv[3]) if len(sys.argv)>3 else 0.15; HD=float(sys.argv[4]) if len(sys.argv)>4 else 0.021
rows=read_beads(fn)
mat={0:(2.8e6,0.4,1e6,1280),1:(2.84e6,0.42,1e6,910)}
steel=(182e9,0.3,182e9/2.6)
def estar(a,b): return 1/((1-a[1]**2)/a[0]+(1-b[1]**2)/b[0])
def gstar(a,b): return 1/((2-a[1])/a[2]+(2-b[1])/b[2])
N=len(rows); x=[(r[3],r[4],r[5]) for r in rows]; R=[r[2] for r in rows]; c=[int(r[1]) for r in rows]
m=[mat[c[i]][3]*4/3*math.pi*R[i]**3 for i in range(N)]
h=0.0021; grid=defaultdict(list)
for i,p in enumerate(x): grid[(int(p[0]//h),int(p[1]//h),int(p[2]//h))].append(i)
S=[0.0]*N; Srot=[0.0]*N; Z=[0]*N
worst_t=0; worst_n=0; maxov=0
def add(i,j,kn,kt):
    global worst_t,worst_n
    mi=m[i]; inv=1/mi+(1/m[j] if j>=0 else 0)
    wt=math.sqrt(kt*3.5*inv); wn=math.sqrt(kn*inv)
    worst_t=max(worst_t,wt); worst_n=max(worst_n,wn)
for (cx,cy,cz),lst in grid.items():
    for dx in (-1,0,1):
        for dy in (-1,0,1):
            for dz in (-1,0,1):
                other=grid.get((cx+dx,cy+dy,cz+dz))
                if not other: continue
                for i in lst:
                    for j in other:
                        if j<=i: continue
                        d=math.dist(x[i],x[j]); ov=R[i]+R[j]-d
                        if ov<=0: continue
                        Rs=R[i]*R[j]/(R[i]+R[j]); a=mat[c[i]]; b=mat[c[j]]
                        root=math.sqrt(Rs*ov); kn=2*estar(a,b)*root; kt=8*gstar(a,b)*root
                        maxov=max(maxov,ov/(2*min(R[i],R[j])))
                        add(i,j,kn,kt)
                        for k in (i,j): S[k]+=kn+3.5*kt; Srot[k]+=kt; Z[k]+=1
Rsh=RS*math.cos(math.pi/128)
for i in range(N):
    rr=math.hypot(x[i][0],x[i][1]); ovs=[]
    ovs.append(R[i]-(Rsh-rr))  # approx facet distance
    ovs.append(R[i]-(HD-abs(x[i][2])))
    for ov in ovs:
        if ov>0:
            a=mat[c[i]]; root=math.sqrt(R[i]*ov); kn=2*estar(a,steel)*root; kt=8*gstar(a,steel)*root
            add(i,-1,kn,kt); S[i]+=kn+3.5*kt; Srot[i]+=kt; Z[i]+=1
g=max(math.sqrt(2*S[i]/m[i]) for i in range(N))
rot=max(math.sqrt(2.5*Srot[i]/m[i]) for i in range(N))
print(f"{fn}: dt={dt:.3g} max overlap {100*maxov:.2f}%  dt*w: single-contact normal {dt*worst_n:.2f} tangential {dt*worst_t:.2f}; bead rotation (fixed nbrs) {dt*rot:.2f}; Gershgorin {dt*g:.2f}; mean Z {sum(Z)/N:.1f}")
