"""What cad_corpus.py and random_cad_requests.py share: the parts and their
sizes, how to run our CLI and Gmsh on one part, the measuring tool's
--fidelity figures, and issue 20's targets evaluated on them.

Parts: every *.msh of the corpus (../shared/data/cad beside the repository;
make_cad_samples.py builds it) and of the samples (tests/data, the copies of
../shared/data). Every subprocess has a timeout.
"""
import glob
import json
import math
import os
import re

import bench_common as bc

CAD_DATA = os.environ.get("BICAMERAL_CAD_DATA", os.path.join(os.path.dirname(bc.ROOT), "shared", "data", "cad"))
GMSH_CAD_CASE = os.path.join(bc.ROOT, "tests", "bench", "gmsh_cad_case.py")
FEATURE_ANGLE = 30.0

# s_g per part and why. The corpus: the sizes issue 20 names; sphere, torus
# and tube at about the size where curvature 16 starts to bind (2 rho sin(pi/16)
# = 0.39 rho: 3.9 on the sphere r 10, 1.56 on the torus tube r 4, 3.1 on the
# tube r 8). The samples: the sizes ./run main meshes them at
# (scripts/main-job.sh); curved_plate, not in it, at 4 (R 50: s_g governs).
SIZES = {
    "bracket_small_holes": 5, "filleted_block_boss": 4, "narrow_faces": 4, "bent_sheet_one_tag": 4,
    "acute_wedge": 4, "sphere": 4, "torus": 2, "tube": 4,
    "plate": 4, "plate_hole": 3, "l_bracket": 2.5, "box": 2, "curved_plate": 4,
}
SAMPLE_GEOMETRIES = ("plate", "plate_hole", "l_bracket", "curved_plate", "box")


def bbox_diagonal(path):
    """Bounding-box diagonal of the nodes of an MSH 4.1 ASCII file."""
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    with open(path) as f:
        lines = iter(f)
        for line in lines:
            if line.strip() != "$Nodes":
                continue
            blocks = int(next(lines).split()[0])
            for _ in range(blocks):
                dim, entity, parametric, n = (int(x) for x in next(lines).split())
                for _ in range(n):
                    next(lines)
                for _ in range(n):
                    xyz = [float(x) for x in next(lines).split()[:3]]
                    lo = [min(a, b) for a, b in zip(lo, xyz)]
                    hi = [max(a, b) for a, b in zip(hi, xyz)]
            break
    return math.dist(lo, hi)


def binary_msh(path):
    """Whether an MSH 4.1 file is binary (its $MeshFormat line reads "4.1 1 8")."""
    with open(path, "rb") as f:
        head = f.read(64).split(b"\n")
    return len(head) > 1 and head[0].strip() == b"$MeshFormat" and head[1].split()[1:2] == [b"1"]


def parts():
    """[(name, path, s_g, how s_g was chosen, Gmsh route)] of every corpus and sample part."""
    out = []
    for directory, kind in [(CAD_DATA, "corpus"), (bc.DATA, "sample")]:
        for path in sorted(glob.glob(os.path.join(directory, "*.msh"))):
            name = os.path.splitext(os.path.basename(path))[0]
            if binary_msh(path):  # a reader test's copy of an ASCII part (plate_binary: plate)
                continue
            if name in SIZES:
                sg, why = SIZES[name], "stated"
            else:  # a part added to the corpus later: a twentieth of its diagonal
                sg, why = float("%.2g" % (bbox_diagonal(path) / 20)), "diagonal/20"
            cad = kind == "sample" and name in SAMPLE_GEOMETRIES or kind == "corpus" and has_cad_builder(name)
            out.append(dict(name=name, path=path, sg=sg, why=why, kind=kind, route="cad" if cad else "discrete"))
    return out


def has_cad_builder(name):
    script = os.path.join(CAD_DATA, "make_cad_samples.py")
    return os.path.exists(script) and re.search(r"^def %s\(" % re.escape(name), open(script).read(), re.M) is not None


def cli_accepts(flag):
    """Whether `bicameral mesh --help` lists flag (options not built yet are not offered)."""
    p, _, _ = bc.run([bc.CLI, "mesh", "--help"], 60)
    return re.search(r"(^|\s)%s\b" % re.escape(flag), p.stdout) is not None


def error_code(stderr):
    m = re.search(r"\b(INVALID_ARGUMENT|FAILED_PRECONDITION|UNIMPLEMENTED|INTERNAL|RESOURCE_EXHAUSTED|"
                  r"OUT_OF_RANGE|UNKNOWN|CANCELLED|DEADLINE_EXCEEDED|NOT_FOUND|ABORTED)\b", stderr)
    return m.group(1) if m else "error"


def run_ours(path, sizing, out_mesh, report, timeout):
    """One embedded CLI run. Returns dict(ok, code, message, seconds, command)."""
    cmd = [bc.CLI, "mesh", path, "--embedded"] + list(sizing) + ["-o", out_mesh, "--report", report]
    try:
        p, wall, _ = bc.run(cmd, timeout)
    except bc.Failed as e:
        return dict(ok=False, code="TIMEOUT", message=str(e), seconds=timeout, command=cmd)
    if p.returncode != 0:
        last = (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
        code = error_code(p.stderr) if p.returncode > 0 else "CRASH (signal %d)" % -p.returncode
        return dict(ok=False, code=code, message=last, seconds=wall, command=cmd)
    return dict(ok=True, code="OK", message="", seconds=wall, command=cmd)


def run_gmsh(part, element, curvature, out_mesh, spec_path, timeout, recombination=3):
    """One gmsh_cad_case.py run. A quad run whose full-quad recombination aborts
    (periodic surfaces) is run again with Blossom (1); the result says so."""
    spec = dict(part=part["name"], route=part["route"], input=part["path"],
                cad_script=os.path.join(CAD_DATA, "make_cad_samples.py"), global_size=part["sg"], element=element,
                curvature=curvature, feature_angle=FEATURE_ANGLE, recombination=recombination, out=out_mesh)
    with open(spec_path, "w") as f:
        json.dump(spec, f)
    try:
        p, wall, _ = bc.run([bc.PYTHON, GMSH_CAD_CASE, spec_path], timeout)
    except bc.Failed as e:
        return dict(ok=False, code="TIMEOUT", message=str(e))
    if p.returncode != 0:
        code = "CRASH (signal %d)" % -p.returncode if p.returncode < 0 else "error"
        message = (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
        if element == "quad" and recombination == 3:
            retry = run_gmsh(part, element, curvature, out_mesh, spec_path, timeout, recombination=1)
            retry["fallback"] = "full-quad recombination (3) aborted (%s); Blossom (1) instead" % code
            return retry
        return dict(ok=False, code=code, message=message)
    return dict(ok=True, code="OK", message="", **json.loads(p.stdout.strip().splitlines()[-1]))


def fidelity(path, mesh, sg, curvature, locals_=(), beta=None, timeout=600):
    cmd = [bc.MEASURE, path, "--global-size", repr(sg), "--fidelity", "--mesh", mesh,
           "--curvature-segments", str(curvature), "--feature-angle", repr(FEATURE_ANGLE)]
    if beta:
        cmd += ["--beta", repr(beta)]
    for spec in locals_:
        cmd += ["--local", spec]
    p, _, _ = bc.run(cmd, timeout)
    if p.returncode != 0:
        raise bc.Failed("measure: " + (p.stderr.strip() or "exit %d" % p.returncode))
    return json.loads(p.stdout.strip().splitlines()[-1])


def quality_floor(m, element, smallest_corner):
    """Issue 20's quality floors: (passed, text). An element at a corner of a
    degrees has an angle of at most a there (a quad: a scaled Jacobian of at
    most sin a, for a up to 90), so the minimum floor is the corner's where it is sharper;
    the 1st percentile is over the elements away from the input's corners
    under 45 degrees (issue 21's count), since in a small mesh a sharp
    corner's own element alone can be 1 % of them."""
    if element == "quad":
        sj = m["scaled_jacobian"]
        off = m.get("scaled_jacobian_off_sharp_corners") or sj
        # Past 90 degrees a corner takes two quads or more (180: no corner).
        floor = min(0.3, math.sin(math.radians(min(smallest_corner, 90.0))))
        ok = (m["triangles"] == 0 and sj is not None and sj["min"] >= floor - 1e-9 and off is not None
              and off["p1"] >= 0.6)
        return ok, "quads only, SJ min >= %.3g, p1 away from sharp corners >= 0.6" % floor
    a = m["min_angle"]
    off = m.get("min_angle_off_sharp_corners") or a
    floor = min(25.0, smallest_corner)
    ok = m["quads"] == 0 and a is not None and a["min"] >= floor - 1e-9 and off is not None and off["p1"] >= 38
    return ok, "min angle >= %.3g, p1 away from sharp corners >= 38" % floor


def targets(ran_ok, d, element):
    """{target: passed} of issue 20 for one measured mesh (d: --fidelity JSON; None when no mesh)."""
    names = ["run", "inverted", "conform", "corners", "boundary", "surface", "far field", "quality"]
    if not ran_ok or d is None:
        return dict({n: False for n in names}, run=False)
    m = d["mesh"]
    surf = [m["surface_mesh_to_input"], m["surface_input_to_mesh"]]
    return {
        "run": True,
        "inverted": m["inverted"] == 0 and m["degenerate"] == 0 and m["elements"] > 0,
        "conform": m["nonconforming_edges"] == 0 and m["nonmanifold_edges"] == 0,
        "corners": m["missing_corners"] == 0,
        "boundary": m["boundary_mesh_to_input"]["violations"] == 0 and m["boundary_input_to_mesh"]["violations"] == 0,
        "surface": all(x is not None and x <= 0.005 for x in surf),
        "far field": m["far_field"]["share"] >= 0.9,
        "quality": quality_floor(m, element, d["input"]["smallest_corner_deg"])[0],
    }
