"""The files users hand on, read back by other programs (meshio, Gmsh 4.8,
CalculiX): dense numbering on every sample part, binary MSH both ways, a
solved .inp; and the CLI's promises about its files and its messages: no
file unless all are written, nothing on stderr but our own lines."""

import os
import pty
import re
import select
import shutil
import subprocess

import meshio
import numpy as np
import pytest

import bicameral as bc
from conftest import CLI, data, run

SAMPLES = [("plate", 8.0, "tri"), ("plate_hole", 6.0, "quad"), ("l_bracket", 5.0, "tri"),
           ("curved_plate", 6.0, "tri"), ("box", 4.0, "quad")]
FORMATS = ("msh", "vtk", "vtu", "obj", "inp", "bdf")


def gmsh_counts(path, workdir):
    """Gmsh 4.8 reads `path` and writes it back as ASCII MSH 4.1: (nodes, elements, its stderr)."""
    back = os.path.join(workdir, "gmsh_back.msh")
    res = subprocess.run(["gmsh", path, "-0", "-format", "msh41", "-o", back], capture_output=True, text=True,
                         timeout=60)
    assert res.returncode == 0, res.stdout + res.stderr
    with open(back) as f:
        text = f.read()
    nodes = re.search(r"\$Nodes\n(\d+) (\d+) (\d+) (\d+)\n", text)
    elements = re.search(r"\$Elements\n(\d+) (\d+) (\d+) (\d+)\n", text)
    return (int(nodes.group(2)), int(nodes.group(3)), int(nodes.group(4))), int(elements.group(2)), \
        res.stdout + res.stderr


@pytest.mark.parametrize("name,size,element", SAMPLES)
def test_every_output_reads_back_with_dense_numbers(name, size, element, workdir):
    out = os.path.join(workdir, "%s_%s" % (name, element))
    cmd = [CLI, "mesh", data(name + ".msh"), "--embedded", "--global-size", str(size), "--element", element,
           "-q", "--report", out + ".json"]
    for fmt in FORMATS:
        cmd += ["-o" if fmt == "msh" else "--" + fmt, "%s.%s" % (out, fmt)]
    assert run(cmd).returncode == 0
    assert run([CLI, "mesh", data(name + ".msh"), "--embedded", "--global-size", str(size), "--element", element,
                "-q", "-o", out + "_binary.msh", "--binary"]).returncode == 0
    import json
    with open(out + ".json") as f:
        summary = json.load(f)["summary"]
    nodes, elements = int(summary["nodes"]), int(summary["elements"])
    cell_type = "quad" if element == "quad" else "triangle"
    for fmt in FORMATS + ("binary.msh",):
        path = out + ("_binary.msh" if fmt == "binary.msh" else "." + fmt)
        m = meshio.read(path, file_format="abaqus" if fmt == "inp" else None)
        assert len(m.points) == nodes, path
        assert sum(len(c.data) for c in m.cells) == elements, path
        assert all(c.type == cell_type for c in m.cells), path
        cells = np.concatenate([c.data for c in m.cells])
        assert cells.min() == 0 and cells.max() == nodes - 1, path  # every node used, numbered densely
    # Gmsh reads the MSH files (ASCII, binary), the VTK and the BDF (one entity per PSHELL).
    for path in (out + ".msh", out + "_binary.msh", out + ".vtk", out + ".bdf"):
        (count, lo, hi), gmsh_elements, said = gmsh_counts(path, workdir)
        assert (count, lo, hi) == (nodes, 1, nodes) and gmsh_elements == elements, path
        assert "Error" not in said, said
    vtu = meshio.read(out + ".vtu")
    assert set(vtu.cell_data) >= {"face_id", "zone", "min_angle"}
    assert np.concatenate(vtu.cell_data["min_angle"]).min() == pytest.approx(summary["quality"]["min_angle"])


def test_gmsh_binary_msh_reads_as_its_ascii_twin(workdir):
    binary = os.path.join(workdir, "l_bracket_gmsh_binary.msh")
    assert subprocess.run(["gmsh", data("l_bracket.msh"), "-0", "-bin", "-format", "msh41", "-o", binary],
                          capture_output=True, timeout=60).returncode == 0
    outs = []
    for source in (data("l_bracket.msh"), binary):
        target = os.path.join(workdir, "from_%s" % os.path.basename(source))
        assert run([CLI, "mesh", source, "--embedded", "--global-size", "5", "-q", "-o", target]).returncode == 0
        with open(target, "rb") as f:
            outs.append(f.read())
    assert outs[0] == outs[1]


def test_calculix_solves_a_shell_job_on_our_inp(workdir):
    if shutil.which("ccx") is None:
        pytest.fail("ccx not found (Debian: calculix-ccx, in scripts/install-deps.sh)")
    job = os.path.join(workdir, "ccx")
    os.makedirs(job, exist_ok=True)
    assert run([CLI, "mesh", data("plate.msh"), "--embedded", "--global-size", "10", "-q",
                "--local", "face@50,50,0:size=2,radius=12", "--inp", os.path.join(job, "plate.inp")]).returncode == 0
    with open(os.path.join(job, "job.inp"), "w") as f:
        f.write("*INCLUDE, INPUT=plate.inp\n*MATERIAL, NAME=STEEL\n*ELASTIC\n210000., 0.3\n"
                "*SHELL SECTION, ELSET=EALL, MATERIAL=STEEL\n1.\n*BOUNDARY\nFACE1_BOUNDARY, 1, 6, 0.\n"
                "*STEP\n*STATIC\n*DLOAD\nEALL, P, 0.01\n*NODE FILE, OUTPUT=2D\nU\n*END STEP\n")
    res = run(["ccx", "job"], cwd=job, timeout=120)
    assert res.returncode == 0 and "Job finished" in res.stdout
    assert "*ERROR" not in res.stdout + res.stderr
    with open(os.path.join(job, "plate.inp")) as f:
        inp = f.read()
    assert "ELSET=CHAMBER" in inp and "ELSET=RESIDUAL" in inp
    # Displacements (the .frd's DISP block): zero on the clamped boundary, the most at the centre.
    disp = {}
    with open(os.path.join(job, "job.frd")) as f:
        block = False
        for line in f:
            if line.startswith(" -4  DISP"):
                block = True
            elif block and line.startswith(" -3"):
                break
            elif block and line.startswith(" -1"):
                node = int(line[3:13])
                disp[node] = [float(line[13 + 12 * i:25 + 12 * i]) for i in range(3)]
    mesh = meshio.read(os.path.join(job, "plate.inp"), file_format="abaqus")
    assert sorted(disp) == list(range(1, len(mesh.points) + 1))  # OUTPUT=2D: on our nodes
    w = np.array([abs(disp[n + 1][2]) for n in range(len(mesh.points))])
    centre = np.argmin(np.linalg.norm(mesh.points[:, :2] - 50, axis=1))
    assert w.max() > 0 and w[centre] == pytest.approx(w.max(), rel=0.05)
    boundary = np.flatnonzero((mesh.points[:, :2] < 1e-9).any(axis=1) | (mesh.points[:, :2] > 100 - 1e-9).any(axis=1))
    assert np.all(w[boundary] == 0)


def listing(directory):
    return sorted(os.listdir(directory))


def test_a_failed_write_leaves_no_file(workdir):
    d = os.path.join(workdir, "failed_writes")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    with open(os.path.join(d, "plain"), "w") as f:
        f.write("a file where a directory is expected\n")
    base = [CLI, "mesh", data("plate.msh"), "--embedded", "--global-size", "8", "-o", os.path.join(d, "o.msh")]
    # A full disk (/dev/full): the mesh is made, the write fails, o.msh never appears.
    res = run(base + ["--vtk", "/dev/full", "--vtu", os.path.join(d, "o.vtu")])
    assert res.returncode == 1 and "No space left on device" in res.stderr
    assert listing(d) == ["plain"]
    res = run(base[:-1] + ["/dev/full", "--vtk", os.path.join(d, "o.vtk")])
    assert res.returncode == 1 and listing(d) == ["plain"]
    # A path that cannot be created: refused before meshing (exit 2).
    for bad in (os.path.join(d, "missing", "r.json"), os.path.join(d, "plain", "r.json")):
        res = run(base + ["--report", bad])
        assert res.returncode == 2 and bad in res.stderr
        assert listing(d) == ["plain"]
    # Two outputs naming one file.
    res = run(base + ["--inp", os.path.join(d, "o.msh")])
    assert res.returncode == 2 and listing(d) == ["plain"]
    assert run(base + ["--bdf", os.path.join(d, "o.bdf")]).returncode == 0
    assert listing(d) == ["o.bdf", "o.msh", "plain"]


def nonmanifold_stl(path):
    facets = [((0, 0, 0), (10, 0, 0), (5, 10, 0)), ((10, 0, 0), (0, 0, 0), (5, -10, 0)),
              ((0, 0, 0), (10, 0, 0), (5, 0, 10))]  # three triangles on one edge: OpenMesh's "complex edge"
    with open(path, "w") as f:
        f.write("solid t\n")
        for tri in facets:
            f.write("facet normal 0 0 1\nouter loop\n" + "".join("vertex %g %g %g\n" % v for v in tri)
                    + "endloop\nendfacet\n")
        f.write("endsolid t\n")


def test_stderr_has_only_our_lines_and_quiet_and_verbose_do_what_they_say(workdir):
    stl = os.path.join(workdir, "three_on_an_edge.stl")
    nonmanifold_stl(stl)
    res = run([CLI, "mesh", stl, "--embedded", "--global-size", "2", "-o", os.path.join(workdir, "t.msh")])
    assert res.returncode == 0 and res.stderr == ""
    assert "complex edge" not in res.stdout
    quiet = run([CLI, "mesh", data("box.msh"), "--embedded", "--global-size", "4", "-q"])
    assert quiet.returncode == 0 and quiet.stdout == "" and quiet.stderr == ""
    verbose = run([CLI, "mesh", data("box.msh"), "--embedded", "--global-size", "4", "--verbose"])
    assert verbose.returncode == 0 and len(re.findall(r"^  face \d+: \d+ triangles", verbose.stdout, re.M)) == 6
    bad = run([CLI, "mesh", data("box.msh"), "--embedded", "--global-size", "-1"])
    assert bad.returncode == 1 and bad.stderr.startswith("bicameral: INVALID_ARGUMENT: sizing.global_size")


def test_progress_bar_only_on_a_terminal(workdir):
    # About 0.5 s of meshing on one thread: the embedded run polls its
    # progress every 200 ms, and 64k triangles on an idle machine were done
    # before the first poll.
    cmd = [CLI, "mesh", data("plate.msh"), "--embedded", "--threads", "1", "--global-size", "0.4", "-o",
           os.path.join(workdir, "p.msh")]
    piped = run(cmd)
    assert piped.returncode == 0 and piped.stderr == ""
    master, slave = pty.openpty()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=slave, text=True)
    os.close(slave)
    seen = b""
    while True:
        ready, _, _ = select.select([master], [], [], 30)
        if not ready:
            break
        try:
            chunk = os.read(master, 4096)
        except OSError:  # the child closed the terminal
            break
        if not chunk:
            break
        seen += chunk
    out, _ = proc.communicate(timeout=60)
    os.close(master)
    assert proc.returncode == 0 and "1 faces" in out
    frames = re.findall(rb"\r\[[# ]{30}\] +(\d+)%  (\d)/1 faces", seen)
    assert frames and frames[-1] == (b"100", b"1")
    assert any(int(p) < 100 and done == b"0" for p, done in frames), "progress moved within the face"


def test_package_writes_equal_the_clis(server, workdir):
    """The package's writers against the CLI's, byte for byte: triangles with a chamber, quads."""
    cases = [("box.msh", "tri", 4.0, "face@5,5,0:size=1,radius=3", bc.FacePoint((5, 5, 0), size=1, radius=3)),
             ("plate_hole.msh", "quad", 6.0, "vertex@120,0,0:size=1,radius=6", bc.Vertex((120, 0, 0), size=1, radius=6))]
    for name, element, size, spec, control in cases:
        with bc.Client(server.target) as client:
            mesh = client.mesh(bc.Surface.from_file(data(name)), global_size=size, element=element,
                               controls=[control])
        stem = os.path.join(workdir, "cmp_" + os.path.splitext(name)[0])
        cmd = [CLI, "mesh", data(name), "--server", server.target, "--global-size", str(size), "--element", element,
               "--local", spec, "-q"]
        for fmt in FORMATS:
            cmd += ["-o" if fmt == "msh" else "--" + fmt, "%s_cli.%s" % (stem, fmt)]
            mesh.write("%s_py.%s" % (stem, fmt))
        assert run(cmd).returncode == 0
        assert run(cmd[:-len(FORMATS) * 2] + ["-o", stem + "_cli_binary.msh", "--binary"]).returncode == 0
        mesh.write(stem + "_py_binary.msh", binary=True)
        for suffix in ["." + f for f in FORMATS] + ["_binary.msh"]:
            with open(stem + "_cli" + suffix, "rb") as a, open(stem + "_py" + suffix, "rb") as b:
                assert a.read() == b.read(), name + suffix
        m = mesh.to_meshio()
        assert len(m.points) == len(mesh.points) and len(m.cells[0].data) == mesh.element_count
        assert set(m.cell_data) == {"face_id", "zone"}
