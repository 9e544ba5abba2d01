#!/usr/bin/python3
# SPDX-License-Identifier: BSD-2-Clause
"""Runs scripts/plot_impact.py (or scripts/plot_contact.py) on CSV series written by
test_impact_diagnostics and checks the PNG: it exists, is wider than high (the panels of an
oblique run; the contact plot's two panels), and is not blank (enough non-white pixels,
several distinct colours: curves of more than one run). And the figures' contract (issue 35):
the PNG at 200 dpi or more (its pHYs chunk), a title naming the case (the PNG's tEXt "Title",
drawn on the figure: U0 and D0/dx of every run's summary.json), and the SVG copy beside it
with the same title."""
import json
import os
import re
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

script, out, *csvs = sys.argv[1:]
svg = os.path.splitext(out)[0] + ".svg"
for f in (out, svg):
    if os.path.exists(f):
        os.remove(f)
if os.path.basename(script) == "plot_contact.py":
    subprocess.run([sys.executable, script, "-o", out, *[f"run{i}={c}" for i, c in enumerate(csvs)]], check=True)
else:
    subprocess.run([sys.executable, script, "-o", out, *csvs, "--labels", *[f"run{i}" for i in range(len(csvs))],
                    "--method1", "--method4", "--raw"], check=True)
ok = True


def check(what, cond, detail=""):
    global ok
    print(("PASS " if cond else "FAIL ") + what + (f" ({detail})" if detail else ""))
    ok = ok and cond


def png_chunks(path):
    """{type: [data, ...]} of a PNG file's chunks."""
    with open(path, "rb") as f:
        b = f.read()
    if b[:8] != b"\x89PNG\r\n\x1a\n":
        return {}
    chunks, i = {}, 8
    while i + 8 <= len(b):
        n, = struct.unpack(">I", b[i:i + 4])
        chunks.setdefault(b[i + 4:i + 8].decode("latin-1"), []).append(b[i + 8:i + 8 + n])
        i += 12 + n
    return chunks


check("PNG written", os.path.isfile(out))
img = mpimg.imread(out)
h, w = img.shape[:2]
check("two panel columns: width > height", w > h, f"{w} x {h}")
rgb = img[..., :3]
nonwhite = float(np.mean(rgb.min(axis=2) < 0.95))
check("non-white pixel fraction > 2%", nonwhite > 0.02, f"{nonwhite:.3f}")
colours = {tuple(c) for c in (rgb.reshape(-1, 3) * 16).astype(int)}
check("more than 8 distinct (quantised) colours", len(colours) > 8, f"{len(colours)}")

# the contract of a figure for a talk
chunks = png_chunks(out)
phys = chunks.get("pHYs", [b""])[0]
dpi = 0.0
if len(phys) == 9 and phys[8] == 1:  # unit 1: pixels per metre
    ppm_x, ppm_y = struct.unpack(">II", phys[:8])
    dpi = min(ppm_x, ppm_y) * 0.0254
check("PNG at 200 dpi or more (pHYs)", dpi >= 199.5, f"{dpi:.1f} dpi")
text = dict(c.split(b"\0", 1) for c in chunks.get("tEXt", []) if b"\0" in c)
title = text.get(b"Title", b"").decode("latin-1")
check("PNG has a Title", bool(title), repr(title))
for c in csvs:
    with open(os.path.join(os.path.dirname(os.path.abspath(c)), "summary.json")) as f:
        inputs = json.load(f)["inputs"]
    u0 = "U0 %.4g m/s" % inputs["U0"]
    check(f"title names the case's {u0}", u0 in title)
    m = re.search(r"D0/dx ([0-9.]+(?:, [0-9.]+)*)", title)
    grids = m.group(1).split(", ") if m else []
    check("title names the case's D0/dx %g" % inputs["D0_over_dx"], "%.4g" % inputs["D0_over_dx"] in grids, m.group(0) if m else "")
check("SVG beside the PNG", os.path.isfile(svg), svg)
if os.path.isfile(svg):
    with open(svg, encoding="utf-8") as f:
        body = f.read()
    try:
        root = ET.fromstring(body)
        svg_title = next((e.text for e in root.iter() if e.tag.endswith("}title") and e.text), "")
        check("SVG is XML with the PNG's title", svg_title == title, repr(svg_title))
    except ET.ParseError as e:
        check("SVG is XML", False, str(e))
    # the title is drawn: matplotlib writes each text it draws as paths after a comment holding it
    drawn = " ".join(re.findall(r"<!-- (.*?) -->", body, re.S)).replace("\n", " ")
    check("the title is drawn on the figure", title[:30] in drawn, title[:30])
sys.exit(0 if ok else 1)
