#!/usr/bin/env python3
"""fasc serve, end to end (docs/serve.md), through the Python client of client.py: the session
plays the two-robot cell's scenarios and chooses what `fasc simulate` chooses on them, from the
source and from the .fasb; bad lines get error replies naming the line and the problem, and
change nothing; end of input ends the session with status 0.

The command line is tests/script_cases.py's.
"""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)
from client import ServeClient, replay  # noqa: E402
from script_cases import Cases, check  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(HERE))
CELL = os.path.join(ROOT, "examples", "two-robot-cell")
STREAM = os.path.join(CELL, "stream.fas")
CASES = Cases()
case = CASES.case


def simulated(scn, rules=STREAM):
    rc, out, err = CASES.fasc("simulate", rules, "--scenario", os.path.join(CELL, "scenarios", scn), "--policy", "offline",
                              "--json", "--trace", timeout=600)
    check(rc == 0, f"simulate {scn}: exit {rc}: {err}")
    return json.loads(out)


def same_as_simulate(scn, rules):
    sim = simulated(scn)
    c = ServeClient([CASES.binary, "serve", rules, "--completion", "reported"], timeout=600)
    check(c.hello["protocol"] == 1 and c.hello["completion"] == "reported", f"hello: {c.hello}")
    fired = replay(c, sim)
    stats = c.ok("stats")["stats"]
    final = c.ok("facts")
    check(c.close() == 0, "serve did not end with status 0 at the end of its input")
    trace = sim["trace"]
    check(len(fired) == len(trace), f"{scn}: the session fired {len(fired)} times, the simulation {len(trace)}")
    for k, (f, t) in enumerate(zip(fired, trace)):
        check(round(f[0] * 1e9) == round(t["start"] * 1e9) and f[1] == t["rule"] and f[2] == t["actions"],
              f"{scn}: firing {k} differs: serve {f}, simulate {t}")
    check(round(final["time"] * 1e9) == round(sim["end"] * 1e9), f"{scn}: serve ends at {final['time']}, simulate at {sim['end']}")
    check(final["goal"], f"{scn}: the goal does not hold at the end")
    check(stats["decisions"] >= sim["decisions"], f"{scn}: decisions {stats}, simulate {sim['decisions']}")
    check(stats["searched"] == sim["searched"], f"{scn}: searched {stats['searched']}, simulate {sim['searched']}")


@case
def plays_the_cell_as_simulate_does(d):
    for scn in ("pump-gearbox.scn", "mixed.scn"):
        same_as_simulate(scn, STREAM)


@case
def plays_the_cell_from_the_fasb(d):
    fasb = os.path.join(d, "stream.fasb")
    rc, _, err = CASES.fasc("compile", STREAM, "-o", fasb)
    check(rc == 0, err)
    same_as_simulate("pump-gearbox.scn", fasb)


@case
def bad_lines_are_answered_and_change_nothing(d):
    c = ServeClient([CASES.binary, "serve", STREAM])
    c.ok("assert", fact=["Unit", "u1", "Pump"])
    before = c.ok("facts")["facts"]
    bad = [
        ("this is not json", "malformed", "not a JSON object"),
        ('[1, 2]', "malformed", "a request is a JSON object"),
        ('{"fact": ["Open", "u1"]}', "malformed", '"op" is missing'),
        ('{"op": "launch"}', "unknown-op", 'no op "launch"'),
        ('{"op": "assert", "fact": ["Arrival", "one", "u1", "PumpShaft"]}', "input", "no declared state Arrival has 4 fields"),
        ('{"op": "assert", "fact": ["Teleport", "u1"]}', "input", "declares no state Teleport"),
        ('{"op": "assert", "fact": [1, "u1"]}', "input", "first field names its state"),
        ('{"op": "assert", "fact": ["Open", [1]]}', "malformed", "field 2"),
        ('{"op": "assert", "fact": []}', "malformed", "an array of fields"),
        ('{"op": "retract", "fact": ["Open", "u9"]}', "input", "(Open u9): no such fact"),
        ('{"op": "advance", "to": -1}', "malformed", "is not a time"),
        ('{"op": "advance", "to": "soon"}', "malformed", "a number of time units"),
        ('{"op": "finished", "operation": 42}', "input", "operation 42 is not under way"),
        ('{"op": "decide", "nodes": -5}', "malformed", "non-negative integer"),
        ('{"op": "assert", "fact": ["Open", "u1"], "at": 1e400}', "malformed", "not a JSON object"),
        ("", "malformed", "an empty line"),
        ("x" * (1 << 20 + 1), "malformed", "a request has at most"),
    ]
    for text, kind, words in bad:
        r = c.send_raw(text)
        check(r.get("ok") is False and r.get("error") == kind, f"{text[:60]!r}: {r}")
        check(r.get("line") == c.lines and f"line {c.lines}: " in r.get("message", ""), f"{text[:60]!r}: no line: {r}")
        check(words in r["message"], f"{text[:60]!r}: {r['message']!r} does not say {words!r}")
    check(c.ok("facts")["facts"] == before, "a refused line changed the facts")
    r = c.request("assert", fact=["Open", "u1"], id="req-7")
    check(r["ok"] and r["id"] == "req-7" and r["inserted"], f"the session does not go on after errors: {r}")
    r = c.request("assert", fact=["Open", "u1"])
    check(r["ok"] and r["inserted"] is False, f"a fact asserted twice: {r}")
    check(c.request("advance", to=5)["time"] == 5, "advance")
    r = c.request("assert", fact=["Open", "u2"], at=4)
    check(not r["ok"] and r["error"] == "input" and "the clock is at 5" in r["message"], f"a fact in the past: {r}")
    r = c.request("plan", tt_mb=1 << 20)  # a terabyte asked for: capped by --max-tt-mb (256)
    check(r["ok"], f"a huge table: {r}")
    check(c.close() == 0, "end of input does not end the session with status 0")


@case
def a_host_that_stops_reading_ends_the_session_with_exit_8(d):
    p = subprocess.Popen([CASES.binary, "serve", STREAM], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    check(json.loads(p.stdout.readline())["hello"] == "fasc serve", "no hello")
    p.stdout.close()
    try:
        for _ in range(20000):  # the pipe's buffer fills, then a write fails
            p.stdin.write('{"op": "facts"}\n')
            p.stdin.flush()
    except BrokenPipeError:
        pass
    try:
        p.stdin.close()
    except BrokenPipeError:
        pass
    rc = p.wait(timeout=120)
    err = p.stderr.read()
    check(rc == 8 and "cannot write" in err, f"exit {rc}: {err}")


@case
def max_nodes_caps_every_search(d):
    c = ServeClient([CASES.binary, "serve", os.path.join(CELL, "instances", "pump-gearbox.fas"), "--max-nodes", "50"])
    r = c.ok("plan")  # unbounded as asked: 1.19M nodes to the proof
    check(not r["schedule"]["found"] or r["schedule"]["proof"] == "best-found", f"plan: {r['schedule']}")
    check(r["schedule"]["stopped_by"] == "max-nodes" and r["schedule"]["nodes"] <= 60, f"plan: {r['schedule']}")
    r = c.ok("decide", nodes=1000000)
    check(r["searched"] and r["nodes"] <= 60 and not r["proven"], f"decide: {r}")
    check(c.close() == 0, "exit status")


@case
def decide_reports_its_schedule_and_plan_a_whole_one(d):
    c = ServeClient([CASES.binary, "serve", os.path.join(CELL, "instances", "flashlight.fas")])
    r = c.ok("plan")
    s = r["schedule"]
    check(s["found"] and s["proof"] == "optimal-nondelay" and s["makespan"] == 15, f"plan: {s}")
    check(r["fired"] == [] and r["time"] == 0, f"plan fired something: {r}")
    r = c.ok("decide", nodes=100000, schedule=True)
    check(r["searched"] and r["proven"] and r["makespan"] == 15, f"decide: {r}")
    first = r["schedule"]["steps"][0]
    check([first["rule"], first["actions"]] == [r["fired"][0]["rule"], r["fired"][0]["actions"]],
          f"decide fired {r['fired']} not its schedule's first step {first}")
    ops = c.ok("operations")["operations"]
    check(len(ops) == 1 and ops[0]["operation"] == r["fired"][0]["operation"], f"operations: {ops}")
    # Timed: the clock passing the planned end brings the operation's adds.
    end = ops[0]["planned_end"]
    c.ok("advance", to=end)
    check(c.ok("operations")["operations"] == [], "the operation is still under way after its planned end")
    n = 0
    while True:
        r = c.ok("step")
        if not r["fired"]:
            break
        n += 1
    check(r["goal"], f"stepping did not reach the goal: {r}")
    check(c.close() == 0, "exit status")


if __name__ == "__main__":
    sys.exit(CASES.main())
