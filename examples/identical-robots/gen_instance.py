#!/usr/bin/env python3
"""Random instances for robots.fas: an AND/OR graph of two-child ops over N parts (g.aog), and the
rule file for R identical robots with every part at hand (rules.fas).

  gen_instance.py --parts 6 --robots 2 --seed 7 --out DIR [--decimals 1] [--max-ops 40] [--subassemblies K]

The graph: a chain of ops adding one part at a time (so the root is always solvable), then ops
that split a node into two pieces that can be made, or join two such pieces into their union (a
new subassembly while there is room for one: --subassemblies, default 3 a part); times 1-5 (with --decimals, that many
decimal places). Only what the root can use is kept. `graph(...)` returns the same
graph as data, for the tests' brute force.
"""
import argparse
import os
import random


def graph(parts, seed, max_ops=40, decimals=0, subassemblies=None):
    rng = random.Random(seed)
    full = (1 << parts) - 1
    nodes = {1 << i for i in range(parts)} | {full}
    # A solvable chain: {p0,p1}, {p0,p1,p2}, ... so that the root has a tree.
    chain = [(1 << (k + 1)) - 1 for k in range(1, parts)]
    nodes.update(chain)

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
    # Ops bottom-up: two disjoint pieces that can be made join into their union, so that every
    # op's children can be made; the union is a new subassembly while there is room for one.
    made = sorted({1 << i for i in range(parts)} | set(chain))
    room = parts * 3 if subassemblies is None else subassemblies
    for _ in range(max_ops * 50):
        if len(ops) >= max_ops:
            break
        a = rng.choice(made)
        if rng.random() < 0.5:  # a new way to make a node there is: split it into made pieces
            parent = rng.choice(made)
            b = parent & ~a
            if a & ~parent or not b or b not in nodes:
                continue
        else:  # a join of two made pieces into their union
            b = rng.choice(made)
            parent = a | b
        if a & b or (parent, min(a, b)) in seen or (parent not in nodes and len(nodes) >= parts + room):
            continue
        seen.add((parent, min(a, b)))
        if parent not in nodes:
            nodes.add(parent)
            made.append(parent)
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
    ap.add_argument("--subassemblies", type=int, help="random subassemblies tried (default 3 a part)")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    g = graph(a.parts, a.seed, a.max_ops, a.decimals, a.subassemblies)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "g.aog"), "w") as f:
        f.write(aog_text(g))
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(a.out, "rules.fas"), "w") as f:
        f.write(rules_text(a.robots, a.parts, os.path.join(here, "robots.fas")))


if __name__ == "__main__":
    main()
