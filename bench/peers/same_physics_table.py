#!/usr/bin/env python3
"""The "same physics" table (issue 5) from the runs of bench/peers/same_physics.sh.

  same_physics_table.py [--reference LABEL] [--csv OUT] SOURCE [SOURCE ...]

SOURCE is LABEL=CODE@DIR, the runs of one code (tumble or liggghts) in a same_physics.sh work
folder (every seed found there: CODE-sN.json, and Tumble's snapshots' or LIGGGHTS's
third-revolution frames' indices.csv), or LABEL=FILE.csv, per-seed values written earlier by
--csv (columns label, seed, phase, frames, GSI, FLSI, RLSI, DAR_deg; phase "end" or "rev3").
Sources with the same label are pooled (e.g. seeds 1-3 from one day's CSV, 4-6 from a folder).

Prints markdown: per seed, the end state and the average over the third revolution (frames
every 0.5 s); per label the mean +- sample sd; and each label against the reference (default:
the last label) as |difference of means| / larger sd and Welch's t.
"""
import csv, glob, json, math, os, re, statistics, sys

KEYS = ["GSI", "FLSI", "RLSI", "DAR_deg"]


def from_dir(code, w):
    rows = []
    seeds = sorted(int(m.group(1)) for f in glob.glob(os.path.join(w, code + "-s*.json"))
                   if (m := re.search(r"-s(\d+)\.json$", f)) and os.path.getsize(f) > 0)
    for s in seeds:
        j = json.load(open(os.path.join(w, "%s-s%d.json" % (code, s))))
        rows.append((s, "end", 1, [float(j[k]) for k in KEYS]))
        if code == "tumble":
            f = os.path.join(w, "tumble-s%d" % s, "analysis-all", "indices.csv")
            keep = lambda r: float(r["rotation_time_s"]) >= 12.0 - 1e-6  # third revolution at 10 rpm
        else:
            f = os.path.join(w, "liggghts-s%d" % s, "analysis-rev3", "indices.csv")
            keep = lambda r: True  # every frame of dump-rev3-frames is in the third revolution
        if os.path.exists(f):
            frames = [r for r in csv.DictReader(open(f)) if keep(r)]
            if frames:
                rows.append((s, "rev3", len(frames), [statistics.mean(float(r[k]) for r in frames) for k in KEYS]))
    return rows


def from_csv(label, path):
    return [(int(r["seed"]), r["phase"], int(r["frames"]), [float(r[k]) for k in KEYS])
            for r in csv.DictReader(open(path)) if r["label"] == label]


def main(argv):
    reference, out_csv, sources = None, None, []
    i = 0
    while i < len(argv):
        if argv[i] == "--reference":
            reference = argv[i + 1]; i += 2
        elif argv[i] == "--csv":
            out_csv = argv[i + 1]; i += 2
        elif argv[i] in ("-h", "--help"):
            print(__doc__); return 0
        else:
            sources.append(argv[i]); i += 1
    if not sources:
        sys.exit(__doc__)
    data = {}  # label -> list of (seed, phase, frames, values)
    for src in sources:
        if "=" not in src:
            sys.exit("source '%s': expected LABEL=CODE@DIR or LABEL=FILE.csv" % src)
        label, what = src.split("=", 1)
        if what.endswith(".csv"):
            rows = from_csv(label, what)
        elif "@" in what and what.split("@", 1)[0] in ("tumble", "liggghts"):
            rows = from_dir(*what.split("@", 1))
        else:
            sys.exit("source '%s': expected LABEL=CODE@DIR (CODE tumble or liggghts) or LABEL=FILE.csv" % src)
        if not rows:
            sys.exit("source '%s': no runs found" % src)
        data.setdefault(label, []).extend(rows)
    labels = list(data)
    reference = reference or labels[-1]
    if reference not in data:
        sys.exit("--reference %s: not a label of the sources (%s)" % (reference, ", ".join(labels)))

    def fmt(k, v):
        return "%.2f" % v if k == "DAR_deg" else "%.3f" % v

    for phase, title in (("end", "End state (after 3 revolutions)"),
                         ("rev3", "Averaged over the third revolution (frames every 0.5 s)")):
        print("\n%s:\n" % title)
        print("| run | seed | frames | GSI | FLSI | RLSI | DAR (deg) |\n|---|---|---|---|---|---|---|")
        per = {}
        for label in labels:
            for s, ph, frames, vals in sorted(data[label]):
                if ph != phase:
                    continue
                per.setdefault(label, []).append(vals)
                print("| %s | %d | %d | %s |" % (label, s, frames, " | ".join(fmt(k, v) for k, v in zip(KEYS, vals))))
        print("\n| | GSI | FLSI | RLSI | DAR (deg) |\n|---|---|---|---|---|")
        for label in labels:
            if label not in per:
                continue
            cols = list(zip(*per[label]))
            print("| %s: mean +- sd (%d seeds) | " % (label, len(per[label])) + " | ".join(
                "%s +- %s" % (fmt(k, statistics.mean(c)), fmt(k, statistics.stdev(c)) if len(c) > 1 else "n/a")
                for k, c in zip(KEYS, cols)) + " |")
        ref = list(zip(*per.get(reference, [])))
        for label in labels:
            if label == reference or label not in per or not ref:
                continue
            cols = list(zip(*per[label]))
            cells_sd, cells_t = [], []
            for x, y in zip(cols, ref):
                if len(x) < 2 or len(y) < 2:
                    cells_sd.append("n/a"); cells_t.append("n/a"); continue
                d = statistics.mean(x) - statistics.mean(y)
                sx, sy = statistics.stdev(x), statistics.stdev(y)
                cells_sd.append("%.2f" % (abs(d) / max(sx, sy)) if max(sx, sy) > 0 else "n/a")
                se = math.sqrt(sx * sx / len(x) + sy * sy / len(y))
                cells_t.append("%.2f" % (d / se) if se > 0 else "n/a")
            print("| %s against %s: difference / larger sd | %s |" % (label, reference, " | ".join(cells_sd)))
            print("| %s against %s: Welch's t | %s |" % (label, reference, " | ".join(cells_t)))
    if out_csv:
        with open(out_csv, "w", newline="") as f:
            wr = csv.writer(f)
            wr.writerow(["label", "seed", "phase", "frames"] + KEYS)
            for label in labels:
                for s, ph, frames, vals in sorted(data[label]):
                    wr.writerow([label, s, ph, frames] + ["%.6g" % v for v in vals])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
