#!/usr/bin/python3
"""Side-by-side benchmark: our mesher (CLI, embedded, one thread) against Gmsh 4.8.

    /usr/bin/python3 tests/bench/compare_gmsh.py [--runs 5] [--quick] [--cases REGEX] [--out DIR]

Needs build/release with bicameral and bicameral_bench_measure (ninja -C
build/release bicameral bicameral_bench_measure) and Debian's python3-gmsh.

For every case both meshers get the same request in the same run: ours via
`bicameral mesh --embedded --threads 1`; Gmsh via gmsh_case.py (Frontal-Delaunay,
Mesh.Algorithm 6; quads: + Blossom full-quad recombination, Mesh.RecombinationAlgorithm 3,
Mesh.RecombineAll 1), one Distance + Threshold field per control (s_l within R,
linear to s_g at the distance where our law reaches s_g). Then ONE tool,
bicameral_bench_measure, measures both meshes the same way:

  elements      surface triangles + quads
  wall s        median of --runs runs. Ours: the report's summary.wall_seconds
                (prepare + mesh + quality statistics, no file I/O); Gmsh: the
                wall time of gmsh.model.mesh.generate(2) (no geometry, no I/O).
  cpu s         median CPU seconds of the same runs (ours: the whole CLI
                process, including reading the input; Gmsh: process_time of
                generate). Wall time suffers from the machine's load; CPU less.
  el/s          elements / wall s
  min p1 mean   of the per-triangle smallest angle (deg), or of the per-quad
                scaled Jacobian for quad cases
  conf ch / ff  size conformity: share of unique edges with length / target in
                [1/sqrt 2, sqrt 2], target = the core's SourceSizeField for the
                request at the edge midpoint (the same analytic function for
                both meshes), split into chamber (midpoint within R of a
                source) and far field (every other edge)
  ratio row     ours / Gmsh for each figure (for time: < 1 means we are faster)

A case our mesher refuses as UNIMPLEMENTED (quads, curved faces, chambers not
built yet) is printed as "n/a (UNIMPLEMENTED)"; Gmsh's figures are still given.
Below the table: Gmsh's conformity against its own Threshold field, the issue-5
distance along the Fig. 19 diagonal, and the issue-22 targets for the large case
(triangles against Frontal-Delaunay, quads against Blossom).
"""
import argparse
import json
import math
import os
import re
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402

FIG19 = ["vertex@100,0,0:size=0.5,radius=5"]
COLLIDING = ["face@40,50,0:size=0.5,radius=5", "face@52,50,0:size=0.5,radius=5"]
EDGE = ["edge@50,0,0:size=0.5,radius=5"]
REVERSE = ["face@50,50,0:size=8,radius=20"]


def cases(out_dir):
    plate = os.path.join(bc.DATA, "plate.msh")
    big = os.path.join(out_dir, "plate1000.msh")
    c = []
    for element in ["tri", "quad"]:
        c.append(dict(name="fig19 plate", input=plate, geometry="plate", sg=8, locals=FIG19, element=element))
        c.append(dict(name="colliding chambers", input=plate, geometry="plate", sg=8, locals=COLLIDING, element=element))
    c.append(dict(name="edge-interior point", input=plate, geometry="plate", sg=8, locals=EDGE, element="tri"))
    c.append(dict(name="reverse (coarser local)", input=plate, geometry="plate", sg=2, locals=REVERSE, element="tri"))
    # The sample parts at the sizes ./run main meshes them with (scripts/main-job.sh).
    for part, sg in [("plate_hole", 3), ("l_bracket", 2.5), ("box", 2)]:
        for element in ["tri", "quad"] if part != "box" else ["tri"]:
            c.append(dict(name=part, input=os.path.join(bc.DATA, part + ".msh"), geometry=part, sg=sg, locals=[],
                          element=element))
    for element in ["tri", "quad"]:
        c.append(dict(name="large plate 1000", input=big, geometry="square", side=1000, sg=4,
                      locals=bc.large_case_locals(), element=element, large=True))
    return c


def run_ours(case, sizing, out_dir, tag, runs):
    walls, cpus, procs = [], [], []
    timeout = 1800 if case.get("large") else 300
    for _ in range(runs):
        r = bc.mesh_ours(case["input"], sizing, out_dir, tag, extra=["--threads", "1"], keep_mesh=False, timeout=timeout)
        walls.append(r["report"]["summary"]["wall_seconds"])
        cpus.append(r["cpu"])
        procs.append(r["wall"])
    r = bc.mesh_ours(case["input"], sizing, out_dir, tag, extra=["--threads", "1"], timeout=timeout)
    m = bc.measure(case["input"], sizing, mesh=r["mesh"])
    return dict(wall=bc.median(walls), cpu=bc.median(cpus), process=bc.median(procs), measured=m, report=r["report"],
                mesh=r["mesh"])


def run_gmsh(case, controls, out_dir, tag, runs, sizing):
    mesh = os.path.join(out_dir, tag + ".gmsh.msh")
    spec = dict(geometry=case["geometry"], side=case.get("side", 0), global_size=case["sg"], element=case["element"],
                controls=controls, runs=runs, out=mesh)
    spec_path = os.path.join(out_dir, tag + ".gmsh.json")
    with open(spec_path, "w") as f:
        json.dump(spec, f)
    timeout = 3600 if case.get("large") else 600
    p, _, _ = bc.run([bc.PYTHON, bc.GMSH_CASE, spec_path], timeout)
    if p.returncode != 0:
        raise bc.Failed("gmsh exit %d%s" % (p.returncode, " (signal %d)" % -p.returncode if p.returncode < 0 else "")
                        + ": " + (p.stderr.strip().splitlines() or [""])[-1])
    g = json.loads(p.stdout.strip().splitlines()[-1])
    m = bc.measure(case["input"], sizing, mesh=mesh)
    own = bc.measure(case["input"], sizing, mesh=mesh, target="threshold")
    return dict(wall=bc.median(g["times"]), cpu=bc.median(g["cpu_times"]), measured=m, own=own, mesh=mesh)


def figures(res, element):
    """(elements, wall, cpu, el/s, min, p1, mean, conf ch, conf ff) of one mesher."""
    m = res["measured"]
    q = m["scaled_jacobian"] if element == "quad" else m["min_angle"]
    # A quad request must yield quads only; a mesh with triangles left is not a quad mesh.
    ch, ff = m["conformity_chamber"], m["conformity_far_field"]
    return [m["elements"], res["wall"], res["cpu"], m["elements"] / res["wall"] if res["wall"] > 0 else None,
            q["min"] if q else None, q["p1"] if q else None, q["mean"] if q else None,
            ch["share"] if ch else None, ff["share"] if ff else None]


SPECS = ["d", ".4f", ".3f", ".0f", ".3f", ".3f", ".3f", ".4f", ".4f"]
HEAD = ("case", "mesher", "elements", "wall s", "cpu s", "el/s", "min", "p1", "mean", "conf ch", "conf ff")
WIDTH = (28, 7, 9, 9, 8, 9, 7, 7, 7, 8, 8)


def row(cells):
    return " ".join(str(c).rjust(w) if i > 1 else str(c).ljust(w) for i, (c, w) in enumerate(zip(cells, WIDTH)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=5, help="timed runs per mesher and case (median)")
    ap.add_argument("--quick", action="store_true", help="skip the large case")
    ap.add_argument("--cases", default="", help="only cases whose name matches this regex")
    ap.add_argument("--out", default=os.path.join(bc.ROOT, "out", "bench"), help="meshes, reports, plots")
    ap.add_argument("--json", default="", help="also write every figure to this file")
    args = ap.parse_args()
    bc.check_binaries()
    os.makedirs(args.out, exist_ok=True)
    bc.write_square_msh(os.path.join(args.out, "plate1000.msh"), 1000)
    load0 = bc.load_average()

    lines, notes, records, failures = [], [], [], 0
    lines.append(row(HEAD))
    lines.append("-" * (sum(WIDTH) + len(WIDTH) - 1))
    for case in cases(args.out):
        if args.quick and case.get("large"):
            continue
        if args.cases and not re.search(args.cases, case["name"]):
            continue
        label = "%s %s" % (case["name"], case["element"])
        tag = re.sub(r"[^a-z0-9]+", "_", label.lower()).strip("_")
        sizing = bc.sizing_args(case["sg"], case["locals"], case["element"])
        print("... %s" % label, file=sys.stderr, flush=True)
        controls = bc.measure(case["input"], bc.sizing_args(case["sg"], case["locals"]), describe=True)["controls"]
        rec = dict(case=case["name"], element=case["element"], global_size=case["sg"], locals=case["locals"])
        ours = gm = None
        try:
            ours = run_ours(case, sizing, args.out, tag, args.runs)
            rec["ours"] = figures(ours, case["element"])
            # Summed over the faces: the summary does not carry the zone counts.
            chamber = sum(int(f["quality"].get("chamber_elements", 0)) for f in ours["report"]["faces"])
            if chamber:
                notes.append("%s: ours has %d local-chamber elements (zone 1) of %s" % (
                    label, chamber, ours["report"]["summary"]["elements"]))
            if case["element"] == "quad" and ours["measured"]["triangles"]:
                notes.append("%s: ours has %d triangles in a quad request" % (label, ours["measured"]["triangles"]))
        except bc.Unimplemented as e:
            rec["ours"] = "n/a (UNIMPLEMENTED)"
            rec["ours_message"] = str(e)
        except bc.Failed as e:
            rec["ours"] = "FAILED"
            notes.append("%s: ours FAILED: %s" % (label, e))
            failures += 1
        try:
            gm = run_gmsh(case, controls, args.out, tag, args.runs, sizing)
            rec["gmsh"] = figures(gm, case["element"])
            own = gm["own"]
            notes.append("%s: Gmsh conformity against its own Threshold field: chamber %s, far field %s%s" % (
                label, bc.fmt((own["conformity_chamber"] or {}).get("share"), ".4f"),
                bc.fmt((own["conformity_far_field"] or {}).get("share"), ".4f"),
                "; %d triangles left in the quad mesh" % gm["measured"]["triangles"]
                if case["element"] == "quad" and gm["measured"]["triangles"] else ""))
        except bc.Failed as e:
            rec["gmsh"] = "FAILED"
            notes.append("%s: Gmsh FAILED: %s" % (label, e))
        for who, name in [("ours", "ours"), ("gmsh", "gmsh")]:
            v = rec[who]
            first = label if who == "ours" else ""
            if isinstance(v, str):
                lines.append(row([first, name, v]))
            else:
                lines.append(row([first, name] + [bc.fmt(x, s) for x, s in zip(v, SPECS)]))
        if isinstance(rec["ours"], list) and isinstance(rec["gmsh"], list):
            ratio = [a / b if (a is not None and b) else None for a, b in zip(rec["ours"], rec["gmsh"])]
            rec["ratio"] = ratio
            lines.append(row(["", "ratio"] + [bc.fmt(x, ".3f") for x in ratio]))
        if case["name"] == "fig19 plate" and case["element"] == "tri":
            rec["diagonal"] = diagonal(case, args.out, gm)
        if case.get("large") and isinstance(rec["ours"], list) and isinstance(rec["gmsh"], list):
            rec["targets"] = large_targets(rec, ours["process"])
        records.append(rec)

    print("Bicameral vs Gmsh %s, one thread each, median of %d runs; load average at start %.2f, at end %.2f (%d cores)"
          % (gmsh_version(), args.runs, load0[0], bc.load_average()[0], os.cpu_count()))
    print("\n".join(lines))
    print("min / p1 / mean: per-triangle smallest angle (deg); quad rows: per-quad scaled Jacobian.")
    print("conformity: length/target in [1/sqrt2, sqrt2], target = our request's analytic size field; "
          "ch = midpoint within R of a source.")
    for rec in records:
        if "diagonal" in rec:
            print(rec["diagonal"]["text"])
        if "targets" in rec:
            print(rec["targets"]["text"])
    for n in notes:
        print("note: " + n)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(records, f, indent=1)
    return 1 if failures else 0


def gmsh_version():
    p, _, _ = bc.run([bc.PYTHON, "-c", "import gmsh; print(gmsh.__version__)"], 60)
    return p.stdout.strip() or "?"


def diagonal(case, out_dir, gm):
    """Issue 5: along the diagonal from the refined corner, where the size
    reaches 0.9 s_g, for the request and for a pure H-shock field."""
    line = "100,0,0:0,100,0"
    svg = os.path.join(out_dir, "fig19_size_diagonal.svg")
    js = os.path.join(out_dir, "fig19_size_diagonal.json")
    cmd = [bc.CLI, "plot-size", case["input"], "--line", line, "--svg", svg, "--json", js, "--threads", "1"]
    cmd += bc.sizing_args(case["sg"], case["locals"])
    p, _, _ = bc.run(cmd, 300)
    if p.returncode != 0:
        return dict(text="fig19 diagonal: plot-size failed: " + p.stderr.strip())
    with open(js) as f:
        d = json.load(f)
    g = None
    if gm:
        g = bc.measure(case["input"], bc.sizing_args(case["sg"], case["locals"]), mesh=gm["mesh"], line=line)
    f2 = lambda x: bc.fmt(x, ".2f")
    text = ("fig19 diagonal (issue 5): distance from the refined corner (100,0,0) along the diagonal where the "
            "element size first reaches 0.9 s_g = %.2f:\n"
            "    ours (request):      analytic target %s, realized mesh (bin median) %s\n"
            "    pure H-shock field:  analytic min(s_g, s_l + ln(beta) d) %s, realized (our mesher, scheme=immediate, "
            "R = s_l) %s\n"
            "    Gmsh Threshold mesh: realized %s    (plot: %s)" % (
                0.9 * case["sg"], f2(d["reach_target"]), f2(d["reach_mesh"]), f2(d["reach_hshock_target"]),
                f2(d["reach_hshock_mesh"]), f2(g.get("reach_mesh") if g else None), svg))
    verdict = ""
    if d["reach_target"] is not None and d["reach_hshock_target"] is not None:
        verdict = ("\n    issue-5 target 'closer to the corner than a pure H-shock field': %s (analytic %.2f vs %.2f)" % (
            "met" if d["reach_target"] < d["reach_hshock_target"] else "NOT met",
            d["reach_target"], d["reach_hshock_target"]))
    return dict(text=text + verdict, plot=d)


def large_targets(rec, process_wall):
    """Issue 22's targets for the large case: triangles against Frontal-Delaunay, quads against Blossom."""
    o, g = rec["ours"], rec["gmsh"]
    speed = o[3] / g[3] if g[3] else float("nan")
    better = all(a >= b for a, b in zip(o[4:7], g[4:7]))
    cpu_o, cpu_g = o[0] / o[2], g[0] / g[2]
    proc_rate = o[0] / process_wall if process_wall > 0 else float("nan")
    f3 = lambda v: "/".join("%.3f" % x for x in v)
    if rec["element"] == "quad":
        text = ("large case in quads (issue 22 targets): ours %.0f quads/s (core wall; whole CLI process %.0f) vs "
                "Gmsh's Blossom %.0f quads/s = %.2fx (target >= 5x); per CPU second %.2fx; scaled Jacobian "
                "min/p1/mean %s vs %s: minimum %s (target: better)" % (
                    o[3], proc_rate, g[3], speed, cpu_o / cpu_g, f3(o[4:7]), f3(g[4:7]),
                    "better" if o[4] > g[4] else "NOT better"))
        return dict(text=text, speedup=speed)
    quality = o[4] >= 38 and o[5] >= 45 and o[6] >= 58
    text = ("large case (issue 22 targets): whole CLI process %.0f triangles/s (target >= 300k), core wall %.0f el/s vs "
            "Gmsh %.0f el/s (generate()) = %.2fx (target >= 10x), per CPU second %.2fx; angles min/p1/mean %s "
            "(target >= 38/45/58: %s), %s Gmsh's (%s); far-field conformity %.4f (target >= 0.99)" % (
                proc_rate, o[3], g[3], speed, cpu_o / cpu_g, "/".join("%.2f" % x for x in o[4:7]),
                "met" if quality else "NOT met", "equal or better than" if better else "NOT all equal or better than",
                "/".join("%.2f" % x for x in g[4:7]), o[8] if o[8] is not None else float("nan")))
    return dict(text=text, speedup=speed)


if __name__ == "__main__":
    sys.exit(main())
