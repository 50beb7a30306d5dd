#!/usr/bin/python3
"""Prints the kiln / LIGGGHTS side-by-side table from a liggghts_side_by_side.sh run folder.
Usage: summarize_side_by_side.py RUNDIR"""
import os
import re
import statistics as st
import sys

d = sys.argv[1]
lig = {}
for line in open(os.path.join(d, "index.tsv")):
    tag, model, roll, np_, rep, wall = line.rstrip("\n").split("\t")
    txt = open(os.path.join(d, "log." + tag)).read()
    m = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", txt)
    mem = re.findall(r"Memory usage per processor = ([0-9.]+) Mbytes", txt)
    loop, procs, steps, atoms = float(m[-1][0]), int(m[-1][1]), int(m[-1][2]), int(m[-1][3])
    rss = os.path.join(d, "rss." + tag)
    rss_kb, cpu = float("nan"), float("nan")
    if os.path.exists(rss):
        f = open(rss).read().split()[-1].split("_")
        rss_kb, cpu = float(f[0]), float(f[1]) + float(f[2])
    lig.setdefault(int(np_), []).append((loop, steps, atoms, float(mem[-1]) * procs if mem else float("nan"), rss_kb, cpu))
kiln = {}
for line in open(os.path.join(d, "kiln.txt")):
    f = dict(kv.split("=", 1) for kv in line.split())
    kiln.setdefault((int(f["threads"]), f["policy"]), []).append(
        (float(f["loop_s"]), int(f["steps"]), int(f["particles"]), float(f["bytes_per_particle"]), float(f["rss_kB"]),
         float(f.get("process_cpu_s", "nan"))))


def rate(v):
    loop = st.median(x[0] for x in v)
    return loop / v[0][1] * 1e3, v[0][2] * v[0][1] / loop


def rss_text(v):
    kb = st.median(x[4] for x in v)
    return "-" if kb != kb else f"{kb / 1024:.0f} MiB"


print(open(os.path.join(d, "load.txt")).read().strip())
def cpu_text(v):
    c = st.median(x[5] for x in v)
    return "-" if c != c else f"{c:.1f}"


print("| code | threads/ranks | runs (loop s) | ms per step | particle-steps/s | kiln / LIGGGHTS | process CPU s (median) | memory per particle | peak RSS |")
print("|---|---|---|---|---|---|---|---|---|")
for n in sorted(lig):
    ms, ps = rate(lig[n])
    mem = st.median(x[3] for x in lig[n]) * 1e6 / lig[n][0][2]
    print(f"| LIGGGHTS 3.8.0 | {n} MPI | {', '.join(f'{x[0]:.2f}' for x in lig[n])} | {ms:.3f} | {ps:.3e} | 1 | {cpu_text(lig[n])} | "
          f"{mem:.0f} B (its 'Memory usage per processor' x ranks / N) | {rss_text(lig[n])} |")
    for (t, pol), v in sorted(kiln.items()):
        if t != n:
            continue
        kms, kps = rate(v)
        print(f"| kiln | {t} OpenMP ({pol}) | {', '.join(f'{x[0]:.2f}' for x in v)} | {kms:.3f} | {kps:.3e} | "
              f"{kps / ps:.2f} | {cpu_text(v) if t == 1 else '-'} | {v[0][3]:.0f} B (engine arrays, lists, history, buffers) | {rss_text(v)} |")
