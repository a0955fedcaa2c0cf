#!/usr/bin/python3
"""Random requests over the CAD corpus and the samples (issue 20, item 8),
through the CLI (embedded); prints every request that ends in an error other
than a documented refusal, or misses the floors, with its full command line,
and the count.

    /usr/bin/python3 tests/bench/random_cad_requests.py [--seed S] [--runs 500] [--timeout 120]
        [--parts REGEX] [--out DIR]

Each request: a part (cad_common.parts()), s_g = its corpus size times 0.5,
0.75, 1, 1.5 or 2, triangles or quads, curvature on (16) or off (0) when the
CLI lists --curvature-segments (else the request has none and the line above
the count says so), and 0-3 local controls placed on the actual geometry, as
a user clicks (bicameral_bench_measure --candidates): a vertex (an input
corner or CAD point), a point inside a feature-curve segment (t in [0.2,
0.8]), or the centroid of a random input triangle (a face point, wherever it
falls, near the boundary too); s_l = s_g times 0.1-1.5, R = max(s_l, s_g)
times 0.5-2.

Documented refusals (counted, not printed): UNIMPLEMENTED (an option not
built yet, README) and INVALID_ARGUMENT for two face points of one face
closer than half the smaller size (the message asks to merge or move them).
Every other error is off target, a face point refused for lying near its
face's boundary included (issue 20 item 6: it is to become an edge point).
A meshed request is measured by bicameral_bench_measure --fidelity and is off
target when an element is inverted or degenerate, faces do not conform, or
the quality floors are missed: triangles min angle >= min(25 deg, the
smallest input corner), 1st percentile >= 38 deg; quads only, scaled
Jacobian min >= min(0.3, sin of the smallest input corner), 1st percentile
>= 0.6; the percentiles over the elements with no node at an input corner
under 45 degrees (cad_common.quality_floor). Each request runs under
--timeout seconds (a timeout is off target).
"""
import argparse
import collections
import json
import os
import random
import re
import shlex
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402
import cad_common as cc  # noqa: E402

DOCUMENTED = [("UNIMPLEMENTED", "", "option not built yet"),
              ("INVALID_ARGUMENT", "closer than half the smaller local_size", "face points too close to each other")]


def candidates(part, cache):
    if part["name"] not in cache:
        cmd = [bc.MEASURE, part["path"], "--global-size", "1", "--candidates"]
        p, _, _ = bc.run(cmd, 300)
        if p.returncode != 0:
            raise bc.Failed("candidates of %s: %s" % (part["name"], p.stderr.strip()))
        cache[part["name"]] = json.loads(p.stdout)
    return cache[part["name"]]


def fmt_point(p):
    return ",".join("%.6g" % x for x in p)


def random_controls(rng, cand, sg):
    out = []
    for _ in range(rng.randint(0, 3)):
        kinds = [k for k, key in (("vertex", "vertices"), ("edge", "edges"), ("face", "faces")) if cand[key]]
        kind = rng.choice(kinds)
        s = sg * rng.choice([0.1, 0.2, 0.3, 0.5, 1.5])
        r = max(s, sg) * rng.choice([0.5, 1, 2])
        if kind == "vertex":
            p = rng.choice(cand["vertices"])
        elif kind == "edge":
            a, b = rng.choice(cand["edges"])
            t = rng.uniform(0.2, 0.8)
            p = [x + t * (y - x) for x, y in zip(a, b)]
        else:
            p = rng.choice(cand["faces"])[:3]
        out.append("%s@%s:size=%.4g,radius=%.4g" % (kind, fmt_point(p), s, r))
    return out


def classify_error(r):
    for code, text, why in DOCUMENTED:
        if r["code"] == code and text in r["message"]:
            return "refused (documented): " + why
    if "from the boundary of face" in r["message"]:
        return "refused: face point near its boundary"
    return "%s" % r["code"]


def check_mesh(part, mesh, sg, element, curvature, locals_):
    """[(kind, text)] of the floors a meshed request misses."""
    d = cc.fidelity(part["path"], mesh, sg, curvature, locals_)
    m = d["mesh"]
    off = []
    if m["inverted"] or m["degenerate"] or m["elements"] == 0:
        off.append(("inverted", "%d inverted, %d degenerate of %d" % (m["inverted"], m["degenerate"], m["elements"])))
    if m["nonconforming_edges"] or m["nonmanifold_edges"]:
        off.append(("non-conforming", "%d non-conforming edges" % (m["nonconforming_edges"] + m["nonmanifold_edges"])))
    ok, floor = cc.quality_floor(m, element, d["input"]["smallest_corner_deg"])
    if not ok:
        q = m["scaled_jacobian"] if element == "quad" else m["min_angle"]
        away = m["scaled_jacobian_off_sharp_corners"] if element == "quad" else m["min_angle_off_sharp_corners"]
        off.append(("quality " + element, "quality (%s): min %s, p1 away %s, %d triangles, %d quads" % (
            floor, bc.fmt(q and q["min"], ".3f"), bc.fmt(away and away["p1"], ".3f"), m["triangles"], m["quads"])))
    return off


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--runs", type=int, default=500)
    ap.add_argument("--timeout", type=int, default=120, help="seconds per request")
    ap.add_argument("--parts", default="", help="only parts whose name matches this regex")
    args = ap.parse_args()
    bc.check_binaries()
    pool = [p for p in cc.parts() if not args.parts or re.search(args.parts, p["name"])]
    curvature_flag = cc.cli_accepts("--curvature-segments")
    rng = random.Random(args.seed)
    cache, counts, off_kinds = {}, collections.Counter(), collections.Counter()
    with tempfile.TemporaryDirectory() as tmp:
        mesh, report = os.path.join(tmp, "mesh.msh"), os.path.join(tmp, "report.json")
        for i in range(args.runs):
            part = rng.choice(pool)
            sg = float("%.3g" % (part["sg"] * rng.choice([0.5, 0.75, 1, 1.5, 2])))
            element = rng.choice(["tri", "quad"])
            curvature = rng.choice([16, 0]) if curvature_flag else 16
            locals_ = random_controls(rng, candidates(part, cache), sg)
            sizing = ["--global-size", repr(sg), "--element", element]
            if curvature_flag:
                sizing += ["--curvature-segments", str(curvature)]
            for spec in locals_:
                sizing += ["--local", spec]
            r = cc.run_ours(part["path"], sizing, mesh, report, args.timeout)
            shown = " ".join(shlex.quote(a) for a in r["command"] if a not in ("-o", mesh, "--report", report))
            if not r["ok"]:
                kind = classify_error(r)
                counts[kind] += 1
                if not kind.startswith("refused (documented)"):
                    off_kinds[kind] += 1
                    print("OFF  #%d %s: %s: %s" % (i, kind, shown, r["message"]), flush=True)
                continue
            try:
                off = check_mesh(part, mesh, sg, element, curvature, locals_)
            except bc.Failed as e:
                off = [("measure failed", str(e))]
            counts["meshed, off target" if off else "meshed, on target"] += 1
            if off:
                off_kinds.update(kind for kind, _ in off)
                print("OFF  #%d %s: %s" % (i, "; ".join(text for _, text in off), shown), flush=True)
    off_total = sum(v for k, v in counts.items() if k != "meshed, on target" and not k.startswith("refused (documented)"))
    print("seed %d: %d requests (%s); curvature %s" % (
        args.seed, args.runs, ", ".join("%s %d" % kv for kv in sorted(counts.items())),
        "on/off at random" if curvature_flag else "not offered by this CLI (requests carry none)"))
    print("off target: %d of %d (by cause, a request may have several: %s)" % (
        off_total, args.runs, ", ".join("%s %d" % kv for kv in sorted(off_kinds.items()))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
