"""make test's browser test of the run pages (examples/view/view.py): each page is opened in a
real, headless Chromium with every host name unresolvable and a proxy that refuses, and

- the page's own self test (#selftest) passes: every point of the body drawn in the first
  frame (ink under each), a step of a tenth of the run that changes the figure's pixels, the
  animation's clock at the run's own pace (frame times fed by hand at 1x and 0.2x), no error
  and no console error, no resource requested (performance's resource entries);
- no console error or uncaught exception reaches the browser's log;
- a screenshot of the page shows the figure: pixels of the body's colours (the legs' blues,
  the prosthetic orange) in the body's canvas, at least 300.

usage: python3 check_pages.py BROWSER PAGE.html...   ends with "N passed, M failed".
Standard library only (the PNG decoder of tests/plots/check_png.py)."""
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "plots"))
from check_png import rgb_rows  # noqa: E402

ISOLATED = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
            "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9",
            "--enable-logging=stderr", "--v=0"]
BODY_COLOURS = [(0x1f, 0x4e, 0x9c), (0x6f, 0x9b, 0xe0), (0xd2, 0x52, 0x1b)]
# the body's canvas in the page at this window size (12 px margin, the title, the controls)
CANVAS = (12, 60, 632, 540)


def browse(browser, args, url):
    r = subprocess.run([browser] + ISOLATED + args + [url], capture_output=True, text=True, timeout=120)
    return r.stdout, r.stderr


def console_errors(log):
    return [l for l in log.splitlines() if "CONSOLE" in l and ("Uncaught" in l or "rror" in l)]


def figure_pixels(png):
    width, bpp, rows = rgb_rows(png)
    x0, y0, x1, y1 = CANVAS
    n = 0
    for y in range(y0, min(y1, len(rows))):
        line = rows[y]
        for x in range(x0, min(x1, width)):
            r, g, b = line[bpp * x], line[bpp * x + 1], line[bpp * x + 2]
            if any(abs(r - c[0]) + abs(g - c[1]) + abs(b - c[2]) < 40 for c in BODY_COLOURS):
                n += 1
    return n


def check(browser, page):
    url = "file://" + os.path.abspath(page)
    dom, log = browse(browser, ["--dump-dom", "--virtual-time-budget=5000"], url + "#selftest")
    m = re.search(r'<pre id="selftest">(.*?)</pre>', dom, re.S)
    verdict = m.group(1).strip() if m else "no self-test output"
    problems = []
    if not verdict.endswith("PASS"):
        problems.append("self test: " + verdict.replace("\n", "; "))
    errors = console_errors(log)
    if errors:
        problems.append("console: " + errors[0][:200])
    with tempfile.TemporaryDirectory() as d:
        png = os.path.join(d, "page.png")
        _, log2 = browse(browser, ["--window-size=1300,900", "--virtual-time-budget=2000",
                                   "--screenshot=" + png], url)
        n = figure_pixels(png) if os.path.exists(png) else 0
    if n < 300:
        problems.append("screenshot: %d pixels of the body's colours in its canvas" % n)
    errors = console_errors(log2)
    if errors:
        problems.append("console: " + errors[0][:200])
    frames = re.search(r"frames (\d+)", verdict)
    ready = re.search(r"ready_ms (\d+)", verdict)
    return problems, n, "%s frames, ready %s ms after it was asked for" % (
        frames.group(1) if frames else "?", ready.group(1) if ready else "?")


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    browser, passed, failed = sys.argv[1], 0, 0
    for page in sys.argv[2:]:
        try:
            problems, n, frames = check(browser, page)
        except (OSError, ValueError, subprocess.TimeoutExpired) as e:
            problems, n, frames = [str(e)], 0, ""
        if problems:
            print("page %s: FAILED (%s)" % (page, "; ".join(problems)))
            failed += 1
        else:
            print("page %s: draws (%d figure pixels), steps, no error, no request (%s)" % (page, n, frames))
            passed += 1
    print("%d passed, %d failed" % (passed, failed))
    return failed != 0


if __name__ == "__main__":
    sys.exit(main())
