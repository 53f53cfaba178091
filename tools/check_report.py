#!/usr/bin/env python3
"""Opens the progress page (rt_progress --html, target `report`) in headless Chromium and checks it.

  tools/check_report.py build/student/report [--expect ch02=failing] [--hint ch02=REGEX]
                        [--differs ch02]

Checks that every picture loads (naturalWidth > 0), that the page logs no console error, that
each chapter's section shows the counts and status of the test run the page was made from
(the build's Testing/rt_progress_exercise.xml, read here with Python's own XML parser), that at
a phone's width nothing is wider than the screen, and writes screenshot.png (desktop) and
screenshot-phone.png beside the page. Chromium is driven over its DevTools protocol on a pipe
(--remote-debugging-pipe), with the standard library only.

Where no Chromium is installed it says so and exits 0 (skipped), unless RT_REQUIRE_BROWSER=1
(CI sets it): then a skip is a failure.
"""
import argparse
import base64
import json
import os
import re
import select
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ElementTree

BROWSERS = ["chromium", "chromium-headless-shell", "chromium-browser", "google-chrome"]
# The whole check: Chromium starts in about a second; a page of some 40 pictures loads in
# another. Far beyond that, something hangs.
TIMEOUT_SECONDS = 60
DESKTOP_WIDTH, PHONE_WIDTH = 1200, 390  # CSS pixels; 390 is a common phone's width


def fail(message):
    print("check_report: FAILED: " + message)
    sys.exit(1)


class DevTools:
    """Chromium's DevTools protocol over --remote-debugging-pipe: JSON messages ending in NUL,
    commands on the browser's fd 3, replies and events on its fd 4."""

    def __init__(self, browser, profile):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        # The child gets fd 3 and fd 4 as the protocol wants them; a shell does the renumbering.
        command = [browser, "--headless", "--no-sandbox", "--disable-gpu",
                   "--disable-background-networking", "--disable-component-update",
                   "--disable-sync", "--no-first-run", "--no-default-browser-check",
                   "--disable-extensions", "--remote-debugging-pipe",
                   "--user-data-dir=" + profile, "about:blank"]
        self.process = subprocess.Popen(
            ["sh", "-c", 'exec 3<&"$0" 4>&"$1"; shift; exec "$@"',
             str(to_browser_r), str(from_browser_w)] + command,
            pass_fds=(to_browser_r, from_browser_w),
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []
        self.deadline = time.monotonic() + TIMEOUT_SECONDS

    def _read_message(self):
        while b"\0" not in self.buffer:
            left = self.deadline - time.monotonic()
            if left <= 0:
                fail("Chromium did not answer within %d s" % TIMEOUT_SECONDS)
            ready, _, _ = select.select([self.from_browser], [], [], left)
            if ready:
                chunk = os.read(self.from_browser, 1 << 20)
                if not chunk:
                    fail("Chromium closed the DevTools pipe (it exited with %s)"
                         % self.process.poll())
                self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, session=None, **params):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        while True:
            reply = self._read_message()
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    fail("%s: %s" % (method, reply["error"].get("message")))
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for(self, method):
        for i, event in enumerate(self.events):
            if event.get("method") == method:
                return self.events.pop(i)
        while True:
            event = self._read_message()
            if event.get("method") == method:
                return event
            self.events.append(event)

    def close(self):
        if self.process.poll() is None:
            try:
                os.write(self.to_browser, json.dumps(
                    {"id": self.next_id + 1, "method": "Browser.close"}).encode() + b"\0")
            except OSError:
                pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()


def save_screenshot(tools, session, path, x, y, width, height):
    """Writes the page's rectangle (x, y, width, height), in CSS pixels, as a PNG file."""
    shot = tools.call("Page.captureScreenshot", session, format="png",
                      captureBeyondViewport=True,
                      clip={"x": x, "y": y, "width": width, "height": height, "scale": 1})
    with open(path, "wb") as f:
        f.write(base64.b64decode(shot["data"]))


def expected_chapters(junit_path):
    """Per chapter: (tests, passed) as ctest reported them."""
    if not os.path.exists(junit_path):
        fail(junit_path + " does not exist; expected the JUnit report of the run the page was "
             "made from (make the page with the target `report`)")
    chapters = {}
    for case in ElementTree.parse(junit_path).getroot().iter("testcase"):
        chapter = case.get("name", "").split(":")[0]
        tests, passed = chapters.get(chapter, (0, 0))
        chapters[chapter] = (tests + 1, passed + (case.get("status") == "run"))
    return chapters


PAGE_FACTS = """JSON.stringify({
  images: [...document.images].map(i => ({src: i.getAttribute('src'), width: i.naturalWidth,
                                          complete: i.complete})),
  sections: [...document.querySelectorAll('section.chapter')].map(s => ({
    id: s.id, status: s.dataset.status, tests: +s.dataset.tests, passed: +s.dataset.passed,
    shown: s.querySelector('h2 .status').innerText, text: s.innerText,
    hints: [...s.querySelectorAll('.hint')].map(h => h.innerText),
    differing: [...s.querySelectorAll('.picture')].map(p => p.dataset.differing)})),
  height: document.documentElement.scrollHeight,
  overflow: document.documentElement.scrollWidth - window.innerWidth
})"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("page_dir", help="the page's folder, build/<preset>/report")
    parser.add_argument("--build-dir", help="the build it was made from (default: its parent)")
    parser.add_argument("--expect", action="append", default=[], metavar="chNN=STATUS")
    parser.add_argument("--hint", action="append", default=[], metavar="chNN=REGEX",
                        help="a failing test of the chapter shows a hint matching REGEX")
    parser.add_argument("--differs", action="append", default=[], metavar="chNN",
                        help="a picture of the chapter differs from the reference")
    parser.add_argument("--section-screenshots", action="store_true",
                        help="also screenshot-chNN.png of each chapter's section (desktop width)")
    args = parser.parse_args()
    page = os.path.abspath(os.path.join(args.page_dir, "index.html"))
    if not os.path.isfile(page):
        fail(page + " does not exist; expected the page (cmake --build --preset student "
             "--target report)")
    build_dir = args.build_dir or os.path.dirname(os.path.abspath(args.page_dir))

    browser = next((b for b in map(shutil.which, BROWSERS) if b), None)
    if not browser:
        message = ("no Chromium installed (looked for %s on PATH): the browser check is "
                   "SKIPPED; on Debian: apt-get install chromium" % ", ".join(BROWSERS))
        if os.environ.get("RT_REQUIRE_BROWSER") == "1":
            fail(message + ", and RT_REQUIRE_BROWSER=1 says it must run here")
        print("check_report: " + message)
        return 0

    expected = expected_chapters(os.path.join(build_dir, "Testing", "rt_progress_exercise.xml"))
    with tempfile.TemporaryDirectory(prefix="rt-report-chromium-") as profile:
        tools = DevTools(browser, profile)
        try:
            target = next(t for t in tools.call("Target.getTargets")["targetInfos"]
                          if t["type"] == "page")
            session = tools.call("Target.attachToTarget", targetId=target["targetId"],
                                 flatten=True)["sessionId"]
            for domain in ("Page", "Runtime", "Log"):
                tools.call(domain + ".enable", session)
            tools.call("Emulation.setDeviceMetricsOverride", session, width=DESKTOP_WIDTH,
                       height=900, deviceScaleFactor=1, mobile=False)
            tools.call("Page.navigate", session, url="file://" + page)
            tools.wait_for("Page.loadEventFired")
            facts = json.loads(tools.call("Runtime.evaluate", session, expression=PAGE_FACTS,
                                          returnByValue=True)["result"]["value"])
            save_screenshot(tools, session, os.path.join(args.page_dir, "screenshot.png"),
                            0, 0, DESKTOP_WIDTH, min(facts["height"], 16000))
            for section in facts["sections"] if args.section_screenshots else []:
                box = json.loads(tools.call(
                    "Runtime.evaluate", session, returnByValue=True,
                    expression="(r => JSON.stringify([r.x, r.y + scrollY, r.width, r.height]))"
                               "(document.getElementById('%s').getBoundingClientRect())"
                               % section["id"])["result"]["value"])
                save_screenshot(tools, session,
                                os.path.join(args.page_dir, "screenshot-%s.png" % section["id"]),
                                box[0], box[1], box[2], min(box[3], 8000))
            tools.call("Emulation.setDeviceMetricsOverride", session, width=PHONE_WIDTH,
                       height=844, deviceScaleFactor=1, mobile=True)
            phone = json.loads(tools.call("Runtime.evaluate", session, expression=PAGE_FACTS,
                                          returnByValue=True)["result"]["value"])
            save_screenshot(tools, session, os.path.join(args.page_dir, "screenshot-phone.png"),
                            0, 0, PHONE_WIDTH, min(phone["height"], 3000))
            errors = []
            for event in tools.events:
                method, params = event.get("method"), event.get("params", {})
                if method == "Runtime.consoleAPICalled" and params.get("type") == "error":
                    errors.append(" ".join(str(a.get("value")) for a in params.get("args", [])))
                elif method == "Runtime.exceptionThrown":
                    errors.append(params["exceptionDetails"].get("text", "an exception"))
                elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
                    errors.append(params["entry"].get("text", "") + " " +
                                  params["entry"].get("url", ""))
        finally:
            tools.close()

    problems = []
    if errors:
        problems.append("console errors: " + "; ".join(errors[:5]))
    broken = [i["src"] for i in facts["images"] if not i["width"]]
    if broken:
        problems.append("%d of %d pictures do not load: %s"
                        % (len(broken), len(facts["images"]), ", ".join(broken[:5])))
    if phone["overflow"] > 0:
        problems.append("at %d px wide the page is %d px wider than the screen"
                        % (PHONE_WIDTH, phone["overflow"]))
    sections = {s["id"]: s for s in facts["sections"]}
    for chapter, (tests, passed) in sorted(expected.items()):
        s = sections.get(chapter)
        if not s:
            problems.append("no section for %s, which has %d tests" % (chapter, tests))
            continue
        counts = "%d of %d exercise tests pass" % (passed, tests)
        if counts not in s["text"]:
            problems.append("%s: the test run says '%s'; the page does not" % (chapter, counts))
        if s["shown"].strip().lower() != s["status"]:
            problems.append("%s: shows '%s' but its status is '%s'"
                            % (chapter, s["shown"], s["status"]))
        if (s["status"] == "done") != (passed == tests):
            problems.append("%s: status '%s' with %s" % (chapter, s["status"], counts))
    for rule in args.expect:
        chapter, status = rule.split("=", 1)
        if sections.get(chapter, {}).get("status") != status:
            problems.append("%s: expected status '%s', the page says '%s'"
                            % (chapter, status, sections.get(chapter, {}).get("status")))
    for rule in args.hint:
        chapter, regex = rule.split("=", 1)
        hints = sections.get(chapter, {}).get("hints", [])
        if not any(re.search(regex, h) for h in hints):
            problems.append("%s: expected a hint matching '%s'; the page shows %s"
                            % (chapter, regex, "; ".join(hints[:3]) or "none"))
    for chapter in args.differs:
        counts = [d for d in sections.get(chapter, {}).get("differing", []) if d not in ("-", "0")]
        if not counts:
            problems.append("%s: expected a picture that differs from the reference; none does"
                            % chapter)
    if problems:
        fail("%s\n  " % page + "\n  ".join(problems))
    print("check_report: ok: %s in %s: %d pictures load, no console errors, %d chapters show "
          "their tests' status; screenshots beside it"
          % (page, os.path.basename(browser), len(facts["images"]), len(expected)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
