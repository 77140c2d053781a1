#!/usr/bin/env python3
"""The modeller's tools (issue 16): editor syntax files, fasc fmt, fasc explain, fasc replay and
the warnings that catch slow models. Each case runs the real binary where it needs one.

The command line is tests/script_cases.py's.
"""
import json
import os
import re
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from script_cases import Cases, check  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(HERE))
EDITORS = os.path.join(ROOT, "grammar", "editors")
CASES = Cases()
case = CASES.case


def grammar_keywords(g4):
    """The words of a grammar's keyword tokens: lexer rules whose alternatives are all quoted
    words (`PRE : 'pre' | 'precondition' ;`)."""
    text = open(os.path.join(ROOT, "grammar", g4)).read()
    words = set()
    for m in re.finditer(r"^([A-Z][A-Z_]*)\s*:\s*((?:'[A-Za-z_]+'\s*\|?\s*)+);", text, re.M):
        words.update(re.findall(r"'([A-Za-z_]+)'", m.group(2)))
    check(words, f"{g4}: no keyword tokens found")
    return words


def textmate_keywords(path, scope):
    grammar = json.load(open(path))  # the grammar must parse as JSON
    check(grammar.get("scopeName") == f"source.{scope}", f"{path}: scopeName {grammar.get('scopeName')!r}")
    found = []

    def walk(node):
        if isinstance(node, dict):
            if node.get("name", "").startswith("keyword.control.") and "match" in node:
                found.append(node["match"])
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)
    walk(grammar)
    check(len(found) == 1, f"{path}: {len(found)} keyword.control patterns, want 1")
    m = re.fullmatch(r"\\b\(\?:([A-Za-z_|]+)\)\\b", found[0])
    check(m, f"{path}: keyword pattern {found[0]!r} is not \\b(?:a|b|...)\\b")
    return set(m.group(1).split("|"))


def vim_keywords(path, group):
    words = set()
    for line in open(path):
        parts = line.split()
        if parts[:3] == ["syn", "keyword", group]:
            words.update(parts[3:])
    return words


@case
def editor_keywords(_d):
    for g4, scope, group in (("Fas.g4", "fas", "fasKeyword"), ("Aog.g4", "aog", "aogKeyword")):
        want = grammar_keywords(g4)
        tm = textmate_keywords(os.path.join(EDITORS, "textmate", f"{scope}.tmLanguage.json"), scope)
        check(tm == want, f"TextMate {scope}: missing {sorted(want - tm)}, extra {sorted(tm - want)}")
        vim = vim_keywords(os.path.join(EDITORS, "vim", "syntax", f"{scope}.vim"), group)
        check(vim == want, f"Vim {scope}: missing {sorted(want - vim)}, extra {sorted(vim - want)}")


WORKSTATION = os.path.join(ROOT, "examples", "workstation")


def without_timing(text):
    return "\n".join(l for l in text.splitlines() if not l.startswith("seconds "))


@case
def fasb_takes_facts(d):
    """One .fasb, many instances: the same runs as the sources with the same --facts."""
    fasb = os.path.join(d, "ws.fasb")
    rc, _, err = CASES.fasc("compile", os.path.join(WORKSTATION, "workstation.fas"), "-o", fasb)
    check(rc == 0, f"compile: {rc} {err}")
    for order in ("SHRC", "CSHR", "RHSC"):
        facts = os.path.join(WORKSTATION, "orders", f"{order}.fas")
        for extra in ([], ["--json"], ["--mode", "chain", "--final-facts"]):
            rc1, a, e1 = CASES.fasc("run", fasb, "--facts", facts, *extra)
            rc2, b, e2 = CASES.fasc("run", os.path.join(WORKSTATION, "workstation.fas"), "--facts", facts, *extra)
            check(rc1 == rc2 and rc1 in (0, 3) and e1 == e2, f"{order} {extra}: exits {rc1} {rc2}: {e1} {e2}")
            if "--json" in extra:
                a, b = json.loads(a), json.loads(b)
                for j in (a, b):
                    j.get("stats", {}).pop("seconds", None)
                    j.get("stats", {}).pop("nodes_per_second", None)
            else:
                a, b = without_timing(a), without_timing(b)
            check(a == b, f"{order} {extra}: the .fasb run differs from the sources'")
    # Two orders give two schedules: the facts reach the run.
    outs = [without_timing(CASES.fasc("run", fasb, "--facts", os.path.join(WORKSTATION, "orders", f"{o}.fas"))[1])
            for o in ("SHRC", "CSHR")]
    check(outs[0] != outs[1], "two arrival orders gave one schedule")


@case
def fasb_facts_errors(d):
    fasb = os.path.join(d, "ws.fasb")
    CASES.fasc("compile", os.path.join(WORKSTATION, "workstation.fas"), "-o", fasb)
    bad = os.path.join(d, "bad.fas")
    with open(bad, "w") as f:
        f.write("init {\n  (Arrival 1 Cap)\n  (Arrival 2 Cap 7)\n}\n")
    rc, out, err = CASES.fasc("run", fasb, "--facts", bad)
    check(rc == 1 and out == "", f"exit {rc}, stdout {out!r}")
    check(f"{bad}:3:3: error:" in err and "[arity-mismatch]" in err, err)
    rule = os.path.join(d, "rule.fas")
    with open(rule, "w") as f:
        f.write("init { (Arrival 1 Cap) }\nrule r { pre (Arrival 1 Cap) delete (Arrival 1 Cap) }\n")
    rc, _, err = CASES.fasc("run", fasb, "--facts", rule)
    check(rc == 1 and f"{rule}:2:6: error:" in err and "[not-facts]" in err, f"{rc} {err}")
    rc, _, err = CASES.fasc("run", fasb, "--facts", os.path.join(d, "missing.fas"))
    check(rc == 1 and "[file-not-found]" in err, f"{rc} {err}")
    rc, _, err = CASES.fasc("run", fasb, "--graph", os.path.join(ROOT, "examples", "flashlight", "flashlight.aog"))
    check(rc == 2 and "apply to sources" in err, f"{rc} {err}")


PLANNED = [
    [os.path.join(ROOT, "examples", "base-cylinder", "base_cylinder.fas")],
    [os.path.join(WORKSTATION, "workstation.fas"), "--facts", os.path.join(WORKSTATION, "orders", "CSHR.fas")],
    [os.path.join(ROOT, "examples", "two-robot-cell", "instances", "flashlight.fas")],
    [os.path.join(ROOT, "examples", "two-robot-cell", "instances", "pump-flashlight.fas")],
]


@case
def replay_round_trip(d):
    """Every shipped example's plan replays as valid, with its makespan and its actions."""
    for args in PLANNED:
        rc, out, err = CASES.fasc("run", *args, "--json", timeout=300)
        check(rc == 0, f"{args}: run exit {rc}: {err}")
        plan = json.loads(out)
        path = os.path.join(d, "plan.json")
        with open(path, "w") as f:
            f.write(out)
        rc, out, err = CASES.fasc("replay", *args, "--schedule", path, "--json")
        check(rc == 0, f"{args}: replay exit {rc}: {out} {err}")
        r = json.loads(out)
        check(r["valid"] and r["makespan"] == plan["makespan"], f"{args}: replay {r['makespan']} against {plan['makespan']}")
        check([[s["time"], s["rule"], s["actions"]] for s in r["steps"]] ==
              [[s["time"], s["rule"], s["actions"]] for s in plan["schedule"]], f"{args}: the steps differ")
        # Each step's time moved earlier than the one before breaks it; a step left out too.
        if len(plan["schedule"]) > 2:
            broken = dict(plan, schedule=plan["schedule"][1:])
            with open(path, "w") as f:
                json.dump(broken, f)
            rc, out, err = CASES.fasc("replay", *args, "--schedule", path, "--json")
            r = json.loads(out)
            check(rc == 5 and not r["valid"] and r["failure"]["kind"] in ("not-enabled", "no-such-action", "goal-unmet"),
                  f"{args}: a schedule without its first step: exit {rc}, {r.get('failure')}")


@case
def replay_against_fasb(d):
    """A .fasb's plan replays against the sources, and a changed rule set rejects it."""
    src = os.path.join(ROOT, "examples", "two-robot-cell", "instances", "flashlight.fas")
    fasb = os.path.join(d, "f.fasb")
    check(CASES.fasc("compile", src, "-o", fasb)[0] == 0, "compile")
    rc, out, _ = CASES.fasc("run", fasb, "--json")
    path = os.path.join(d, "plan.json")
    with open(path, "w") as f:
        f.write(out)
    rc, out, err = CASES.fasc("replay", src, "--schedule", path)
    check(rc == 0 and "valid: 10 steps" in out, f"exit {rc}: {out} {err}")
    # The same rules with a slower stow: the plan's retrieve at 1 finds nothing buffered yet.
    cell_dir = os.path.dirname(os.path.dirname(src))
    cell = open(os.path.join(cell_dir, "cell.fas")).read()
    check("(Takes stow 1)" in cell, "the cell's stow time moved")
    with open(os.path.join(d, "cell.fas"), "w") as f:
        f.write(cell.replace("(Takes stow 1)", "(Takes stow 3)"))
    instance = open(src).read().replace('import "../cell.fas";', 'import "cell.fas";').replace(
        'import "../products/', f'import "{cell_dir}/products/')
    changed = os.path.join(d, "changed.fas")
    with open(changed, "w") as f:
        f.write(instance)
    rc, out, err = CASES.fasc("replay", changed, "--schedule", path)
    check(rc == 5 and "step 2 at time 1: rule retrieve is not enabled" in out and "there is no Buffered fact" in out,
          f"exit {rc}: {out} {err}")


MESSY = """import "cell";   // the states
states {(A ?x:int)   (B ?y)}
rule r {pre (A ?x) ?x>0 // needs an A
  delete (A ?x) add (B ( ?x + 1 )) delay   uniform( 1 ,3 )
}
goal (B ?_)
"""


@case
def fmt_rewrites_checks_and_refuses(d):
    path = os.path.join(d, "messy.fas")
    with open(path, "w") as f:
        f.write(MESSY)
    rc, out, _ = CASES.fasc("fmt", "--check", path)
    check(rc == 1 and out == f"{path}: not formatted\n" and open(path).read() == MESSY, f"--check: {rc} {out!r}")
    rc, printed, _ = CASES.fasc("fmt", "--stdout", path)
    check(rc == 0 and open(path).read() == MESSY and printed != MESSY, f"--stdout: {rc}")
    rc, out, _ = CASES.fasc("fmt", path)
    check(rc == 0 and out == f"formatted {path}\n" and open(path).read() == printed, f"fmt: {rc} {out!r}")
    rc, out, _ = CASES.fasc("fmt", "--check", path)
    check(rc == 0 and out == "", f"--check after fmt: {rc} {out!r}")
    rc, _, _ = CASES.fasc("fmt", path)
    check(rc == 0 and open(path).read() == printed, "a second fmt changed the file")
    bad = os.path.join(d, "bad.fas")
    with open(bad, "w") as f:
        f.write("rule r { pre (A ?x) delete }\nrule {\n")
    rc, out, err = CASES.fasc("fmt", bad)
    check(rc == 1 and f"{bad}:2:6: error:" in err and open(bad).read().startswith("rule r"), f"syntax error: {rc} {err}")
    rc, _, err = CASES.fasc("fmt", os.path.join(d, "x.txt"))
    check(rc == 1 and "not a .fas rule file" in err, err)


@case
def fmt_keeps_the_rule_set(d):
    """Formatted copies of the shipped examples compile to the same network and run the same."""
    for rel in ("examples/two-robot-cell/instances/flashlight.fas", "examples/base-cylinder/base_cylinder.fas"):
        src = os.path.join(ROOT, rel)
        copy_dir = os.path.join(d, os.path.basename(os.path.dirname(src)))
        shutil.copytree(os.path.dirname(os.path.dirname(src)) if "instances" in rel else os.path.dirname(src), copy_dir)
        files = [os.path.join(r, f) for r, _, fs in os.walk(copy_dir) for f in fs if f.endswith((".fas", ".aog"))]
        rc, _, err = CASES.fasc("fmt", *files)
        check(rc == 0, f"fmt: {err}")
        copy = os.path.join(copy_dir, os.path.relpath(src, os.path.dirname(os.path.dirname(src)) if "instances" in rel else os.path.dirname(src)))
        for args in (["compile", "--dump=rete"], ["run"]):
            a = CASES.fasc(*args, src)[1]
            b = CASES.fasc(*args, copy)[1]
            check(without_timing(a) == without_timing(b), f"{rel} {args}: the formatted copy differs")


if __name__ == "__main__":
    sys.exit(CASES.main())
