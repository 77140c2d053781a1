#!/usr/bin/env python3
"""The installed package (docs/embedding.md): `cmake --install` into a temporary prefix, then, built
against that prefix only: examples/embed with find_package, run with its rule set loaded from the
.fasb and from the C++ of `fasc compile --emit cpp`, its actions the same both ways and the same
as `fasc serve` gives a Python host on the same events; a host compiling at run time with
fas::compiler; a host built with pkg-config; every public header compiling alone with
-Wall -Wextra -Werror and reaching no Boost, ANTLR or runtime-internal header.

The command line is tests/script_cases.py's; the build tree is the one holding --fasc.
"""
import glob
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TESTS = os.path.dirname(HERE)
sys.path.insert(0, TESTS)
sys.path.insert(0, os.path.join(TESTS, "serve"))
from client import ServeClient, action_text, ticks  # noqa: E402
from script_cases import Cases, check  # noqa: E402

ROOT = os.path.dirname(TESTS)
CELL = os.path.join(ROOT, "examples", "two-robot-cell")
SCENARIO = os.path.join(CELL, "scenarios", "pump-gearbox.scn")
CASES = Cases()
case = CASES.case
SAN = ["-fsanitize=address,undefined", "-fno-omit-frame-pointer"]


def run(argv, cwd=None, timeout=900):
    p = subprocess.run(argv, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=timeout)
    return p.returncode, p.stdout


def install(d):
    prefix = os.path.join(d, "prefix")
    build = os.path.dirname(CASES.binary)
    rc, out = run(["cmake", "--install", build, "--prefix", prefix])
    check(rc == 0, f"cmake --install: {out}")
    return prefix


def cxx_flags():
    return " ".join(SAN) if CASES.sanitized else ""


def build_project(src, build, prefix):
    rc, out = run(["cmake", "-S", src, "-B", build, "-G", "Ninja", f"-DCMAKE_PREFIX_PATH={prefix}",
                   f"-DCMAKE_CXX_FLAGS={cxx_flags()}", "-DCMAKE_BUILD_TYPE=Debug"])
    check(rc == 0, f"configure {src}: {out}")
    rc, out = run(["cmake", "--build", build])
    check(rc == 0, f"build {src}: {out}")


def time_text(t):
    """Time::text(): the exact decimal of the ticks, "27.4", "3"."""
    n = ticks(t)
    whole, frac = divmod(n, 1_000_000_000)
    return str(whole) if frac == 0 else f"{whole}.{frac:09d}".rstrip("0")


def served(argv):
    """examples/embed/main.cpp's loop, with fasc serve as the session: its printed lines."""
    arrivals = []
    for line in open(SCENARIO):
        w = line.split("#")[0].split()
        if w:
            arrivals.append((float(w[0]), w[1], w[2]))
    c = ServeClient(argv)
    product = {f[2]: f[1] for f in c.ok("facts")["facts"] if len(f) == 3 and f[0] == "Part"}
    out, seen, nxt, n = [], set(), 0, 0
    last = c.ok("stats")

    def show(r):
        for f in r["fired"]:
            acts = " ".join(action_text([a]) for a in f["actions"]) or "-"
            out.append(f"{time_text(f['time'])} {f['rule']} {acts}")
        return r

    while True:
        now = ticks(last["time"])
        while nxt < len(arrivals) and ticks(arrivals[nxt][0]) <= now:
            at, unit, part = arrivals[nxt]
            if unit not in seen:
                seen.add(unit)
                c.ok("assert", fact=["Unit", unit, product[part]])
                c.ok("assert", fact=["Open", unit])
            n += 1
            last = c.ok("assert", fact=["Arrival", n, unit, part])
            nxt += 1
        if nxt == len(arrivals) and last["goal"]:
            out.append(f"done at {time_text(last['time'])}")
            break
        r = show(c.ok("decide"))
        last = r
        if r["fired"]:
            continue
        later = [ticks(r["next_event"])] if r["next_event"] is not None else []
        if nxt < len(arrivals):
            later.append(ticks(arrivals[nxt][0]))
        if not later:
            out.append(f"stuck at {time_text(last['time'])}")
            break
        last = show(c.ok("advance", to=min(later) / 1_000_000_000))
    check(c.close() == 0, "serve's exit status")
    return "\n".join(out) + "\n"


@case
def the_embed_example_builds_on_the_package_and_runs_both_ways(d):
    prefix = install(d)
    check(not os.path.exists(os.path.join(prefix, "include", "fas", "detail")), "runtime internals were installed")
    build = os.path.join(d, "embed")
    build_project(os.path.join(ROOT, "examples", "embed"), build, prefix)
    exe = os.path.join(build, "embed")
    rc, from_file = run([exe, "--fasb", os.path.join(build, "two_robot_cell.fasb"), SCENARIO])
    check(rc == 0, f"embed --fasb: {from_file}")
    rc, embedded = run([exe, "--embedded", SCENARIO])
    check(rc == 0, f"embed --embedded: {embedded}")
    check(from_file == embedded, f"the emitted C++ behaves unlike its .fasb:\n{from_file}\n---\n{embedded}")
    lines = from_file.splitlines()
    check(len(lines) > 20 and lines[-1].startswith("done at "), f"the example did not finish the cell:\n{from_file}")
    check(any(" finish (finish " in line for line in lines), f"no product was finished:\n{from_file}")
    # The same events through fasc serve (the installed one), from the source and from the .fasb.
    fasc = os.path.join(prefix, "bin", "fasc")
    for rules in (os.path.join(CELL, "stream.fas"), os.path.join(build, "two_robot_cell.fasb")):
        via_serve = served([fasc, "serve", rules])
        check(via_serve == from_file, f"fasc serve ({rules}) and the embedded session differ:\n{via_serve}\n---\n{from_file}")
    rc, out = run([exe, "--fasb", os.path.join(d, "missing.fasb"), SCENARIO])
    check(rc == 1 and "load error" in out and "missing.fasb" in out, f"a missing .fasb: {rc} {out}")


@case
def a_host_compiles_at_run_time_with_the_compiler_package(d):
    prefix = install(d)
    build = os.path.join(d, "host")
    build_project(os.path.join(HERE, "compile_host"), build, prefix)
    exe = os.path.join(build, "compile_host")
    rc, out = run([exe, os.path.join(CELL, "instances", "flashlight.fas")])
    check(rc == 0 and out.startswith("makespan 15 optimal-nondelay steps "), f"compile_host: {rc} {out}")
    bad = os.path.join(d, "bad.fas")
    with open(bad, "w") as f:
        f.write("rule r {\n  when (A ?x)\n  then add (B ?y)\n}\n")
    rc, out = run([exe, bad])
    check(rc == 1 and out.startswith("compile error:") and f"{bad}:2:3: error: unexpected 'when'" in out, f"a bad source: {rc} {out}")


@case
def pkg_config_builds_a_host(d):
    prefix = install(d)
    env = dict(os.environ, PKG_CONFIG_PATH=os.path.join(prefix, "lib", "pkgconfig"))
    p = subprocess.run(["pkg-config", "--cflags", "--libs", "--static", "fas"], env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    check(p.returncode == 0, f"pkg-config: {p.stdout}")
    exe = os.path.join(d, "embed")
    rc, out = run(["c++", "-std=c++20", *(SAN if CASES.sanitized else []), os.path.join(ROOT, "examples", "embed", "main.cpp"),
                   "-o", exe, *p.stdout.split()])
    check(rc == 0, f"c++ with pkg-config's flags: {out}")
    fasb = os.path.join(d, "cell.fasb")
    rc, out = CASES.fasc("compile", os.path.join(CELL, "stream.fas"), "-o", fasb)[:2]
    check(rc == 0, out)
    rc, out = run([exe, "--fasb", fasb, SCENARIO])
    check(rc == 0 and out.splitlines()[-1].startswith("done at "), f"embed built with pkg-config: {out}")


@case
def a_host_links_a_native_modules_sources(d):
    """`fasc compile --emit native DIR` (docs/native.md): the generated sources compiled into a host
    with FASC_NATIVE_LINKED, built with pkg-config's flags against the installed runtime; its
    sessions match natively and plan what the interpreter plans, node for node."""
    prefix = install(d)
    rules = os.path.join(CELL, "instances", "flashlight.fas")
    src = os.path.join(d, "src")
    rc, out, err = CASES.fasc("compile", rules, "--emit", "native", src)
    check(rc == 0, err)
    check(sorted(os.listdir(src)) == ["fasc_join_index.h", "fasc_native_abi.h", "fasc_native_support.h", "fasc_value_ops.h",
                                      "flashlight.cpp"], f"files: {os.listdir(src)}")
    host = os.path.join(d, "host.cpp")
    with open(host, "w") as f:
        f.write(r'''
#include <cstdio>
#include "fasc_native_abi.h"
#include "fas/fas.h"
extern "C" const fasc_native_module* flashlight_native(void);
int main(int, char** argv) {
  fas::RuleSet native = fas::RuleSet::from_native(flashlight_native());
  fas::Session a(native), b(fas::RuleSet::load_file(argv[1]));
  fas::PlanOptions o;
  fas::Schedule x = a.plan(o), y = b.plan(o);
  std::printf("%d %s %s %llu %llu\n", native.native() ? 1 : 0, x.makespan.text().c_str(), y.makespan.text().c_str(),
              (unsigned long long)x.nodes, (unsigned long long)y.nodes);
}
''')
    env = dict(os.environ, PKG_CONFIG_PATH=os.path.join(prefix, "lib", "pkgconfig"))
    p = subprocess.run(["pkg-config", "--cflags", "--libs", "--static", "fas"], env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    check(p.returncode == 0, f"pkg-config: {p.stdout}")
    exe = os.path.join(d, "host")
    rc, out = run(["c++", "-std=c++20", "-O1", *(SAN if CASES.sanitized else []), "-DFASC_NATIVE_LINKED", "-I", src, host,
                   os.path.join(src, "flashlight.cpp"), "-o", exe, *p.stdout.split()])
    check(rc == 0, f"c++ of the host and the generated sources: {out}")
    fasb = os.path.join(d, "flashlight.fasb")
    rc, out = CASES.fasc("compile", rules, "-o", fasb)[:2]
    check(rc == 0, out)
    rc, out = run([exe, fasb])
    check(rc == 0, out)
    native, m1, m2, n1, n2 = out.split()
    check(native == "1" and m1 == m2 and n1 == n2, f"native against interpreted: {out}")


@case
def every_public_header_compiles_alone(d):
    prefix = install(d)
    headers = sorted(glob.glob(os.path.join(prefix, "include", "fas", "*.h")))
    check(len(headers) >= 8, f"public headers: {headers}")
    cxx = shutil.which("c++")
    for h in headers:
        name = os.path.relpath(h, os.path.join(prefix, "include"))
        src = os.path.join(d, "one.cpp")
        with open(src, "w") as f:
            f.write(f"#include <{name}>\n#include <{name}>\n")  # twice: include guards
        rc, out = run([cxx, "-std=c++20", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-fsyntax-only", "-H",
                       "-I", os.path.join(prefix, "include"), src])
        check(rc == 0, f"{name} does not compile alone: {out}")
        reached = [line.lstrip(". ") for line in out.splitlines() if line.startswith(".")]
        for path in reached:
            check("boost" not in path and "antlr" not in path and "fmt/" not in path and "nlohmann" not in path,
                  f"{name} reaches {path}")
            check(path.startswith(os.path.join(prefix, "include")) or path.startswith("/usr/"), f"{name} reaches {path}")


if __name__ == "__main__":
    sys.exit(CASES.main())
