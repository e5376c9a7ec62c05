#!/usr/bin/env python3
"""Writes the small analysis samples: the same beads as a Tumble snapshot, a LIGGGHTS/LAMMPS
custom dump (drum axis along the dump's x, scrambled columns, two timesteps, offset centre) and
an EDEM CSV export (mm, glass panel at -z, custom column names, two times). Frame 2 of both
foreign files is the beads of sample_snapshot.txt. Run from this folder; output is committed."""
import math, random

random.seed(4)
D, DEPTH = 0.1, 0.012
CLASSES = [("small", 0.002, "CA", "#e8731c"), ("large", 0.003, "CA", "#1c1c1c")]

def bed(n, angle_deg, shift):
    b = math.tan(math.radians(angle_deg))
    out = []
    while len(out) < n:
        c = 0 if random.random() < 0.75 else 1
        r = CLASSES[c][1] / 2
        x, y = random.uniform(-0.05, 0.05), random.uniform(-0.05, 0.05)
        z = random.uniform(-DEPTH / 2 + r, DEPTH / 2 - r)
        if x * x + y * y > (0.05 - r) ** 2 or y > -0.01 + b * x - r:
            continue
        # segregation: large beads pushed out of the core and towards the front panel
        if c == 1 and x * x + (y + 0.02) ** 2 < 0.015 ** 2 and random.random() < 0.7:
            continue
        if c == 0 and z > DEPTH / 2 - 0.003 and random.random() < 0.4 + shift:
            continue
        out.append((c, r, round(x, 9), round(y, 9), round(z, 9)))
    return out

frames = [bed(1100, 22.0, 0.2), bed(1200, 26.0, 0.0)]
times = [0.5, 1.0]

# native snapshot of frame 2
with open("sample_snapshot.txt", "w") as f:
    f.write("format: tumble-snapshot/1\nscene: sample\nversion: 0.1.0\n")
    f.write("time_s: 1\nrotation_time_s: 1\nstep: 100000\n")
    f.write(f"drum_inner_diameter_m: {D}\ndrum_depth_m: {DEPTH}\ndrum_baffles: 0\n")
    f.write("drum_baffle_height_m: 0\ndrum_baffle_thickness_m: 0\ndrum_angle_rad: 0\ndrum_speed_rpm: 3\n")
    f.write("index_class: 0\n")
    for k, (name, d, mat, col) in enumerate(CLASSES):
        f.write(f"class: {k} {name} {d} {mat} {col}\n")
    f.write(f"beads: {len(frames[1])}\n")
    f.write("id,class,radius_m,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,first_wall_contact_s\n")
    for i, (c, r, x, y, z) in enumerate(frames[1]):
        f.write(f"{i + 1},{c},{r},{x:.9f},{y:.9f},{z:.9f},0,0,0,0,0,0,none\n")
    f.write("contacts: 0\nid_i,id_j\n")

# LIGGGHTS dump: drum axis = dump x (glass at +x), up = +z, centre (0.1, 0.2, 0.3) m.
# Drum frame -> dump: x_d = z + 0.1, y_d = x + 0.2, z_d = y + 0.3 (x_drum = up x front = z x x = y).
with open("sample_liggghts.dump", "w") as f:
    for t, fr in zip(times, frames):
        f.write(f"ITEM: TIMESTEP\n{int(round(t / 1e-5))}\nITEM: NUMBER OF ATOMS\n{len(fr)}\n")
        f.write("ITEM: BOX BOUNDS ff ff ff\n0.09 0.11\n0.14 0.26\n0.24 0.36\n")
        f.write("ITEM: ATOMS x type vx id z radius y vy vz omegax omegay omegaz\n")
        for i, (c, r, x, y, z) in enumerate(fr):
            f.write(f"{z + 0.1:.9f} {c + 1} 0 {i + 1} {y + 0.3:.9f} {r} {x + 0.2:.9f} 0 0 0 0 0\n")

# EDEM CSV: mm, glass panel at -z, up +y: x_drum = y x (-z) = -x, so x_e = -x, y_e = y, z_e = -z.
with open("sample_edem.csv", "w") as f:
    f.write("EDEM export, sample drum\n")
    f.write('"Time (s)","Particle ID","Particle Type","Diameter (mm)","Pos X (mm)","Pos Y (mm)","Pos Z (mm)"\n')
    for t, fr in zip(times, frames):
        for i, (c, r, x, y, z) in enumerate(fr):
            f.write(f"{t},{i + 1},{'CA2' if c == 0 else 'CA3'},{2e3 * r:g},{-x * 1e3:.6f},{y * 1e3:.6f},{-z * 1e3:.6f}\n")
