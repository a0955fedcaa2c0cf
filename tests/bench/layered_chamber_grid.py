#!/usr/bin/python3
"""A fixed grid of single layered triangle chambers through the CLI
(embedded): every layer function at s_l 0.25 / 0.5 / 1 and R 3-10, at a plate
corner (90 degrees), an edge point, the curved plate's corner and a face
point, s_g 6. Prints, per site and function, how many chambers reach issue
21's 95 % near-ideal (smallest angle >= 50 degrees; the chamber is the zone-1
elements, as random_layered_requests.py counts them) and their mean share;
--out keeps one line per request, so that two builds can be compared.

The random script finds the misses; this grid says which class moved when
a pattern changes (every request here scales with s_l, so a class is a few
distinct chambers, each at three sizes).

    /usr/bin/python3 tests/bench/layered_chamber_grid.py [--kinds vertex,edge,face] [--out FILE]
"""
import argparse
import collections
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402
import chamber_cases as cc  # noqa: E402
import random_layered_requests as rl  # noqa: E402

# R and S stand for the radius and the local size.
FUNCTIONS = ["fibonacci:3", "fibonacci:5", "fibonacci:7", "ramp", "sinusoidal", "parabolic", "constant:3",
             "constant:6", "explicit:0.4R/R", "explicit:0.2R/0.5R/R", "ramp,end=3S"]
SITES = [("plate.msh", "face", (50, 50, 0)), ("plate.msh", "vertex", (0, 0, 0)), ("plate.msh", "edge", (50, 0, 0)),
         ("curved_plate.msh", "vertex", (50, 0, 0))]


def layers(function, size, radius):
    out = function.replace("0.4R", "%.3g" % (0.4 * radius)).replace("0.2R", "%.3g" % (0.2 * radius))
    out = out.replace("0.5R", "%.3g" % (0.5 * radius)).replace("/R", "/%g" % radius)
    return out.replace("3S", "%g" % (3 * size))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--kinds", default="vertex,edge,face")
    ap.add_argument("--out")
    args = ap.parse_args()
    kinds = args.kinds.split(",")
    lines = []
    classes = collections.defaultdict(lambda: [0, 0, 0.0])  # (part, kind, function): count, >= 95 %, share sum
    with tempfile.TemporaryDirectory() as tmp:
        mesh = os.path.join(tmp, "mesh.msh")
        for part, kind, at in SITES:
            if kind not in kinds:
                continue
            for function in FUNCTIONS:
                for size in (0.25, 0.5, 1.0):
                    for radius in (3, 4, 6, 8, 10):
                        local = "%s@%g,%g,%g:size=%g,radius=%g,layers=%s" % (
                            (kind,) + at + (size, radius, layers(function, size, radius)))
                        run = subprocess.run([bc.CLI, "mesh", os.path.join(bc.DATA, part), "--embedded", "--global-size",
                                              "6", "--element", "tri", "--local", local, "-o", mesh],
                                             capture_output=True, text=True)
                        if run.returncode != 0:
                            lines.append("%s %s REFUSED %s" % (part, local, run.stderr.strip().split("\n")[-1][:80]))
                            continue
                        nodes, elements, zone = cc.read_msh(mesh)
                        (count, share, worst), = rl.chamber_shares(nodes, elements, zone, [at], False)
                        lines.append("%s %s %d %.3f %.1f" % (part, local, count, share, worst or 0))
                        c = classes[(part, kind, function.split(":")[0].split(",")[0])]
                        c[0] += 1
                        c[1] += share >= 0.95
                        c[2] += share
    if args.out:
        with open(args.out, "w") as f:
            f.write("\n".join(lines) + "\n")
    print("%-18s %-7s %-11s %6s %6s %6s" % ("part", "source", "function", "cases", ">=95%", "mean"))
    for (part, kind, function), (n, good, total) in sorted(classes.items()):
        print("%-18s %-7s %-11s %6d %6d %6.3f" % (part, kind, function, n, good, total / n))
    print("all: %d chambers, %d at >= 95 %% near-ideal; %d refused" % (
        sum(c[0] for c in classes.values()), sum(c[1] for c in classes.values()),
        sum("REFUSED" in line for line in lines)))


if __name__ == "__main__":
    main()
