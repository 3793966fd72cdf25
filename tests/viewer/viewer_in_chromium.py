#!/usr/bin/env python3
"""The plan viewer in a real browser (docs/viewer.md): headless Chromium loads plan.html from file://,
the test steps the page's clock to t = 0, the middle and the end through its script hook
(window.junctionViewer) and checks that every robot's drawn pose (read back from the DOM) equals the
trajectory's interpolated pose (docs/file-formats.md, an implementation of its own here) within 1e-6,
that the page made no network request and logged no console error; it writes a screenshot at each time.

usage: viewer_in_chromium.py PAGE SOLUTION_JSON SCREENSHOT_DIR
       viewer_in_chromium.py --panels PAGE COUNT SCREENSHOT_DIR   (several plans on one clock)
Exit 0 pass, 1 fail, 77 skip (no chromium that can run here). Standard library only; Chromium is
driven over --remote-debugging-pipe (fds 3 and 4, NUL-terminated JSON messages)."""

import base64
import json
import math
import os
import select
import shutil
import subprocess
import sys
import tempfile
import time

SKIP = 77


def interpolate(waypoints, t):
    """The contract of docs/file-formats.md, "Trajectory time parameterization"."""
    if t <= waypoints[0][0]:
        return waypoints[0][1:]
    if t >= waypoints[-1][0]:
        return waypoints[-1][1:]
    k = max(i for i in range(len(waypoints)) if waypoints[i][0] <= t)
    a, b = waypoints[k], waypoints[k + 1]
    s = (t - a[0]) / (b[0] - a[0])
    turn = math.remainder(b[3] - a[3], 2 * math.pi)
    if turn <= -math.pi:
        turn += 2 * math.pi
    return [a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]), a[3] + s * turn]


def angle_gap(a, b):
    return abs(math.remainder(a - b, 2 * math.pi))


class Browser:
    """Chromium over the DevTools pipe: send() a command, events collected while waiting."""

    def __init__(self, exe, profile, log_path):
        to_child_r, self.to_child = os.pipe()
        self.from_child, from_child_w = os.pipe()
        os.set_inheritable(to_child_r, True)
        os.set_inheritable(from_child_w, True)

        def fds():  # the child reads fd 3 and writes fd 4
            os.dup2(to_child_r, 3)
            os.dup2(from_child_w, 4)

        args = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                "--disable-background-networking", "--disable-component-update", "--disable-sync",
                "--disable-default-apps", "--disable-extensions", "--mute-audio", "--hide-scrollbars",
                "--window-size=1400,1000", "--user-data-dir=" + profile, "--remote-debugging-pipe", "about:blank"]
        self.log = open(log_path, "wb")
        self.proc = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=self.log, stderr=self.log,
                                     preexec_fn=fds, close_fds=False)
        os.close(to_child_r)
        os.close(from_child_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def _read(self, deadline):
        while b"\0" not in self.buffer:
            left = deadline - time.time()
            if left <= 0:
                raise TimeoutError("no answer from chromium")
            ready, _, _ = select.select([self.from_child], [], [], left)
            if ready:
                chunk = os.read(self.from_child, 1 << 20)
                if not chunk:
                    raise EOFError("chromium closed the pipe")
                self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method, params=None, session=None, timeout=30.0):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_child, json.dumps(message).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            answer = self._read(deadline)
            if answer.get("id") == self.next_id:
                if "error" in answer:
                    raise RuntimeError(f"{method}: {answer['error']}")
                return answer.get("result", {})
            self.events.append(answer)

    def wait_event(self, method, timeout=30.0):
        deadline = time.time() + timeout
        while True:
            for e in self.events:
                if e.get("method") == method:
                    return e
            self.events.append(self._read(deadline))

    def close(self):
        try:
            self.send("Browser.close", timeout=5.0)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.log.close()


def embedded_plans(page):
    """The plans the page carries: [[{id, waypoints}, ...] per plan] from its data element."""
    with open(page) as f:
        html = f.read()
    start = html.index('<script id="junction-data" type="application/json">')
    start = html.index(">", start) + 1
    data = json.loads(html[start:html.index("</script>", start)].replace("<\\/", "</"))
    return [[{"id": str(r["id"]), "trajectory": r["waypoints"]} for r in plan["robots"]] for plan in data["plans"]]


def main():
    """PAGE SOLUTION_JSON SCREENSHOT_DIR: one plan, against its solution file, lattices, screenshots.
    --panels PAGE COUNT SCREENSHOT_DIR: a page of COUNT plans (compare or study folders), each panel
    against the plan the page embeds at the same three times of the one clock; the draw time."""
    panels = sys.argv[1] == "--panels"
    if panels:
        page, count, shots = sys.argv[2], int(sys.argv[3]), sys.argv[4]
    else:
        page, solution_path, shots = sys.argv[1:4]
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        print("SKIP: chromium is not installed (scripts/packages.txt lists it; scripts/setup.sh installs it)")
        return SKIP
    if panels:
        plans = embedded_plans(page)
        if len(plans) != count:
            print(f"FAIL: the page embeds {len(plans)} plans, expected {count}")
            return 1
    else:
        with open(solution_path) as f:
            plans = [json.load(f)["robots"]]
    os.makedirs(shots, exist_ok=True)
    profile = tempfile.mkdtemp(prefix="junction-viewer-")
    browser = Browser(exe, profile, os.path.join(shots, "chromium.log"))
    failures = []
    try:
        try:
            version = browser.send("Browser.getVersion", timeout=30.0)
        except (TimeoutError, EOFError) as e:
            print(f"SKIP: chromium cannot run here ({e}); its log: {browser.log.name}")
            return SKIP
        print("browser", version.get("product"))
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Network", "Runtime", "Log", "Page"):
            browser.send(domain + ".enable", session=session)
        browser.events.clear()
        url = "file://" + os.path.abspath(page)
        browser.send("Page.navigate", {"url": url}, session=session)
        browser.wait_event("Page.loadEventFired")

        def evaluate(expression):
            result = browser.send("Runtime.evaluate", {"expression": expression, "returnByValue": True},
                                  session=session)
            if "exceptionDetails" in result:
                raise RuntimeError(f"{expression}: {result['exceptionDetails']}")
            return result["result"].get("value")

        duration = evaluate("window.junctionViewer.duration")
        makespan = max(r["trajectory"][-1][0] for plan in plans for r in plan)
        if abs(duration - makespan) > 1e-9:
            failures.append(f"the page's duration {duration} is not the makespan {makespan}")
        if evaluate("window.junctionViewer.plans") != len(plans):
            failures.append(f"the page shows {evaluate('window.junctionViewer.plans')} plans, not {len(plans)}")
        prefix = "panels" if panels else "viewer"
        for name, t in (("start", 0.0), ("middle", 0.5 * makespan), ("end", makespan)):
            evaluate(f"window.junctionViewer.setTime({t!r})")  # one clock: every panel at t
            worst = 0.0
            for k, robots in enumerate(plans):
                drawn = json.loads(evaluate(f"JSON.stringify(window.junctionViewer.drawnPoses({k}))"))
                by_id = {d["id"]: d for d in drawn}
                for robot in robots:
                    rid = str(robot["id"])
                    if rid not in by_id:
                        failures.append(f"t = {t}: plan {k}: robot {rid} is not drawn")
                        continue
                    x, y, theta = interpolate(robot["trajectory"], t)
                    d = by_id[rid]
                    gap = max(abs(d["x"] - x), abs(d["y"] - y), angle_gap(d["theta"], theta))
                    worst = max(worst, gap)
                    if gap > 1e-6:
                        failures.append(f"t = {t}: plan {k}: robot {rid} drawn at ({d['x']}, {d['y']}, "
                                        f"{d['theta']}), trajectory at ({x}, {y}, {theta})")
                if len(drawn) != len(robots):
                    failures.append(f"t = {t}: plan {k}: {len(drawn)} robots drawn, {len(robots)} in the plan")
            shot = browser.send("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": True},
                                session=session)
            path = os.path.join(shots, f"{prefix}-{name}.png")
            with open(path, "wb") as f:
                f.write(base64.b64decode(shot["data"]))
            print(f"t = {t:.6f}: {len(plans)} plan(s), {sum(map(len, plans))} robots, largest pose difference "
                  f"{worst:.3g}; screenshot {path}")
        ms = evaluate("window.junctionViewer.drawMilliseconds(50)")
        print(f"one draw of every panel (with layout): {ms:.2f} ms (mean of 50 at spread times)")

        # Lattices on demand: built and shown when the box is ticked (one path per robot); the pages
        # of compare and study folders carry none.
        if not panels:
            shown = evaluate("(() => { document.getElementById('lattices').click(); "
                             "const g = document.querySelector('svg g.lattices'); "
                             "return [getComputedStyle(g).display, g.querySelectorAll('path').length]; })()")
            if shown != ["inline", len(plans[0])]:
                failures.append(f"lattices after ticking the box: display, paths = {shown}")
            else:
                print(f"lattices: shown on demand, {shown[1]} layers")

        # Events that arrived meanwhile: requests, console messages, exceptions.
        browser.send("Runtime.evaluate", {"expression": "1"}, session=session)
        for e in browser.events:
            method, params = e.get("method"), e.get("params", {})
            if method == "Network.requestWillBeSent" and params["request"]["url"] != url:
                failures.append("network request: " + params["request"]["url"])
            elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                failures.append("console error: " + json.dumps(params.get("args")))
            elif method == "Runtime.exceptionThrown":
                failures.append("exception: " + json.dumps(params.get("exceptionDetails")))
            elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
                failures.append("log error: " + params["entry"].get("text", ""))
        requests = [e for e in browser.events if e.get("method") == "Network.requestWillBeSent"]
        print(f"requests: {len(requests)} (the page itself only: {url})")
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
