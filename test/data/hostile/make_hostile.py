#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Hostile-input corpus for `pliant` (issue 11), generated here rather than checked in.

Writes each hostile input into WORK (nested XML, lying PLY headers, NaN origins, huge counts,
devices and link loops as outputs, ...), runs the `pliant` command that reads it, and checks that
the run ends as docs/limits.md says: exit 1 with `pliant: error: ...` naming the problem on
stderr (with --json: one JSON error object on stdout), within a time and memory limit, no crash,
no replaced device, no temporary left behind. One line per case; exit status 1 if any fails.

Usage: make_hostile.py --pliant PATH --fixtures TEST_DATA_DIR --work DIR [--no-memory-limit]
(ctest runs it as `hostile_inputs`; --no-memory-limit for sanitizer builds, whose shadow memory
no address-space limit allows).
"""
import argparse
import json
import os
import resource
import shutil
import signal
import struct
import subprocess
import sys
import time

MEMORY_LIMIT = 4 << 30  # bytes of address space per run
TIME_LIMIT = 120  # seconds per run


class Corpus:
    def __init__(self, args):
        self.pliant = os.path.abspath(args.pliant)
        self.fixtures = args.fixtures
        self.work = args.work
        self.memory_limit = not args.no_memory_limit
        self.failures = []
        self.count = 0

    def path(self, name):
        return os.path.join(self.work, name)

    def write(self, name, data):
        mode = "wb" if isinstance(data, bytes) else "w"
        with open(self.path(name), mode) as f:
            f.write(data)
        return self.path(name)

    def run(self, argv):
        def limit():
            if self.memory_limit:
                resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
        start = time.monotonic()
        try:
            p = subprocess.run([self.pliant] + argv, capture_output=True, text=True, errors="replace",
                               timeout=TIME_LIMIT, preexec_fn=limit, cwd=self.work)
        except subprocess.TimeoutExpired:
            return None, "", "", TIME_LIMIT
        return p.returncode, p.stdout, p.stderr, time.monotonic() - start

    def expect_error(self, name, argv, message, json_object=False):
        """The run exits 1 and stderr names `message`; with json_object, stdout is one error object."""
        self.count += 1
        code, out, err, seconds = self.run(argv)
        problems = []
        if code is None:
            problems.append(f"no exit within {TIME_LIMIT} s")
        elif code < 0:
            problems.append(f"died of signal {-code}")
        elif code != 1:
            problems.append(f"exit {code}, expected 1")
        if code is not None and not err.startswith("pliant: error: "):
            problems.append("stderr does not start with 'pliant: error: '")
        if code is not None and message not in err:
            problems.append(f"stderr lacks {message!r}")
        if json_object and code is not None:
            try:
                j = json.loads(out)
                if not isinstance(j, dict) or not isinstance(j.get("error"), str):
                    problems.append("stdout is not a JSON error object")
            except ValueError:
                problems.append("stdout is not one JSON document")
        self.report(name, problems, seconds, err)

    def check(self, name, ok, detail, seconds=0.0):
        self.count += 1
        self.report(name, [] if ok else [detail], seconds, "")

    def report(self, name, problems, seconds, err):
        if problems:
            self.failures.append(name)
            print(f"FAIL {name} ({seconds:.2f} s): {'; '.join(problems)}\n     stderr: {err.strip()[:400]}")
        else:
            print(f"ok   {name} ({seconds:.2f} s)")


def nested(depth, open_tag, close_tag):
    return open_tag * depth + close_tag * depth


def robot_scenario(corpus, name, urdf):
    return corpus.write(name, f"[problem]\nstart.q = 0\ngoal.q = 0.5\n[pliant.robot]\nurdf = {urdf}\n"
                              "resolution = 0.02\n[pliant.grid]\nresolution = 0.05\norigin = -1 -1 -1\n"
                              "dims = 40 40 40\n")


def one_joint_urdf(collision_origin):
    return ('<?xml version="1.0"?>\n<robot name="hostile">\n'
            '  <link name="base"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>\n'
            f'  <link name="arm"><collision><origin {collision_origin}/><geometry><box size="0.3 0.04 0.04"/>'
            '</geometry></collision></link>\n'
            '  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.2"/>'
            '<axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>\n</robot>\n')


def cube_ply_ascii(faces_written):
    v = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    f = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7), (2, 7, 6), (0, 2, 6),
         (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    head = ("ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 12\nproperty list uchar int vertex_indices\nend_header\n")
    return head + "".join(f"{a:.6f} {b:.6f} {c:.6f}\n" for a, b, c in v) + \
        "".join(f"3 {a} {b} {c}\n" for a, b, c in f[:faces_written])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--pliant", required=True)
    parser.add_argument("--fixtures", required=True, help="the repository's test/data")
    parser.add_argument("--work", required=True)
    parser.add_argument("--no-memory-limit", action="store_true")
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    c = Corpus(args)
    triple = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(args.fixtures))), "data", "scenarios",
                          "triple_wall.cfg")
    c.write("bench.cfg", f"[benchmark]\npliant.scenario = {triple}\ntime_limit = 1\nmem_limit = 1024\n"
            "run_count = 1\n[planner]\nrrtconnect =\n")
    box = os.path.abspath(os.path.join(args.fixtures, "meshes", "box_1x2x3.stl"))

    # Crashes that were: XML nested past the parsers' recursion.
    deep_urdf = c.write("deep.urdf", '<?xml version="1.0"?>\n<robot name="r">' +
                        nested(50000, "<a>", "</a>") + "</robot>\n")
    c.expect_error("urdf_nested_50000", ["plan", robot_scenario(c, "deep_urdf.cfg", deep_urdf)],
                   "nested deeper than 1000 levels")
    c.write("deep.dae", '<?xml version="1.0"?>\n<COLLADA><library_visual_scenes><visual_scene id="s">' +
            nested(20000, "<node>", "</node>") + "</visual_scene></library_visual_scenes></COLLADA>\n")
    c.expect_error("collada_nested_20000", ["voxelize", "deep.dae", "-r", "0.1", "--out", "x.pgrid"],
                   "nested deeper than 1000 levels")

    # Runaway memory that was.
    c.write("huge.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
            b"property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
            b"end_header\n" + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<B3i", 3, 0, 1, 2))
    c.expect_error("ply_header_2e9_vertices", ["voxelize", "huge.ply", "-r", "0.1", "--out", "x.pgrid"],
                   "more vertices than the limit")
    c.write("runs.cfg", f"[benchmark]\npliant.scenario = {triple}\ntime_limit = 1\nmem_limit = 1024\n"
            "run_count = 1000000000\n[planner]\nrrtconnect =\n")
    c.expect_error("bench_run_count_1e9", ["bench", "runs.cfg"], "run_count must be <= 1000000")
    c.expect_error("grid_100000_cubed", ["info", triple, "-D", "pliant.grid:dims=100000 100000 100000"],
                   "above the cap")
    c.write("big.cfg", "[problem]\nname = " + "x" * (20 << 20) + "\n")
    c.expect_error("scenario_20_MB_line", ["info", "big.cfg"], "larger than")

    # Files that are not ours to replace.
    if os.path.exists("/dev/full"):
        c.expect_error("out_onto_a_device", ["voxelize", box, "-r", "0.25", "--out", "/dev/full"],
                       "is a character device")
        c.check("device_still_a_device", os.path.exists("/dev/full") and not os.path.isfile("/dev/full"),
                "/dev/full was replaced by a regular file")
    os.symlink("loop.pgrid", c.path("loop.pgrid"))
    c.expect_error("out_onto_a_link_loop", ["voxelize", box, "-r", "0.25", "--out", "loop.pgrid"],
                   "does not resolve")
    c.check("link_loop_kept", os.path.islink(c.path("loop.pgrid")), "the link loop was replaced")
    os.mkfifo(c.path("fifo.log"))
    c.expect_error("bench_out_onto_a_fifo", ["bench", "bench.cfg", "--out", "fifo.log"], "is a FIFO")

    # SIGTERM while the grid file is being written: no temporary left behind.
    proc = subprocess.Popen([c.pliant, "voxelize", box, "-r", "0.008", "--out", "big.pgrid"], cwd=c.work,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    caught = False
    deadline = time.monotonic() + TIME_LIMIT
    while proc.poll() is None and time.monotonic() < deadline:
        if any(n.startswith("big.pgrid.tmp-") for n in os.listdir(c.work)):
            proc.send_signal(signal.SIGTERM)
            caught = True
            break
        time.sleep(0.002)
    proc.wait()
    left = [n for n in os.listdir(c.work) if n.startswith("big.pgrid.tmp-")]
    c.check("sigterm_during_write_leaves_no_temporary", not left, f"left behind: {left}")
    if caught:
        c.check("sigterm_still_terminates", proc.returncode == -signal.SIGTERM, f"exit {proc.returncode}")
    else:
        print("note sigterm case: the write finished before a temporary was seen (not a failure)")

    # Silently accepted values that were.
    c.expect_error("seed_minus_one", ["plan", triple, "--seed", "-1"], "--seed")
    c.expect_error("param_range_negative", ["plan", triple, "--param", "range=-1"], "must be >= 0")
    c.expect_error("shard_empty", ["bench", "bench.cfg", "--shard", ""], "expects I/N")
    for name, origin in (("nan", 'xyz="0 nan 0"'), ("abc", 'rpy="0 abc 0"')):
        urdf = c.write(f"{name}_origin.urdf", one_joint_urdf(origin))
        c.expect_error(f"urdf_collision_origin_{name}", ["plan", robot_scenario(c, f"{name}_origin.cfg", urdf)],
                       "<collision> elements could not be read")
    c.write("flat.stl", "solid flat\n facet normal 0 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
            "   vertex 2 0 0\n  endloop\n endfacet\nendsolid flat\n")
    c.expect_error("stl_zero_area", ["voxelize", "flat.stl", "-r", "0.1", "--out", "x.pgrid"], "zero area")
    c.write("cut.ply", cube_ply_ascii(7))
    c.expect_error("ply_truncated_7_of_12_faces", ["voxelize", "cut.ply", "-r", "0.1", "--out", "x.pgrid"],
                   "truncated PLY")
    c.write("hex.csv", "path,run,computed,measured\na,1,0x10,1\n")
    c.expect_error("csv_hex_number", ["calibrate", "hex.csv"], "'0x10': not a number")
    c.expect_error("padding_1e30", ["voxelize", box, "-r", "0.1", "--padding", "1e30", "--out", "x.pgrid"],
                   "more than a grid can hold")
    for value in ("nan", "inf", "1e400", "0x10", "0,5"):
        c.expect_error(f"scenario_number_{value}",
                       ["info", triple, "-D", f"pliant.material.wall:deformability={value}"], "deformability")

    # Errors a script can read.
    c.expect_error("time_minus_one", ["plan", triple, "--time", "-1"], "--time")
    c.expect_error("unknown_command", ["frobnicate"], "unknown command 'frobnicate'")
    for command in (["plan", "nowhere.cfg"], ["info", "nowhere.cfg"], ["calibrate", "nowhere.csv"],
                    ["voxelize", "nowhere.stl", "-r", "0.1", "--out", "x.pgrid"], ["pareto", "nowhere.cfg"]):
        c.expect_error(f"json_error_{command[0]}", command + ["--json"], "nowhere", json_object=True)

    print(f"{c.count - len(c.failures)} of {c.count} hostile-input cases as documented (docs/limits.md)")
    return 1 if c.failures else 0


if __name__ == "__main__":
    sys.exit(main())
