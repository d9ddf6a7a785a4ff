#!/usr/bin/env python3
"""soarsim view's pages in a real browser: Debian's headless Chromium.

Makes three pages (the paper's single-UAV run, a real flight, 50 UAVs over an
hour), opens each at page.html#selftest (the page then draws itself at the
start, the middle and the end and writes what it saw into <pre id="selftest">),
reads the DOM back with --dump-dom, and checks: no JavaScript error, the canvas
drawn (not blank) at the start and at the end, the slider changing what is
drawn, and the single-UAV page at most 5 MB. Exit status 77 (CTest: skipped)
with a message where Chromium is absent.

    browser_test.py SOARSIM_EXE SOURCE_DIR
"""

import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

SKIP = 77
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--hide-scrollbars", "--force-device-scale-factor=1"]


def chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


def selftest(browser, page, work):
    profile = tempfile.mkdtemp(dir=work)
    out = subprocess.run([browser, *FLAGS, "--user-data-dir=" + profile, "--virtual-time-budget=30000",
                          "--dump-dom", "file://" + os.path.abspath(page) + "#selftest"],
                         capture_output=True, text=True, timeout=300)
    found = re.search(r'<pre id="selftest">(\{.*?)</pre>', out.stdout, re.S)
    if not found:
        raise AssertionError("%s: no self-test result in the DOM (exit %d)\n%s" % (page, out.returncode, out.stderr[-2000:]))
    return json.loads(html.unescape(found.group(1)))


def check(name, result, failures):
    print("%s: %s" % (name, json.dumps(result)))
    if result["errors"]:
        failures.append("%s: JavaScript errors: %s" % (name, result["errors"]))
    for when in ("start", "end"):
        seen = result.get(when, {})
        if seen.get("drawn", 0.0) < 0.002:  # the area's outline alone is more
            failures.append("%s: the canvas is blank at the %s" % (name, when))
        if seen.get("uav_pixels", 0) < 20:
            failures.append("%s: no UAV drawn at the %s" % (name, when))
    if not result.get("slider_changes_drawing"):
        failures.append("%s: moving the slider did not change what is drawn" % name)


def main(exe, source):
    browser = chromium()
    if browser is None:
        print("SKIPPED: Chromium is not installed (apt-get install chromium; scripts/setup.sh installs it)")
        return SKIP
    work = tempfile.mkdtemp()
    try:
        run = lambda *args: subprocess.run([exe, *args], check=True, capture_output=True, text=True, cwd=work)
        run("run", os.path.join(source, "scenarios", "paper_single_uav.yaml"), "--out", "single.h5")
        run("run", os.path.join(source, "tests", "viewer", "crowd_hour.yaml"), "--out", "crowd.h5")
        failures = []
        inputs = {"single": "single.h5", "flight": os.path.join(source, "tests", "data", "igc", "olsztyn.igc"),
                  "crowd": "crowd.h5"}
        for name, path in inputs.items():  # a real flight's page straight from its IGC log
            print(run("view", path, "--out", name + ".html").stdout.strip())
            check(name, selftest(browser, os.path.join(work, name + ".html"), work), failures)
        size = os.path.getsize(os.path.join(work, "single.html"))
        print("single-UAV page: %.2f MB" % (size / 1e6))
        if size > 5e6:
            failures.append("the single-UAV page is %.2f MB, more than 5" % (size / 1e6))
        for f in failures:
            print("FAILED: " + f)
        return 1 if failures else 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
