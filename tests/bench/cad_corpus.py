#!/usr/bin/python3
"""Issue 20's corpus table: every part of the CAD corpus and the samples,
triangles and quads, meshed by our CLI (embedded) and by Gmsh 4.8 in the same
run, both measured by one tool against the same input tessellation.

    /usr/bin/python3 tests/bench/cad_corpus.py [--parts REGEX] [--elements tri,quad]
        [--curvature 16] [--gmsh-route cad|discrete] [--small-feature-tolerance T] [--out DIR] [--json F]

Needs build/release with bicameral and bicameral_bench_measure and Debian's
python3-gmsh (scripts/install-deps.sh --bench). Parts and sizes: cad_common.py.

Ours: `bicameral mesh PART --embedded --global-size S --element E`, plus
`--curvature-segments N` when the CLI lists it in --help (said above the table)
and `--small-feature-tolerance T` when given (ours only: Gmsh has no such option).
Gmsh: gmsh_cad_case.py: Frontal-Delaunay (Mesh.Algorithm 6),
Mesh.MeshSizeMax = s_g, Mesh.MeshSizeFromCurvature = N, quads by Blossom
full-quad recombination (Algorithm 8 segfaults in this build). By default on
the CAD rebuilt by make_cad_samples.py (or make_samples.py's construction for
the samples): the model the input tessellation was made from, meshed the way a
Gmsh user meshes a part, so its element count is the fair peer;
--gmsh-route discrete meshes the input tessellation itself (classifySurfaces
at 30 degrees + createGeometry).

Columns (bicameral_bench_measure --fidelity; tests/bench/measure/mesh_fidelity.h):
  elements     surface triangles + quads (ours/Gmsh ratio on the Gmsh row)
  corners      input corners (turn > 30 deg, or not two curves) missing as mesh nodes / all
  bnd m>i i>m  boundary deviation: largest distance / tolerance of mesh boundary
               points to the input curves, and of input curve points to the mesh's
               curves (tolerance: 2 % of the input curve's radius, at least its own
               chord sag; 1 % of s_g on straight curves); <= 1 passes
  srf m>i i>m  surface deviation, % of the input's bounding-box diagonal (target 0.5)
  min p1 mean  per-triangle smallest angle (deg) or per-quad scaled Jacobian
  ff           far-field share of edges within [0.71, 1.41] of the reference size
               min(s_g, 2 rho sin(pi/N), proximity) graded at ln(1.4) per unit
               length, computed from the input alone (target 0.9)
  nc inv       non-conforming edges, inverted + degenerate elements
  off target   issue 20's targets missed (run, inverted, conform, corners,
               boundary, surface, far field, quality); "-" when all are met
"""
import argparse
import json
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402
import cad_common as cc  # noqa: E402

HEAD = ("case", "mesher", "elements", "corners", "bnd m>i", "i>m", "srf m>i", "i>m", "min", "p1", "mean", "ff",
        "nc", "inv", "off target")
WIDTH = (30, 6, 9, 7, 8, 7, 7, 6, 6, 6, 6, 6, 4, 4, 0)


def row(cells):
    return " ".join(str(c).rjust(w) if 1 < i < len(WIDTH) - 1 else str(c).ljust(w)
                    for i, (c, w) in enumerate(zip(cells, WIDTH))).rstrip()


def figures(d, element):
    m = d["mesh"]
    q = m["scaled_jacobian"] if element == "quad" else m["min_angle"]
    qs = ".3f" if element == "quad" else ".1f"
    pct = lambda x: bc.fmt(None if x is None else 100 * x, ".3f")
    return [m["elements"], "%d/%d" % (m["missing_corners"], m["corners"]),
            bc.fmt(m["boundary_mesh_to_input"]["max_ratio"], ".2f"), bc.fmt(m["boundary_input_to_mesh"]["max_ratio"], ".2f"),
            pct(m["surface_mesh_to_input"]), pct(m["surface_input_to_mesh"]),
            bc.fmt(q and q["min"], qs), bc.fmt(q and q["p1"], qs), bc.fmt(q and q["mean"], qs),
            bc.fmt(m["far_field"]["share"], ".3f"), m["nonconforming_edges"] + m["nonmanifold_edges"],
            m["inverted"] + m["degenerate"]]


def off_target(t):
    missed = [k for k, ok in t.items() if not ok]
    return "-" if not missed else ", ".join(missed)


def one_case(part, element, args, curvature_flag, notes):
    label = "%s %s s_g %g" % (part["name"], element, part["sg"])
    tag = re.sub(r"[^a-z0-9]+", "_", label.lower()).strip("_")
    rec = dict(part=part["name"], element=element, global_size=part["sg"], size_choice=part["why"],
               gmsh_route=part["route"] if args.gmsh_route == "cad" else "discrete")
    sizing = ["--global-size", repr(part["sg"]), "--element", element]
    if curvature_flag:
        sizing += ["--curvature-segments", str(args.curvature)]
    if args.small_feature_tolerance > 0:
        sizing += ["--small-feature-tolerance", repr(args.small_feature_tolerance)]
    lines = []
    for who in ("ours", "gmsh"):
        mesh = os.path.join(args.out, "%s.%s.msh" % (tag, who))
        if who == "ours":
            r = cc.run_ours(part["path"], sizing, mesh, os.path.join(args.out, tag + ".report.json"), args.timeout)
        else:
            gpart = dict(part, route=rec["gmsh_route"])
            r = cc.run_gmsh(gpart, element, args.curvature, mesh, os.path.join(args.out, tag + ".gmsh.json"),
                            args.timeout)
        if r.get("fallback"):
            notes.append("%s, gmsh: %s" % (label, r["fallback"]))
        d = None
        if r["ok"]:
            try:
                d = cc.fidelity(part["path"], mesh, part["sg"], args.curvature)
            except bc.Failed as e:
                r = dict(r, ok=False, code="MEASURE", message=str(e))
        t = cc.targets(r["ok"], d, element)
        rec[who] = dict(code=r["code"], message=r["message"], fidelity=d, targets=t)
        first = label if who == "ours" else ""
        if d is None:
            lines.append(row([first, who, "%s: %s" % (r["code"], r["message"])[:100]]))
            notes.append("%s, %s: %s %s" % (label, who, r["code"], r["message"]))
            continue
        cells = figures(d, element)
        if who == "gmsh" and rec["ours"]["fidelity"]:
            rec["element_ratio"] = rec["ours"]["fidelity"]["mesh"]["elements"] / max(d["mesh"]["elements"], 1)
        lines.append(row([first, who] + cells + [off_target(t)]))
        if d["mesh"]["flipped_entities"]:
            notes.append("%s, %s: %d entities oriented against the input" % (label, who, d["mesh"]["flipped_entities"]))
    if "element_ratio" in rec:
        lines.append(row(["", "ratio", "%.3f" % rec["element_ratio"]]))
    return rec, lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--parts", default="", help="only parts whose name matches this regex")
    ap.add_argument("--elements", default="tri,quad")
    ap.add_argument("--curvature", type=int, default=16, help="N: segments per full circle (ours and Gmsh)")
    ap.add_argument("--gmsh-route", choices=["cad", "discrete"], default="cad")
    ap.add_argument("--small-feature-tolerance", type=float, default=0, help="ours only: merge faces narrower than this")
    ap.add_argument("--timeout", type=int, default=600, help="seconds per mesher run")
    ap.add_argument("--out", default=os.path.join(bc.ROOT, "out", "cad_corpus"))
    ap.add_argument("--json", default="", help="also write every figure to this file")
    args = ap.parse_args()
    bc.check_binaries()
    os.makedirs(args.out, exist_ok=True)
    curvature_flag = cc.cli_accepts("--curvature-segments")
    notes, records, lines = [], [], [row(HEAD), "-" * 150]
    for part in cc.parts():
        if args.parts and not re.search(args.parts, part["name"]):
            continue
        for element in args.elements.split(","):
            print("... %s %s" % (part["name"], element), file=sys.stderr, flush=True)
            rec, case_lines = one_case(part, element, args, curvature_flag, notes)
            records.append(rec)
            lines += case_lines
    print("issue 20 corpus: ours (bicameral mesh --embedded%s%s) beside Gmsh %s (%s route, Frontal-Delaunay, "
          "MeshSizeFromCurvature %d, MeshSizeMax s_g)" % (
              " --curvature-segments %d" % args.curvature if curvature_flag else "",
              " --small-feature-tolerance %g" % args.small_feature_tolerance if args.small_feature_tolerance > 0 else "",
              gmsh_version(),
              args.gmsh_route, args.curvature))
    if not curvature_flag:
        print("note: this CLI does not accept --curvature-segments (not in `bicameral mesh --help`): ours ran "
              "without it; the reference size still has curvature %d" % args.curvature)
    print("\n".join(lines))
    print_summary(records)
    for n in notes:
        print("note: " + n)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(dict(curvature_flag=curvature_flag, records=records), f, indent=1)
    return 0


def print_summary(records):
    for who in ("ours", "gmsh"):
        met = sum(all(r[who]["targets"].values()) for r in records)
        per = {}
        for r in records:
            for k, ok in r[who]["targets"].items():
                per[k] = per.get(k, 0) + (not ok)
        print("%s: %d of %d cases meet every target; cases off per target: %s" % (
            who, met, len(records), ", ".join("%s %d" % kv for kv in per.items())))


def gmsh_version():
    p, _, _ = bc.run([bc.PYTHON, "-c", "import gmsh; print(gmsh.__version__)"], 60)
    return p.stdout.strip() or "?"


if __name__ == "__main__":
    sys.exit(main())
