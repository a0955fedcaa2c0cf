#!/usr/bin/python3
"""Random layered chambers at vertex, edge and face sources through the CLI
(embedded): counts the requests off issue 21's chamber targets and prints
each with its command line.

Parts: plate, plate_hole, curved_plate; 1-2 controls (a corner, a point on
the edge y = 0, a point inside the face) of s_l 0.25-1, R 3-10, each with a
layer function (fibonacci:N, ramp, sinusoidal, parabolic, constant:N,
explicit radii), in triangles (equilateral or right) or quads.

Targets (issue 21): in every chamber (its elements are the MSH's zone-1
elements nearest to its source) at least 95 % near-ideal elements
(equilateral triangles: smallest angle >= 50 deg; right triangles, whose
ideal is 45-45-90: smallest angle >= 35 deg and largest <= 100 deg, the same
10 deg off their ideal; quads: scaled Jacobian >= 0.9 and aspect <= 1.5, the
ratio of the quad's two mid-lines, so that a ring's trapezoid is measured
by its mean width and not by its inner side alone); quad faces: quads only, scaled Jacobian
>= 0.5 and angles in [50, 130] deg everywhere. These parts have no corner
under 45 deg, so no element is exempt. A chamber the mesher yields (no
zone-1 element near it) is not counted; the request is. Requests the product
refuses (UNIMPLEMENTED, INVALID_ARGUMENT) are skipped and counted apart; any
other failure counts as off.

    /usr/bin/python3 tests/bench/random_layered_requests.py [--seed S] [--runs N]
"""
import argparse
import json
import math
import os
import random
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402
import chamber_cases as cc  # noqa: E402

# part: corners, a point on the edge y = 0 as x range, the face interior (x, y) box, and z of a point at (x, y)
PARTS = {
    "plate.msh": dict(corners=[(0, 0, 0), (100, 0, 0), (100, 100, 0), (0, 100, 0)], edge=(8, 92),
                      face=((12, 88), (12, 88)), hole=None),
    "plate_hole.msh": dict(corners=[(0, 0, 0), (120, 0, 0), (120, 80, 0), (0, 80, 0)], edge=(8, 112),
                           face=((12, 108), (12, 68)), hole=(60, 40, 16)),
    "curved_plate.msh": dict(corners=[(50, 0, 0)], edge=None, face=None, hole=None),
}
FUNCTIONS = ["fibonacci", "ramp", "sinusoidal", "parabolic", "constant", "explicit"]


def layers_spec(rng, size, radius):
    """A layer function as a user would ask it: counts and radii whose layers
    are at least 0.8 s_l thick and grow by at most 2x from one to the next
    (a thinner layer cannot hold near-ideal elements of its chamber's size)."""
    f = rng.choice(FUNCTIONS)
    if f == "fibonacci":
        return "layers=fibonacci:%d" % rng.randint(3, 7)
    if f == "constant":
        fit = max(1, int(radius / size))
        return "layers=constant:%d" % rng.randint(max(1, fit // 2), fit)
    if f == "explicit":
        for _ in range(100):
            n = rng.randint(2, 5)
            radii = sorted(rng.uniform(0.1, 1.0) * radius for _ in range(n - 1)) + [radius]
            thick = [radii[0]] + [b - a for a, b in zip(radii, radii[1:])]
            if min(thick) >= 0.8 * size and all(0.5 <= b / a <= 2 for a, b in zip(thick, thick[1:])):
                return "layers=explicit:" + "/".join("%.3g" % r for r in radii)
        return "layers=constant"
    return "layers=" + f


def random_controls(rng, part):
    spec = PARTS[part]
    out, sources = [], []
    for _ in range(rng.randint(1, 2)):
        kinds = ["vertex"] + (["edge"] if spec["edge"] else []) + (["face"] if spec["face"] else [])
        kind = rng.choice(kinds)
        s, r = rng.choice([0.25, 0.5, 1.0]), rng.choice([3, 4, 6, 8, 10])
        if kind == "vertex":
            at = rng.choice(spec["corners"])
        elif kind == "edge":
            at = (round(rng.uniform(*spec["edge"]), 2), 0, 0)
        else:
            at = (round(rng.uniform(*spec["face"][0]), 2), round(rng.uniform(*spec["face"][1]), 2), 0)
            hole = spec["hole"]
            if hole and math.hypot(at[0] - hole[0], at[1] - hole[1]) < hole[2] + r + 2:
                continue
        extra = [layers_spec(rng, s, r)]
        if rng.random() < 0.3:
            extra.append("end=%g" % round(s * rng.uniform(1.5, 4), 2))
        out.append("%s@%g,%g,%g:size=%g,radius=%g,%s" % ((kind,) + at + (s, r, ",".join(extra))))
        sources.append(at)
    return out, sources


def angles(p):
    out = []
    for k in range(3):
        u, v = cc.sub(p[(k + 1) % 3], p[k]), cc.sub(p[(k + 2) % 3], p[k])
        out.append(math.degrees(math.acos(max(-1.0, min(1.0, cc.dot(u, v) / (cc.norm(u) * cc.norm(v)))))))
    return out


def quad_aspect(p):
    """The ratio of the mid-lines joining opposite sides' midpoints (>= 1)."""
    a = cc.norm(tuple(p[1][i] + p[2][i] - p[0][i] - p[3][i] for i in range(3)))
    b = cc.norm(tuple(p[2][i] + p[3][i] - p[0][i] - p[1][i] for i in range(3)))
    return max(a, b) / min(a, b)


def near_ideal(p, right):
    if len(p) == 4:
        return cc.scaled_jacobian(p) >= 0.9 and quad_aspect(p) <= 1.5
    a = angles(p)
    return min(a) >= 35 and max(a) <= 100 if right else min(a) >= 50


def chamber_shares(nodes, elements, zone, sources, right):
    """Per source: (zone-1 elements nearest to it, near-ideal share, worst)."""
    count = [0] * len(sources)
    good = [0] * len(sources)
    worst = [None] * len(sources)
    for tag, vs in elements:
        if zone.get(tag, 0) != 1:
            continue
        p = [nodes[v] for v in vs]
        c = tuple(sum(x[i] for x in p) / len(p) for i in range(3))
        k = min(range(len(sources)), key=lambda i: cc.norm(cc.sub(c, sources[i])))
        q = min(angles(p)) if len(p) == 3 else cc.scaled_jacobian(p)
        ideal = near_ideal(p, right)
        count[k] += 1
        good[k] += ideal
        worst[k] = q if worst[k] is None else min(worst[k], q)
    return [(count[k], good[k] / count[k] if count[k] else 1.0, worst[k]) for k in range(len(sources))]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--runs", type=int, default=100)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    parts = ["plate.msh", "plate.msh", "plate_hole.msh", "curved_plate.msh"]
    off = requests = 0
    reasons = {}  # refusal message: count
    with tempfile.TemporaryDirectory() as tmp:
        report, mesh = os.path.join(tmp, "report.json"), os.path.join(tmp, "mesh.msh")
        for _ in range(args.runs):
            part = rng.choice(parts)
            sg = rng.choice([4, 6, 8])
            element = rng.choice(["tri", "tri", "right", "quad"])
            controls, sources = random_controls(rng, part)
            if not controls:
                continue
            cmd = [bc.CLI, "mesh", os.path.join(bc.DATA, part), "--embedded", "--global-size", str(sg),
                   "--element", "quad" if element == "quad" else "tri", "--report", report, "-o", mesh]
            for spec in controls:
                cmd += ["--local", spec + (",tri=right" if element == "right" else "")]
            shown = " ".join(cmd[2:]).replace(bc.DATA + "/", "").replace(tmp + "/", "")
            requests += 1
            outcome, last = bc.run_request(cmd)
            if outcome == "refused":
                reason = last.split(":")[-1].strip()[:90]
                reasons[reason] = reasons.get(reason, 0) + 1
                continue
            if outcome == "failed":
                off += 1
                print("FAILED  %s: %s" % (shown, last))
                continue
            with open(report) as f:
                q = json.load(f)["summary"]["quality"]
            misses = []
            if element == "quad" and (int(q["triangles"]) > 0 or int(q["inverted"]) > 0 or
                                      q["min_scaled_jacobian"] < 0.5 or q["min_angle"] < 50 or q["max_angle"] > 130):
                misses.append("face: SJ %.3f, angles %.1f-%.1f, triangles %s" % (
                    q["min_scaled_jacobian"], q["min_angle"], q["max_angle"], q["triangles"]))
            nodes, elements, zone = cc.read_msh(mesh)
            for k, (n, share, worst) in enumerate(chamber_shares(nodes, elements, zone, sources, element == "right")):
                if n and share < 0.95:
                    misses.append("chamber %d: %d elements, %.1f %% near-ideal, worst %.3f" % (k, n, 100 * share, worst))
            if misses:
                off += 1
                print("OFF     %s: %s" % (shown, "; ".join(misses)), flush=True)
    refused = sum(reasons.values())
    print("seed %d: %d requests (of %d draws), %d refused, %d meshed, %d off the chamber targets" % (
        args.seed, requests, args.runs, refused, requests - refused, off))
    for reason, n in sorted(reasons.items(), key=lambda kv: -kv[1]):
        print("  refused %3d x %s" % (n, reason))


if __name__ == "__main__":
    main()
