"""`python -m bicameral`, the package's command line (what client/python/
bicameral_client.py was): health, mesh with its checks, exit codes."""

import json
import os
import sys

from conftest import data, run

PY = [sys.executable, "-m", "bicameral"]


def obj_counts(path):
    v = f = 0
    with open(path) as fh:
        for line in fh:
            v += line.startswith("v ")
            f += line.startswith("f ")
    return v, f


def test_health(server):
    res = run(PY + ["health", "--server", server.target])
    assert res.returncode == 0 and res.stdout.strip() == "SERVING"
    res = run(PY + ["health", "--server", "ipv4:" + server.target, "--round-robin"])
    assert res.returncode == 0 and res.stdout.strip() == "SERVING"


def test_mesh_msh_adds_up(server, workdir):
    out_json, out_obj, out_inp = (os.path.join(workdir, "box_py." + e) for e in ("json", "obj", "inp"))
    res = run(PY + ["mesh", data("box.msh"), "--server", server.target, "--global-size", "4", "--obj", out_obj,
                    "-o", out_inp, "--json", out_json])
    assert res.returncode == 0
    with open(out_json) as fh:
        r = json.load(fh)
    s = r["summary"]
    assert s["faces"] == 6 and sorted(f["face_id"] for f in r["faces"]) == [1, 2, 3, 4, 5, 6]
    assert s["elements"] == sum(f["elements"] for f in r["faces"])
    assert r["assembled"]["nodes"] == s["nodes"] < r["assembled"]["face_local_nodes"]
    assert r["problems"] == [] and r["chunked_faces"] > 0
    assert obj_counts(out_obj) == (s["nodes"], s["elements"])
    assert os.path.getsize(out_inp) > 1000


def test_mesh_stl_finds_faces_by_feature_angle(server, workdir):
    out_json = os.path.join(workdir, "box_stl_py.json")
    res = run(PY + ["mesh", data("box.stl"), "--server", server.target, "--global-size", "5", "--json", out_json,
                    "--quiet"])
    assert res.returncode == 0
    with open(out_json) as fh:
        r = json.load(fh)
    assert r["summary"]["faces"] == 6 and r["assembled"]["nodes"] == r["summary"]["nodes"]


def test_exit_codes(server):
    res = run(PY + ["mesh", data("box.msh"), "--server", server.target, "--global-size", "-1", "--quiet"])
    assert res.returncode == 1 and "INVALID_ARGUMENT" in res.stderr and "sizing.global_size" in res.stderr
    assert run(PY + ["mesh", data("README.md"), "--server", server.target, "--global-size", "4"]).returncode == 2


def test_small_feature_tolerance_reaches_the_server(server, workdir):
    out_json = os.path.join(workdir, "narrow_py.json")
    res = run(PY + ["mesh", data("cad/narrow_faces.msh"), "--server", server.target, "--global-size", "4",
                    "--small-feature-tolerance", "0.5", "--json", out_json, "--quiet"])
    assert res.returncode == 0, res.stderr
    with open(out_json) as fh:
        r = json.load(fh)
    assert sorted(f["face_id"] for f in r["faces"]) == [1, 2, 3, 4, 5]  # the merged 0.3 strip keeps its id
    assert r["problems"] == []
    res = run(PY + ["mesh", data("box.msh"), "--server", server.target, "--global-size", "4",
                    "--small-feature-tolerance", "-1", "--quiet"])
    assert res.returncode == 1 and "sizing.small_feature_tolerance" in res.stderr
