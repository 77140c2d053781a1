#!/usr/bin/env python3
"""The symmetry reduction (issue 13, runtime/search/symmetry.h) on the scaling workload's cells:
the two-robot cell's instances with 2 to 4 robots R1..Rn (bench/run's scaled_cell), planned with
all enhancements (Commute on), with --symmetry (canonical states, Commute on) and with
--symmetry --no-commute (canonical states and mirrored siblings skipped), each stopped at
--limit seconds, interleaved. Nodes repeat exactly; seconds are one machine's.

  bench/symmetry.py --fasc build-bench/fasc [--limit 10] [--instances flashlight,pump-gearbox]
"""
import argparse
import json
import os
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_bench_run():
    mod = {"__file__": os.path.join(ROOT, "bench", "run"), "__name__": "bench_run"}
    exec(compile(open(mod["__file__"]).read(), mod["__file__"], "exec"), mod)
    return mod


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fasc", required=True)
    ap.add_argument("--limit", type=float, default=10)
    ap.add_argument("--instances", default="flashlight,pump-flashlight,pump-gearbox,valve-pump,three-products")
    a = ap.parse_args()
    bench = load_bench_run()
    tmp = tempfile.mkdtemp(prefix="symmetry-")
    print("| instance | robots | enhancements | makespan | proof | expanded | symmetry prunes | commute prunes | seconds |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for inst in a.instances.split(","):
        for robots in (2, 3, 4):
            path = bench["scaled_cell"](tmp, inst, robots)
            for label, flags in (("all on", []), ("--symmetry", ["--symmetry"]),
                                 ("--symmetry --no-commute", ["--symmetry", "--no-commute"])):
                p = subprocess.run([a.fasc, "run", path, "--json", "--time-limit", str(a.limit), *flags],
                                   stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
                j = json.loads(p.stdout)
                st = j["stats"]
                print(f"| {inst} | {robots} | {label} | {j['makespan']} | {j['proof']} | {st['expanded']:,} | "
                      f"{st['symmetry_prunes']:,} | {st['commute_prunes']:,} | {st['seconds']:.2f} |", flush=True)


if __name__ == "__main__":
    main()
