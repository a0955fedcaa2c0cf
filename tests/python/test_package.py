"""The `bicameral` package against real servers: arrays, controls, typed
errors, callbacks, cancellation, TLS and token, and fan-out."""

import _thread
import os
import threading
import time

import numpy as np
import pytest

import bicameral as bc
from conftest import data


def box(server, **kw):
    with bc.Client(server.target) as client:
        return client.mesh(bc.Surface.from_file(data("box.msh")), global_size=4.0, **kw)


def test_mesh_of_a_file_is_numpy_arrays_that_add_up_to_the_summary(server):
    mesh = box(server)
    s = mesh.summary
    assert s["faces"] == 6 and sorted(f.face_id for f in mesh.faces) == [1, 2, 3, 4, 5, 6]
    assert mesh.points.shape == (s["nodes"], 3) and mesh.points.dtype == np.float64
    assert mesh.cells.shape == (s["elements"], 3) and mesh.cell_type == "triangle"
    assert mesh.cells.min() == 0 and mesh.cells.max() == len(mesh.points) - 1
    assert len(np.unique(mesh.node_ids)) == len(mesh.points)  # shared edge nodes once
    assert mesh.face_local_nodes > len(mesh.points) and mesh.coordinate_mismatches == 0
    assert set(np.unique(mesh.face_ids)) == {1, 2, 3, 4, 5, 6}
    assert mesh.zones.shape == (s["elements"],) and not mesh.zones.any()
    q = mesh.quality
    assert q.summary["elements"] == s["elements"] and q.summary["inverted"] == 0 and q.summary["min_angle"] > 30
    assert sum(fq["elements"] for fq in q.faces.values()) == s["elements"]
    # Faces over the server's 4 KiB chunks came in several events, joined here.
    assert any(f.chunks > 1 for f in mesh.faces)
    # Every triangle is counter-clockwise seen from outside the box (centre at 10, 10, 10).
    a, b, c = (mesh.points[mesh.cells[:, i]] for i in range(3))
    outward = np.einsum("ij,ij->i", np.cross(b - a, c - a), (a + b + c) / 3 - 10.0)
    assert (outward > 0).all()


def test_numpy_surface_with_a_vertex_control_refines_the_corner(server):
    points = np.array([[0, 0, 0], [100, 0, 0], [100, 100, 0], [0, 100, 0]], dtype=float)
    surface = bc.Surface(points, [[0, 1, 2], [0, 2, 3]], face_ids=[1, 1])
    with bc.Client(server.target) as client:
        plain = client.mesh(surface, global_size=8.0)
        refined = client.mesh(surface, global_size=8.0, controls=[bc.Vertex((100, 0, 0), size=0.5, radius=5)])
    area = lambda m: 0.5 * np.abs(np.cross(m.points[m.cells[:, 1]] - m.points[m.cells[:, 0]],  # noqa: E731
                                           m.points[m.cells[:, 2]] - m.points[m.cells[:, 0]])[:, 2]).sum()
    assert area(plain) == pytest.approx(1e4) and area(refined) == pytest.approx(1e4)
    assert refined.element_count > plain.element_count + 200
    near = np.linalg.norm(refined.points - [100, 0, 0], axis=1) < 4
    edges = refined.cells[np.isin(refined.cells, np.flatnonzero(near)).all(axis=1)]
    lengths = np.linalg.norm(refined.points[edges[:, 0]] - refined.points[edges[:, 1]], axis=1)
    assert 0.35 < np.median(lengths) < 0.7  # s_l = 0.5 inside R
    assert refined.zones.sum() > 0


def test_quads_with_a_face_point_chamber(server):
    with bc.Client(server.target) as client:
        mesh = client.mesh(bc.Surface.from_file(data("plate.msh")), global_size=8.0, element="quad",
                           controls=[bc.FacePoint((50, 50, 0), size=1.0, radius=6.0)])
    assert mesh.cell_type == "quad" and mesh.cells.shape[1] == 4
    assert mesh.quality.summary["quads"] == mesh.element_count and mesh.quality.summary["triangles"] == 0
    assert 0 < mesh.zones.sum() < mesh.element_count
    assert mesh.quality.summary["min_scaled_jacobian"] > 0.3


def test_transition_rows_widen_a_quad_box_and_are_refused_at_a_quad_edge(server):
    surface = bc.Surface.from_file(data("plate.msh"))
    with bc.Client(server.target) as client:
        box = lambda rows: client.mesh(surface, global_size=8.0, element="quad",  # noqa: E731
                                       controls=[bc.FacePoint((50, 50, 0), size=0.5, radius=5.0,
                                                              transition_layers=rows)])
        assert [int(box(rows).zones.sum()) for rows in (0, 1)] == [400, 576]  # 20 x 20 quads, then 24 x 24
        with pytest.raises(bc.Unimplemented) as e:
            client.mesh(surface, global_size=8.0, element="quad",
                        controls=[bc.EdgePoint((50, 0, 0), size=0.5, radius=5.0, transition_layers=1)])
        assert e.value.field == "sizing.local_controls[0].transition_layers"


def test_errors_are_typed_and_name_the_field(server):
    surface = bc.Surface.from_file(data("plate.msh"))
    with bc.Client(server.target) as client:
        with pytest.raises(bc.InvalidArgument) as e:
            client.mesh(surface, global_size=-1)
        assert e.value.code == "INVALID_ARGUMENT" and e.value.field == "sizing.global_size"
        with pytest.raises(bc.InvalidArgument) as e:
            client.mesh(surface, controls=[bc.FacePoint((50, 50, 0), size=1, radius=-1)])
        assert e.value.field == "sizing.local_controls[0].radius"
        with pytest.raises(bc.InvalidArgument) as e:
            client.mesh(bc.Surface.from_bytes(b"$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", "msh"))
        assert e.value.field == "surface.file"
        with pytest.raises(TypeError, match="no_such_field"):
            client.mesh(surface, no_such_field=3)
        with pytest.raises(ValueError, match="element"):
            client.mesh(surface, element="hex")
        with pytest.raises(ValueError, match="shape"):
            client.mesh(surface, controls=[bc.FacePoint((50, 50, 0), size=1, radius=5, shape="hexagon")])
    with pytest.raises(ValueError, match="unknown surface format"):
        bc.Surface.from_file(data("README.md"))
    with bc.Client("127.0.0.1:1", timeout=2) as nobody:
        with pytest.raises(bc.Unavailable):
            nobody.mesh(surface)


def test_faces_and_progress_stream_to_callbacks(server):
    faces, progress = [], []
    mesh = box(server, on_face=faces.append, on_progress=progress.append)
    assert sorted(f.face_id for f in faces) == [f.face_id for f in mesh.faces]
    assert progress and progress[-1].faces_done == 6 and progress[-1].fraction == 1.0
    fractions = [p.fraction for p in progress]
    assert fractions == sorted(fractions) and all(0 <= f <= 1 for f in fractions)


def test_keyboard_interrupt_cancels_the_call_on_the_server(server):
    surface = bc.Surface.from_file(data("plate.msh"))
    with bc.Client(server.target) as client:
        before = client.stats()["calls_cancelled"]
        seen = threading.Event()
        timer = threading.Timer(0.3, _thread.interrupt_main)
        started = time.monotonic()
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            client.mesh(surface, global_size=0.25, on_progress=lambda p: seen.set())  # about 5 s of work
        timer.cancel()
        assert time.monotonic() - started < 2.5
        deadline = time.monotonic() + 5
        while time.monotonic() < deadline:
            stats = client.stats()
            if stats["calls_cancelled"] > before and stats["active_calls"] == 0 and stats["running_faces"] == 0:
                break
            time.sleep(0.05)
        assert stats["calls_cancelled"] == before + 1 and stats["active_calls"] == 0
        assert stats["running_faces"] == 0, "the face job stopped too"


def test_tls_and_token(secure_server):
    server, ca, token = secure_server
    surface = bc.Surface.from_file(data("plate.msh"))
    with bc.Client("localhost:%d" % server.port, tls=ca) as anonymous:
        with pytest.raises(bc.Unauthenticated):
            anonymous.mesh(surface)
    with bc.Client("localhost:%d" % server.port, tls=bc.TLS(ca=ca), token="wrong") as wrong:
        with pytest.raises(bc.Unauthenticated):
            wrong.mesh(surface)
    with bc.Client("localhost:%d" % server.port, tls=ca, token=token) as client:
        assert client.mesh(surface, global_size=10.0).element_count > 100
    with bc.Client(server.target, token=token, timeout=5) as plaintext:  # a TLS port does not talk plaintext
        with pytest.raises(bc.Unavailable):
            plaintext.mesh(surface)


def test_fan_out_gives_the_single_servers_mesh_byte_for_byte(server, second_server, workdir):
    surface = bc.Surface.from_file(data("box.msh"))
    request = dict(global_size=3.0, controls=[bc.FacePoint((5, 5, 0), size=0.8, radius=3)])
    with bc.Client(server.target) as one:
        single = one.mesh(surface, **request)
    progress = []
    with bc.Client([server.target, second_server.target]) as two:
        spread = two.mesh(surface, on_progress=progress.append, **request)
    assert progress[-1].fraction == 1.0 and progress[-1].faces_done == 6
    for ext in (".msh", ".vtu", ".inp", ".bdf"):
        a, b = os.path.join(workdir, "single" + ext), os.path.join(workdir, "spread" + ext)
        single.write(a)
        spread.write(b)
        with open(a, "rb") as fa, open(b, "rb") as fb:
            assert fa.read() == fb.read(), ext
    s, f = single.quality.summary, spread.quality.summary
    for key in ("elements", "triangles", "inverted", "chamber_elements", "min_angle", "max_angle", "mean_min_angle",
                "min_gamma", "mean_gamma", "max_aspect_ratio", "min_angle_histogram", "gamma_histogram"):
        assert f[key] == s[key], key
    assert spread.summary["nodes"] == single.summary["nodes"] == len(spread.points)
    assert f["min_angle_p1"] is None and f["conformity_far_field"] is None
    with bc.Client([server.target, second_server.target]) as two:
        counts = two.mesh(surface, statistics_only=True, **request)
    assert counts.element_count == 0 and counts.summary["nodes"] == single.summary["nodes"]
    assert counts.quality.summary["elements"] == single.summary["elements"]


def test_example_script_runs(server, workdir):
    from conftest import EXAMPLES, run
    import sys
    res = run([sys.executable, os.path.join(EXAMPLES, "mesh_a_plate.py"), "--server", server.target,
               "--data", data(""), "--out", workdir], timeout=120)
    assert res.returncode == 0
    assert os.path.getsize(os.path.join(workdir, "plate_corner.inp")) > 1000
