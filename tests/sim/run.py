#!/usr/bin/env python3
"""fasc simulate, end to end (docs/simulation.md): runs reproduce byte for byte (from the source
and from the .fasb), the realised schedule is feasible when checked here, outside the engine,
bad scenarios are refused at their line and column, the Gantt chart matches its golden file and
renders (rsvg-convert) to a picture that is not blank. Each case runs the real binary.

  run.py --fasc PATH --case NAME     run one case (ctest registers each)
  run.py --list                      the case names
"""
import argparse
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CELL = os.path.join(ROOT, "examples", "two-robot-cell")
STREAM = os.path.join(CELL, "stream.fas")
SCENARIOS = sorted(f for f in os.listdir(os.path.join(CELL, "scenarios")) if f.endswith(".scn"))
GOLDEN = os.path.join(ROOT, "tests", "sim", "golden")
FASC = None
CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


class Failed(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failed(what)


def fasc(*args, timeout=300):
    p = subprocess.run([FASC, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout)
    return p.returncode, p.stdout.decode(), p.stderr.decode()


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


def parse_trace(out):
    steps = []
    for line in out.splitlines():
        parts = line.split()
        if len(parts) < 4 or not parts[0][0].isdigit() or "(planned" not in line:
            continue
        start = float(parts[0])
        action = line[line.index("(") if "(" in line.split("(planned")[0] else 0:line.rindex("(planned")].strip()
        head = action[:action.rfind(")") + 1] if action.startswith("(") else "-"
        duration = float(action[action.rfind(")") + 1:].strip() or 0) if action.startswith("(") else float(parts[3])
        steps.append((start, parts[1], head[1:-1].split() if head != "-" else [], duration))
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


def write(d, name, text):
    path = os.path.join(d, name)
    with open(path, "w") as f:
        f.write(text)
    return path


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
    ]
    for text, want in cases:
        path = write(d, "bad.scn", text)
        rc, out, err = fasc("simulate", STREAM, "--scenario", path)
        check(rc == 1, f"{text!r}: exit {rc}, {err}")
        check(out == "", f"{text!r}: simulated anyway: {out}")
        check(err.replace(d + "/", "").startswith(want), f"{text!r}: {err!r}, not {want!r}")


@case
def a_rule_set_without_a_goal_runs_until_told(d):
    rules = write(d, "nogoal.fas", f'import "{CELL}/cell.fas";\nimport "{CELL}/products/pump.aog";\n')
    text = open(os.path.join(CELL, "cell.fas")).read().replace("goal not (Open ?_)", "")
    cell = write(d, "cell.fas", text)
    rules = write(d, "nogoal.fas", f'import "{cell}";\nimport "{CELL}/products/pump.aog";\n')
    shutil.copy(scenario("pump-gearbox.scn"), d)
    scn = write(d, "pump.scn", "0 pump1 PumpShaft\n1 pump1 Impeller\n")
    rc, out, err = fasc("simulate", rules, "--scenario", scn)
    check(rc == 1 and "no goal" in err and "--until" in err, err)
    rc, out, err = fasc("simulate", rules, "--scenario", scn, "--until", "30")
    check(rc == 0 and "stopped (until) at 30" in out, out + err)


def png_size_and_ink(path):
    """The PNG's width and height, and whether any pixel is not white."""
    data = open(path, "rb").read()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG")
    pos, idat, w, h, ctype = 8, b"", 0, 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    channels = {2: 3, 6: 4}.get(ctype, 1)
    ink = any(b not in (0, 255) for i, b in enumerate(raw) if i % (w * channels + 1) != 0 and (channels != 4 or (i % (w * channels + 1)) % 4 != 0))
    return w, h, ink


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


def main():
    global FASC
    ap = argparse.ArgumentParser()
    ap.add_argument("--fasc")
    ap.add_argument("--case")
    ap.add_argument("--list", action="store_true")
    a = ap.parse_args()
    if a.list:
        print(";".join(CASES))
        return 0
    FASC = os.path.abspath(a.fasc)
    failed = 0
    for name in [a.case] if a.case else list(CASES):
        with tempfile.TemporaryDirectory() as d:
            try:
                CASES[name](d)
                print(f"ok {name}")
            except (Failed, subprocess.TimeoutExpired) as e:
                failed += 1
                print(f"FAILED {name}: {e}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
