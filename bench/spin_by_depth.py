#!/usr/bin/env python3
"""Kinetic energy (translational, rotational) and speed and spin by height of a Tumble
snapshot: how much a bed that should be at rest still moves, and where (docs/performance.md,
"The 113k bed"). Densities: class 0 = 1280 (CA), otherwise 910 (PP), as in the paper scenes.
Usage: bench/spin_by_depth.py SNAPSHOT.txt   (a snapshots/snap_*.txt or failed_step_*.txt)
"""
import os, sys, math
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from snapshot_beads import read_beads
import sys, math, statistics as st
fn=sys.argv[1]
rows=read_beads(fn)
kt=kr=0
sp=[];ws=[];ys=[];rads=[]
for a in rows:
    r=a[2]; rho=1280 if a[1]==0 else 910
    m=rho*4/3*math.pi*r**3; I=0.4*m*r*r
    v2=a[6]**2+a[7]**2+a[8]**2; w2=a[9]**2+a[10]**2+a[11]**2
    kt+=0.5*m*v2; kr+=0.5*I*w2
    sp.append(math.sqrt(v2)); ws.append(math.sqrt(w2)); ys.append(a[4]); rads.append(math.hypot(a[3],a[4]))
print("N",len(rows),"KE trans %.3g rot %.3g"%(kt,kr))
def pct(x,p): x=sorted(x); return x[int(p/100*(len(x)-1))]
print("speed mm/s median %.2f p99 %.2f max %.1f"%(1e3*pct(sp,50),1e3*pct(sp,99),1e3*max(sp)))
print("spin rad/s median %.2f p99 %.1f max %.1f"%(pct(ws,50),pct(ws,99),max(ws)))
print("top y %.4f"%max(ys))
for lo,hi in [(-0.15,-0.13),(-0.13,-0.11),(-0.11,-0.09),(-0.09,-0.07),(-0.07,-0.03)]:
    idx=[i for i,y in enumerate(ys) if lo<=y<hi]
    if not idx: continue
    print("y [%.2f,%.2f) n=%d spin med %.2f p99 %.1f | speed med %.2f mm/s"%(lo,hi,len(idx),pct([ws[i] for i in idx],50),pct([ws[i] for i in idx],99),1e3*pct([sp[i] for i in idx],50)))
