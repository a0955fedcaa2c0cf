#!/usr/bin/python3
"""Scaling figures of our mesher (issue 7, item 3).

    /usr/bin/python3 tests/bench/scaling.py [--runs 3] [--sizes 16,8,4,2] [--out DIR]

Needs build/release with bicameral, bicameral-server and bicameral_bench_measure.

1. Size sweep: the large case (plate 1000 x 1000, 20 interior points s_l 0.25,
   R 6) at s_g 16, 8, 4, 2, embedded, one thread. Per size: elements, core
   wall time (report summary.wall_seconds, median of --runs), process wall,
   peak resident memory of the CLI process (/usr/bin/time, max over the runs;
   the run writes the MSH, so the whole mesh is held once more for writing),
   bytes per element (total, and marginal: the slope between sizes, which
   removes the process's fixed base), and the least-squares exponent of
   time against elements.
2. Per-face parallel speed-up, --threads 1 vs 2: box at s_g 0.5 (6 faces) and
   an assembly of 64 separate 100 x 100 plates built here (one MSH 4.1 file,
   64 faces) at s_g 2.
3. gRPC end to end vs embedded, same case (large, s_g 4), same thread count:
   the CLI's process wall time (reading the input, meshing, receiving, writing
   the MSH) both ways; the server is started on 127.0.0.1:0 here and stopped
   at the end.
4. Fan-out over local replicas (issue 9): the 64-plate assembly at s_g 2
   through one server (a plain call), through the same server as face jobs
   (--fan-out 3: the cost of the face jobs alone) and spread over three
   servers on loopback; every server --threads 2. Median CLI process wall
   time; the fanned-out MSH must equal the single server's byte for byte.
5. One face on every core (issue 22): the large case (one face, s_g 4) at
   --threads 1 and 2, whole CLI process wall (median of --runs), writing the
   MSH; both files must be the same byte for byte.
6. Ten million elements (issue 22): a 4000 x 4000 plate with 100 interior
   points (10 x 10 grid, s_l 0.25, R 6). Size sweep --huge-sizes (default
   16,8,4,2: 1.6e5 ... 1.06e7 elements), embedded, one thread,
   --statistics-only: elements, core and process time, peak memory, B/element
   and the fitted time exponent. Then at the smallest size, --threads 2: the
   outputs (--statistics-only, binary MSH, ASCII MSH: process wall, peak
   memory, file size) and gRPC end to end vs embedded, both writing the binary
   MSH, median of --huge-runs (the server --threads 2; its peak memory is its
   VmHWM). The ASCII and binary files are deleted after they were measured.
"""
import argparse
import math
import os
import select
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402


def timed_cli(cmd, timeout, with_cpu=False):
    """Runs the CLI under /usr/bin/time; returns (process wall s, peak RSS bytes[, CPU s])."""
    p, wall, cpu = bc.run(["/usr/bin/time", "-f", "BENCH_TIME %M %e"] + cmd, timeout)
    if p.returncode != 0:
        if "UNIMPLEMENTED" in p.stderr:
            raise bc.Unimplemented(p.stderr.strip().splitlines()[-1])
        raise bc.Failed(p.stderr.strip()[-400:])
    for line in p.stderr.splitlines():
        if line.startswith("BENCH_TIME "):
            _, rss_kb, _ = line.split()
            return (wall, int(rss_kb) * 1024, cpu) if with_cpu else (wall, int(rss_kb) * 1024)
    raise bc.Failed("no /usr/bin/time output")


def mesh_cmd(input_path, sizing, out_dir, tag, threads, server=None, keep=True):
    report = os.path.join(out_dir, tag + ".report.json")
    cmd = [bc.CLI, "mesh", input_path] + (["--server", server] if server else ["--embedded"]) + sizing
    cmd += ["--threads", str(threads)] if not server else []
    cmd += ["--report", report] + (["-o", os.path.join(out_dir, tag + ".msh")] if keep else ["--statistics-only"])
    return cmd, report


def read_report(path):
    import json
    with open(path) as f:
        return json.load(f)


def fit_exponent(xs, ys):
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    sxx = sum((a - mx) ** 2 for a in lx)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sxx if sxx > 0 else float("nan")


def size_sweep(args, big):
    print("1. size sweep: plate 1000 x 1000, 20 interior points s_l 0.25 R 6, embedded, --threads 1, "
          "median of %d runs" % args.runs)
    head = "%6s %10s %9s %9s %10s %10s %9s %9s" % ("s_g", "elements", "core s", "proc s", "el/s", "peak MB",
                                                  "B/elem", "us/elem")
    print(head)
    rows = []
    for sg in [float(s) for s in args.sizes.split(",")]:
        sizing = bc.sizing_args(sg, bc.large_case_locals())
        cores, procs, peaks = [], [], []
        elements = 0
        for _ in range(args.runs):
            cmd, report = mesh_cmd(big, sizing, args.out, "scale_sg%g" % sg, 1)
            wall, rss = timed_cli(cmd, 3600)
            rep = read_report(report)
            elements = int(rep["summary"]["elements"])
            cores.append(rep["summary"]["wall_seconds"])
            procs.append(wall)
            peaks.append(rss)
        core, proc, peak = bc.median(cores), bc.median(procs), max(peaks)
        rows.append((sg, elements, core, proc, peak))
        print("%6g %10d %9.3f %9.3f %10.0f %10.1f %9.0f %9.3f" % (
            sg, elements, core, proc, elements / core, peak / 2**20, peak / elements, 1e6 * core / elements),
            flush=True)
    ex_core = fit_exponent([r[1] for r in rows], [r[2] for r in rows])
    ex_proc = fit_exponent([r[1] for r in rows], [r[3] for r in rows])
    print("fitted exponent of time vs elements (least squares on log-log, %d sizes): core %.3f, process %.3f "
          "(issue-7 target <= 1.1)" % (len(rows), ex_core, ex_proc))
    if len(rows) >= 2:
        a, b = min(rows, key=lambda r: r[1]), max(rows, key=lambda r: r[1])
        print("marginal peak memory between %d and %d elements: %.0f B/element (issue-7 target <= 300 B/triangle)"
              % (a[1], b[1], (b[4] - a[4]) / (b[1] - a[1])))
    return rows


def lpt_makespan(times, workers):
    """Longest-processing-time-first schedule of the face jobs on `workers`."""
    load = [0.0] * workers
    for t in sorted(times, reverse=True):
        load[load.index(min(load))] += t
    return max(load)


def speedup(args, assembly):
    print("\n2. per-face parallel speed-up, embedded, --threads 1 vs 2 (median of %d runs, core wall time)"
          % args.runs)
    print("%-24s %6s %10s %9s %9s %8s %7s %7s %9s" % ("part", "faces", "elements", "1 thr s", "2 thr s", "speedup",
                                                   "cpu% 1", "cpu% 2", "bound 2"))
    for name, path, sg in [("box s_g 0.5", os.path.join(bc.DATA, "box.msh"), 0.5),
                           ("64-plate assembly s_g 2", assembly, 2.0)]:
        sizing = bc.sizing_args(sg, [])
        times, util, bounds = {}, {}, []
        faces = elements = 0
        for threads in [1, 2]:
            t, u = [], []
            for _ in range(args.runs):
                cmd, report = mesh_cmd(path, sizing, args.out, "speedup", threads, keep=False)
                wall, _, cpu = timed_cli(cmd, 1800, with_cpu=True)
                rep = read_report(report)
                t.append(rep["summary"]["wall_seconds"])
                u.append(100 * cpu / wall)
                faces, elements = rep["summary"]["faces"], int(rep["summary"]["elements"])
                if threads == 1:
                    # What 2 workers could do with these face times: the serial part plus
                    # the best greedy schedule of the faces.
                    face_s = [f["mesh_seconds"] for f in rep["faces"]]
                    serial = max(0.0, rep["summary"]["wall_seconds"] - sum(face_s))
                    bounds.append(rep["summary"]["wall_seconds"] / (serial + lpt_makespan(face_s, 2)))
            times[threads], util[threads] = bc.median(t), bc.median(u)
        print("%-24s %6d %10d %9.3f %9.3f %7.2fx %6.0f%% %6.0f%% %8.2fx" % (
            name, faces, elements, times[1], times[2], times[1] / times[2], util[1], util[2], bc.median(bounds)),
            flush=True)
    print("(issue-7 target on the 64-plate assembly: >= 1.7x; this machine has %d cores, load average %.2f.\n"
          " cpu%%: the CLI's CPU time / wall time (200%% would be two busy cores); bound 2: the speed-up two\n"
          " workers would reach with the 1-thread run's own face times (serial part + greedy schedule))"
          % (os.cpu_count(), bc.load_average()[0]))


class Server:
    """bicameral-server on 127.0.0.1:0; PORT n read from its stdout (bounded)."""

    def __init__(self, threads, log_path, extra_args=()):
        self.log = open(log_path, "w")
        self.proc = subprocess.Popen([bc.SERVER, "--listen", "127.0.0.1:0", "--threads", str(threads)] + list(extra_args),
                                     stdout=subprocess.PIPE, stderr=self.log, text=True)
        self.port = None
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and self.port is None:
            ready, _, _ = select.select([self.proc.stdout], [], [], max(0.0, deadline - time.monotonic()))
            if not ready:
                break
            line = self.proc.stdout.readline()
            if not line:
                break
            if line.startswith("PORT "):
                self.port = int(line.split()[1])
        if self.port is None:
            self.stop()
            raise bc.Failed("the server printed no PORT line within 30 s (log: %s)" % log_path)

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=10)
        self.log.close()


def grpc_vs_embedded(args, big):
    print("\n3. gRPC end to end vs embedded: large case s_g 4, --threads 2 (server: --threads 2), "
          "median of %d CLI process wall times" % args.runs)
    sizing = bc.sizing_args(4, bc.large_case_locals())
    server = Server(2, os.path.join(args.out, "server.log"))
    try:
        address = "127.0.0.1:%d" % server.port
        result = {}
        for mode in ["embedded", "grpc"]:
            walls, cores = [], []
            for _ in range(args.runs):
                cmd, report = mesh_cmd(big, sizing, args.out, "e2e_" + mode, 2,
                                       server=address if mode == "grpc" else None)
                wall, _ = timed_cli(cmd, 1800)
                walls.append(wall)
                cores.append(read_report(report)["summary"]["wall_seconds"])
            result[mode] = (bc.median(walls), bc.median(cores))
        e, g = result["embedded"], result["grpc"]
        print("embedded: process %.3f s (core %.3f s); gRPC on loopback: process %.3f s (server-side %.3f s); "
              "gRPC / embedded = %.3f (issue-7 target <= 1.15)" % (e[0], e[1], g[0], g[1], g[0] / e[0]))
    finally:
        server.stop()


def fan_out(args, assembly):
    print("\n4. fan-out over local replicas: 64-plate assembly s_g 2, every server --threads 2, "
          "median of %d CLI process wall times" % args.runs)
    sizing = bc.sizing_args(2.0, [])
    servers = [Server(2, os.path.join(args.out, "replica%d.log" % i)) for i in range(3)]
    try:
        addresses = ["127.0.0.1:%d" % s.port for s in servers]
        modes = [("one server, one call", addresses[0], []),
                 ("one server, 3 face-job calls", addresses[0], ["--fan-out", "3"]),
                 ("three servers, fan-out", ",".join(addresses), [])]
        walls, files = {}, {}
        for name, target, extra in modes:
            tag = "fanout_%d" % len(walls)
            t = []
            for _ in range(args.runs):
                cmd, _ = mesh_cmd(assembly, sizing + extra, args.out, tag, 2, server=target)
                wall, _ = timed_cli(cmd, 1800)
                t.append(wall)
            walls[name] = bc.median(t)
            with open(os.path.join(args.out, tag + ".msh"), "rb") as f:
                files[name] = f.read()
        base = walls[modes[0][0]]
        for name, _, _ in modes:
            print("%-30s %8.3f s  speed-up %.2fx  mesh %s" % (
                name, walls[name], base / walls[name],
                "identical" if files[name] == files[modes[0][0]] else "DIFFERENT"))
        print("(this machine has %d cores: three replicas share them, so expect little; load average %.2f)"
              % (os.cpu_count(), bc.load_average()[0]))
    finally:
        for s in servers:
            s.stop()


def one_face_speedup(args, big):
    print("\n5. one face on every core: large case s_g 4 (one face), embedded, writing the MSH, "
          "median of %d CLI process wall times" % args.runs)
    sizing = bc.sizing_args(4, bc.large_case_locals())
    walls, cores, files = {}, {}, {}
    for threads in [1, 2]:
        w, c = [], []
        for _ in range(args.runs):
            cmd, report = mesh_cmd(big, sizing, args.out, "oneface_t%d" % threads, threads)
            wall, _ = timed_cli(cmd, 1800)
            w.append(wall)
            c.append(read_report(report)["summary"]["wall_seconds"])
        walls[threads], cores[threads] = bc.median(w), bc.median(c)
        with open(os.path.join(args.out, "oneface_t%d.msh" % threads), "rb") as f:
            files[threads] = f.read()
    print("--threads 1: process %.3f s (core %.3f s); --threads 2: process %.3f s (core %.3f s); speed-up %.2fx "
          "process, %.2fx core (issue-22 target >= 1.7x); meshes %s" % (
              walls[1], cores[1], walls[2], cores[2], walls[1] / walls[2], cores[1] / cores[2],
              "identical" if files[1] == files[2] else "DIFFERENT"))


def server_peak_bytes(server):
    try:
        with open("/proc/%d/status" % server.proc.pid) as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return float("nan")


def ten_million(args):
    side = 4000
    huge = os.path.join(args.out, "plate%d.msh" % side)
    bc.write_square_msh(huge, side)
    points = ["face@%g,%g,0:size=0.25,radius=6" % (200 + 400 * i, 200 + 400 * j) for i in range(10) for j in range(10)]
    print("\n6. ten million elements: plate %d x %d, 100 interior points s_l 0.25 R 6, embedded, --threads 1, "
          "--statistics-only, one run per size" % (side, side))
    print("%6s %10s %9s %9s %10s %10s %9s" % ("s_g", "elements", "core s", "proc s", "el/s", "peak MB", "B/elem"))
    rows = []
    for sg in [float(x) for x in args.huge_sizes.split(",")]:
        cmd, report = mesh_cmd(huge, bc.sizing_args(sg, points), args.out, "huge_sg%g" % sg, 1, keep=False)
        wall, rss = timed_cli(cmd, 7200)
        rep = read_report(report)
        elements, core = int(rep["summary"]["elements"]), rep["summary"]["wall_seconds"]
        rows.append((sg, elements, core, wall, rss))
        print("%6g %10d %9.2f %9.2f %10.0f %10.1f %9.0f" % (sg, elements, core, wall, elements / core, rss / 2**20,
                                                           rss / elements), flush=True)
    ex_core = fit_exponent([r[1] for r in rows], [r[2] for r in rows])
    ex_proc = fit_exponent([r[1] for r in rows], [r[3] for r in rows])
    top = max(rows, key=lambda r: r[1])
    print("fitted time exponent (%d sizes): core %.3f, process %.3f (issue-22 target <= 1.1); peak memory at %d "
          "elements: %.0f B/element (target <= 300)" % (len(rows), ex_core, ex_proc, top[1], top[4] / top[1]))
    sg = top[0]
    sizing = bc.sizing_args(sg, points)
    print("outputs at s_g %g, embedded, --threads 2 (one run each):" % sg)
    for name, extra in [("--statistics-only", None), ("-o binary MSH", ["--binary"]), ("-o ASCII MSH", [])]:
        tag = "huge_out"
        cmd, _ = mesh_cmd(huge, sizing, args.out, tag, 2, keep=extra is not None)
        wall, rss = timed_cli(cmd + (extra or []), 7200)
        path = os.path.join(args.out, tag + ".msh")
        size = os.path.getsize(path) if extra is not None and os.path.exists(path) else 0
        print("  %-18s process %8.2f s  peak %8.1f MB  %6.0f B/element  file %8.1f MB" % (
            name, wall, rss / 2**20, rss / top[1], size / 2**20), flush=True)
        if os.path.exists(path):
            os.remove(path)
    server = Server(2, os.path.join(args.out, "huge_server.log"))
    try:
        address = "127.0.0.1:%d" % server.port
        walls = {}
        for mode in ["embedded", "grpc"]:
            w = []
            for _ in range(args.huge_runs):
                cmd, _ = mesh_cmd(huge, sizing + ["--binary"], args.out, "huge_e2e", 2,
                                  server=address if mode == "grpc" else None)
                wall, rss = timed_cli(cmd, 7200)
                w.append(wall)
                if mode == "grpc":
                    client_rss = rss
            walls[mode] = bc.median(w)
        server_rss = server_peak_bytes(server)
        print("gRPC end to end vs embedded (binary MSH, --threads 2, median of %d): embedded %.2f s, gRPC %.2f s, "
              "ratio %.3f (issue-22 target <= 1.15); peak memory through the server: server %.0f B/element, "
              "client %.0f B/element" % (args.huge_runs, walls["embedded"], walls["grpc"],
                                        walls["grpc"] / walls["embedded"], server_rss / top[1], client_rss / top[1]))
    finally:
        server.stop()
        path = os.path.join(args.out, "huge_e2e.msh")
        if os.path.exists(path):
            os.remove(path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--sizes", default="16,8,4,2")
    ap.add_argument("--out", default=os.path.join(bc.ROOT, "out", "bench"))
    ap.add_argument("--huge-sizes", default="16,8,4,2", help="s_g of the ten-million sweep (part 6)")
    ap.add_argument("--huge-runs", type=int, default=5, help="runs of each mode of part 6's gRPC comparison")
    ap.add_argument("--skip", default="",
                    help="comma list of parts to skip: sweep,speedup,grpc,fanout,oneface,huge")
    args = ap.parse_args()
    bc.check_binaries(need_server=True)
    os.makedirs(args.out, exist_ok=True)
    big = os.path.join(args.out, "plate1000.msh")
    bc.write_square_msh(big, 1000)
    assembly = os.path.join(args.out, "assembly64.msh")
    bc.write_assembly_msh(assembly)
    print("load average at start %.2f (%d cores)" % (bc.load_average()[0], os.cpu_count()))
    skip = set(filter(None, args.skip.split(",")))
    if "sweep" not in skip:
        size_sweep(args, big)
    if "speedup" not in skip:
        speedup(args, assembly)
    if "grpc" not in skip:
        grpc_vs_embedded(args, big)
    if "fanout" not in skip:
        fan_out(args, assembly)
    if "oneface" not in skip:
        one_face_speedup(args, big)
    if "huge" not in skip:
        ten_million(args)
    print("load average at end %.2f" % bc.load_average()[0])
    return 0


if __name__ == "__main__":
    sys.exit(main())
