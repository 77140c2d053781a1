#!/usr/bin/env python3
"""The native back end (docs/native.md) against the interpreter, the hand-written workstation
search and CLIPS 6.30: issue 14's targets, every one reported met or missed.

Search: each workstation instance (plain IDA*, the zero and the assembly estimate; the gearbox's
first 2,000,000 nodes, a search neither finishes in minutes) and the
two-robot cell's pump-gearbox (all enhancements, one thread), run from the interpreter and from
the native module interleaved (A B A B ...), --runs times: nodes/s medians and ranges, the ratio
of the medians (target 10x), and the hand-written search's rate over native's (target 3x).
Results must agree first: the same makespan and expanded count both ways.

Chaining: Manners 128, Waltz 50 and cell.clp at 1M facts, whole process including load: the
interpreter, the native module (built beforehand; `fasc run NAME.so --facts DATA`) and CLIPS
interleaved; the same firings from all three; CLIPS / native (targets 3x, 10x, 10x).

Compilation: generated rule sets of 10 to N rules (bench/run's), `fasc compile --native` with a
cold cache and again with the warm one; the module's size and the compile's peak memory.

  bench/native.py --fasc build/fasc [--runs 3] [--max-rules 10000] [--skip search,chaining,compile]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_bench_run():
    mod = {"__file__": os.path.join(ROOT, "bench", "run"), "__name__": "bench_run"}
    exec(compile(open(mod["__file__"]).read(), mod["__file__"], "exec"), mod)
    return mod


B = load_bench_run()


def rng(v):
    return f"{statistics.median(v):,.0f} ({min(v):,.0f}-{max(v):,.0f})"


def srng(v):
    return f"{statistics.median(v):.3f} ({min(v):.3f}-{max(v):.3f})"


def plan(fasc, args, flags):
    p = subprocess.run([fasc, "run", *args, "--json", *flags], capture_output=True, text=True)
    if p.returncode not in (0, 3):
        raise B["CheckFailed"](f"fasc run {args}: exit {p.returncode}\n{p.stderr[:2000]}")
    return json.loads(p.stdout)


def build_module(fasc, args, out, env=None):
    p = subprocess.run([fasc, "compile", *args, "--native", "-o", out], capture_output=True, text=True, env=env)
    if p.returncode != 0:
        raise B["CheckFailed"](f"fasc compile {args} --native: {p.stderr[:2000]}")


BUDGET = 2_000_000  # the gearbox's search: the nodes timed


def search(fasc, runs, tmp):
    rows = []
    hand = os.path.join(os.path.dirname(fasc), "bench", "workstation", "fasc_workstation")
    rules = open(os.path.join(B["WORKSTATION"], "workstation.fas")).read()
    cases = []
    # The instances the hand-written search solves, then the gearbox, whose plain IDA* it does
    # not finish (nor fasc, in minutes): the assembly estimate's searches of the others are
    # 16-90 nodes, which time the start of a search, not its nodes, so the gearbox's first
    # BUDGET nodes are the rate (both sides stop at the same node, with the same lower bound).
    gearbox = (f"gearbox (first {BUDGET:,} nodes)", os.path.join(B["CELL"], "products", "gearbox.aog"),
               ["GearCase", "InputShaft", "GearA", "OutputShaft", "GearB", "GearLid"])
    for label, graph, order in B["HANDWRITTEN_INSTANCES"] + [gearbox]:
        budget = ["--max-nodes", str(BUDGET)] if (label, graph, order) == gearbox else []
        facts = os.path.join(tmp, f"order_{label.split(' (')[0].replace(' ', '_')}.fas")
        with open(facts, "w") as f:
            f.write("init { " + " ".join(f"(Arrival {i + 1} {p})" for i, p in enumerate(order)) + " }\n")
        for heuristic in ("zero", "assembly"):
            rule_file = os.path.join(tmp, f"workstation_{heuristic}.fas")
            text = rules.replace('import "flashlight.aog";', f'import "{os.path.join(B["WORKSTATION"], "flashlight.aog")}";')
            if heuristic == "zero":
                start = text.index("heuristic assembly")
                text = text[:start] + "heuristic zero" + text[text.index("}", start) + 1:]
            with open(rule_file, "w") as f:
                f.write(text)
            src = [rule_file, "--graph", graph, "--facts", facts]
            h = None
            if not budget:
                p = subprocess.run([hand, graph, ",".join(order), heuristic, "1"], capture_output=True, text=True)
                h = json.loads(p.stdout) if p.returncode == 0 else None
            cases.append((f"workstation {label}", heuristic, src,
                          ["--no-sort", "--no-cycle", "--no-trans", "--no-commute", "--threads", "1", *budget], h))
    pump = os.path.join(B["CELL"], "instances", "pump-gearbox.fas")
    cases.append(("two-robot cell pump-gearbox", "assembly, all enhancements", [pump], ["--threads", "1"], None))
    for label, heuristic, src, flags, h in cases:
        module = os.path.join(tmp, f"m_{abs(hash((label, heuristic)))}.so")
        build_module(fasc, src, module)
        rates = {"interpreter": [], "native": []}
        outs = {}
        for _ in range(runs):
            for side, args in (("interpreter", src), ("native", [module])):
                out = plan(fasc, args, flags)
                rates[side].append(out["stats"]["nodes_per_second"])
                outs[side] = out
        a, b = outs["interpreter"], outs["native"]
        if (a["makespan"] != b["makespan"] or a["stats"]["expanded"] != b["stats"]["expanded"]
                or a.get("lower_bound") != b.get("lower_bound")):
            raise B["CheckFailed"](f"{label} {heuristic}: interpreter {a['makespan']}/{a['stats']['expanded']}/{a.get('lower_bound')}, "
                                   f"native {b['makespan']}/{b['stats']['expanded']}/{b.get('lower_bound')} (makespan/expanded/lower bound)")
        ratio = statistics.median(rates["native"]) / statistics.median(rates["interpreter"])
        row = {"workload": label, "heuristic": heuristic, "expanded": a["stats"]["expanded"], "makespan": a["makespan"],
               "interpreter": rates["interpreter"], "native": rates["native"], "ratio": ratio}
        if h:
            row["hand"] = h["nodes_per_second"]
            row["hand_over_native"] = h["nodes_per_second"] / statistics.median(rates["native"])
        rows.append(row)
        print(f"search {label} {heuristic}: interpreter {rng(rates['interpreter'])}, native {rng(rates['native'])} nodes/s, "
              f"{ratio:.2f}x" + (f"; hand-written {h['nodes_per_second']:,.0f} ({row['hand_over_native']:.0f}x native)" if h else ""),
              flush=True)
    return rows


def chaining(fasc, runs, tmp):
    rows = []
    targets = {"Manners": ("128", 3), "Waltz": ("50", 10), "cell.clp": ("1M facts", 10)}
    for w in B["CHAINING"]:
        want, target = targets[w["name"]]
        label, args = next((lb, a) for lb, a in w["sizes"] if str(lb) == want)
        gen = os.path.join(os.path.dirname(fasc), "examples", os.path.basename(os.path.dirname(w["rules"])), f"gen_{w['gen']}")
        stem = os.path.join(tmp, f"{w['gen']}_{'_'.join(map(str, args))}")
        fas_data, clips_data, bat = stem + ".fas", stem + ".clp", stem + ".bat"
        for path, extra in ((fas_data, []), (clips_data, ["--clips"])):
            with open(path, "w") as f:
                subprocess.run([gen, *map(str, args), *extra], check=True, stdout=f)
        with open(bat, "w") as f:
            f.write(f'(load* "{os.path.join(ROOT, w["clips"])}")\n(load* "{clips_data}")\n(reset)\n'
                    f'(watch statistics)\n(run)\n(unwatch statistics)\n{"(facts)" if w["final_facts"] else ""}\n(exit)\n')
        module = os.path.join(tmp, f"{w['gen']}.so")
        build_module(fasc, [os.path.join(ROOT, w["rules"])], module)
        tail = ["--mode", "chain", "--trace", w["trace"], "--max-firings", "100000000"] + (["--final-facts"] if w["final_facts"] else [])
        cmds = {"interpreter": [fasc, "run", os.path.join(ROOT, w["rules"]), fas_data, *tail],
                "native": [fasc, "run", module, "--facts", fas_data, *tail],
                "clips": ["clips", "-f2", bat],
                # fasc runs rules on huge pages with a padded heap (tools/fasc/huge_pages.h):
                # CLIPS is timed under the same malloc tunables too, so the ratio is not only malloc's.
                "clips_huge": ["env", f"GLIBC_TUNABLES={B['FASC_TUNABLES']}", "clips", "-f2", bat]}
        secs = {k: [] for k in cmds}
        # The peaks from one run of each side under GNU time; the times from runs of their own,
        # not under it (bench/run's timed()).
        peaks = {side: B["timed_with_peak"](cmd)[2] for side, cmd in cmds.items()}
        for _ in range(runs):
            outs = {}
            for side, cmd in cmds.items():
                out, wall = B["timed"](cmd)
                outs[side] = out
                secs[side].append(wall)
            fired = {B["fasc_firings"](outs["interpreter"]), B["fasc_firings"](outs["native"]), B["clips_firings"](outs["clips"]),
                     B["clips_firings"](outs["clips_huge"])}
            if len(fired) != 1:
                raise B["CheckFailed"](f"{w['name']} {label}: firings differ: {fired}")
            if outs["interpreter"] != outs["native"]:
                raise B["CheckFailed"](f"{w['name']} {label}: the native run's output differs from the interpreter's")
            w["check"](label, fas_data, outs["native"], outs["clips"])
        m = {k: statistics.median(v) for k, v in secs.items()}
        row = {"workload": f"{w['name']} {label}", "seconds": secs, "peak_mib": peaks, "target": target,
               "clips_over_native": m["clips"] / m["native"], "clips_huge_over_native": m["clips_huge"] / m["native"],
               "interpreter_over_native": m["interpreter"] / m["native"],
               "clips_over_interpreter": m["clips"] / m["interpreter"]}
        rows.append(row)
        print(f"chain {row['workload']}: interpreter {srng(secs['interpreter'])} s, native {srng(secs['native'])} s, "
              f"CLIPS {srng(secs['clips'])} s; CLIPS/native {row['clips_over_native']:.2f}x (target {target}x), "
              f"CLIPS under fasc's malloc tunables {srng(secs['clips_huge'])} s, {row['clips_huge_over_native']:.2f}x, "
              f"interpreter/native {row['interpreter_over_native']:.2f}x", flush=True)
    return rows


def compiling(fasc, max_rules, tmp):
    rows = []
    n = 10
    while n <= max_rules:
        src = os.path.join(tmp, f"rules_{n}.fas")
        B["generated_rules"](src, n)
        cache = tempfile.mkdtemp(dir=tmp)
        env = dict(os.environ, FASC_CACHE_DIR=cache)
        module = os.path.join(tmp, f"rules_{n}.so")
        t0 = time.perf_counter()
        build_module(fasc, [src], module, env)
        cold = time.perf_counter() - t0
        t0 = time.perf_counter()
        build_module(fasc, [src], module, env)
        warm = time.perf_counter() - t0
        out = subprocess.run([fasc, "run", module, "--mode", "chain", "--trace", "none"], capture_output=True, text=True).stdout
        if B["fasc_firings"](out) != n:
            raise B["CheckFailed"](f"compile {n}: the module fired {B['fasc_firings'](out)} rules, want {n}")
        row = {"rules": n, "cold_seconds": cold, "warm_seconds": warm, "module_bytes": os.path.getsize(module)}
        rows.append(row)
        print(f"compile {n:,} rules: cold {cold:.2f} s, warm (cached) {warm:.3f} s, module {row['module_bytes']:,} bytes", flush=True)
        n *= 10
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fasc", required=True)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--max-rules", type=int, default=10000)
    ap.add_argument("--skip", default="")
    ap.add_argument("--json", default="")
    a = ap.parse_args()
    fasc = os.path.abspath(a.fasc)
    skip = set(a.skip.split(",")) if a.skip else set()
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        if "search" not in skip:
            results["search"] = search(fasc, a.runs, tmp)
        if "chaining" not in skip:
            results["chaining"] = chaining(fasc, a.runs, tmp)
        if "compile" not in skip:
            results["compile"] = compiling(fasc, a.max_rules, tmp)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(results, f, indent=2)


if __name__ == "__main__":
    main()
