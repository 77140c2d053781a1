#!/usr/bin/env python3
"""The parallel search (issue 13, runtime/search/parallel.h) and the anytime answers.

Speed-up: the scaling workload's instances that take over a second on one thread, each planned
with --threads 1 and --threads 2 interleaved (1 2 1 2 ...), --runs times; the median seconds of
each, their range, the speed-up of the medians, and the nodes each thread expanded and its idle
share (from the JSON stats). Makespans and proofs must agree.

Anytime: on the instances that do not prove within 10 s, the best makespan found and the proven
lower bound against the time limit (1, 2, 4, 8, 16 s), into an SVG plot.

  bench/parallel.py --fasc build/fasc [--runs 3] [--plot docs/performance/anytime.svg]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_bench_run():
    mod = {"__file__": os.path.join(ROOT, "bench", "run"), "__name__": "bench_run"}
    exec(compile(open(mod["__file__"]).read(), mod["__file__"], "exec"), mod)
    return mod


def plan(fasc, path, flags):
    p = subprocess.run([fasc, "run", path, "--json", *flags], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    return json.loads(p.stdout)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fasc", required=True)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--plot", default="")
    ap.add_argument("--skip-speedup", action="store_true")
    ap.add_argument("--skip-anytime", action="store_true")
    a = ap.parse_args()
    bench = load_bench_run()
    tmp = tempfile.mkdtemp(prefix="parallel-")
    cases = [("pump-flashlight", 2, []), ("pump-gearbox", 2, []), ("pump-gearbox", 2, ["--symmetry"]),
             ("valve-pump", 2, ["--symmetry"]), ("flashlight", 4, [])]
    stall = os.path.join(ROOT, "..", "shared", "repro", "decimal-stall")
    if not a.skip_speedup:
        print("| instance | robots | flags | makespan | proof | 1 thread s (median, range) | 2 threads s (median, range) "
              "| speed-up | nodes 1 | nodes 2 | nodes per thread | idle |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
        rows = [(inst, robots, flags, bench["scaled_cell"](tmp, inst, robots)) for inst, robots, flags in cases]
        if os.path.isdir(stall):  # shared/repro/decimal-stall's run (its README)
            rows.append(("decimal-stall", 2, ["--facts", os.path.join(stall, "orders", "O1.fas")],
                         os.path.join(stall, "drivecell_stow14.fas")))
        for inst, robots, flags, path in rows:
            one, two = [], []
            for _ in range(a.runs):
                one.append(plan(a.fasc, path, ["--threads", "1", *flags]))
                two.append(plan(a.fasc, path, ["--threads", "2", *flags]))
            for j in one + two:
                if (j["makespan"], j["proof"]) != (one[0]["makespan"], one[0]["proof"]):
                    raise SystemExit(f"{inst}: makespans differ: {j['makespan']} {j['proof']} against "
                                     f"{one[0]['makespan']} {one[0]['proof']}")
            s1 = [j["stats"]["seconds"] for j in one]
            s2 = [j["stats"]["seconds"] for j in two]
            m1, m2 = statistics.median(s1), statistics.median(s2)
            last = two[-1]["stats"]
            print(f"| {inst} | {robots} | {' '.join(f for f in flags if not f.endswith('.fas')) or '-'} | {one[0]['makespan']} | {one[0]['proof']} | "
                  f"{m1:.2f} ({min(s1):.2f}-{max(s1):.2f}) | {m2:.2f} ({min(s2):.2f}-{max(s2):.2f}) | {m1 / m2:.2f}x | "
                  f"{one[-1]['stats']['expanded']:,} | {last['expanded']:,} | "
                  f"{' / '.join(f'{n:,}' for n in last['thread_expanded'])} | {100 * last['idle_share']:.1f}% |", flush=True)
    if not a.skip_anytime:
        print()
        print("| instance | robots | limit s | makespan | lower bound | proof |")
        print("| --- | --- | --- | --- | --- | --- |")
        series = {}
        for inst, robots in (("pump-gearbox", 3), ("pump-gearbox", 4), ("three-products", 2)):
            path = bench["scaled_cell"](tmp, inst, robots)
            best, low = [], []
            for limit in (1, 2, 4, 8, 16):
                j = plan(a.fasc, path, ["--time-limit", str(limit), "--symmetry"])
                print(f"| {inst} | {robots} | {limit} | {j['makespan']} | {j['lower_bound']} | {j['proof']} |", flush=True)
                if j["makespan"] is not None:
                    best.append((limit, j["makespan"]))
                low.append((limit, j["lower_bound"]))
            series[f"{inst} {robots}r best"] = best
            series[f"{inst} {robots}r bound"] = low
        if a.plot:
            bench["svg_plot"](a.plot, "Anytime: best makespan and lower bound against the time limit", "time limit (s)",
                              "makespan", series, log=False)


if __name__ == "__main__":
    main()
