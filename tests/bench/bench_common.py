"""Helpers shared by compare_gmsh.py and scaling.py: where things are, how
to run the CLI and the measuring tool with a time bound, and the synthetic
parts (the 1000 x 1000 plate, the 64-plate assembly).

Every subprocess here has a timeout; nothing listens beyond loopback.
"""
import json
import os
import re
import resource
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("BICAMERAL_BUILD", os.path.join(ROOT, "build", "release"))
CLI = os.path.join(BUILD, "client", "cli", "bicameral")
SERVER = os.path.join(BUILD, "server", "bicameral-server")
MEASURE = os.path.join(BUILD, "tests", "bench", "bicameral_bench_measure")
GMSH_CASE = os.path.join(ROOT, "tests", "bench", "gmsh_case.py")
DATA = os.path.join(ROOT, "tests", "data")
PYTHON = "/usr/bin/python3"  # Debian's, which has python3-gmsh


class Unimplemented(Exception):
    """The mesher refused the request as UNIMPLEMENTED (a feature not built yet)."""


class Failed(Exception):
    pass


def check_binaries(need_server=False):
    missing = [p for p in [CLI, MEASURE] + ([SERVER] if need_server else []) if not os.access(p, os.X_OK)]
    if missing:
        sys.exit("missing binaries (build them: ninja -C %s bicameral bicameral-server bicameral_bench_measure): %s"
                 % (BUILD, ", ".join(missing)))


def run(cmd, timeout, **kw):
    """Runs cmd with a time bound; returns (CompletedProcess, wall seconds, child CPU seconds)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, **kw)
    except subprocess.TimeoutExpired:
        raise Failed("timed out after %d s: %s" % (timeout, " ".join(cmd[:3])))
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return p, wall, cpu


def run_request(cmd, timeout=300):
    """One request of a random script: ("ok" | "refused" | "failed", the last stderr line). Refused is
    UNIMPLEMENTED or INVALID_ARGUMENT (an option not built, or a request the product rejects by name)."""
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    last = (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
    if p.returncode == 0:
        return "ok", last
    if "UNIMPLEMENTED" in p.stderr or "INVALID_ARGUMENT" in p.stderr:
        return "refused", last
    return "failed", last


def sizing_args(global_size, locals_, element="tri", beta=None):
    args = ["--global-size", repr(global_size), "--element", element]
    if beta:
        args += ["--beta", repr(beta)]
    for spec in locals_:
        args += ["--local", spec]
    return args


def mesh_ours(input_path, sizing, out_dir, tag, extra=(), timeout=900, keep_mesh=True, server=None):
    """One CLI run. Returns dict(report=..., wall=process wall, cpu=child CPU, mesh=path or None).
    Raises Unimplemented / Failed."""
    report = os.path.join(out_dir, tag + ".report.json")
    mesh = os.path.join(out_dir, tag + ".msh") if keep_mesh else None
    cmd = [CLI, "mesh", input_path] + (["--server", server] if server else ["--embedded"]) + list(sizing)
    cmd += ["--report", report] + (["-o", mesh] if mesh else ["--statistics-only"]) + list(extra)
    p, wall, cpu = run(cmd, timeout)
    if p.returncode != 0:
        msg = (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
        if "UNIMPLEMENTED" in p.stderr:
            raise Unimplemented(msg)
        raise Failed(msg)
    with open(report) as f:
        rep = json.load(f)
    return {"report": rep, "wall": wall, "cpu": cpu, "mesh": mesh}


def measure(input_path, sizing, mesh=None, describe=False, target="request", line=None, timeout=600):
    """The measuring tool's JSON for a mesh (or the resolved controls with describe=True)."""
    cmd = [MEASURE, input_path] + [a for a in sizing]
    cmd += ["--describe"] if describe else ["--mesh", mesh, "--target", target]
    if line:
        cmd += ["--line", line]
    p, _, _ = run(cmd, timeout)
    if p.returncode != 0:
        raise Failed("measure: " + (p.stderr.strip() or "exit %d" % p.returncode))
    return json.loads(p.stdout.strip().splitlines()[-1])


def median(xs):
    return statistics.median(xs) if xs else float("nan")


def write_square_msh(path, side):
    """A square [0, side]^2 as two triangles of one face (MSH 4.1; the corners
    are point entities, so they become CAD vertices)."""
    lines = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat", "$Nodes", "4 4 1 4"]
    corners = [(0, 0), (side, 0), (side, side), (0, side)]
    for k, (x, y) in enumerate(corners, 1):
        lines += ["0 %d 0 1" % k, str(k), "%r %r 0" % (x, y)]
    lines += ["$EndNodes", "$Elements", "1 2 1 2", "2 1 2 2", "1 1 2 3", "2 1 3 4", "$EndElements"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_assembly_msh(path, plates_per_side=8, side=100.0, gap=10.0):
    """plates_per_side^2 separate square faces (no shared edges) in one MSH 4.1
    file: face f is two triangles; its corners are point entities."""
    n = plates_per_side * plates_per_side
    nodes, elements = [], []
    for f in range(n):
        ox, oy = (f % plates_per_side) * (side + gap), (f // plates_per_side) * (side + gap)
        base = 4 * f
        for k, (x, y) in enumerate([(ox, oy), (ox + side, oy), (ox + side, oy + side), (ox, oy + side)]):
            nodes += ["0 %d 0 1" % (base + k + 1), str(base + k + 1), "%r %r 0" % (x, y)]
        elements += ["2 %d 2 2" % (f + 1), "%d %d %d %d" % (2 * f + 1, base + 1, base + 2, base + 3),
                     "%d %d %d %d" % (2 * f + 2, base + 1, base + 3, base + 4)]
    lines = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat", "$Nodes", "%d %d 1 %d" % (4 * n, 4 * n, 4 * n)]
    lines += nodes + ["$EndNodes", "$Elements", "%d %d 1 %d" % (n, 2 * n, 2 * n)] + elements + ["$EndElements"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def large_case_locals():
    """20 interior points on a 5 x 4 grid of the 1000 x 1000 plate, s_l 0.25, R 6."""
    return ["face@%g,%g,0:size=0.25,radius=6" % (100 + 200 * i, 125 + 250 * j) for i in range(5) for j in range(4)]


def load_average():
    try:
        return os.getloadavg()
    except OSError:
        return (float("nan"),) * 3


def fmt(x, spec):
    if x is None or (isinstance(x, float) and x != x):
        return "-"
    return format(x, spec)
