#!/usr/bin/env python3
"""The native back end on the command line (docs/native.md): a module built, cached and run
as the interpreter runs; a host linking the generated sources; and every way a module can be
wrong (foreign, stale, for another rule set, not there) or cannot be built (no C++ compiler)
refused with a message and a clean exit status.

The command line is tests/script_cases.py's.
"""
import fcntl
import glob
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from script_cases import Cases, check, write  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CELL = os.path.join(ROOT, "examples", "two-robot-cell", "instances", "flashlight.fas")
CASES = Cases()
case = CASES.case


def fasc(*args, env=None, cwd=None):
    e = dict(os.environ)
    e.update(env or {})
    p = subprocess.run([CASES.binary, *args], cwd=cwd, env=e, capture_output=True, timeout=600)
    return p.returncode, p.stdout.decode(errors="backslashreplace"), p.stderr.decode(errors="backslashreplace")


def clean_exit(rc, err, want):
    check(rc == want, f"exit {rc}, want {want}; stderr: {err[:800]}")
    check("terminate called" not in err and "Sanitizer" not in err and "runtime error" not in err,
          f"a crash or a sanitizer report: {err[:800]}")


def steady(out):
    """The output without the run's own time and rate."""
    return re.sub(r"seconds [0-9.]+, [0-9]+ nodes/s", "seconds S", out)


def same_bytes(a, b):
    with open(a, "rb") as x, open(b, "rb") as y:
        return x.read() == y.read()


def compile_so(d, source, out, *extra):
    flags = os.environ.get("FASC_NATIVE_CXXFLAGS", "").split()
    p = subprocess.run(["c++", "-std=c++20", "-O1", "-fPIC", "-shared", *flags, *extra, "-o", out, source],
                       capture_output=True, timeout=600)
    check(p.returncode == 0, p.stderr.decode()[:2000])


@case
def a_module_runs_as_the_interpreter_does(d):
    module = os.path.join(d, "flashlight.so")
    rc, out, err = fasc("compile", CELL, "--native", "-o", module)
    clean_exit(rc, err, 0)
    rc, want, err = fasc("run", CELL, "--threads", "1")
    clean_exit(rc, err, 0)
    # The module's joins recomputed at each node (the default) or its matches kept: the same plan,
    # node for node.
    for args in ([module], [CELL, "--native"], [module, "--match", "recompute"], [module, "--match", "incremental"]):
        rc, got, err = fasc("run", *args, "--threads", "1")
        clean_exit(rc, err, 0)
        check(steady(got) == steady(want), f"{args}: the plan differs:\n{got}\n---\n{want}")
    # chain mode and the simulator too
    for mode in (["--mode", "chain", "--max-firings", "30"],):
        rc, want, err = fasc("run", CELL, *mode)
        rc2, got, err2 = fasc("run", module, *mode)
        check(rc == rc2 and got == want, f"{mode}: {got} / {want} {err2}")
    # The simulator, with the search in the loop, on the stream rules and two scenarios.
    stream = os.path.join(ROOT, "examples", "two-robot-cell", "stream.fas")
    for scn in ("mixed.scn", "pump-gearbox.scn"):
        path = os.path.join(ROOT, "examples", "two-robot-cell", "scenarios", scn)
        rc, want, err = fasc("simulate", stream, "--scenario", path, "--trace")
        clean_exit(rc, err, 0)
        rc2, got, err2 = fasc("simulate", stream, "--scenario", path, "--trace", "--native")
        clean_exit(rc2, err2, 0)
        check(steady(got) == steady(want) and "decisions" in want, f"simulate {scn}:\n{got[:800]}\n---\n{want[:800]}")


@case
def unconditional_rules_plan_alike_through_a_module_both_ways(d):
    # The unconditional rules' matches are asked for apart from the others' (at each time step).
    rules = write(d, "tick.fas", """states { (A ?n:int) (B ?n:int) (Count ?k:int) (Ready ?r) }
init { (A 1) (A 2) (A 3) (Count 0) (Ready r1) (Ready r2) }
rule start { pre (A ?n) (Ready ?r) delete (A ?n) (Ready ?r) add (B ?n) (Ready ?r) delay ?n * 2 }
rule tick { pre (B ?n) (Count ?k) delete (B ?n) (Count ?k) add (Count ?k + 1) unconditional every 3 }
goal (Count 3)
""")
    rc, want, err = fasc("run", rules, "--threads", "1")
    clean_exit(rc, err, 0)
    check("makespan 9" in want, want)
    for match in ("recompute", "incremental"):
        rc, got, err = fasc("run", rules, "--native", "--match", match, "--threads", "1")
        clean_exit(rc, err, 0)
        check(steady(got) == steady(want), f"{match}:\n{got}\n---\n{want}")


@case
def recomputing_needs_a_module(d):
    rc, out, err = fasc("run", CELL, "--match", "recompute")
    clean_exit(rc, err, 2)
    check("--match recompute" in err and "--native" in err and out == "", err)


@case
def a_match_blocked_again_and_again_in_a_crowded_list_is_found(d):
    """A match of `(phase run) not (item ?_)` has one fact, the control fact, which a hundred
    other records hold: blocking it walks that list once, then the rule's matches are filed
    by their facts (native_support.h, Matcher::lose). A hundred blockings in chain mode, and a
    search over a dozen, give what the interpreter gives."""
    slots = " ".join(f"(slot {i})" for i in range(1, 101))

    def rules(limit, goal):
        return (f"states {{ (phase ?p) (item ?i:int) (counter ?n:int) (slot ?s:int) (done) }}\n"
                f"init {{ (phase run) (counter 0) {slots} }}\n"
                "rule idle { pre (phase run) not (item ?_) not (done) add (item 1) priority 5 }\n"
                f"rule consume {{ pre ?i <- (item ?_) ?c <- (counter ?n) ?n < {limit} delete ?i ?c add (counter ?n + 1) priority 5 }}\n"
                f"rule stop {{ pre (counter {limit}) not (done) add (done) priority 9 }}\n"
                "rule low { pre (phase run) (slot ?s) action (low ?s) priority 1 }\n" + goal)

    chain = write(d, "chain.fas", rules(100, ""))
    args = ["--mode", "chain", "--final-facts"]
    rc, want, err = fasc("run", chain, *args)
    clean_exit(rc, err, 0)
    rc, got, err = fasc("run", chain, "--native", *args)
    clean_exit(rc, err, 0)
    check(got == want and want.count("idle") == 100 and "(counter 100)" in want, f"chain:\n{got[-600:]}\n---\n{want[-600:]}")
    plan = write(d, "plan.fas", rules(12, "goal (done)\n"))
    rc, want, err = fasc("run", plan, "--threads", "1")
    clean_exit(rc, err, 0)
    rc, got, err = fasc("run", plan, "--native", "--threads", "1")
    clean_exit(rc, err, 0)
    check(steady(got) == steady(want) and "makespan" in want, f"plan:\n{got}\n---\n{want}")


@case
def a_second_build_of_the_same_rules_is_a_cache_hit(d):
    cache = os.path.join(d, "cache")
    env = {"FASC_CACHE_DIR": cache}
    rc, out, err = fasc("compile", CELL, "--native", "-o", os.path.join(d, "a.so"), env=env)
    clean_exit(rc, err, 0)
    built = glob.glob(os.path.join(cache, "*.so"))
    check(len(built) == 1, f"the cache holds {built}")
    stamp = os.stat(built[0]).st_mtime_ns
    # No compiler is needed the second time: the module is found by its sources' hash.
    rc, out, err = fasc("compile", CELL, "--native", "-o", os.path.join(d, "b.so"), env={**env, "CXX": "/nonexistent/c++"})
    check(rc == 9, "CXX is consulted before the cache, so the second build must still find the compiler")
    rc, out, err = fasc("compile", CELL, "--native", "-o", os.path.join(d, "b.so"), env=env)
    clean_exit(rc, err, 0)
    check(glob.glob(os.path.join(cache, "*.so")) == built and os.stat(built[0]).st_mtime_ns == stamp, "built again")
    check(same_bytes(os.path.join(d, "a.so"), os.path.join(d, "b.so")), "the two modules differ")
    # A cached module cut short (by something outside fasc) is built again, not loaded.
    with open(built[0], "r+b") as f:
        f.truncate(4096)
    rc, out, err = fasc("compile", CELL, "--native", "-o", os.path.join(d, "c.so"), env=env)
    clean_exit(rc, err, 0)
    check(os.path.getsize(built[0]) > 4096 and same_bytes(built[0], os.path.join(d, "c.so")), "the cut module was not built again")
    rc, out, err = fasc("run", os.path.join(d, "c.so"), "--threads", "1")
    clean_exit(rc, err, 0)


# A rule set of three files: main.fas imports "step" (a stdlib module, from the first of
# --stdlib lib1, lib2 that has it) and part.fas; each firing is one action, so the actions name
# which rules ran.
MAIN = 'import "step";\nimport "part.fas";\ninit { (Part a) (Part b) }\n'
PART = 'states { (Part ?p) (Done ?p) }\n'
STEP = 'rule step {\n  pre (Part ?p) not (Done ?p)\n  add (Done ?p)\n  action (WHO ?p)\n}\n'


def inputs_layout(d):
    os.makedirs(os.path.join(d, "lib1"), exist_ok=True)
    os.makedirs(os.path.join(d, "lib2"), exist_ok=True)
    write(d, "main.fas", MAIN)
    write(d, "part.fas", PART)
    write(d, "lib2/step.fas", STEP.replace("WHO", "lib2"))
    return ["--stdlib", os.path.join(d, "lib1"), "--stdlib", os.path.join(d, "lib2")]


def chain(*args, cwd):
    rc, out, err = fasc("run", *args, "--mode", "chain", "--trace", "actions", cwd=cwd)
    clean_exit(rc, err, 0)
    return out


@case
def a_module_is_found_by_its_inputs_until_one_of_them_changes(d):
    """A second build from the same files takes the module from the cache without compiling the
    sources (a manifest of the files read); an imported file changed, or a stdlib module put in a
    folder searched before the one it came from, is a new build, never the old module."""
    stdlib = inputs_layout(d)
    env = {"FASC_CACHE_DIR": os.path.join(d, "cache")}
    rc, out, err = fasc("compile", *stdlib, "main.fas", "--native", "-o", "a.so", env=env, cwd=d)
    clean_exit(rc, err, 0)
    (manifest,) = glob.glob(os.path.join(d, "cache", "fasc-inputs-*.txt"))
    with open(manifest) as f:
        lines = f.read().splitlines()
    read = [l.split(" ", 3)[3] for l in lines if l.startswith("read ")]
    check(read == ["main.fas", os.path.join(d, "lib2", "step.fas"), "part.fas"], f"read {read}")
    check(f"absent {os.path.join(d, 'lib1', 'step.fas')}" in lines and lines[-1] == "end", f"manifest {lines}")
    stamp = os.stat(manifest).st_mtime_ns
    rc, out, err = fasc("compile", *stdlib, "main.fas", "--native", "-o", "b.so", env=env, cwd=d)
    clean_exit(rc, err, 0)
    check(same_bytes(os.path.join(d, "a.so"), os.path.join(d, "b.so")), "the second build differs")
    check(os.stat(manifest).st_mtime_ns == stamp, "the manifest was written again on a hit")
    check("(lib2 a)" in chain("b.so", cwd=d), "the module does not run lib2's rule")

    # An imported file changed: built again, the change in the module.
    write(d, "part.fas", PART + "init { (Part c) }\n")
    rc, out, err = fasc("compile", *stdlib, "main.fas", "--native", "-o", "c.so", env=env, cwd=d)
    clean_exit(rc, err, 0)
    check("(lib2 c)" in chain("c.so", cwd=d), "the changed import is not in the module")
    # A stdlib module in the folder searched first now: its rule, not lib2's.
    write(d, "lib1/step.fas", STEP.replace("WHO", "lib1"))
    rc, out, err = fasc("compile", *stdlib, "main.fas", "--native", "-o", "e.so", env=env, cwd=d)
    clean_exit(rc, err, 0)
    got = chain("e.so", cwd=d)
    check("(lib1 a)" in got and "lib2" not in got, f"the module runs {got!r}")
    # fasc run --native likewise: each time what the interpreter runs from the files as they are.
    for n in range(2):
        check(chain(*stdlib, "main.fas", "--native", cwd=d) == chain(*stdlib, "main.fas", cwd=d), f"run {n}")
    write(d, "lib1/step.fas", STEP.replace("WHO", "lib1b"))
    got = chain(*stdlib, "main.fas", "--native", cwd=d)
    check("(lib1b a)" in got and got == chain(*stdlib, "main.fas", cwd=d), f"run --native after a change: {got!r}")
    # A compiled rule set (.fasb) run --native is not found by its file name: a new .fasb under
    # the same name runs as it is.
    for who in ("fasb1", "fasb2"):
        write(d, "lib1/step.fas", STEP.replace("WHO", who))
        rc, out, err = fasc("compile", *stdlib, "main.fas", "-o", "r.fasb", cwd=d)
        clean_exit(rc, err, 0)
        got = chain("r.fasb", "--native", cwd=d)
        check(f"({who} a)" in got, f"r.fasb --native runs {got!r}")


@case
def inputs_that_warn_or_a_manifest_cut_short_are_compiled_again(d):
    """Sources with warnings are compiled each time (so each build prints them); a manifest cut
    short, or one whose module has gone from the cache, is not taken."""
    stdlib = inputs_layout(d)
    cache = os.path.join(d, "cache")
    env = {"FASC_CACHE_DIR": cache}
    write(d, "warns.fas", MAIN + "states { (Unused ?x) }\n")
    for out in ("w1.so", "w2.so"):
        rc, _, err = fasc("compile", *stdlib, "warns.fas", "--native", "-o", out, env=env, cwd=d)
        clean_exit(rc, err, 0)
        check("unused-state" in err, f"no warning: {err}")
    check(not glob.glob(os.path.join(cache, "fasc-inputs-*.txt")), "a manifest for sources that warn")
    rc, _, err = fasc("compile", *stdlib, "main.fas", "--native", "-o", "a.so", env=env, cwd=d)
    clean_exit(rc, err, 0)
    (manifest,) = glob.glob(os.path.join(cache, "fasc-inputs-*.txt"))
    with open(manifest) as f:
        text = f.read()
    with open(manifest, "w") as f:
        f.write(text.replace("end\n", ""))
    rc, _, err = fasc("compile", *stdlib, "main.fas", "--native", "-o", "b.so", env=env, cwd=d)
    clean_exit(rc, err, 0)
    with open(manifest) as f:
        check(f.read() == text, "the manifest cut short was not written again whole")
    module = [l.split(" ", 1)[1] for l in text.splitlines() if l.startswith("module ")][0]
    os.remove(module)
    rc, _, err = fasc("compile", *stdlib, "main.fas", "--native", "-o", "c.so", env=env, cwd=d)
    clean_exit(rc, err, 0)
    check(os.path.exists(module) and same_bytes(module, os.path.join(d, "c.so")), "the module gone was not built again")
    check("(lib2 a)" in chain("c.so", cwd=d), "the module rebuilt does not run")


@case
def builds_of_one_module_at_once_compile_it_once(d):
    """A build that finds another process building the same module (its lock held) waits, and
    then takes the module that process put in the cache instead of compiling it again. The
    other process here is this test: it holds the lock, sees the build wait on it (/proc/locks
    lists a blocked request), puts the module in place and lets go."""
    cache = os.path.join(d, "cache")
    calls = os.path.join(d, "calls")
    cxx = write(d, "cxx", f'#!/bin/sh\necho "$@" >> {calls}\nexec c++ "$@"\n')
    os.chmod(cxx, 0o755)
    env = {"FASC_CACHE_DIR": cache, "CXX": cxx}
    rc, out, err = fasc("compile", CELL, "--native", "-o", os.path.join(d, "a.so"), env=env)
    clean_exit(rc, err, 0)
    (module,) = glob.glob(os.path.join(cache, "*.so"))
    lock_path = module[:-3] + ".lock"
    check(os.path.exists(lock_path), f"no lock beside {module}")
    saved = os.path.join(d, "saved.so")
    shutil.move(module, saved)
    e = dict(os.environ)
    e.update(env)
    with open(lock_path, "r+") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        p = subprocess.Popen([CASES.binary, "compile", CELL, "--native", "-o", os.path.join(d, "b.so")], env=e,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        ino = f":{os.stat(lock_path).st_ino} "
        waited = False
        for _ in range(6000):  # until the build is seen waiting (10 minutes at most)
            with open("/proc/locks") as locks:
                if any("->" in line and ino in line for line in locks):
                    waited = True
                    break
            if p.poll() is not None:
                break
            time.sleep(0.1)
        check(waited, f"the build did not wait on the lock (exit {p.poll()})")
        shutil.move(saved, module)
    out, err = p.communicate(timeout=600)
    clean_exit(p.returncode, err.decode(), 0)
    with open(calls) as f:
        check(len(f.readlines()) == 1, "the module was compiled again")
    check(same_bytes(os.path.join(d, "a.so"), os.path.join(d, "b.so")), "the two modules differ")


@case
def check_native_builds_the_module_too(d):
    env = {"FASC_CACHE_DIR": os.path.join(d, "cache")}
    rc, out, err = fasc("check", CELL, env=env)
    clean_exit(rc, err, 0)
    check("native" not in out and not os.path.exists(env["FASC_CACHE_DIR"]), out)
    rc, out, err = fasc("check", CELL, "--native", env=env)
    clean_exit(rc, err, 0)
    check(out.startswith("ok: ") and "its native module built" in out, out)
    check(len(glob.glob(os.path.join(env["FASC_CACHE_DIR"], "*.so"))) == 1, "no module in the cache")
    # What the compiler refuses is found by check, with its exit status.
    rc, out, err = fasc("check", CELL, "--native", env={"CXX": "/nonexistent/c++", "FASC_CACHE_DIR": os.path.join(d, "other")})
    clean_exit(rc, err, 9)
    check(out == "" and "CXX is '/nonexistent/c++'" in err, out + err)


@case
def no_cpp_compiler_names_what_to_install(d):
    rc, out, err = fasc("run", CELL, "--native", env={"CXX": "", "PATH": d, "FASC_CACHE_DIR": d})
    clean_exit(rc, err, 9)
    check("no C++ compiler found" in err and "apt install g++" in err and out == "", err)
    rc, out, err = fasc("compile", CELL, "--native", "-o", os.path.join(d, "m.so"), env={"CXX": "/nonexistent/c++"})
    clean_exit(rc, err, 9)
    check("CXX is '/nonexistent/c++'" in err, err)
    check(not os.path.exists(os.path.join(d, "m.so")), "a module was written")
    rc, out, err = fasc("compile", CELL, "--native")
    clean_exit(rc, err, 2)
    check("-o NAME.so" in err, err)


@case
def foreign_and_broken_modules_are_refused(d):
    junk = write(d, "junk.so", b"not an ELF file at all")
    rc, out, err = fasc("run", junk)
    clean_exit(rc, err, 1)
    check(err.startswith(junk + ": error: cannot load this native module"), err)
    src = write(d, "other.cpp", 'extern "C" int something_else() { return 1; }\n')
    other = os.path.join(d, "other.so")
    compile_so(d, src, other)
    rc, out, err = fasc("run", other)
    clean_exit(rc, err, 1)
    check("not a fasc native module" in err, err)
    rc, out, err = fasc("run", os.path.join(d, "missing.so"))
    clean_exit(rc, err, 1)
    check("cannot load this native module" in err, err)
    rc, out, err = fasc("run", other, CELL)
    clean_exit(rc, err, 2)
    check("runs alone" in err, err)


@case
def modules_cut_short_or_for_another_machine_are_refused(d):
    # A module file cut short crashed the loader with SIGBUS; one for another machine failed inside
    # it. Both are read from the ELF headers first (native/module_file.h).
    import struct
    module = os.path.join(d, "whole.so")
    rc, out, err = fasc("compile", CELL, "--native", "-o", module)
    clean_exit(rc, err, 0)
    with open(module, "rb") as f:
        whole = f.read()

    def refused(name, data, words):
        path = write(d, name, data)
        rc, out, err = fasc("run", path)
        clean_exit(rc, err, 1)
        check(err.startswith(path + ": error: cannot load this native module: ") and words in err and out == "", f"{name}: {err}")

    for n in (10, 64, 200, 3000, len(whole) // 2, len(whole) - 1):
        refused(f"cut{n}.so", whole[:n], "cut short")
    # Without its section headers (which lie at the end, and are what a cut reaches first), a cut
    # is found at the segments.
    ident = whole[:16]
    check(ident[4] == 2 and ident[5] == 1, "the tests read a 64-bit little-endian ELF file")
    bare = bytearray(whole)
    struct.pack_into("<Q", bare, 40, 0)
    struct.pack_into("<HHH", bare, 58, 0, 0, 0)
    refused("bare.so", bytes(bare[: len(whole) // 2]), "segments")
    machine = struct.unpack_from("<H", whole, 18)[0]
    other = bytearray(whole)
    struct.pack_into("<H", other, 18, 183 if machine != 183 else 62)  # aarch64, or x86-64 on one
    refused("other-cpu.so", bytes(other), "another processor")
    narrow = bytearray(whole)
    narrow[4] = 1  # ELFCLASS32
    refused("32bit.so", bytes(narrow), "another kind of machine")
    # The whole file still loads.
    rc, out, err = fasc("run", module, "--threads", "1")
    clean_exit(rc, err, 0)


@case
def stale_modules_are_refused(d):
    src = os.path.join(d, "src")
    rc, out, err = fasc("compile", CELL, "--emit", "native", src)
    clean_exit(rc, err, 0)
    main = os.path.join(src, "flashlight.cpp")
    with open(main) as f:
        text = f.read()
    m = re.search(r'FASC_NATIVE_ABI, "([^"]+)", (0x[0-9a-f]+ull), (0x[0-9a-f]+ull)', text)
    check(m, "the module's header fields are not where they were")
    edits = {
        "version": (text.replace(m.group(0), f'FASC_NATIVE_ABI, "0.0.9", {m.group(2)}, {m.group(3)}'), "generated by fasc 0.0.9"),
        "support": (text.replace(m.group(0), f'FASC_NATIVE_ABI, "{m.group(1)}", 0x1ull, {m.group(3)}'),
                    "its runtime code (hash 0000000000000001) is not this one's"),
        "network": (text.replace(m.group(0), f'FASC_NATIVE_ABI, "{m.group(1)}", {m.group(2)}, 0x2ull'), "generated for another rule set"),
        "abi": (text.replace(m.group(0), f'FASC_NATIVE_ABI + 1, "{m.group(1)}", {m.group(2)}, {m.group(3)}'), "interface version"),
    }
    for name, (edited, words) in edits.items():
        check(edited != text, name)
        path = write(src, f"{name}.cpp", edited)
        so = os.path.join(d, f"{name}.so")
        compile_so(d, path, so, "-I", src)
        rc, out, err = fasc("run", so)
        clean_exit(rc, err, 1)
        check(words in err and "compile" in err and out == "", f"{name}: {err}")
    # The sources as they were do load.
    so = os.path.join(d, "ok.so")
    compile_so(d, main, so)
    rc, out, err = fasc("run", so, "--threads", "1")
    clean_exit(rc, err, 0)


if __name__ == "__main__":
    sys.exit(CASES.main())
