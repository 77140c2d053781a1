#!/usr/bin/env python3
"""The modeller's tools (issue 16): editor syntax files, fasc fmt, fasc explain, fasc replay and
the warnings that catch slow models. Each case runs the real binary where it needs one.

The command line is tests/script_cases.py's.
"""
import json
import os
import re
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


if __name__ == "__main__":
    sys.exit(CASES.main())
