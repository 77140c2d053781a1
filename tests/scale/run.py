#!/usr/bin/env python3
"""The search at scale (issue 13): examples/identical-robots checked against brute force.

R identical robots, every part at hand, a random AND/OR graph of two-child ops: the least
makespan over every solution tree and every schedule of it (each topological order of its ops,
each op on the robot that frees first: these schedules include an optimal one) must be what
`fasc run --wait` proves `optimal`; without --wait the label is `optimal-nondelay` and the
makespan no shorter. Graphs of 3 to 6 parts, 1 to 3 robots, integer and decimal times.

The command line is tests/script_cases.py's.
"""
import itertools
import json
import os
import sys
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from script_cases import Cases, check  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "examples", "identical-robots"))
import gen_instance  # noqa: E402

CASES = Cases()
case = CASES.case


def trees(g, node):
    """Every solution tree of `node`, as a list of ops (parent, a, b, time)."""
    if bin(node).count("1") == 1:
        return [[]]
    out = []
    for op in g["ops"]:
        if op[0] != node:
            continue
        for ta in trees(g, op[1]):
            for tb in trees(g, op[2]):
                out.append([op] + ta + tb)
    return out


def best_schedule(tree, robots):
    """The least makespan of one tree's ops on `robots` identical robots (times exact)."""
    if not tree:
        return Fraction(0)
    made_by = {op[0]: i for i, op in enumerate(tree)}
    preds = [[made_by[c] for c in (op[1], op[2]) if c in made_by] for op in tree]
    best = None
    for order in itertools.permutations(range(len(tree))):
        pos = {o: k for k, o in enumerate(order)}
        if any(pos[p] > pos[o] for o in order for p in preds[o]):
            continue
        free = [Fraction(0)] * robots
        end = {}
        for o in order:
            ready = max([end[p] for p in preds[o]], default=Fraction(0))
            r = min(range(robots), key=lambda k: free[k])
            start = max(ready, free[r])
            end[o] = start + Fraction(str(tree[o][3]))
            free[r] = end[o]
        m = max(end.values())
        best = m if best is None or m < best else best
    return best


def optimum(g, robots):
    return min(best_schedule(t, robots) for t in trees(g, g["full"]))


def plan(d, *extra):
    rc, out, err = CASES.fasc("run", os.path.join(d, "rules.fas"), "--json", *extra, timeout=300)
    check(rc == 0, f"{d} {extra}: exit {rc}: {err}")
    j = json.loads(out)
    return Fraction(str(j["makespan"])), j["proof"]


def check_instances(d, instances):
    wrong_labels = 0
    for parts, robots, seed, decimals in instances:
        g = gen_instance.graph(parts, seed, max_ops=14, decimals=decimals)
        inst = os.path.join(d, f"p{parts}r{robots}s{seed}d{decimals}")
        os.makedirs(inst)
        with open(os.path.join(inst, "g.aog"), "w") as f:
            f.write(gen_instance.aog_text(g))
        with open(os.path.join(inst, "rules.fas"), "w") as f:
            f.write(gen_instance.rules_text(robots, parts, os.path.join(ROOT, "examples", "identical-robots", "robots.fas")))
        want = optimum(g, robots)
        got, proof = plan(inst, "--wait")
        check(got == want and proof == "optimal",
              f"{inst}: --wait gave {got} ({proof}), the optimum over every tree and schedule is {want}")
        nd, nd_proof = plan(inst)
        check(nd >= want and nd_proof == "optimal-nondelay",
              f"{inst}: without --wait {nd} ({nd_proof}) against the optimum {want}")
        wrong_labels += nd > want
    return wrong_labels


@case
def wait_proves_the_brute_force_optimum(d):
    instances = [(p, r, s, 0) for p in (3, 4, 5, 6) for r in (1, 2, 3) for s in (1, 2)]
    check_instances(d, instances)


@case
def decimal_times_prove_the_brute_force_optimum(d):
    instances = [(p, r, s, dec) for p in (4, 6) for r in (2, 3) for s in (3, 4) for dec in (1, 2)]
    check_instances(d, instances)


if __name__ == "__main__":
    sys.exit(CASES.main())
