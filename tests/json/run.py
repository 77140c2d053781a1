#!/usr/bin/env python3
"""fasc's JSON outputs against docs/json.md: fields, actions and versions in one shape across
fasc run (plan and chain), fasc simulate and fasc serve. Each case runs the real binary.

The command line is tests/script_cases.py's.
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "serve"))
from client import ServeClient  # noqa: E402
from script_cases import Cases, check  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(HERE))
CELL = os.path.join(ROOT, "examples", "two-robot-cell")
TOUR = os.path.join(ROOT, "tests", "golden", "dumps", "language_tour.fas")
CASES = Cases()
case = CASES.case


def field(f, where):
    ok = (isinstance(f, (str, int, float)) and not isinstance(f, bool)) or (
        isinstance(f, dict) and list(f) == ["string"] and isinstance(f["string"], str))
    check(ok, f"{where}: {f!r} is not a field")


def tuples(ts, where):
    check(isinstance(ts, list), f"{where}: {ts!r} is not a list of facts")
    for t in ts:
        check(isinstance(t, list) and t and isinstance(t[0], str), f"{where}: {t!r} is not a fact")
        for f in t:
            field(f, where)


def number(x, where):
    check(isinstance(x, (int, float)) and not isinstance(x, bool), f"{where}: {x!r} is not a number")


def run_json(*args, ok=(0,)):
    rc, out, err = CASES.fasc(*args, timeout=300)
    check(rc in ok, f"{args}: exit {rc}: {err}")
    return out


@case
def plan_json(d):
    j = json.loads(run_json("run", os.path.join(CELL, "instances", "flashlight.fas"), "--json"))
    check(j["version"] == 1, f"version: {j.get('version')}")
    check(j["proof"] in ("optimal", "optimal-nondelay", "best-found"), j["proof"])
    for k in ("makespan", "lower_bound"):
        number(j[k], k)
    check(j["schedule"], "an empty schedule")
    for s in j["schedule"]:
        check(set(s) == {"time", "rule", "actions", "duration"}, f"step members: {sorted(s)}")
        number(s["time"], "time")
        number(s["duration"], "duration")
        tuples(s["actions"], "plan actions")
    check(set(j["stats"]) >= {"iterations", "expanded", "generated", "seconds"}, f"stats: {sorted(j['stats'])}")


@case
def chain_json(d):
    lines = [json.loads(x) for x in run_json("run", TOUR, "--mode", "chain", "--json", "--trace=matches", "--final-facts",
                                               "--max-firings", "40", ok=(0, 3)).splitlines()]
    end = lines[-1]
    check(end.get("version") == 1 and end["end"] in ("quiescent", "max-firings", "interrupted"), f"end: {end}")
    tuples(end["facts"], "final facts")
    strings = 0
    for x in lines[:-1]:
        if "goal" in x:
            continue
        check({"time", "rule", "delay", "actions", "matches", "bindings"} <= set(x), f"firing members: {sorted(x)}")
        tuples(x["actions"], "chain actions")
        tuples([m for m in x["matches"] if m is not None], "matches")
        for v in x["bindings"].values():
            field(v, "binding")
        strings += sum(isinstance(f, dict) for a in x["actions"] for f in a)
    check(strings > 0, "the tour's string actions are not {\"string\": ...}")


@case
def simulate_json(d):
    j = json.loads(run_json("simulate", os.path.join(CELL, "stream.fas"), "--scenario",
                            os.path.join(CELL, "scenarios", "pump-gearbox.scn"), "--policy", "priority", "--json", "--trace"))
    check(j["version"] == 1, f"version: {j.get('version')}")
    check(len(j["trace"]) == j["firings"], "the trace is not every firing")
    for t in j["trace"]:
        check(set(t) == {"start", "rule", "actions", "duration", "planned"}, f"trace members: {sorted(t)}")
        tuples(t["actions"], "simulate actions")
    for a in j["arrivals"]:
        check(set(a) == {"at", "unit", "part", "product"}, f"arrival members: {sorted(a)}")


@case
def the_same_actions_from_plan_and_serve(d):
    rules = os.path.join(CELL, "instances", "flashlight.fas")
    plan = json.loads(run_json("run", rules, "--json"))
    c = ServeClient([CASES.binary, "serve", rules])
    check(c.hello["protocol"] == 1, f"hello: {c.hello}")
    s = c.ok("plan")["schedule"]
    c.close()
    check([[x["time"], x["rule"], x["actions"]] for x in s["steps"]] ==
          [[x["time"], x["rule"], x["actions"]] for x in plan["schedule"]] and s["makespan"] == plan["makespan"],
          f"serve's plan and run's differ:\n{s}\n{plan}")
    for x in s["steps"]:
        tuples(x["actions"], "serve actions")


EXPLAIN = os.path.join(ROOT, "tests", "golden", "explain", "closest.fas")
RULE_MEMBERS = {"name", "conditions", "matches", "complete", "unconditional", "on_agenda", "enabled"}
NOT_MET = {"held", "bindings", "partial", "failing", "why", "closest", "closest_total", "coming"}


def explanation(e, where, goal=False):
    want = {"name", "conditions", "matches", "complete"} | ({"met"} if goal else RULE_MEMBERS - {"name", "conditions", "matches", "complete"})
    check(want <= set(e), f"{where}: members {sorted(e)}")
    check(all(isinstance(c, str) for c in e["conditions"]), f"{where}: conditions {e['conditions']}")
    if e["matches"] == 0:
        check(NOT_MET <= set(e), f"{where}: members {sorted(e)}")
        tuples(e["partial"], f"{where} partial")
        for v in e["bindings"].values():
            field(v, f"{where} binding")
        for c in e["closest"]:
            check(set(c) == {"fact", "reason"}, f"{where}: closest {c}")
            tuples([c["fact"]], f"{where} closest")


@case
def explain_json(d):
    j = json.loads(run_json("explain", EXPLAIN, "--json"))
    check(j["version"] == 1 and set(j) == {"version", "time", "firings", "facts", "pending", "rules", "goal"}, f"members {sorted(j)}")
    check([r["name"] for r in j["rules"]] == ["stow", "take", "idle", "pass", "fix"], "rules")
    for r in j["rules"]:
        explanation(r, r["name"])
    explanation(j["goal"], "goal", goal=True)
    check(j["rules"][3]["bindings"] == {"?r": "R1"} and j["rules"][1]["closest"][0]["fact"] == ["Sites", "R1", 0],
          "fields are not the one shape's")


@case
def no_schedule_json(d):
    j = json.loads(run_json("run", EXPLAIN, "--json", ok=(5,)))
    n = j["no_schedule"]
    check(set(n) == {"depth", "time", "facts", "rules", "goal"} and n["depth"] == 0, f"no_schedule: {sorted(n)}")
    check([r["name"] for r in n["rules"]] == ["stow", "idle", "pass"], f"nearest: {[r['name'] for r in n['rules']]}")
    for r in n["rules"]:
        explanation(r, r["name"])
    explanation(n["goal"], "goal", goal=True)


if __name__ == "__main__":
    sys.exit(CASES.main())
