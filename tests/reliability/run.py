#!/usr/bin/env python3
"""Regression tests of fasc as an attacker and a careless user meet it (issue 15): every bad
input gets a clear message and a clean exit status, every budget holds, nothing is left
half-written. Each case runs the real binary on inputs it makes in a temporary folder.

The command line is tests/script_cases.py's.
"""
import json
import os
import resource
import signal
import stat
import struct
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from script_cases import Cases, check, write  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CELL = os.path.join(ROOT, "examples", "two-robot-cell")
CASES = Cases()
case = CASES.case
fasc = CASES.fasc


def clean_exit(rc, err, want):
    check(rc == want, f"exit {rc}, want {want}; stderr: {err[:500]}")
    check("terminate called" not in err and "Sanitizer" not in err and "runtime error" not in err,
          f"a crash or a sanitizer report: {err[:500]}")


def fnv1a(data):
    h = 0xcbf29ce484222325
    for b in data:
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return h


def reseal(body):
    """A .fasb body with its checksum recomputed, so the loader's validator is what refuses it."""
    return body + struct.pack("<Q", fnv1a(body))


def compile_fasb(d, *files):
    out = os.path.join(d, "rules.fasb")
    rc, _, err = fasc("compile", *files, "-o", out)
    check(rc == 0, f"compile failed: {err}")
    with open(out, "rb") as f:
        return f.read()


RULES = "states { (A ?x) (B ?y) } init { (A 1) }\n"


# --- usage ---

@case
def an_option_of_the_other_mode_is_refused(d):
    rules = os.path.join(CELL, "instances", "flashlight.fas")
    for args, words in ((["--final-facts"], "--final-facts applies to --mode chain"),
                        (["--trace", "matches"], "--trace applies to --mode chain"),
                        (["--mode", "chain", "--wait"], "--wait applies to --mode plan"),
                        (["--mode", "chain", "--max-nodes", "5"], "--max-nodes applies to --mode plan")):
        rc, out, err = fasc("run", rules, *args)
        clean_exit(rc, err, 2)
        check(words in err and out == "", f"{args}: {err}")


@case
def emit_cpp_names_files_not_folders(d):
    rules = os.path.join(CELL, "instances", "flashlight.fas")
    for name in (d + "/", os.path.join(d, "."), os.path.join(d, "..")):
        rc, out, err = fasc("compile", rules, "--emit", "cpp", name)
        clean_exit(rc, err, 2)
        check("not a folder" in err, err)
    check(sorted(os.listdir(d)) == [], f"something was written: {os.listdir(d)}")
    rc, out, err = fasc("compile", rules, "--emit", "c", os.path.join(d, "x"))
    clean_exit(rc, err, 2)
    check("the forms are cpp (--emit cpp NAME) and native (--emit native DIR)" in err, err)
    rc, out, err = fasc("compile", rules, "--emit", "cpp", os.path.join(d, "no-such-folder", "x"))
    clean_exit(rc, err, 8)
    rc, out, err = fasc("compile", rules, "--emit", "cpp", os.path.join(d, "flash-light"))
    clean_exit(rc, err, 0)
    with open(os.path.join(d, "flash-light.hpp")) as f:
        check("fas::RuleSet flash_light();" in f.read(), "the function is not named from the file")
    check(sorted(os.listdir(d)) == ["flash-light.cpp", "flash-light.hpp"], f"files: {os.listdir(d)}")


@case
def a_chain_run_that_loops_stops_and_names_the_loop(d):
    f = write(d, "loop.fas", "states { (Has ?r ?p) (Robot ?r) (Log ?x) }\n"
              "init { (Robot A) (Robot B) (Has A part) (Log start) }\n"
              "rule note { pre (Log ?x) action (print ?x) }\n"  # a firing that changes no fact is no loop
              "rule give { pre (Has A ?p) delete (Has A ?p) add (Has B ?p) delay 2 }\n"
              "rule back { pre (Has B ?p) delete (Has B ?p) add (Has A ?p) delay 3 }\n")
    rc, out, err = fasc("run", f, "--mode", "chain")
    clean_exit(rc, err, 3)
    check("the run loops:" in out and "the loop fires give, back (2 firings a turn)" in out, out)
    rc, out, err = fasc("run", f, "--mode", "chain", "--json", "--trace=none")
    end = json.loads(out.splitlines()[-1])
    check(end["end"] == "loop" and "give, back" in end["loop"], end)
    rc, out, err = fasc("run", f, "--mode", "chain", "--no-loop-check", "--max-firings", "300", "--trace=none")
    clean_exit(rc, err, 3)
    check("--max-firings 300 reached; 300 firings" in out, out)


# --- crashes ---

@case
def invalid_utf8_everywhere(d):
    # Check, compile, run and graph; in a fact, a comment and a graph.
    fas = write(d, "x.fas", b"init { (A \xff) }\n")
    comment = write(d, "c.fas", b"states { (A) } // \xc0\xaf overlong\n")
    aog = write(d, "g.aog", b"graph G { parts { a b } op o join G <- a \xed\xa0\x80 ; }\n")
    for args in (["check", fas], ["compile", fas], ["run", fas], ["check", comment], ["graph", aog]):
        rc, _, err = fasc(*args)
        clean_exit(rc, err, 1)
        check("[invalid-encoding]" in err, f"{args}: {err}")
    rc, _, err = fasc("check", fas)
    check("x.fas:1:11:" in err, f"the byte's line and column: {err}")


@case
def nesting_has_a_limit(d):
    deep = write(d, "deep.fas", RULES + "rule r { pre (A ?x) delete (A ?x) add (B " + "(" * 20000 + "?x" + ")" * 20000 + ") }\n")
    chain = write(d, "chain.fas", RULES + "rule r { pre (A ?x) delete (A ?x) add (B ?x" + " + 1" * 100000 + ") }\n")
    calls = write(d, "abs.fas", RULES + "rule r { pre (A ?x) delete (A ?x) add (B " + "abs(" * 1000 + "?x" + ")" * 1000 + ") }\n")
    minus = write(d, "neg.fas", RULES + "rule r { pre (A ?x) delete (A ?x) add (B " + "- " * 5000 + "?x) }\n")
    for f in (deep, chain, calls, minus):
        rc, _, err = fasc("check", f)
        clean_exit(rc, err, 1)
        check("[nesting-too-deep]" in err, err[:300])


@case
def what_compiles_at_the_limit_also_loads(d):
    # 200 levels compile, and the .fasb of it loads and runs (the loader's limit is the same).
    f = write(d, "ok.fas", RULES + "rule r { pre (A ?x) delete (A ?x) add (B " + "abs(" * 199 + "?x" + ")" * 199 + ") }\n")
    compile_fasb(d, f)
    rc, out, err = fasc("run", os.path.join(d, "rules.fasb"), "--mode", "chain", "--final-facts")
    clean_exit(rc, err, 0)
    check("(B 1)" in out, out)


@case
def a_plan_of_100000_steps(d):
    f = write(d, "long.fas", "states { (N ?x:int) } init { (N 0) }\n"
              "rule step { pre (N ?x) ?x < 100000 delete (N ?x) add (N ?x + 1) }\ngoal (N 100000)\n")
    rc, out, err = fasc("run", f, timeout=600)
    clean_exit(rc, err, 0)
    check("makespan 0 (optimal-nondelay)" in out, out[-500:])
    check(out.count(" step ") == 100000, "every step in the schedule")


def flashlight_without_handle(d):
    return write(d, "no-handle.fas", f'import "{CELL}/cell.fas";\nimport "{CELL}/products/flashlight.aog";\n'
                 "init { (Unit f1 Flashlight) (Open f1) (Arrival 1 f1 Stick) (Arrival 2 f1 Receptacle) (Arrival 3 f1 Cap) }\n")


@case
def budgets_hold_for_the_whole_search(d):
    f = flashlight_without_handle(d)
    # How long --time-limit takes is measured, not asserted (docs/reliability.md: 1.15 s of wall
    # time for --time-limit 1 here); what is checked is that it ends the search, fallback and all.
    for args in (["--time-limit", "1"], ["--max-nodes", "1000"]):
        rc, out, err = fasc("run", f, *args)
        clean_exit(rc, err, 3)
        check("no schedule found before" in out and "lower bound" in out, out)
    rc, out, err = fasc("run", f, "--max-nodes", "1000", "--json")
    j = json.loads(out)
    check(j["stats"]["expanded"] + j["stats"]["dive_expanded"] <= 1000, out)


@case
def json_never_meets_a_symbol_that_is_not_utf8(d):
    f = write(d, "s.fas", RULES + 'rule r { pre (A ?x) delete (A ?x) add (B Zebra) action (say Zebra) }\n')
    data = bytearray(compile_fasb(d, f))
    i = data.find(b"Zebra")
    check(i > 0, "the symbol is in the file")
    data[i] = 0xFF
    bad = write(d, "bad.fasb", reseal(bytes(data[:-8])))
    rc, out, err = fasc("run", bad, "--mode", "chain", "--json")
    clean_exit(rc, err, 1)
    check("not UTF-8" in err, err)


@case
def transposition_table_sizes_are_checked(d):
    f = os.path.join(CELL, "instances", "flashlight.fas")
    for v in ("-1", "18446744073709551615", "17592186044415", "100000000", str(2 ** 44), "1e3", ""):
        rc, _, err = fasc("run", f, "--tt-mb", v)
        clean_exit(rc, err, 2)
        check("--tt-mb" in err, err)
    rc, out, err = fasc("run", f, "--tt-mb", "0")
    clean_exit(rc, err, 0)
    check("transposition hits 0" in out, out)


@case
def fasb_counts_allocate_nothing(d):
    data = compile_fasb(d, os.path.join(CELL, "instances", "flashlight.fas"))
    body = bytearray(data[:-8])
    # The graph section (after its tag): name (u32 length + text), then part_count.
    name = b"Flashlight"
    i = body.find(struct.pack("<I", len(name)) + name, body.find(b"GRPH"))
    check(i > 0, "the graph's name is in the file")
    struct.pack_into("<I", body, i + 4 + len(name), 0xFFFFFFFF)
    bad = write(d, "bad.fasb", reseal(bytes(body)))
    rc, _, err = fasc("run", bad, timeout=20,
                      preexec_fn=None if CASES.sanitized else lambda: resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30)))
    clean_exit(rc, err, 1)
    check("too large" in err, err)


@case
def fasb_must_be_a_regular_file(d):
    z = os.path.join(d, "z.fasb")
    os.symlink("/dev/zero", z)
    fifo = os.path.join(d, "f.fasb")
    os.mkfifo(fifo)
    folder = os.path.join(d, "dir.fasb")
    os.mkdir(folder)
    for f in (z, fifo, folder):
        rc, _, err = fasc("run", f, timeout=20)
        clean_exit(rc, err, 1)
        check("not a regular file" in err, err)


@case
def large_inputs_are_refused_before_they_cost(d):
    big = write(d, "big.fas", "states { (A ?x) }\n" + "rule r { pre (A ?x) delete (A ?x) add (A ?x) }\n" * 400000)
    rc, _, err = fasc("check", big)
    clean_exit(rc, err, 1)
    check("[input-too-large]" in err, err)
    rc, _, err = fasc("--max-input", "1M", "check", big)
    clean_exit(rc, err, 1)
    check("[input-too-large]" in err and "--max-input" in err, err)
    comment = write(d, "comment.fas", "states { (A ?x) }\n/*" + "x" * (2 << 20) + "\n")
    rc, _, err = fasc("check", comment)
    clean_exit(rc, err, 1)
    check("[unterminated-comment]" in err and ":2:1:" in err, err)


@case
def graph_trees_are_not_all_enumerated(d):
    import itertools
    n = 10
    parts = [f"x{i}" for i in range(n)]
    def name(s):
        return parts[s[0]] if len(s) == 1 else ("P" if len(s) == n else "n" + "_".join(map(str, s)))
    lines = ["graph P {", "  parts { " + " ".join(parts) + " }"]
    for k in range(2, n):
        for s in itertools.combinations(range(n), k):
            lines.append("  node %s { %s }" % (name(s), " ".join(parts[i] for i in s)))
    op = 0
    for k in range(2, n + 1):
        for s in itertools.combinations(range(n), k):
            for r in range(len(s) - 1):
                for extra in itertools.combinations(s[1:], r):
                    left = tuple(sorted((s[0],) + extra))
                    right = tuple(x for x in s if x not in left)
                    lines.append(f"  op o{op} join {name(s)} <- {name(left)} {name(right)};")
                    op += 1
    f = write(d, "every.aog", "\n".join(lines + ["}"]) + "\n")
    limit = None if CASES.sanitized else lambda: resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))
    rc, out, err = fasc("graph", f, "--max-trees", "1", preexec_fn=limit)
    clean_exit(rc, err, 0)
    check("solution trees: 34459425" in out and "best cost: 9 (1 tree;" in out, out)


@case
def many_errors_print_little(d):
    f = write(d, "many.fas", "init { " + "(B ?) " * 10000 + "}\n")
    rc, _, err = fasc("check", f)
    clean_exit(rc, err, 1)
    check(len(err) < 64 * 1024, f"{len(err)} bytes of diagnostics")
    check("more errors not shown (--error-limit 50)" in err, err[-300:])
    shown = [line for line in err.splitlines() if ": error: " in line]
    check(len(shown) == 50, f"{len(shown)} errors shown")
    f = write(d, "some.fas", "init { " + "(B ?) " * 1000 + "}\n")
    rc, _, err = fasc("--error-limit", "0", "check", f)
    shown = [line for line in err.splitlines() if ": error: " in line]
    check(len(shown) > 1000, f"all shown with --error-limit 0: {len(shown)}")
    check(max(len(line) for line in err.splitlines()) < 200, "long lines cut around the caret")


@case
def out_of_memory_is_a_message(d):
    if CASES.sanitized:
        return  # the sanitizers reserve terabytes of address space: RLIMIT_AS cannot be set
    f = os.path.join(CELL, "instances", "flashlight.fas")
    rc, out, err = fasc("run", f, "--tt-mb", "4096",
                        preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30)))
    clean_exit(rc, err, 7)
    check("out of memory" in err, err)


@case
def max_memory_ends_the_search(d):
    f = os.path.join(CELL, "instances", "three-products.fas")
    rc, out, err = fasc("run", f, "--max-memory", "1", "--tt-mb", "1")
    clean_exit(rc, err, 6)
    check("max-memory was reached" in out, out)


@case
def a_failed_stdout_is_an_error(d):
    f = os.path.join(CELL, "instances", "flashlight.fas")
    b = os.path.join(ROOT, "examples", "base-cylinder", "base_cylinder.fas")
    g = os.path.join(ROOT, "examples", "flashlight", "flashlight.aog")
    with open("/dev/full", "w") as full:
        for args in (["run", f], ["run", b, "--mode", "chain"], ["compile", b, "--dump=rete"], ["graph", g, "--trees"]):
            rc, _, err = fasc(*args, stdout=full)
            clean_exit(rc, err, 8)
            check("cannot write the output" in err, f"{args}: {err}")


@case
def outputs_are_written_whole_and_only_to_files(d):
    b = os.path.join(ROOT, "examples", "base-cylinder", "base_cylinder.fas")
    rc, _, err = fasc("compile", b, "-o", "/dev/null")
    clean_exit(rc, err, 8)
    check(stat.S_ISCHR(os.stat("/dev/null").st_mode), "/dev/null is still a device")
    os.mkdir(os.path.join(d, "adir"))
    rc, _, err = fasc("compile", b, "-o", os.path.join(d, "adir"))
    clean_exit(rc, err, 8)
    check("a directory" in err and "Success" not in err, err)
    rc, _, err = fasc("compile", b, "-o", "")
    clean_exit(rc, err, 2)
    link = os.path.join(d, "link.fasb")
    os.symlink("real.fasb", link)
    rc, _, err = fasc("compile", b, "-o", link)
    clean_exit(rc, err, 0)
    check(os.path.islink(link) and os.path.isfile(os.path.join(d, "real.fasb")), "written through the symlink")
    # A failed compile keeps the old file.
    before = open(os.path.join(d, "real.fasb"), "rb").read()
    bad = write(d, "bad.fas", "states { (A) } init { (B) }\n")
    rc, _, err = fasc("compile", bad, "-o", link)
    clean_exit(rc, err, 1)
    check(open(os.path.join(d, "real.fasb"), "rb").read() == before, "the old file is kept")


@case
def interrupt_prints_what_the_search_has(d):
    f = os.path.join(CELL, "instances", "three-products.fas")
    for sig in (signal.SIGINT, signal.SIGTERM):
        p = subprocess.Popen([CASES.binary, "run", f, "--tt-mb", "16"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        time.sleep(1.5)
        p.send_signal(sig)
        out, err = p.communicate(timeout=60)
        out, err = out.decode(), err.decode()
        clean_exit(p.returncode, err, 130)
        check("the search was interrupted" in out and "iterations" in out, out)
    # Chain mode too: a rule set that never ends.
    loop = write(d, "loop.fas", "states { (N ?x:int) } init { (N 0) }\n"
                 "rule up { pre (N ?x) delete (N ?x) add (N ?x + 1) delay 1 }\n")
    p = subprocess.Popen([CASES.binary, "run", loop, "--mode", "chain", "--max-firings", "9000000000", "--trace", "none"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    clean_exit(p.returncode, err.decode(), 130)
    check("interrupted" in out.decode(), out.decode())


@case
def no_infinity_or_nan_becomes_a_fact(d):
    f = write(d, "inf.fas", "states { (A ?x) (B ?y) } init { (A 1.0e308) }\n"
              "rule r { pre (A ?x) delete (A ?x) add (B ?x * 10) }\n")
    rc, out, err = fasc("run", f, "--mode", "chain", "--json")
    clean_exit(rc, err, 4)
    check("rule r" in err and "not finite" in err, err)
    check("null" not in out and "nan" not in out.lower(), out)


@case
def control_bytes_are_escaped(d):
    f = write(d, "nul.fas", b"states { (A) }\ninit { (A \x00 B) }\n")
    rc, _, err = fasc("check", f)
    clean_exit(rc, err, 1)
    check("\\x00" in err and "\x00" not in err, repr(err))


@case
def options_are_validated(d):
    f = os.path.join(CELL, "instances", "flashlight.fas")
    g = os.path.join(ROOT, "examples", "flashlight", "flashlight.aog")
    for args in (["run", f, "--time-limit", "0"], ["run", f, "--time-limit", "-1"], ["run", f, "--time-limit", "nan"],
                 ["run", f, "--max-nodes", "-1"], ["run", f, "--max-nodes", "0"], ["run", f, "--max-memory", "0"],
                 ["graph", g, "--max-trees", "0"], ["run", f, "--mode", "chain", "--max-firings", "0"],
                 ["--error-limit", "-1", "check", f], ["run", f, "--graph", f]):
        rc, _, err = fasc(*args)
        clean_exit(rc, err, 2)
        check(len(err) < 300, f"{args}: a short message: {err}")
    rc, out, err = fasc("run", f, "--time-limit", "1e-9")
    clean_exit(rc, err, 3)
    check("(optimal" not in out and ("best-found" in out or "no schedule found before time-limit" in out), out)


@case
def check_takes_files_after_stdlib(d):
    lib = os.path.join(d, "lib")
    os.mkdir(lib)
    f = write(d, "one.fas", "states { (A) } init { (A) }\n")
    rc, out, err = fasc("check", "--stdlib", lib, f)
    clean_exit(rc, err, 0)
    check("1 file" in out + err, out + err)
    rc, out, err = fasc("--stdlib", lib, "check", f)
    clean_exit(rc, err, 0)


@case
def times_are_exact_or_refused(d):
    # A delay or a period that is no time (fas/time.h) is refused at compile time, one computed
    # at run time past the largest time stops the run naming the rule.
    f = write(d, "big.fas", "states { (A) (B) } init { (A) }\n"
              "rule r { pre (A) delete (A) add (B) delay 1.0e12 }\n"
              "rule t { pre (B) delete (B) unconditional every 1.0e-12 }\n")
    rc, _, err = fasc("check", f)
    clean_exit(rc, err, 1)
    check("[number-out-of-range]" in err and "[invalid-period]" in err, err)
    g = write(d, "run.fas", "states { (A ?x) (B) } init { (A 1.0e12) }\n"
              "rule r { pre (A ?x) delete (A ?x) add (B) delay ?x }\ngoal (B)\n")
    rc, _, err = fasc("run", g)
    clean_exit(rc, err, 4)
    check("rule r" in err and "delay" in err, err)
    # Sums of decimals are exact: three stows of 1.4 end at 4.2.
    h = write(d, "sum.fas", "states { (N ?x:int) } init { (N 0) }\n"
              "rule step { pre (N ?x) ?x < 3 delete (N ?x) add (N ?x + 1) delay 1.4 }\ngoal (N 3)\n")
    rc, out, err = fasc("run", h)
    clean_exit(rc, err, 0)
    check("makespan 4.2 (optimal-nondelay)" in out, out)


@case
def folding_agrees_with_run_time(d):
    f = write(d, "mod.fas", "states { (A ?x) (B ?y) (C ?z) } init { (A -1) }\n"
              "rule r { pre (A ?x) delete (A ?x) add (B 7 % -1) (C 7 % ?x) }\n")
    rc, out, err = fasc("run", f, "--mode", "chain", "--final-facts")
    clean_exit(rc, err, 0)
    check("(B 0)" in out and "(C 0)" in out, out)


# --- huge pages ---

@case
def runs_and_large_inputs_run_on_huge_pages(d):
    """fasc started on 16 MiB or more of input, or to run rules on 1 MiB or more, starts itself
    again with glibc's huge-page, top-pad and mmap-threshold tunables; started to run rules on a
    smaller input, it asks for huge pages for its heap in the process, without a restart
    (tools/fasc/huge_pages.h); either where the kernel has
    transparent huge pages. Seen from the C++ compiler a --native check or run starts: the
    environment fasc was started with, and fasc's mappings advised as huge pages (the VmFlags
    `hg` of its /proc smaps). The compiler itself inherits the user's environment, not the
    tunables. The user's own tunables are kept, FASC_HUGE_PAGES=0 says no, and the run's output
    is the same either way."""
    try:
        with open("/sys/kernel/mm/transparent_hugepage/enabled") as f:
            available = "[never]" not in f.read()
    except OSError:
        available = False
    available = available and not CASES.sanitized  # a sanitizer's malloc reads no glibc tunable: no restart
    rules = write(d, "rules.fas", "states { (A ?x) (B ?y) } init { (A 1) (A 2) }\n"
                                  "rule r { pre (A ?x) delete (A ?x) add (B ?x) }\n")
    big = write(d, "big.fas", "// " + "x" * (16 << 20) + "\n")
    medium = write(d, "medium.fas", "// " + "x" * (1 << 20) + "\n")
    small = write(d, "small.fas", "// x\n")
    seen, own, advised = os.path.join(d, "tunables.txt"), os.path.join(d, "own.txt"), os.path.join(d, "advised.txt")
    # glibc (2.36) cuts the GLIBC_TUNABLES a process starts with at each ':' in place, so its
    # parent's /proc environ has the tunables as entries of their own after the first.
    cxx = write(d, "cxx.sh", "#!/bin/sh\n"
                "tr '\\000' '\\n' < /proc/$PPID/environ | awk 'f && /^glibc\\./ { printf \":%s\", $0; next } { f = 0 } "
                f"/^GLIBC_TUNABLES=/ {{ f = 1; printf \"%s\", substr($0, 16) }}' > '{seen}'\n"
                f"grep -c '^VmFlags:.* hg' /proc/$PPID/smaps > '{advised}'\n"
                f"printf '%s' \"${{GLIBC_TUNABLES-(unset)}}\" > '{own}'\nexit 1\n")
    os.chmod(cxx, 0o755)

    def run(args, **env):
        e = {k: v for k, v in os.environ.items() if k not in ("GLIBC_TUNABLES", "FASC_HUGE_PAGES")}
        e.update(env)
        p = subprocess.run([CASES.binary, *args], env=e, capture_output=True, timeout=300)
        return p.returncode, p.stdout.decode(errors="backslashreplace"), p.stderr.decode(errors="backslashreplace")

    def tunables(data, command="check", before=(), **env):
        """fasc's GLIBC_TUNABLES as it was started (restarted or not), and whether it had memory
        advised as huge pages, after checking that the compiler it started saw the user's own
        tunables (or none)."""
        for path in (seen, own, advised):
            if os.path.exists(path):
                os.remove(path)
        rc, _, err = run([*before, command, rules, data, "--native"], CXX=cxx, FASC_CACHE_DIR=os.path.join(d, "cache"), **env)
        clean_exit(rc, err, 9)  # the stand-in compiler fails, after it wrote what it saw
        with open(own) as f:
            inherited = f.read()
        check(inherited == env.get("GLIBC_TUNABLES", "(unset)"), f"the compiler's GLIBC_TUNABLES: {inherited!r}, given {env}")
        with open(seen) as f, open(advised) as g:
            return f.read(), int(g.read().strip() or 0) > 0

    on = "glibc.malloc.hugetlb=1:glibc.malloc.top_pad=67108864:glibc.malloc.mmap_threshold=33554432"
    restarted, in_process, neither = (on, available), ("", available), ("", False)
    got = tunables(big)
    check(got == (restarted if available else neither), f"a large input: {got!r}")
    got = tunables(small)
    check(got == neither, f"a small input: {got!r}")
    got = tunables(small, "run")
    check(got == in_process, f"a run of a small input: {got!r}")
    got = tunables(small, "run", before=("--error-limit", "5"))
    check(got == in_process, f"a run after a global option: {got!r}")
    got = tunables(big, "run")
    check(got == (restarted if available else neither), f"a run of a large input: {got!r}")
    got = tunables(medium, "run")
    check(got == (restarted if available else neither), f"a run of 1 MiB of input: {got!r}")
    got = tunables(medium)
    check(got == neither, f"a check of 1 MiB of input: {got!r}")
    got = tunables(big, FASC_HUGE_PAGES="0")
    check(got == neither, f"FASC_HUGE_PAGES=0: {got!r}")
    got = tunables(small, "run", FASC_HUGE_PAGES="0")
    check(got == neither, f"FASC_HUGE_PAGES=0 on a run: {got!r}")
    got = tunables(big, GLIBC_TUNABLES="glibc.malloc.hugetlb=0")
    check(got == ("glibc.malloc.hugetlb=0", False), f"the user's hugetlb: {got!r}")
    got = tunables(small, "run", GLIBC_TUNABLES="glibc.malloc.hugetlb=0")
    check(got == ("glibc.malloc.hugetlb=0", False), f"the user's hugetlb on a run: {got!r}")
    got = tunables(big, GLIBC_TUNABLES="glibc.malloc.arena_max=2")
    check(got == (("glibc.malloc.arena_max=2:" + on, True) if available else ("glibc.malloc.arena_max=2", False)),
          f"the user's other tunables: {got!r}")
    got = tunables(big, GLIBC_TUNABLES="glibc.malloc.top_pad=4096")
    want = "glibc.malloc.top_pad=4096:glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432"
    check(got == ((want, True) if available else ("glibc.malloc.top_pad=4096", False)), f"the user's top_pad: {got!r}")
    got = tunables(big, GLIBC_TUNABLES="glibc.malloc.mmap_threshold=65536")
    want = "glibc.malloc.mmap_threshold=65536:glibc.malloc.hugetlb=1:glibc.malloc.top_pad=67108864"
    check(got == ((want, True) if available else ("glibc.malloc.mmap_threshold=65536", False)), f"the user's mmap_threshold: {got!r}")
    got = tunables(small, "run", GLIBC_TUNABLES="glibc.malloc.top_pad=4096")
    check(got == ("glibc.malloc.top_pad=4096", available), f"the user's top_pad on a run: {got!r}")
    for data in (big, small):
        chain = ["run", rules, data, "--mode", "chain", "--final-facts"]
        on_pages, plain = run(chain), run(chain, FASC_HUGE_PAGES="0")
        clean_exit(on_pages[0], on_pages[2], 0)
        check(on_pages == plain and "(B 1)" in on_pages[1] and "(B 2)" in on_pages[1], f"{on_pages} against {plain}")


if __name__ == "__main__":
    sys.exit(CASES.main())
