#!/usr/bin/env python3
"""walkmech's run viewer: a self-contained web page, or a filmstrip PNG, from a run's view CSV.

  view.py page RUN_view.csv OUT.html [--reference data/winter1991_natural_2pct.csv]
  view.py filmstrip RUN_view.csv OUT.png [--every 0.08]

A view CSV (written by the whole-body examples beside their CSV, "<out>_view.csv") is a CSV
whose first lines are "# key: value" headers (the README's "Viewing a run" lists them): the
title, the points and the segments between them, which of them are prosthetic or the trunk,
the forces and the points they act at, the joint-angle columns, the gait events, an obstacle
or terrain. The page embeds the data and the viewer (view.html beside this script): it needs
no network and no other file. The filmstrip draws the body every --every seconds over one
stride (gnuplot). Standard library only; errors name the file and line, exit status 1
(2 for a wrong command line)."""
import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


class ViewError(Exception):
    pass


def read_view(path):
    """The view CSV as a dict: headers (lists of words), columns, rows (floats)."""
    try:
        lines = open(path, encoding="utf-8").read().splitlines()
    except OSError as e:
        raise ViewError(f"{path}: cannot read ({e.strerror})")
    head, columns, rows, row_lines = {}, None, [], []
    for no, line in enumerate(lines, 1):
        if not line.strip():
            continue
        if line.startswith("#"):
            key, sep, rest = line[1:].partition(":")
            if sep:
                head.setdefault(key.strip(), []).append(rest.strip())
            continue
        cells = [c.strip() for c in line.split(",")]
        if columns is None:
            columns = cells
            continue
        if len(cells) != len(columns):
            raise ViewError(f"{path}:{no}: {len(cells)} values, the header names {len(columns)}")
        try:
            row = [float(c) for c in cells]
        except ValueError:
            raise ViewError(f"{path}:{no}: not a number in {line[:60]!r}")
        if not all(math.isfinite(v) for v in row):
            raise ViewError(f"{path}:{no}: a value that is not finite in {line[:60]!r}")
        rows.append(row)
        row_lines.append(no)
    if columns is None or not rows:
        raise ViewError(f"{path}: no data rows")
    if columns[0] != "t":
        raise ViewError(f"{path}: the first column must be t (s), not {columns[0]!r}")
    for k in range(1, len(rows)):
        if not rows[k][0] > rows[k - 1][0]:
            raise ViewError(f"{path}:{row_lines[k]}: the times do not increase ({rows[k - 1][0]} then {rows[k][0]})")
    return {"path": path, "head": head, "columns": columns, "rows": rows}


def words(view, key, default=""):
    values = view["head"].get(key)
    return " ".join(values).split() if values else default.split()


def one(view, key, default=None):
    values = view["head"].get(key)
    return values[0] if values else default


def model(view):
    """The run as the page's RUN object (without the Winter band)."""
    path, cols = view["path"], view["columns"]
    points = words(view, "points")
    if not points:
        raise ViewError(f"{path}: no '# points:' header")
    for p in points:
        for c in (p + "_x", p + "_z"):
            if c not in cols:
                raise ViewError(f"{path}: point {p} has no column {c}")
    segments = []
    for s in words(view, "segments"):
        a, sep, b = s.partition("-")
        if not sep or a not in points or b not in points:
            raise ViewError(f"{path}: segment {s!r} is not point-point of the points listed")
        segments.append([a, b])
    forces = []
    for f in words(view, "forces"):
        name, sep, at = f.partition("@")
        if not sep or at + "_x" not in cols or "F" + name + "_x" not in cols or "F" + name + "_z" not in cols:
            raise ViewError(f"{path}: force {f!r} needs columns F{name}_x, F{name}_z and {at}_x, {at}_z")
        forces.append({"name": name, "at": at})
    joints = words(view, "joints")
    for j in joints:
        if j not in cols:
            raise ViewError(f"{path}: joint angle {j} has no column")
    events = []
    for e in view["head"].get("events", []):
        w = e.split()
        if len(w) < 2:
            raise ViewError(f"{path}: an events line is 'KIND SIDE t1 t2 ...', not {e!r}")
        try:
            events.append({"kind": w[0], "side": w[1], "times": [float(x) for x in w[2:]]})
        except ValueError:
            raise ViewError(f"{path}: a time in the events line {e!r} is not a number")
    run = {"title": one(view, "title", os.path.basename(path)), "columns": cols, "data": view["rows"],
           "points": points, "segments": segments, "forces": forces, "joints": joints,
           "prosthetic": words(view, "prosthetic"), "prosthetic_side": one(view, "prosthetic_side"),
           "trunk": words(view, "trunk"), "centre": one(view, "centre", points[0]),
           "cmg": one(view, "cmg"), "events": events, "ground": one(view, "ground", "flat") != "none"}
    try:
        run["weight"] = float(one(view, "weight", "784.8"))
        if one(view, "obstacle"):
            x, w, h = (float(v) for v in one(view, "obstacle").split())
            run["obstacle"] = {"x": x, "width": w, "height": h}
        if one(view, "terrain"):
            v = [float(x) for x in one(view, "terrain").split()]
            if len(v) < 3 or not v[1] > 0:
                raise ValueError
            run["terrain"] = {"flat": v[0], "tile": v[1], "heights": v[2:]}
    except ValueError:
        raise ViewError(f"{path}: the weight, obstacle or terrain header is not numbers")
    if not run["weight"] > 0:
        raise ViewError(f"{path}: the weight must be > 0 N")
    return run


def read_reference(path):
    """Winter's ensemble: pct -> (mean, sd) of hip, knee and ankle (deg)."""
    try:
        lines = [l for l in open(path, encoding="utf-8").read().splitlines() if l and not l.startswith("#")]
    except OSError as e:
        raise ViewError(f"{path}: cannot read ({e.strerror})")
    cols = lines[0].split(",")
    ref = {"pct": []}
    for j in ("hip", "knee", "ankle"):
        ref[j] = ([], [])
    for no, line in enumerate(lines[1:], 2):
        v = line.split(",")
        try:
            ref["pct"].append(float(v[cols.index("pct_stride")]))
            for j in ("hip", "knee", "ankle"):
                ref[j][0].append(float(v[cols.index(j + "_angle_deg_avg")]))
                ref[j][1].append(float(v[cols.index(j + "_angle_deg_sd")]))
        except (ValueError, IndexError):
            raise ViewError(f"{path}: line {no} of the data is not Winter's columns")
    return ref


def interp(xs, ys, x):
    if x <= xs[0]:
        return ys[0]
    for i in range(1, len(xs)):
        if x <= xs[i]:
            u = (x - xs[i - 1]) / (xs[i] - xs[i - 1])
            return ys[i - 1] + u * (ys[i] - ys[i - 1])
    return ys[-1]


def band(run, ref):
    """Winter's mean +- 1 SD at the run's times: by the pct column where the run has one (a
    single prescribed stride), else by the heel strikes of the band's side, stride by stride."""
    t = [r[0] for r in run["data"]]
    cols = run["columns"]
    strides = []  # (t list, pct list)
    if "pct_stride" in cols:
        c = cols.index("pct_stride")
        strides.append((t, [r[c] for r in run["data"]]))
    else:
        side = run.get("prosthetic_side") or "R"
        td = next((e["times"] for e in run["events"] if e["kind"] == "touchdown" and e["side"] == side), [])
        for a, b in zip(td, td[1:]):
            ts = [x for x in t if a <= x <= b][::4] + [b]
            strides.append((ts, [100.0 * (x - a) / (b - a) for x in ts]))
    if not strides:
        return None
    out = {}
    for j in ("hip", "knee", "ankle"):
        segs = []
        for ts, pcts in strides:
            mean = [interp(ref["pct"], ref[j][0], p) for p in pcts]
            sd = [interp(ref["pct"], ref[j][1], p) for p in pcts]
            segs.append({"t": ts, "lo": [round(m - s, 2) for m, s in zip(mean, sd)],
                         "hi": [round(m + s, 2) for m, s in zip(mean, sd)]})
        out[j] = segs
    return out


def write_page(view, out, reference):
    run = model(view)
    if reference:
        run["band"] = band(run, read_reference(reference))
    template = open(os.path.join(HERE, "view.html"), encoding="utf-8").read()
    marker = "/*WALKMECH_RUN_DATA*/null"
    if marker not in template:
        raise ViewError("view.html: the data marker is missing")
    data = json.dumps(run, separators=(",", ":"), allow_nan=False)
    try:
        with open(out, "w", encoding="utf-8") as f:
            f.write(template.replace(marker, data.replace("</", "<\\/")))
    except OSError as e:
        raise ViewError(f"{out}: cannot write ({e.strerror})")


def one_stride(run):
    """The stride to show: between two heel strikes of the band's side near the run's middle
    (the whole run when it has none: a single prescribed stride)."""
    t = [r[0] for r in run["data"]]
    side = run.get("prosthetic_side") or "R"
    td = next((e["times"] for e in run["events"] if e["kind"] == "touchdown" and e["side"] == side), [])
    if len(td) >= 2:
        k = max(0, min(len(td) - 2, len(td) // 2 - 1))
        return td[k], td[k + 1]
    return t[0], t[-1]


def write_filmstrip(view, out, every):
    run = model(view)
    cols, data = run["columns"], run["data"]
    strike, t1 = one_stride(run)
    t0, t1 = max(strike, data[0][0]), min(t1, data[-1][0])  # the part of that stride in the run
    n = max(2, int(round((t1 - t0) / every)) + 1)
    times = [t0 + (t1 - t0) * k / (n - 1) for k in range(n)]
    idx = []
    for tk in times:
        idx.append(min(range(len(data)), key=lambda i: abs(data[i][0] - tk)))
    def pt(i, name):
        return data[i][cols.index(name + "_x")], data[i][cols.index(name + "_z")]
    spacing = 1.0
    base = os.path.splitext(out)[0]
    dat = base + ".dat"
    lines = {"prosthetic": [], "intact": [], "left": [], "trunk": [], "force": [], "label": []}
    for k, i in enumerate(idx):
        cx = pt(i, run["centre"])[0]
        off = k * spacing - cx
        for a, b in run["segments"]:
            kind = ("prosthetic" if a in run["prosthetic"] and b in run["prosthetic"]
                    else "trunk" if a in run["trunk"] or b in run["trunk"]
                    else "left" if a.endswith("_L") or b.endswith("_L") else "intact")
            (xa, za), (xb, zb) = pt(i, a), pt(i, b)
            if all(math.isfinite(v) for v in (xa, za, xb, zb)):
                lines[kind].append(f"{xa + off:.4f} {za:.4f}\n{xb + off:.4f} {zb:.4f}\n\n")
        for f in run["forces"]:
            (x, z) = pt(i, f["at"])
            fx, fz = data[i][cols.index("F" + f["name"] + "_x")], data[i][cols.index("F" + f["name"] + "_z")]
            if math.isfinite(x + z + fx + fz) and abs(fx) + abs(fz) > 1e-6 * run["weight"]:
                s = 0.5 / run["weight"]  # 1 BW per 0.5 m, as the page draws it
                lines["force"].append(f"{x + off:.4f} {z:.4f} {fx * s:.4f} {fz * s:.4f}\n")
        lines["label"].append(f"{k * spacing:.4f} -0.12 {data[i][0] - strike:.2f}\n")
    order = ["intact", "left", "prosthetic", "trunk", "force", "label"]
    with open(dat, "w") as f:
        for key in order:
            f.write("".join(lines[key]) or "nan nan nan nan\n")
            f.write("\n\n")
    width = max(900, 150 * n + 160, 8 * len(run["title"]) + 640)  # room for the title line
    colours = {"intact": "#1f4e9c", "left": "#6f9be0", "prosthetic": "#d2521b", "trunk": "#333333"}
    names = ({"intact": "thigh (residual limb)", "left": "intact side", "prosthetic": "prosthetic side", "trunk": "trunk"}
             if run["prosthetic"] else {"intact": "right leg", "left": "left leg", "prosthetic": "", "trunk": "trunk"})
    plots = []
    for j, key in enumerate(order[:4]):
        if lines[key]:
            plots.append(f"'{dat}' index {j} with lines lw 4 lc rgb '{colours[key]}' title '{names[key]}'")
    if lines["force"]:
        label = "ground force" if run["ground"] else "load"
        plots.append(f"'{dat}' index 4 with vectors head filled lw 2 lc rgb '#1b8a3a' "
                     f"title '{label} (1 BW = 0.5 m)'")
    plots.append(f"'{dat}' index 5 using 1:2:3 with labels font ',10' notitle")
    gp = f"""set terminal pngcairo size {width},520 font 'sans,11'
set output '{out}'
set title noenhanced "{run['title'].replace('"', "'")}: one stride, every {1000 * (t1 - t0) / (n - 1):.0f} ms (labels: s from the heel strike at {strike:.3f} s)"
set size ratio -1
set xrange [-0.7:{(n - 1) * spacing + 0.7:.3f}]
set yrange [-0.2:1.95]
unset xtics
set xlabel 'the frames side by side, 1 m apart (each drawn to scale about its hips)'
set ylabel 'z (m)'
set key bottom center horizontal outside noenhanced
{"set arrow from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#6b4f2a' lw 2" if run["ground"] else ""}
plot {", ".join(plots)}
"""
    try:
        r = subprocess.run(["gnuplot"], input=gp, text=True, capture_output=True)
    except FileNotFoundError:
        raise ViewError("gnuplot not found (apt-get install gnuplot-nox)")
    if r.returncode != 0:
        raise ViewError(f"gnuplot failed for {out}: {r.stderr.strip()[:400]}")


def main(argv):
    ap = argparse.ArgumentParser(description="A run's page (self-contained HTML) or filmstrip (PNG) "
                                 "from its view CSV.")
    sub = ap.add_subparsers(dest="what", required=True)
    p = sub.add_parser("page", help="the self-contained web page")
    p.add_argument("view_csv")
    p.add_argument("out_html")
    p.add_argument("--reference", default=None, help="Winter's ensemble CSV for the angle band "
                   "(data/winter1991_natural_2pct.csv); none: no band")
    f = sub.add_parser("filmstrip", help="the body every --every s over one stride (PNG, gnuplot)")
    f.add_argument("view_csv")
    f.add_argument("out_png")
    f.add_argument("--every", type=float, default=0.08, help="s between frames (default 0.08)")
    a = ap.parse_args(argv)
    try:
        view = read_view(a.view_csv)
        if a.what == "page":
            write_page(view, a.out_html, a.reference)
        else:
            if not (0.01 <= a.every <= 1.0):
                ap.error("--every must be between 0.01 and 1 s")
            write_filmstrip(view, a.out_png, a.every)
    except ViewError as e:
        print(f"view.py: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
