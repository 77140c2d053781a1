#!/usr/bin/env python3
"""fasc simulate, end to end (docs/simulation.md): runs reproduce byte for byte (from the source
and from the .fasb), the realised schedule is feasible when checked here, outside the engine,
bad scenarios are refused at their line and column, the Gantt chart matches its golden file and
renders (rsvg-convert) to a picture that is not blank. Each case runs the real binary.

The command line is tests/script_cases.py's.
"""
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from script_cases import Cases, check, write  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CELL = os.path.join(ROOT, "examples", "two-robot-cell")
STREAM = os.path.join(CELL, "stream.fas")
SCENARIOS = sorted(f for f in os.listdir(os.path.join(CELL, "scenarios")) if f.endswith(".scn"))
GOLDEN = os.path.join(ROOT, "tests", "sim", "golden")
CASES = Cases()
case = CASES.case


def fasc(*args):
    return CASES.fasc(*args, timeout=300)


def scenario(name):
    return os.path.join(CELL, "scenarios", name)


@case
def runs_reproduce_from_source_and_fasb(d):
    fasb = os.path.join(d, "stream.fasb")
    rc, out, err = fasc("compile", STREAM, "-o", fasb)
    check(rc == 0, err)
    for scn in SCENARIOS:
        if scn == "rush.scn":
            continue  # the long one: its determinism is the same code's
        for policy in ("priority", "search"):
            outs = []
            for rules in (STREAM, STREAM, fasb):
                rc, out, err = fasc("simulate", rules, "--scenario", scenario(scn), "--policy", policy, "--json", "--trace")
                check(rc == 0, f"{scn} {policy}: exit {rc}: {err}")
                outs.append(out)
            check(outs[0] == outs[1], f"{scn} {policy}: two runs differ")
            check(outs[0] == outs[2], f"{scn} {policy}: the .fasb's run differs from the source's")
    # Another seed draws other durations.
    a = fasc("simulate", STREAM, "--scenario", scenario("mixed.scn"), "--policy", "priority", "--json")[1]
    b = fasc("simulate", STREAM, "--scenario", scenario("mixed.scn"), "--policy", "priority", "--json", "--seed", "2")[1]
    check(a != b, "the seed changes nothing")


# A --trace line: time, rule, the action (or -), the sampled duration, (planned P).
TRACE = re.compile(r"^\s*(\S+)\s+(\S+)\s+(\(.*\)|-)\s+(\S+) \(planned \S+\)$")


def parse_trace(out):
    """(start, rule, action words, duration) for each firing --trace printed."""
    steps = []
    for line in out.splitlines():
        m = TRACE.match(line)
        if m:
            action = m.group(3)[1:-1].split() if m.group(3) != "-" else []
            steps.append((float(m.group(1)), m.group(2), action, float(m.group(4))))
    return steps


@case
def realised_schedules_are_feasible(d):
    arrivals = [l.split() for l in open(scenario("pump-gearbox.scn")) if l.strip() and not l.startswith("#")]
    for policy in ("priority", "search", "offline"):
        rc, out, err = fasc("simulate", STREAM, "--scenario", scenario("pump-gearbox.scn"), "--policy", policy, "--trace")
        check(rc == 0, err)
        busy = {}
        taken, finished, buffer = [], {}, []
        for start, rule, action, duration in parse_trace(out):
            if not action:
                continue
            verb, robot = action[0], action[1]
            busy.setdefault(robot, []).append((start, start + duration))
            if verb == "pass":
                busy.setdefault(action[2], []).append((start, start + duration))
            if verb in ("stow", "retrieve"):
                buffer.append((start, start + duration))
            if verb in ("load", "stow"):
                taken.append((start, action[2], action[3]))
            if verb == "finish":
                finished[action[2]] = start + duration
        busy["buffer"] = buffer
        for who, spans in busy.items():
            spans.sort()
            for a, b in zip(spans, spans[1:]):
                check(b[0] >= a[1] - 1e-9, f"{policy}: {who} does two things at once at {b[0]}")
        check([(u, p) for _, u, p in taken] == [(a[1], a[2]) for a in arrivals], f"{policy}: parts not taken in arrival order")
        for (start, u, p), a in zip(taken, arrivals):
            check(start >= float(a[0]) - 1e-9, f"{policy}: {p} taken at {start}, before it arrived at {a[0]}")
        check(set(finished) == {"pump1", "gearbox1"}, f"{policy}: finished {finished}")
        end = float(out.split("completed at ")[1].split()[0])
        check(abs(end - max(finished.values())) < 1e-6, f"{policy}: completed at {end}, the last finish ends at {max(finished.values())}")


@case
def bad_scenarios_are_refused_where_they_go_wrong(d):
    cases = [
        ("0 pump1 PumpShft\n", "bad.scn:1:9: error: no imported graph has a part 'PumpShft'"),
        ("0 pump1 PumpShaft\n-2 pump1 Impeller\n", "bad.scn:2:1: error: -2 is negative: an arrival is a time, from 0"),
        ("0 pump1 PumpShaft\n\n  1 pump1\n", "bad.scn:3:3: error: an arrival line is `TIME UNIT PART`"),
        ("0 pump1 PumpShaft\n1 pump1 GearA\n", "bad.scn:2:9: error: pump1 is a Pump (line 1); GearA is a part of Gearbox"),
        ("stream 3 mix Pump:1 Cog:2 every 2\n", "bad.scn:1:21: error: no imported graph is named 'Cog'"),
        ("stream 3 mix Pump:1 every exponential(-1)\n", "bad.scn:1:27: error:"),
        ("arrive 3 pump1 PumpShaft\n", "bad.scn:1:1: error: 'arrive' starts no scenario line"),
        ("# nothing\n", "bad.scn: error: the scenario brings no part"),
        (b"0 pump\xff1 PumpShaft\n", "bad.scn:1:7: error: byte 0xFF is not UTF-8"),
    ]
    for text, want in cases:
        path = write(d, "bad.scn", text)
        rc, out, err = fasc("simulate", STREAM, "--scenario", path)
        check(rc == 1 and "terminate called" not in err, f"{text!r}: exit {rc}, {err}")
        check(out == "", f"{text!r}: simulated anyway: {out}")
        check(err.replace(d + "/", "").startswith(want), f"{text!r}: {err!r}, not {want!r}")


@case
def a_rule_set_without_a_goal_runs_until_told(d):
    text = open(os.path.join(CELL, "cell.fas")).read().replace("goal not (Open ?_)", "")
    cell = write(d, "cell.fas", text)
    rules = write(d, "nogoal.fas", f'import "{cell}";\nimport "{CELL}/products/pump.aog";\n')
    scn = write(d, "pump.scn", "0 pump1 PumpShaft\n1 pump1 Impeller\n")
    rc, out, err = fasc("simulate", rules, "--scenario", scn)
    check(rc == 1 and "no goal" in err and "--until" in err, err)
    rc, out, err = fasc("simulate", rules, "--scenario", scn, "--until", "30")
    check(rc == 0 and "stopped (until) at 30" in out, out + err)


def png_size_and_ink(path):
    """The PNG's width and height, and whether any pixel differs from the first (8-bit RGB or
    RGBA, rows unfiltered as the PNG specification says)."""
    data = open(path, "rb").read()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG")
    pos, idat = 8, b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    check(depth == 8 and ctype in (2, 6), f"a PNG of depth {depth}, colour type {ctype}: not 8-bit RGB(A)")
    bpp = 3 if ctype == 2 else 4
    raw, stride = zlib.decompress(idat), w * bpp
    prev, pixels = bytearray(stride), set()
    for y in range(h):
        kind, row = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = row[x - bpp] if x >= bpp else 0
            b, c = prev[x], prev[x - bpp] if x >= bpp else 0
            if kind == 1:
                row[x] = (row[x] + a) & 255
            elif kind == 2:
                row[x] = (row[x] + b) & 255
            elif kind == 3:
                row[x] = (row[x] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[x] = (row[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        pixels.update(bytes(row[i:i + bpp]) for i in range(0, stride, bpp))
        prev = row
    return w, h, len(pixels) > 1


@case
def the_gantt_chart_matches_its_golden_file_and_renders(d):
    gantt, report = os.path.join(d, "gantt.svg"), os.path.join(d, "report.svg")
    rc, out, err = fasc("simulate", STREAM, "--scenario", scenario("pump-gearbox.scn"), "--policy", "priority",
                        "--gantt", gantt, "--report", report)
    check(rc == 0, err)
    for name, path in (("pump-gearbox-priority.gantt.svg", gantt), ("pump-gearbox-priority.report.svg", report)):
        want = os.path.join(GOLDEN, name)
        if os.environ.get("FASC_UPDATE_GOLDEN") == "1":
            shutil.copy(path, want)
        check(open(path).read() == open(want).read(), f"{name} differs from {want} (FASC_UPDATE_GOLDEN=1 rewrites it)")
        rsvg = shutil.which("rsvg-convert")
        check(rsvg is not None, "rsvg-convert is not installed (scripts/install-deps.sh installs librsvg2-bin)")
        png = path + ".png"
        p = subprocess.run([rsvg, "-o", png, path], stderr=subprocess.PIPE)
        check(p.returncode == 0, f"rsvg-convert refused {name}: {p.stderr.decode()}")
        w, h, ink = png_size_and_ink(png)
        svg = open(path).read()
        check(f'width="{w}"' in svg and f'height="{h}"' in svg, f"{name}: rendered {w}x{h}, not the size it declares")
        check(ink, f"{name}: the rendered picture is blank")


if __name__ == "__main__":
    sys.exit(CASES.main())
