#!/usr/bin/env python3
"""Random all-quad requests through the CLI (embedded): counts the ones off
issue 5's quad targets (quads only, none inverted, scaled Jacobian >= 0.75,
angles in [50, 130] degrees) and prints each with its command line.

Parts: plate, plate_hole, l_bracket, curved_plate, box; on the plates 0-3
vertex, edge and face controls of s_l 0.25-1, R 2-6. Requests the product
refuses (UNIMPLEMENTED, INVALID_ARGUMENT) are skipped, any other failure counts.

    python3 tests/bench/random_quad_requests.py [--seed S] [--runs N]
"""
import argparse
import json
import os
import random
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402

PLATES = {"plate.msh": (100, 100, None), "plate_hole.msh": (120, 80, (60, 40, 16))}


def random_controls(rng, part):
    if part not in PLATES:
        return []
    w, h, hole = PLATES[part]
    out = []
    for _ in range(rng.randint(0, 3)):
        kind = rng.choice(["face", "face", "vertex", "edge"])
        s, r = rng.choice([0.25, 0.5, 1.0]), rng.choice([2, 4, 6])
        if kind == "face":
            x, y = rng.uniform(10, w - 10), rng.uniform(10, h - 10)
            if hole and (x - hole[0]) ** 2 + (y - hole[1]) ** 2 < (hole[2] + r + 2) ** 2:
                continue
            out.append("face@%.2f,%.2f,0:size=%g,radius=%g" % (x, y, s, r))
        elif kind == "vertex":
            out.append("vertex@%g,%g,0:size=%g,radius=%g" % (rng.choice([0, w]), rng.choice([0, h]), s, r))
        else:
            out.append("edge@%.2f,0,0:size=%g,radius=%g" % (rng.uniform(10, w - 10), s, r))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--runs", type=int, default=60)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    parts = ["plate.msh", "plate_hole.msh", "plate.msh", "l_bracket.msh", "curved_plate.msh", "box.msh"]
    bad = skipped = 0
    worst = 1.0
    with tempfile.TemporaryDirectory() as tmp:
        report = os.path.join(tmp, "report.json")
        for _ in range(args.runs):
            part = rng.choice(parts)
            sg = rng.choice([2, 3, 4, 5, 6, 8])
            cmd = [bc.CLI, "mesh", os.path.join(bc.DATA, part), "--embedded", "--global-size", str(sg),
                   "--element", "quad", "--statistics-only", "--report", report]
            for spec in random_controls(rng, part):
                cmd += ["--local", spec]
            outcome, last = bc.run_request(cmd)
            shown = " ".join(cmd[2:]).replace(bc.DATA + "/", "")
            if outcome == "refused":
                skipped += 1
                continue
            if outcome == "failed":
                bad += 1
                print("FAILED  %s: %s" % (shown, last))
                continue
            with open(report) as f:
                q = json.load(f)["summary"]["quality"]
            worst = min(worst, q["min_scaled_jacobian"])
            if (int(q["triangles"]) > 0 or int(q["inverted"]) > 0 or q["min_scaled_jacobian"] < 0.75
                    or q["min_angle"] < 50 or q["max_angle"] > 130):
                bad += 1
                print("OFF     %s: SJ %.3f, angles %.1f-%.1f, triangles %s, inverted %s" % (
                    shown, q["min_scaled_jacobian"], q["min_angle"], q["max_angle"], q["triangles"], q["inverted"]))
    print("seed %d: %d requests, %d refused, %d off the quad targets; worst scaled Jacobian %.3f" % (
        args.seed, args.runs, skipped, bad, worst))


if __name__ == "__main__":
    main()
