#!/usr/bin/env python3
"""The join order the compiler chooses (issue 13, compiler/ir/join_order.h) against the written
order, on Manners, Waltz and cell.clp (chain runs: whole-process seconds), the two-robot cell
(plans: seconds to the proof) and the identical-robots rule file on generated graphs of many
parts and of thousands of ops (plans cut at --max-nodes: microseconds a node). Where the
compiler keeps the written order (`fasc compile --dump=rete`: "as written") the two networks are
the same and the difference is the machine's noise. Both orders interleaved (O W O W ...), --runs
times each; medians, ranges, and written / optimised (above 1: the optimiser wins). The results
must agree (firings, makespans).

  bench/join_order.py --fasc build/fasc [--runs 3]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def timed(cmd):
    t = time.perf_counter()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return p, time.perf_counter() - t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fasc", required=True)
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="join-order-")
    examples = os.path.join(os.path.dirname(a.fasc), "examples")
    cases = []
    for name, gen, rules, args, final in (("Manners 64", "manners", "examples/manners/manners.fas", [64], False),
                                          ("Manners 128", "manners", "examples/manners/manners.fas", [128], False),
                                          ("Waltz 37", "waltz", "examples/waltz/waltz.fas", [37], True),
                                          ("Waltz 50", "waltz", "examples/waltz/waltz.fas", [50], True),
                                          ("cell.clp 100k facts", "cell", "examples/cell-throughput/cell.fas", [11111, 2], True)):
        data = os.path.join(tmp, f"{gen}_{'_'.join(map(str, args))}.fas")
        with open(data, "w") as f:
            subprocess.run([os.path.join(examples, os.path.basename(os.path.dirname(rules)), f"gen_{gen}"), *map(str, args)],
                           check=True, stdout=f)
        cmd = [a.fasc, "run", "--mode", "chain", "--trace", "none", "--max-firings", "100000000",
               os.path.join(ROOT, rules), data] + (["--final-facts"] if final else [])
        cases.append((name, cmd, "chain"))
    for inst in ("pump-flashlight", "pump-gearbox"):
        cases.append((f"two-robot cell {inst}", [a.fasc, "run", "--json", "--threads", "1",
                      os.path.join(ROOT, "examples", "two-robot-cell", "instances", f"{inst}.fas")], "plan"))
    for parts, seed, extra in ((60, 1, ["--subassemblies", "40"]), (120, 2, ["--subassemblies", "40"]),
                               (12, 1, ["--subassemblies", "3000", "--max-ops", "8000"]),
                               (10, 2, ["--subassemblies", "3000", "--max-ops", "8000"])):
        out = os.path.join(tmp, f"robots_{parts}")
        subprocess.run(["python3", os.path.join(ROOT, "examples", "identical-robots", "gen_instance.py"), "--parts", str(parts),
                        "--robots", "2", "--seed", str(seed), *extra, "--out", out], check=True, stdout=subprocess.DEVNULL)
        ops = open(os.path.join(out, "g.aog")).read().count(" op ")
        cases.append((f"identical robots, {parts} parts, {ops:,} ops", [a.fasc, "run", "--json", "--threads", "1",
                      "--max-nodes", "3000", os.path.join(out, "rules.fas")], "nodes"))
    print("| workload | optimised s (median, range) | written s (median, range) | written / optimised |")
    print("| --- | --- | --- | --- |")
    for name, cmd, kind in cases:
        samples = {"optimised": [], "written": []}
        results = set()
        for _ in range(a.runs):
            for order in ("optimised", "written"):
                p, wall = timed(cmd + ["--join-order", order])
                if kind == "chain":
                    results.add((p.returncode, p.stdout.count("\n"), p.stdout if "--final-facts" in cmd else ""))
                    samples[order].append(wall)
                else:
                    j = json.loads(p.stdout)
                    results.add((j["makespan"], j["proof"]))
                    samples[order].append(j["stats"]["seconds"] if kind == "plan" else
                                          1e6 * j["stats"]["seconds"] / max(1, j["stats"]["expanded"] + j["stats"]["dive_expanded"]))
        if len(results) != 1:
            raise SystemExit(f"{name}: the two orders disagree")
        o, w = statistics.median(samples["optimised"]), statistics.median(samples["written"])
        unit = " us/node" if kind == "nodes" else ""
        print(f"| {name} | {o:.3f}{unit} ({min(samples['optimised']):.3f}-{max(samples['optimised']):.3f}) | "
              f"{w:.3f}{unit} ({min(samples['written']):.3f}-{max(samples['written']):.3f}) | {w / o:.2f}x |", flush=True)


if __name__ == "__main__":
    main()
