#!/usr/bin/env python3
"""Random instances for robots.fas: an AND/OR graph of two-child ops over N parts (g.aog), and the
rule file for R identical robots with every part at hand (rules.fas).

  gen_instance.py --parts 6 --robots 2 --seed 7 --out DIR [--decimals 1] [--max-ops 40]

The graph: random subassemblies (sets of at least two parts), each op splitting one into two
declared pieces, times 1-5 (with --decimals, that many decimal places). The root is always
solvable: a chain of ops adding one part at a time is there first. `graph(...)` returns the same
graph as data, for the tests' brute force.
"""
import argparse
import os
import random


def graph(parts, seed, max_ops=40, decimals=0):
    rng = random.Random(seed)
    full = (1 << parts) - 1
    nodes = {1 << i for i in range(parts)} | {full}
    # A solvable chain: {p0,p1}, {p0,p1,p2}, ... so that the root has a tree.
    chain = [(1 << (k + 1)) - 1 for k in range(1, parts)]
    nodes.update(chain)
    for _ in range(parts * 3):
        s = rng.randrange(1, full + 1)
        if bin(s).count("1") >= 2:
            nodes.add(s)

    def t():
        v = rng.randint(1, 5) if decimals == 0 else round(rng.uniform(0.5, 5), decimals)
        return v

    ops = []  # (parent, a, b, time)
    seen = set()
    for k in range(1, len(chain)):
        parent, a = chain[k], chain[k - 1]
        b = parent & ~a
        ops.append((parent, a, b, t()))
        seen.add((parent, min(a, b)))
    if parts >= 2:
        ops.insert(0, (chain[0], 1, 2, t()))
        seen.add((chain[0], 1))
    listed = sorted(nodes)
    for _ in range(max_ops * 20):
        if len(ops) >= max_ops:
            break
        parent = rng.choice(listed)
        if bin(parent).count("1") < 2:
            continue
        a = rng.choice(listed)
        b = parent & ~a
        if a & ~parent or a == parent or b not in nodes or (parent, min(a, b)) in seen:
            continue
        seen.add((parent, min(a, b)))
        ops.append((parent, a, b, t()))
    # Only what the root can use: nodes made from parts by ops, and reached from the root.
    made = {1 << i for i in range(parts)}
    grew = True
    while grew:
        grew = False
        for parent, a, b, _ in ops:
            if parent not in made and a in made and b in made:
                made.add(parent)
                grew = True
    ops = [o for o in ops if o[0] in made and o[1] in made and o[2] in made]
    reached, todo = {full}, [full]
    while todo:
        n = todo.pop()
        for parent, a, b, _ in ops:
            if parent == n:
                for c in (a, b):
                    if c not in reached:
                        reached.add(c)
                        todo.append(c)
    ops = [o for o in ops if o[0] in reached]
    nodes = {n for n in nodes if n in reached}
    return {"parts": parts, "full": full, "nodes": nodes, "ops": ops}


def name(g, s):
    if s == g["full"]:
        return "G"
    if bin(s).count("1") == 1:
        return f"p{s.bit_length() - 1}"
    return f"n{s}"


def aog_text(g):
    out = ["graph G {", "  parts { " + " ".join(f"p{i}" for i in range(g["parts"])) + " }"]
    for s in sorted(g["nodes"]):
        if s != g["full"] and bin(s).count("1") >= 2:
            out.append(f"  node {name(g, s)} {{ " + " ".join(f"p{i}" for i in range(g['parts']) if s >> i & 1) + " }")
    for k, (parent, a, b, t) in enumerate(g["ops"]):
        out.append(f"  op o{k} join {name(g, parent)} <- {name(g, a)} {name(g, b)} time {t};")
    return "\n".join(out + ["}"]) + "\n"


def rules_text(robots, parts, template):
    text = open(template).read()
    text = text.replace("robots 2 fetch 0", f"robots {robots} fetch 0")
    free = " ".join(f"(Free {r})" for r in range(1, robots + 1))
    avail = " ".join(f"(Avail p{i})" for i in range(parts))
    return text.replace("init { (Free 1) (Free 2) }", f"init {{ {free} {avail} }}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--parts", type=int, required=True)
    ap.add_argument("--robots", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--max-ops", type=int, default=40)
    ap.add_argument("--decimals", type=int, default=0)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    g = graph(a.parts, a.seed, a.max_ops, a.decimals)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "g.aog"), "w") as f:
        f.write(aog_text(g))
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(a.out, "rules.fas"), "w") as f:
        f.write(rules_text(a.robots, a.parts, os.path.join(here, "robots.fas")))


if __name__ == "__main__":
    main()
