"""make test's check of examples/view/view.py as a program: a good view CSV gives a page with
its data inside and a filmstrip (when gnuplot is here); every malformed file is refused with
exit status 1 and a message naming the file (and the line where there is one); a wrong
command line exits 2. Ends with "N passed, M failed". Standard library only."""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
VIEW = os.path.join(HERE, "..", "..", "examples", "view", "view.py")

GOOD = """# walkmech view
# title: a two-segment leg
# points: hip knee foot
# segments: hip-knee knee-foot
# prosthetic: knee foot
# forces: g@foot
# joints: knee_R
t,hip_x,hip_z,knee_x,knee_z,foot_x,foot_z,Fg_x,Fg_z,knee_R
0,0,0.9,0,0.45,0,0,0,700,5
0.01,0.01,0.9,0.01,0.45,0.02,0,0,710,6
# events: touchdown R 0
"""

# (what is wrong, the file's text, what the message must contain); {f} is the file's path
BAD = [
    ("a value that is not a number", GOOD.replace("0.01,0.01,0.9", "0.01,abc,0.9"), "{f}:10"),
    ("a row of the wrong length", GOOD.replace("0,0,700,5\n", "0,0,700\n"), "{f}:9"),
    ("no rows", "\n".join(GOOD.splitlines()[:8]) + "\n", "{f}: no data rows"),
    ("times that do not increase", GOOD.replace("0.01,0.01", "0,0.01"), "{f}:10: the times do not increase"),
    ("a value that is not finite", GOOD.replace("0.01,0.01,0.9", "0.01,nan,0.9"), "{f}:10: a value that is not finite"),
    ("a first column other than t", GOOD.replace("t,hip_x", "time,hip_x"), "first column"),
    ("no points header", GOOD.replace("# points: hip knee foot\n", ""), "no '# points:'"),
    ("a point without its columns", GOOD.replace("points: hip knee foot", "points: hip knee foot toe"), "toe"),
    ("a segment of an unknown point", GOOD.replace("knee-foot", "knee-toe"), "knee-toe"),
    ("a force without its columns", GOOD.replace("g@foot", "h@foot"), "h@foot"),
    ("an angle without its column", GOOD.replace("joints: knee_R", "joints: knee_R ankle_R"), "ankle_R"),
    ("an events line with a bad time", GOOD.replace("touchdown R 0", "touchdown R x"), "events"),
    ("a weight of 0 N", GOOD.replace("# joints", "# weight: 0\n# joints"), "weight"),
    ("a terrain of one number", GOOD.replace("# joints", "# terrain: 1\n# joints"), "terrain"),
]


def run(args):
    return subprocess.run([sys.executable, VIEW] + args, capture_output=True, text=True)


def main():
    passed = failed = 0

    def report(ok, what):
        nonlocal passed, failed
        print(("view.py: %s" % what) if ok else ("view.py: FAILED %s" % what))
        passed, failed = passed + ok, failed + (not ok)

    with tempfile.TemporaryDirectory() as d:
        good = os.path.join(d, "run_view.csv")
        open(good, "w").write(GOOD)
        page = os.path.join(d, "run.html")
        r = run(["page", good, page])
        ok = r.returncode == 0 and os.path.exists(page)
        if ok:
            m = re.search(r"var RUN = (\{.*?\});\n", open(page).read(), re.S)
            run_obj = json.loads(m.group(1)) if m else {}
            ok = (run_obj.get("points") == ["hip", "knee", "foot"] and len(run_obj.get("data", [])) == 2
                  and run_obj.get("forces") == [{"name": "g", "at": "foot"}]
                  and run_obj["events"][0]["times"] == [0.0] and "http" not in open(page).read().split("<script>")[1])
        report(ok, "a good view CSV gives a page with its data inside")
        if shutil.which("gnuplot"):
            png = os.path.join(d, "run.png")
            r = run(["filmstrip", good, png])
            report(r.returncode == 0 and os.path.getsize(png) > 1000, "a good view CSV gives a filmstrip")
        for what, text, want in BAD:
            bad = os.path.join(d, "bad_view.csv")
            open(bad, "w").write(text)
            r = run(["page", bad, page])
            need = want.format(f=bad)
            report(r.returncode == 1 and need in r.stderr and bad in r.stderr,
                   "refuses %s (exit %d: %s)" % (what, r.returncode, r.stderr.strip()[:90]))
        r = run(["page", os.path.join(d, "missing.csv"), page])
        report(r.returncode == 1 and "missing.csv" in r.stderr, "refuses a file it cannot read")
        r = run(["page", good, os.path.join(d, "no", "such", "dir.html")])
        report(r.returncode == 1 and "dir.html" in r.stderr, "refuses an output it cannot write")
        for args in (["--bogus"], ["page", good], ["filmstrip", good, page, "--every", "5"]):
            r = run(args)
            report(r.returncode == 2, "a wrong command line %s exits 2" % " ".join(a.replace(d, "D") for a in args))
        r = run(["--help"])
        report(r.returncode == 0 and "page" in r.stdout, "--help prints the usage")
    print("%d passed, %d failed" % (passed, failed))
    return failed != 0


if __name__ == "__main__":
    sys.exit(main())
