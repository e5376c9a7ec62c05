"""The bead rows of a Tumble snapshot (tumble-snapshot/1, see docs/run-folder.md): id, class, radius, x, y, z,
vx, vy, vz, wx, wy, wz as floats, for the bench/ analysis scripts."""


def read_beads(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith('id,class'):
                break
        for line in f:
            if not line[0].isdigit():
                break
            rows.append([float(x) for x in line.split(',')[:12]])
    return rows
