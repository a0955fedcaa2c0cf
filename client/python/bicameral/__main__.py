"""python -m bicameral: the package's command line.

    python -m bicameral mesh INPUT --server HOST:PORT[,HOST:PORT...] --global-size S
                        [--element tri|quad] [--beta B] [--small-feature-tolerance T] [--statistics-only]
                        [-o OUT.msh|.vtk|.vtu|.obj|.inp|.bdf]... [--binary] [--obj OUT.obj]
                        [--json OUT.json] [--timeout SEC] [--round-robin] [--fan-out N]
                        [--tls-ca PEM] [--token-file F] [--quiet]
    python -m bicameral health --server HOST:PORT [--service NAME] [--timeout SEC]

INPUT is any surface file the server reads (.stl, .obj, .off, .ply, .msh):
its bytes are sent, the server parses them. `mesh` prints the counts and the
summary quality, checks that the streamed faces add up to the summary, and
writes the assembled mesh and a JSON of the results. `health` prints the
grpc.health.v1 status.

Exit codes: 0 success (health: SERVING); 1 the call failed (its gRPC status
and message on stderr; health: not SERVING or unreachable); 2 bad usage or an
unreadable input; 3 the streamed mesh does not add up to the summary.
"""

import argparse
import json
import sys
import time

from . import Client, Surface, TLS
from .errors import BicameralError


def _quality_line(q):
    def f(key, fmt="%.2f"):
        v = q.get(key)
        return "n/a" if v is None else fmt % v
    return ("quality: min angle %s (p1 %s, mean %s), max angle %s, gamma min %s mean %s, max aspect %s, "
            "conformity far field %s chamber %s, max neighbour size ratio %s, inverted %d, degenerate %d"
            % (f("min_angle"), f("min_angle_p1"), f("mean_min_angle"), f("max_angle"), f("min_gamma", "%.3f"),
               f("mean_gamma", "%.3f"), f("max_aspect_ratio", "%.3f"), f("conformity_far_field", "%.3f"),
               f("conformity_chamber", "%.3f"), f("max_neighbor_size_ratio", "%.3f"), q.get("inverted", 0),
               q.get("degenerate", 0)))


def _problems(mesh, statistics_only):
    s = mesh.summary
    faces = mesh.faces
    problems = []
    elements = sum(int(f.quality["elements"]) for f in faces)
    if elements != s["elements"]:
        problems.append("the faces hold %d elements, the summary says %d" % (elements, s["elements"]))
    if len(faces) != s["faces"]:
        problems.append("%d faces streamed, the summary says %d" % (len(faces), s["faces"]))
    if not statistics_only:
        if len(mesh.points) != s["nodes"]:
            problems.append("%d unique node ids assembled, the summary says %d nodes" % (len(mesh.points), s["nodes"]))
        if mesh.element_count != s["elements"]:
            problems.append("%d elements assembled, the summary says %d" % (mesh.element_count, s["elements"]))
        if mesh.coordinate_mismatches:
            problems.append("%d shared node ids came back with different coordinates" % mesh.coordinate_mismatches)
    return problems


def cmd_mesh(args):
    say = (lambda *a: None) if args.quiet else print
    try:
        surface = Surface.from_file(args.input)
    except (OSError, ValueError) as e:
        print("mesh: %s" % e, file=sys.stderr)
        return 2
    token = None
    if args.token_file:
        with open(args.token_file) as f:
            token = f.readline().strip()
    targets = [t for t in args.server.split(",") if t] if "://" not in args.server else [args.server]
    started = time.monotonic()
    fan_out = args.fan_out or (len(targets) if len(targets) > 1 else None)
    with Client(targets, tls=TLS(ca=args.tls_ca) if args.tls_ca else None, token=token, fan_out=fan_out,
                timeout=args.timeout, round_robin=args.round_robin) as client:
        try:
            mesh = client.mesh(surface, global_size=args.global_size, element=args.element, beta=args.beta or None,
                               statistics_only=args.statistics_only, request_id=args.request_id,
                               small_feature_tolerance=args.small_feature_tolerance,
                               on_face=lambda f: say("  face %d: %d elements, %d nodes%s, min angle %.2f, %.3f s" % (
                                   f.face_id, f.quality["elements"], len(f.node_ids),
                                   " (%d chunks)" % f.chunks if f.chunks > 1 else "", f.quality["min_angle"],
                                   f.mesh_seconds)))
        except BicameralError as err:
            print("mesh: %s" % err, file=sys.stderr)
            return 1
        except KeyboardInterrupt:
            print("mesh: cancelled", file=sys.stderr)
            return 1
    wall = time.monotonic() - started
    s, q = mesh.summary, mesh.quality.summary
    print("summary %s: %d faces, %d nodes, %d elements (%d triangles, %d quads) in %.3f s (call %.3f s)" % (
        s["job_id"], s["faces"], s["nodes"], s["elements"], q.get("triangles", 0), q.get("quads", 0),
        s["wall_seconds"], wall))
    print(_quality_line(q))
    problems = _problems(mesh, args.statistics_only)
    if not args.statistics_only:
        print("assembled: %d unique nodes (from %d face-local nodes), %d elements" % (
            len(mesh.points), mesh.face_local_nodes, mesh.element_count))
        for path in ([args.obj] if args.obj else []) + (args.output or []):
            mesh.write(path, binary=args.binary and path.lower().endswith(".msh"))
            print("  wrote %s" % path)
    if args.json:
        out = {
            "input": {"path": args.input, "bytes": len(surface.data)},
            "accepted": mesh.accepted,
            "faces": [{"face_id": f.face_id, "elements": int(f.quality["elements"]), "nodes": len(f.node_ids),
                       "chunks": f.chunks, "inverted": int(f.quality["inverted"]),
                       "degenerate": int(f.quality["degenerate"]), "mesh_seconds": f.mesh_seconds,
                       "quality": f.quality} for f in mesh.faces],
            "chunked_faces": sum(1 for f in mesh.faces if f.chunks > 1),
            "summary": {"job_id": s["job_id"], "faces": s["faces"], "nodes": int(s["nodes"]),
                        "elements": int(s["elements"]), "wall_seconds": s["wall_seconds"], "quality": q},
            "assembled": None if args.statistics_only else {
                "nodes": len(mesh.points), "elements": mesh.element_count, "face_local_nodes": mesh.face_local_nodes,
                "coordinate_mismatches": mesh.coordinate_mismatches},
            "problems": problems,
            "call_seconds": wall,
        }
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(out, f, indent=2, sort_keys=True, default=str)
        print("  wrote %s" % args.json)
    for p in problems:
        print("mesh: inconsistent result: %s" % p, file=sys.stderr)
    return 3 if problems else 0


def cmd_health(args):
    with Client(args.server, round_robin=args.round_robin) as client:
        try:
            status = client.health(args.service, timeout=args.timeout)
        except BicameralError as err:
            print("health: %s" % err, file=sys.stderr)
            return 1
    print(status)
    return 0 if status == "SERVING" else 1


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m bicameral", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)

    def common(p, timeout):
        p.add_argument("--server", required=True,
                       help="gRPC target: HOST:PORT (several, comma-separated: fan-out), ipv4:A:P,B:P or dns:///NAME:PORT")
        p.add_argument("--timeout", type=float, default=timeout, help="call deadline, seconds (default %(default)s)")
        p.add_argument("--round-robin", action="store_true",
                       help="load-balance over every address the target resolves to (headless Service)")

    m = sub.add_parser("mesh", help="mesh a surface file")
    m.add_argument("input", help="surface: .stl, .obj, .off, .ply or .msh (the server reads it)")
    common(m, 600.0)
    m.add_argument("--global-size", type=float, required=True, help="global element size s_g")
    m.add_argument("--element", choices=("tri", "quad"), default="tri")
    m.add_argument("--beta", type=float, default=0.0, help="H-shock bound (0: the server's default)")
    m.add_argument("--small-feature-tolerance", type=float, default=0.0,
                   help="mesh faces narrower than this as one with a neighbour; elements keep their face's id (0: off)")
    m.add_argument("--statistics-only", action="store_true", help="ask for statistics only, no mesh arrays")
    m.add_argument("--request-id", default="", help="id for the server's logs")
    m.add_argument("-o", "--output", action="append", help="write the mesh (.msh .vtk .vtu .obj .inp .bdf); repeatable")
    m.add_argument("--binary", action="store_true", help="write .msh outputs as binary MSH 4.1")
    m.add_argument("--obj", help="write the assembled mesh as OBJ")
    m.add_argument("--json", help="write counts, per-face and summary quality as JSON")
    m.add_argument("--fan-out", type=int, default=0, help="face-job calls in flight (default: one per --server address)")
    m.add_argument("--tls-ca", help="PEM CA of the server certificate (enables TLS)")
    m.add_argument("--token-file", help="file holding the bearer token")
    m.add_argument("--quiet", action="store_true", help="print only the summary")

    h = sub.add_parser("health", help="check grpc.health.v1 (exit 0 when SERVING)")
    common(h, 5.0)
    h.add_argument("--service", default="", help="service name ('' = the whole server)")

    args = parser.parse_args(argv)
    return cmd_mesh(args) if args.command == "mesh" else cmd_health(args)


if __name__ == "__main__":
    sys.exit(main())
