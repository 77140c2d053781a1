"""What tests/reliability/run.py and tests/sim/run.py share: cases registered by a decorator,
each run in a temporary folder of its own, `check` failing one with a reason, fasc run as a
subprocess, and the command line ctest calls (tests/CMakeLists.txt, fasc_script_cases):

  run.py --fasc PATH --case NAME     run one case (ctest registers each)
  run.py --fasc PATH                 run them all
  run.py --list                      the case names
"""
import argparse
import os
import subprocess
import tempfile


class Failed(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failed(what)


def write(d, name, data):
    path = os.path.join(d, name)
    with open(path, "wb" if isinstance(data, bytes) else "w") as f:
        f.write(data)
    return path


class Cases:
    def __init__(self):
        self.cases = {}
        self.binary = None      # fasc, from --fasc
        self.sanitized = False  # --sanitized ON: a build with ASan+UBSan

    def case(self, fn):
        self.cases[fn.__name__] = fn
        return fn

    def fasc(self, *args, cwd=None, timeout=120, stdout=subprocess.PIPE, preexec_fn=None):
        """Runs fasc; returns (exit status, stdout, stderr) as text (bytes that are not UTF-8 kept
        as escapes, so that a raw byte in the output can be seen)."""
        p = subprocess.run([self.binary, *args], cwd=cwd, stdout=stdout, stderr=subprocess.PIPE, timeout=timeout,
                           preexec_fn=preexec_fn)
        out = p.stdout.decode("utf-8", "backslashreplace") if p.stdout is not None else ""
        return p.returncode, out, p.stderr.decode("utf-8", "backslashreplace")

    def main(self):
        ap = argparse.ArgumentParser()
        ap.add_argument("--fasc")
        ap.add_argument("--case")
        ap.add_argument("--sanitized", default="OFF")
        ap.add_argument("--list", action="store_true")
        a = ap.parse_args()
        if a.list:
            print(";".join(self.cases))
            return 0
        self.binary = os.path.abspath(a.fasc)
        self.sanitized = a.sanitized.upper() in ("ON", "1", "TRUE")
        passed = failed = 0
        for name in [a.case] if a.case else list(self.cases):
            with tempfile.TemporaryDirectory() as d:
                try:
                    self.cases[name](d)
                    passed += 1
                    print(f"ok {name}")
                except (Failed, subprocess.TimeoutExpired) as e:
                    failed += 1
                    print(f"FAILED {name}: {e}")
        print(f"{passed} passed, {failed} failed")
        return 1 if failed else 0
