#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_request: serialized bicameral.v1.MeshRequest
messages built from the sample parts (tests/data), among them issue 25's
requests (plate_hole with one flipped bit: the needle, and the arm variant).

Usage: /usr/bin/python3 tests/fuzz/make_request_corpus.py [OUT_DIR]
(default tests/fuzz/corpus/request; needs protoc and python3-protobuf).
"""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "tests", "data")


def load_proto():
    gen = tempfile.mkdtemp(prefix="bicameral_pb_")
    subprocess.run(["protoc", "--python_out=" + gen, "-I", os.path.join(ROOT, "proto"),
                    os.path.join(ROOT, "proto", "bicameral", "v1", "mesher.proto")], check=True)
    sys.path.insert(0, gen)
    from bicameral.v1 import mesher_pb2  # noqa: E402
    return mesher_pb2


def read_msh(path):
    """Nodes and tagged triangles of an MSH 4.1 ASCII file (as the samples are)."""
    lines = open(path).read().split("\n")
    nodes, index, triangles, faces = [], {}, [], []
    i = lines.index("$Nodes") + 1
    blocks = int(lines[i].split()[0])
    i += 1
    for _ in range(blocks):
        count = int(lines[i].split()[3])
        tags = [int(t) for t in lines[i + 1:i + 1 + count]]
        for k, tag in enumerate(tags):
            index[tag] = len(nodes)
            nodes.append([float(v) for v in lines[i + 1 + count + k].split()])
        i += 1 + 2 * count
    i = lines.index("$Elements") + 1
    blocks = int(lines[i].split()[0])
    i += 1
    for _ in range(blocks):
        _, entity, kind, count = (int(v) for v in lines[i].split())
        for k in range(count):
            row = [int(v) for v in lines[i + 1 + k].split()]
            if kind == 2:
                triangles.append([index[t] for t in row[1:4]])
                faces.append(entity)
        i += 1 + count
    return nodes, triangles, faces


def request(pb, name, size, element=None, move=()):
    nodes, triangles, faces = read_msh(os.path.join(DATA, name))
    for old, new in move:
        for p in nodes:
            if p == list(old):
                p[:] = list(new)
    r = pb.MeshRequest()
    for p in nodes:
        r.surface.coordinates.extend(p)
    for t in triangles:
        r.surface.triangles.extend(t)
    r.surface.face_ids.extend(faces)
    r.sizing.global_size = size
    r.sizing.element_type = element or pb.ELEMENT_TYPE_TRIANGLE
    return r


def main():
    pb = load_proto()
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "tests", "fuzz", "corpus", "request")
    os.makedirs(out, exist_ok=True)
    seeds = {}
    seeds["plate_s8"] = request(pb, "plate.msh", 8)
    # Issue 25: the node (120, 72, 0) at x = 7,864,320 (0x405E... -> 0x415E...).
    seeds["plate_hole_flipped_bit"] = request(pb, "plate_hole.msh", 8, move=[((120, 72, 0), (7864320, 72, 0))])
    seeds["plate_hole_flipped_arm"] = request(pb, "plate_hole.msh", 8, move=[((120, 72, 0), (7864320, 72, 0)),
                                                                             ((120, 76, 0), (7864320, 76, 0))])
    r = request(pb, "l_bracket.msh", 5)
    c = r.sizing.local_controls.add()
    c.kind, c.location.x, c.local_size, c.radius = pb.SOURCE_KIND_EDGE_POINT, 40, 0.5, 4
    r.options.include_edge_discretization = True
    seeds["l_bracket_edge_control"] = r
    r = request(pb, "plate.msh", 8, element=pb.ELEMENT_TYPE_QUAD)
    c = r.sizing.local_controls.add()
    c.kind, c.location.x, c.location.y, c.local_size, c.radius = pb.SOURCE_KIND_FACE_POINT, 50, 50, 0.5, 10
    c.layers.function, c.layers.count = pb.LAYER_FUNCTION_FIBONACCI, 6
    seeds["plate_fibonacci_quads"] = r
    r = request(pb, "plate.msh", 8)
    c = r.sizing.local_controls.add()
    c.kind, c.location.x, c.local_size, c.radius = pb.SOURCE_KIND_FACE_VERTEX, 100, 0.5, 5
    seeds["plate_fig19_corner"] = r
    r = pb.MeshRequest()
    r.surface.file.data = open(os.path.join(DATA, "box.msh"), "rb").read()
    r.surface.file.format = "msh"
    r.sizing.global_size = 4
    r.sizing.element_type = pb.ELEMENT_TYPE_TRIANGLE
    seeds["box_as_file"] = r
    seeds["curved_plate_s6"] = request(pb, "curved_plate.msh", 6)
    for name, message in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(message.SerializeToString())
        print(name, len(message.SerializeToString()), "bytes")


if __name__ == "__main__":
    main()
