#!/usr/bin/env python3
"""What `--wait` costs (issue 13): each shipped example with a goal, and the benchmark's
two-robot-cell instances, planned with and without --wait, interleaved (A B A B). Reports the
makespans, the proof labels, the nodes (deterministic) and the seconds (median of the runs).

  bench/wait_cost.py --fasc build-bench/fasc [--runs 3] [--limit 60]   (--limit: seconds a run may take)
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CELL = os.path.join(ROOT, "examples", "two-robot-cell", "instances")
WS = os.path.join(ROOT, "examples", "workstation")


def instances():
    yield "base-cylinder", [os.path.join(ROOT, "examples", "base-cylinder", "base_cylinder.fas")]
    for order in ("SHRC", "CSHR", "RHSC", "HRCS"):
        yield f"workstation {order}", [os.path.join(WS, "workstation.fas"), "--facts", os.path.join(WS, "orders", f"{order}.fas")]
    for name in ("flashlight", "pump-flashlight", "pump-gearbox", "valve-pump", "three-products"):
        yield f"two-robot cell {name}", [os.path.join(CELL, f"{name}.fas")]
    sys.path.insert(0, os.path.join(ROOT, "examples", "identical-robots"))
    import gen_instance
    import tempfile
    d = tempfile.mkdtemp(prefix="wait-cost-")
    for parts, robots, seed in ((6, 2, 1), (6, 3, 2), (8, 2, 3), (8, 3, 4), (10, 2, 5)):
        inst = os.path.join(d, f"p{parts}r{robots}s{seed}")
        os.makedirs(inst)
        g = gen_instance.graph(parts, seed, max_ops=parts * 4)
        with open(os.path.join(inst, "g.aog"), "w") as f:
            f.write(gen_instance.aog_text(g))
        with open(os.path.join(inst, "rules.fas"), "w") as f:
            f.write(gen_instance.rules_text(robots, parts, os.path.join(ROOT, "examples", "identical-robots", "robots.fas")))
        yield f"identical robots {parts} parts, {robots} robots", [os.path.join(inst, "rules.fas")]


def run(fasc, args, wait, limit):
    """One plan with no budget of the search's own (a budget would add the first dive's nodes), so
    that node counts compare; the process is stopped after `limit` seconds."""
    cmd = [fasc, "run", *args, "--json"] + (["--wait"] if wait else [])
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, timeout=limit)
    except subprocess.TimeoutExpired:
        return "-", f"not within {limit:g} s", None, limit
    j = json.loads(p.stdout)
    return j["makespan"], j["proof"], j["stats"]["expanded"], j["stats"]["seconds"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fasc", required=True)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--limit", type=float, default=60)
    ap.add_argument("--only", default="", help="only the instances whose name contains this")
    a = ap.parse_args()
    print("| instance | makespan | proof | nodes | seconds | makespan --wait | proof --wait | nodes --wait | seconds --wait | nodes ratio |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name, args in instances():
        if a.only not in name:
            continue
        res = {False: [], True: []}
        for _ in range(a.runs):
            for wait in (False, True):
                res[wait].append(run(a.fasc, args, wait, a.limit))
        row = [name]
        for wait in (False, True):
            m, proof, nodes, _ = res[wait][0]
            secs = [r[3] for r in res[wait]]
            row += [str(m), proof, "-" if nodes is None else f"{nodes:,}",
                    f"{statistics.median(secs):.3f} ({min(secs):.3f}-{max(secs):.3f})"]
        a_nodes, b_nodes = res[False][0][2], res[True][0][2]
        row.append(f"{b_nodes / max(1, a_nodes):.2f}x" if a_nodes is not None and b_nodes is not None else "-")
        print("| " + " | ".join(row) + " |", flush=True)


if __name__ == "__main__":
    main()
