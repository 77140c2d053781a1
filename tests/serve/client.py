"""A host driving `fasc serve` (docs/serve.md) with the standard library only: a JSON line per
request, one reply line per request, read in step.

  ServeClient([fasc, "serve", RULES...]) -> .hello, .request(op, **fields), .close() -> exit status

and `replay(client, sim)`: the cell of `fasc simulate --json --trace` (its arrivals, and each
firing's sampled duration) played through the session, the host reporting each operation finished
when the simulated robot would; returns the firings the session chose, as (time, rule, actions).
"""
import json
import subprocess


class ServeError(Exception):
    pass


class ServeClient:
    def __init__(self, argv, timeout=300):
        self.p = subprocess.Popen(argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                  bufsize=1)
        self.timeout = timeout
        line = self.p.stdout.readline()
        if not line:
            raise ServeError("no hello: " + self.p.stderr.read())
        self.hello = json.loads(line)
        self.lines = 0

    def send_raw(self, text):
        """Sends one line as it is; returns the reply (a dict)."""
        self.p.stdin.write(text + "\n")
        self.p.stdin.flush()
        self.lines += 1
        reply = self.p.stdout.readline()
        if not reply:
            raise ServeError(f"no reply to line {self.lines}: " + self.p.stderr.read())
        return json.loads(reply)

    def request(self, op, **fields):
        return self.send_raw(json.dumps({"op": op, **fields}))

    def ok(self, op, **fields):
        r = self.request(op, **fields)
        if not r.get("ok"):
            raise ServeError(f"{op} {fields}: {r}")
        return r

    def close(self):
        self.p.stdin.close()
        try:
            rc = self.p.wait(timeout=self.timeout)
        finally:
            self.p.stdout.close()
            self.p.stderr.close()
        return rc


def action_text(actions):
    if not actions:
        return ""
    return "(" + " ".join(str(f) if not isinstance(f, dict) else json.dumps(f["string"]) for f in actions[0]) + ")"


def ticks(t):
    """A time in the engine's exact ticks (10^-9 units)."""
    return round(t * 1_000_000_000)


def replay(client, sim, nodes=1500):
    """Plays the simulated run through the session; returns [(time, rule, actions)] as fired."""
    trace = sim["trace"]
    # The stream, known from the start (as --policy offline knows it): a unit's Unit and Open come
    # with its first part.
    seen = set()
    for n, a in enumerate(sim["arrivals"], start=1):
        if a["unit"] not in seen:
            seen.add(a["unit"])
            client.ok("assert", fact=["Unit", a["unit"], a["product"]], at=a["at"])
            client.ok("assert", fact=["Open", a["unit"]], at=a["at"])
        r = client.ok("assert", fact=["Arrival", n, a["unit"], a["part"]], at=a["at"])
    arrivals = sorted(ticks(a["at"]) for a in sim["arrivals"])
    fired = []
    running = []  # [end in ticks, operation], in the order started

    last = r
    while True:
        now = ticks(last["time"])
        if all(t <= now for t in arrivals) and last["goal"]:
            break  # as the simulation ends: every part in and the goal holds
        r = client.ok("decide", nodes=nodes)
        last = r
        for f in r["fired"]:
            k = len(fired)
            if k >= len(trace):
                raise ServeError(f"the session fired more than the simulation's {len(trace)} firings: {f}")
            fired.append((f["time"], f["rule"], f["actions"]))
            if "operation" in f:
                running.append([ticks(f["time"]) + ticks(trace[k]["duration"]), f["operation"]])
        if r["fired"]:
            # An operation of zero length ends at once, as the simulated world's do.
            for op in [o for o in running if o[0] <= now]:
                last = client.ok("finished", operation=op[1])
                running.remove(op)
            continue
        # Nothing to start now: the clock goes to the next arrival or operation end.
        later = [t for t in arrivals if t > now] + [o[0] for o in running]
        if not later:
            break
        t = min(later)
        last = client.ok("advance", to=t / 1_000_000_000)
        for op in [o for o in running if o[0] <= t]:
            last = client.ok("finished", operation=op[1])
            running.remove(op)
    return fired
