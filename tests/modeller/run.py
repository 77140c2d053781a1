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


if __name__ == "__main__":
    sys.exit(CASES.main())
