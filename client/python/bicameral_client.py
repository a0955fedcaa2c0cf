#!/usr/bin/python3
"""Bicameral Python client: mesh a surface through a bicameral-server.

    bicameral_client.py mesh INPUT --server HOST:PORT --global-size S
                        [--element tri|quad] [--beta B] [--small-feature-tolerance T]
                        [--statistics-only]
                        [--obj OUT.obj] [--json OUT.json] [--timeout SEC]
                        [--round-robin] [--quiet]
    bicameral_client.py health --server HOST:PORT [--service NAME] [--timeout SEC]

INPUT is Gmsh MSH 4.1 ASCII (each triangle's surface entity tag is its CAD face
id, point-entity nodes are sent as corner hints) or STL, ASCII or binary (a
triangle soup: the server finds faces by feature angle).

`mesh` calls bicameral.v1.Mesher/MeshSurface, joins the chunks of a face that
the server split, reassembles the streamed faces by global node id (a node on
an edge shared by two faces comes back in both with the same id and is kept
once), prints the counts and the summary quality, and
can write the assembled mesh as OBJ (one group per face) and the results as
JSON. `health` calls grpc.health.v1.Health/Check and prints the status.

Exit codes: 0 success (health: SERVING); 1 the call failed (its gRPC status
and message are on stderr; health: not SERVING or unreachable); 2 bad usage or
an unreadable input; 3 the streamed mesh does not add up to the summary.

Run it with Debian's /usr/bin/python3 (python3-grpcio, python3-protobuf). The
stubs are generated at build time (target bicameral_python_stubs, into
BUILD/client/python/stubs); they are looked up in --stubs, then
$BICAMERAL_PY_STUBS, then build/release/client/python/stubs of this checkout.
Plaintext only for now: TLS comes with the production issue.
"""

import argparse
import json
import math
import os
import struct
import sys
import time

MAX_MESSAGE_BYTES = 64 << 20  # the server's default --max_message_mb


class InputError(Exception):
    """An input file this client cannot read."""


# ---------------------------------------------------------------------------
# Stubs


def _stub_dirs(explicit):
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.dirname(os.path.dirname(here))
    dirs = [explicit, os.environ.get("BICAMERAL_PY_STUBS"),
            os.path.join(repo, "build", "release", "clients", "python", "stubs")]
    return [d for d in dirs if d]


def load_stubs(explicit, need_mesher):
    """Puts the generated stubs on sys.path; returns the modules (mesher ones may be None)."""
    for d in _stub_dirs(explicit):
        if os.path.isfile(os.path.join(d, "health_pb2.py")):
            if d not in sys.path:
                sys.path.insert(0, d)
            break
    else:
        raise InputError("generated stubs not found (looked in %s); build the target "
                         "bicameral_python_stubs or pass --stubs DIR" % ", ".join(_stub_dirs(explicit)))
    import health_pb2  # noqa: E402  (flat copy of grpc/health/v1/health.proto: see deps.md §4)
    import health_pb2_grpc  # noqa: E402
    mesher_pb2 = mesher_pb2_grpc = None
    if need_mesher:
        from bicameral.v1 import mesher_pb2, mesher_pb2_grpc  # noqa: E402,F811
    return health_pb2, health_pb2_grpc, mesher_pb2, mesher_pb2_grpc


# ---------------------------------------------------------------------------
# Readers: just enough MSH 4.1 and STL to build a Surface


class SurfaceData:
    """A tessellated surface: flat coordinate and triangle lists, optional face ids."""

    def __init__(self):
        self.coordinates = []  # x0 y0 z0 x1 ...
        self.triangles = []    # i0 j0 k0 ...
        self.face_ids = []     # one per triangle, empty for STL
        self.corner_nodes = []

    @property
    def node_count(self):
        return len(self.coordinates) // 3

    @property
    def triangle_count(self):
        return len(self.triangles) // 3


# Nodes per Gmsh element type, for the types a surface file may carry (to skip
# the ones we do not send: points, lines, higher-order curves).
_GMSH_NODES = {1: 2, 2: 3, 3: 4, 8: 3, 9: 6, 10: 9, 15: 1, 16: 8, 20: 9, 21: 10, 26: 4, 27: 5, 28: 6}


def _msh_sections(text):
    sections = {}
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i].strip()
        if line.startswith("$") and not line.startswith("$End"):
            name = line[1:]
            end = "$End" + name
            j = i + 1
            while j < len(lines) and lines[j].strip() != end:
                j += 1
            if j == len(lines):
                raise InputError("MSH section $%s has no %s" % (name, end))
            sections.setdefault(name, "\n".join(lines[i + 1:j]))
            i = j
        i += 1
    return sections


def read_msh41(path):
    with open(path, "r", encoding="ascii", errors="strict") as f:
        sections = _msh_sections(f.read())
    fmt = sections.get("MeshFormat", "").split()
    if len(fmt) < 3:
        raise InputError("%s: no $MeshFormat" % path)
    if not fmt[0].startswith("4.1") or fmt[1] != "0":
        raise InputError("%s: only MSH 4.1 ASCII is read (found version %s, file type %s)" % (path, fmt[0], fmt[1]))
    for name in ("Nodes", "Elements"):
        if name not in sections:
            raise InputError("%s: no $%s section" % (path, name))

    tok = sections["Nodes"].split()
    pos = 0

    def take(n):
        nonlocal pos
        if pos + n > len(tok):
            raise InputError("%s: $Nodes ends early" % path)
        out = tok[pos:pos + n]
        pos += n
        return out

    blocks = int(take(4)[0])
    xyz = {}       # node tag -> (x, y, z)
    corner_tags = set()
    for _ in range(blocks):
        dim, _entity, parametric, count = (int(t) for t in take(4))
        tags = [int(t) for t in take(count)]
        per = 3 + (dim if parametric else 0)
        values = take(count * per)
        for k, tag in enumerate(tags):
            xyz[tag] = tuple(float(v) for v in values[k * per:k * per + 3])
            if dim == 0:
                corner_tags.add(tag)

    tok = sections["Elements"].split()
    pos = 0
    blocks = int(take(4)[0])
    triangles = []  # (tag, tag, tag, face id)
    for _ in range(blocks):
        dim, entity, etype, count = (int(t) for t in take(4))
        npe = _GMSH_NODES.get(etype)
        if npe is None:
            raise InputError("%s: element type %d is not supported" % (path, etype))
        values = take(count * (1 + npe))
        if dim != 2:
            continue
        if etype != 2:
            raise InputError("%s: surface %d has element type %d; only 3-node triangles (type 2) are read"
                             % (path, entity, etype))
        for k in range(count):
            a, b, c = (int(v) for v in values[k * 4 + 1:k * 4 + 4])
            triangles.append((a, b, c, entity))
    if not triangles:
        raise InputError("%s: no surface triangles" % path)

    surface = SurfaceData()
    index = {}
    for a, b, c, face in triangles:
        for tag in (a, b, c):
            if tag not in index:
                if tag not in xyz:
                    raise InputError("%s: a triangle uses node %d, which $Nodes does not define" % (path, tag))
                index[tag] = len(index)
                surface.coordinates.extend(xyz[tag])
            surface.triangles.append(index[tag])
        surface.face_ids.append(face)
    surface.corner_nodes = sorted(index[t] for t in corner_tags if t in index)
    return surface


def _stl_triangles(path):
    with open(path, "rb") as f:
        data = f.read()
    if len(data) >= 84:
        (count,) = struct.unpack_from("<I", data, 80)
        looks_ascii = data.lstrip()[:5].lower() == b"solid" and b"facet" in data[:1024]
        if len(data) == 84 + 50 * count and not looks_ascii:
            for k in range(count):
                v = struct.unpack_from("<12f", data, 84 + 50 * k)
                yield (v[3:6], v[6:9], v[9:12])
            return
    words = data.decode("ascii", errors="strict").split()
    corners = []
    i = 0
    while i < len(words):
        if words[i] == "vertex":
            corners.append(tuple(float(w) for w in words[i + 1:i + 4]))
            i += 4
            if len(corners) == 3:
                yield tuple(corners)
                corners = []
        else:
            i += 1
    if corners:
        raise InputError("%s: a facet with %d vertices" % (path, len(corners)))


def read_stl(path):
    surface = SurfaceData()
    index = {}
    for tri in _stl_triangles(path):
        for p in tri:
            if not all(math.isfinite(c) for c in p):
                raise InputError("%s: a vertex is not finite" % path)
            if p not in index:  # identical coordinates are one node
                index[p] = len(index)
                surface.coordinates.extend(p)
            surface.triangles.append(index[p])
    if not surface.triangles:
        raise InputError("%s: no triangles" % path)
    return surface


def read_surface(path):
    ext = os.path.splitext(path)[1].lower()
    try:
        if ext == ".msh":
            return read_msh41(path)
        if ext in (".stl", ".stla", ".stlb"):
            return read_stl(path)
    except (ValueError, UnicodeDecodeError, struct.error) as e:
        raise InputError("%s: %s" % (path, e))
    except OSError as e:
        raise InputError("%s: %s" % (path, e.strerror or e))
    raise InputError("%s: unknown format (this client reads .msh 4.1 and .stl)" % path)


# ---------------------------------------------------------------------------
# Assembling the streamed faces


class FaceData:
    """One face's mesh, reassembled from its FaceMesh chunks (a face larger than
    the server's chunk limit arrives as chunk 0 .. chunks-1, each continuing the
    node and element lists of the one before; quality comes with the last)."""

    def __init__(self, first):
        self.face_id = first.face_id
        self.element_type = first.element_type
        self.chunks = max(1, getattr(first, "chunks", 0))
        self.received = 0
        self.node_ids = []
        self.coordinates = []
        self.elements = []
        self.quality = None
        self.mesh_seconds = 0.0

    def add(self, event):
        chunk = getattr(event, "chunk", 0)
        if chunk != self.received:
            raise ValueError("face %d: chunk %d arrived after %d of %d"
                             % (self.face_id, chunk, self.received, self.chunks))
        self.node_ids.extend(event.node_ids)
        self.coordinates.extend(event.coordinates)
        self.elements.extend(event.elements)
        self.received += 1
        if self.complete:
            self.quality = event.quality
            self.mesh_seconds = event.mesh_seconds

    @property
    def complete(self):
        return self.received == self.chunks


class AssembledMesh:
    """The faces of one call glued by global node id."""

    def __init__(self):
        self.index = {}        # global node id -> position in coordinates
        self.coordinates = []  # (x, y, z)
        self.faces = []        # (face id, nodes per element, [global positions...])
        self.face_local_nodes = 0
        self.coordinate_mismatches = 0

    def add_face(self, face, nodes_per_element):
        ids = face.node_ids
        xyz = face.coordinates
        if len(xyz) != 3 * len(ids):
            raise ValueError("face %d: %d coordinates for %d nodes" % (face.face_id, len(xyz), len(ids)))
        local = []
        for i, gid in enumerate(ids):
            p = (xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2])
            at = self.index.get(gid)
            if at is None:
                at = self.index[gid] = len(self.coordinates)
                self.coordinates.append(p)
            elif max(abs(a - b) for a, b in zip(p, self.coordinates[at])) > 1e-9 * (1 + max(abs(c) for c in p)):
                self.coordinate_mismatches += 1
            local.append(at)
        self.face_local_nodes += len(ids)
        if len(face.elements) % nodes_per_element:
            raise ValueError("face %d: %d element indices is not a multiple of %d"
                             % (face.face_id, len(face.elements), nodes_per_element))
        for n in face.elements:
            if n >= len(local):
                raise ValueError("face %d: element node %d out of %d nodes" % (face.face_id, n, len(local)))
        self.faces.append((face.face_id, nodes_per_element, [local[n] for n in face.elements]))

    @property
    def element_count(self):
        return sum(len(e) // npe for _, npe, e in self.faces)

    def write_obj(self, path):
        with open(path, "w", encoding="ascii") as f:
            f.write("# bicameral_client: %d nodes, %d elements, %d faces\n"
                    % (len(self.coordinates), self.element_count, len(self.faces)))
            for x, y, z in self.coordinates:
                f.write("v %.17g %.17g %.17g\n" % (x, y, z))
            for face_id, npe, elems in sorted(self.faces, key=lambda t: t[0]):
                f.write("g face_%d\n" % face_id)
                for k in range(0, len(elems), npe):
                    f.write("f " + " ".join(str(n + 1) for n in elems[k:k + npe]) + "\n")


# ---------------------------------------------------------------------------
# Calls


def open_channel(target, round_robin):
    import grpc
    options = [("grpc.max_receive_message_length", MAX_MESSAGE_BYTES),
               ("grpc.max_send_message_length", MAX_MESSAGE_BYTES)]
    if round_robin:
        # One subchannel per resolved address (e.g. every pod behind a headless
        # Service: dns:///bicameral-server.NS.svc.cluster.local:50051).
        options.append(("grpc.service_config", json.dumps({"loadBalancingConfig": [{"round_robin": {}}]})))
    return grpc.insecure_channel(target, options=options)


def rpc_error_text(err):
    code = err.code() if hasattr(err, "code") else None
    name = code.name if code is not None else "UNKNOWN"
    details = err.details() if hasattr(err, "details") else str(err)
    return "%s: %s" % (name, details)


def cmd_health(args):
    import grpc
    health_pb2, health_pb2_grpc, _, _ = load_stubs(args.stubs, need_mesher=False)
    with open_channel(args.server, args.round_robin) as channel:
        stub = health_pb2_grpc.HealthStub(channel)
        try:
            reply = stub.Check(health_pb2.HealthCheckRequest(service=args.service), timeout=args.timeout)
        except grpc.RpcError as err:
            print("health: %s" % rpc_error_text(err), file=sys.stderr)
            return 1
    status = health_pb2.HealthCheckResponse.ServingStatus.Name(reply.status)
    print(status)
    return 0 if reply.status == health_pb2.HealthCheckResponse.SERVING else 1


def _quality_dict(q, json_format):
    return json_format.MessageToDict(q, preserving_proto_field_name=True, including_default_value_fields=True)


def cmd_mesh(args):
    import grpc
    from google.protobuf import json_format
    _, _, pb, pb_grpc = load_stubs(args.stubs, need_mesher=True)
    surface = read_surface(args.input)

    element = {"tri": pb.ELEMENT_TYPE_TRIANGLE, "quad": pb.ELEMENT_TYPE_QUAD}[args.element]
    request = pb.MeshRequest(
        request_id=args.request_id,
        surface=pb.Surface(coordinates=surface.coordinates, triangles=surface.triangles,
                           face_ids=surface.face_ids, corner_nodes=surface.corner_nodes),
        sizing=pb.SizingRequest(global_size=args.global_size, element_type=element, beta=args.beta,
                                small_feature_tolerance=args.small_feature_tolerance),
        options=pb.MeshOptions(statistics_only=args.statistics_only))
    say = (lambda *a: None) if args.quiet else print
    say("%s: %d nodes, %d triangles, %d tagged faces" % (
        args.input, surface.node_count, surface.triangle_count, len(set(surface.face_ids))))

    mesh = AssembledMesh()
    accepted = summary = None
    faces = []
    pending = {}  # face id -> FaceData still waiting for chunks
    started = time.monotonic()
    with open_channel(args.server, args.round_robin) as channel:
        stub = pb_grpc.MesherStub(channel)
        call = stub.MeshSurface(request, timeout=args.timeout)
        try:
            for event in call:
                kind = event.WhichOneof("event")
                if kind == "accepted":
                    accepted = event.accepted
                    say("accepted %s: %d faces, %d edges, %d vertices" % (
                        accepted.job_id, accepted.face_count, accepted.edge_count, accepted.vertex_count))
                elif kind == "face":
                    f = pending.get(event.face.face_id)
                    if f is None:
                        f = pending[event.face.face_id] = FaceData(event.face)
                    f.add(event.face)
                    if not f.complete:
                        continue
                    del pending[f.face_id]
                    npe = 4 if f.element_type == pb.ELEMENT_TYPE_QUAD else 3
                    if not args.statistics_only:
                        mesh.add_face(f, npe)
                    q = f.quality
                    faces.append({"face_id": f.face_id, "elements": int(q.elements), "nodes": len(f.node_ids),
                                  "chunks": f.chunks, "inverted": int(q.inverted), "degenerate": int(q.degenerate),
                                  "mesh_seconds": f.mesh_seconds, "quality": _quality_dict(q, json_format)})
                    say("  face %d: %d elements, %d nodes%s, min angle %.2f, mean gamma %.3f, %.3f s" % (
                        f.face_id, q.elements, len(f.node_ids),
                        " (%d chunks)" % f.chunks if f.chunks > 1 else "", q.min_angle, q.mean_gamma,
                        f.mesh_seconds))
                elif kind == "summary":
                    summary = event.summary
        except grpc.RpcError as err:
            print("mesh: %s" % rpc_error_text(err), file=sys.stderr)
            return 1
        except KeyboardInterrupt:
            call.cancel()
            print("mesh: cancelled", file=sys.stderr)
            return 1
        except ValueError as err:
            call.cancel()
            print("mesh: malformed reply: %s" % err, file=sys.stderr)
            return 3
    wall = time.monotonic() - started
    if summary is None:
        print("mesh: the stream ended without a summary", file=sys.stderr)
        return 3

    q = summary.quality
    print("summary %s: %d faces, %d nodes, %d elements (%d triangles, %d quads) in %.3f s (call %.3f s)" % (
        summary.job_id, summary.faces, summary.nodes, summary.elements, q.triangles, q.quads,
        summary.wall_seconds, wall))
    print("quality: min angle %.2f (p1 %.2f, mean %.2f), max angle %.2f, gamma min %.3f mean %.3f, "
          "max aspect %.3f, conformity far field %.3f chamber %.3f, max neighbour size ratio %.3f, "
          "inverted %d, degenerate %d" % (
              q.min_angle, q.min_angle_p1, q.mean_min_angle, q.max_angle, q.min_gamma, q.mean_gamma,
              q.max_aspect_ratio, q.conformity_far_field, q.conformity_chamber, q.max_neighbor_size_ratio,
              q.inverted, q.degenerate))

    problems = []
    if pending:
        problems.append("faces %s ended before their last chunk" % sorted(pending))
    face_elements = sum(f["elements"] for f in faces)
    if face_elements != summary.elements:
        problems.append("the faces hold %d elements, the summary says %d" % (face_elements, summary.elements))
    if len(faces) != summary.faces:
        problems.append("%d faces streamed, the summary says %d" % (len(faces), summary.faces))
    if not args.statistics_only:
        print("assembled: %d unique nodes (from %d face-local nodes), %d elements" % (
            len(mesh.coordinates), mesh.face_local_nodes, mesh.element_count))
        if len(mesh.coordinates) != summary.nodes:
            problems.append("%d unique node ids assembled, the summary says %d nodes"
                            % (len(mesh.coordinates), summary.nodes))
        if mesh.element_count != summary.elements:
            problems.append("%d elements assembled, the summary says %d" % (mesh.element_count, summary.elements))
        if mesh.coordinate_mismatches:
            problems.append("%d shared node ids came back with different coordinates" % mesh.coordinate_mismatches)
        if args.obj:
            mesh.write_obj(args.obj)
            print("  wrote %s" % args.obj)
    if args.json:
        out = {
            "input": {"path": args.input, "nodes": surface.node_count, "triangles": surface.triangle_count},
            "accepted": json_format.MessageToDict(accepted, preserving_proto_field_name=True) if accepted else None,
            "faces": faces,
            "chunked_faces": sum(1 for f in faces if f["chunks"] > 1),
            "summary": {"job_id": summary.job_id, "faces": summary.faces, "nodes": int(summary.nodes),
                        "elements": int(summary.elements), "wall_seconds": summary.wall_seconds,
                        "quality": _quality_dict(q, json_format)},
            "assembled": None if args.statistics_only else {
                "nodes": len(mesh.coordinates), "elements": mesh.element_count,
                "face_local_nodes": mesh.face_local_nodes,
                "coordinate_mismatches": mesh.coordinate_mismatches},
            "problems": problems,
            "call_seconds": wall,
        }
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(out, f, indent=2, sort_keys=True)
        print("  wrote %s" % args.json)
    for p in problems:
        print("mesh: inconsistent result: %s" % p, file=sys.stderr)
    return 3 if problems else 0


def main(argv=None):
    parser = argparse.ArgumentParser(prog="bicameral_client.py", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)

    def common(p, timeout):
        p.add_argument("--server", required=True,
                       help="gRPC target: HOST:PORT, ipv4:ADDR:PORT or dns:///NAME:PORT")
        p.add_argument("--timeout", type=float, default=timeout, help="call deadline, seconds (default %(default)s)")
        p.add_argument("--round-robin", action="store_true",
                       help="load-balance over every resolved address (headless Service)")
        p.add_argument("--stubs", help="directory of the generated Python stubs")

    m = sub.add_parser("mesh", help="mesh a surface file")
    m.add_argument("input", help="surface: .msh (Gmsh 4.1 ASCII) or .stl")
    common(m, 600.0)
    m.add_argument("--global-size", type=float, required=True, help="global element size s_g")
    m.add_argument("--element", choices=("tri", "quad"), default="tri")
    m.add_argument("--beta", type=float, default=0.0, help="H-shock bound (0: the server's default)")
    m.add_argument("--small-feature-tolerance", type=float, default=0.0,
                   help="mesh faces narrower than this as one face with a neighbour (0: off)")
    m.add_argument("--statistics-only", action="store_true", help="ask for statistics only, no mesh arrays")
    m.add_argument("--request-id", default="", help="id for the server's logs")
    m.add_argument("--obj", help="write the assembled mesh as OBJ")
    m.add_argument("--json", help="write counts, per-face and summary quality as JSON")
    m.add_argument("--quiet", action="store_true", help="print only the summary")

    h = sub.add_parser("health", help="check grpc.health.v1 (exit 0 when SERVING)")
    common(h, 5.0)
    h.add_argument("--service", default="", help="service name ('' = the whole server)")

    args = parser.parse_args(argv)
    try:
        return cmd_mesh(args) if args.command == "mesh" else cmd_health(args)
    except InputError as err:
        print("%s: %s" % (args.command, err), file=sys.stderr)
        return 2
    except ImportError as err:
        print("%s: %s (run with /usr/bin/python3: python3-grpcio, python3-protobuf)" % (args.command, err),
              file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
