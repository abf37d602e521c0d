#!/usr/bin/env python3
"""Opens a flight viewer (viz/flight_html.hpp) in headless Chromium and checks that it works.

    browser_check.py [--chromium PATH] [--self-test] [--expect-replans N] FILE.html

Fails (exit 1) on any console message (errors, uncaught exceptions), on script errors the page
counted, on a blank canvas (a screenshot with almost no drawn pixels) and if the animation
time does not advance between two runs with different virtual time budgets. --self-test also
checks that the checker catches a page with a script error and a page whose viewer never runs.
--expect-replans N: the page says it drew N replans (data-replans) and, for N > 0, the
screenshot shows the replans' orange (a taken replan's path or marker).
Exit 77 (CTest's SKIP_RETURN_CODE) only if no Chromium is installed. Standard library only:
the screenshot PNG is decoded here with zlib.
"""
import argparse
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

SKIP = 77


def find_chromium(given):
    for c in ([given] if given else []) + ["chromium", "chromium-browser", "google-chrome"]:
        path = shutil.which(c) if c and not os.path.isabs(c) else c
        if path and os.path.exists(path):
            return path
    return None


def run(chromium, url, budget, extra, profile):
    cmd = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
           "--disable-extensions", "--enable-logging=stderr", "--v=0",
           "--user-data-dir=" + profile, "--virtual-time-budget=%d" % budget] + extra + [url]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    console = [l for l in p.stderr.splitlines() if ":CONSOLE" in l]
    return p, console


def body_data(dom):
    m = re.search(r"<body([^>]*)>", dom)
    if not m:
        return {}
    return dict(re.findall(r'data-([a-z]+)="([^"]*)"', m.group(1)))


def png_pixels(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA PNG."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, ctype = struct.unpack(">IIBB", chunk[:10])
            if depth != 8 or ctype not in (2, 6):
                raise ValueError("unsupported PNG (depth %d, colour type %d)" % (depth, ctype))
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(height):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x:x + 3]) for x in range(0, stride, bpp)])
        prev = line
    return width, height, rows


def replan_orange(px):
    """The replans' colour (#ff7f0e) over the canvas, anti-aliased or half transparent."""
    r, g, b = px
    return r >= 235 and 110 <= g <= 190 and b <= 110 and r - g >= 60


def check(chromium, html, workdir, replans=None):
    """The list of problems found (empty: the viewer works)."""
    problems = []
    url = "file://" + os.path.abspath(html)
    profile = tempfile.mkdtemp(dir=workdir)
    states = []
    for budget in (1000, 4000):
        p, console = run(chromium, url, budget, ["--dump-dom"], profile)
        if p.returncode != 0:
            problems.append("chromium exited with %d: %s" % (p.returncode, p.stderr[-500:]))
            return problems
        problems += ["console: " + l.split("] ", 1)[-1] for l in console]
        d = body_data(p.stdout)
        if d.get("ready") != "1":
            problems.append("the viewer did not start (budget %d ms)" % budget)
        if d.get("errors", "0") != "0":
            problems.append("the page caught %s script errors" % d.get("errors"))
        if replans is not None and d.get("replans") != str(replans):
            problems.append("the page drew %s replans, not %d" % (d.get("replans"), replans))
        # played: animation time advanced in all, which unlike the shown time does not wrap
        # when a short flight loops.
        states.append((float(d.get("played", "nan")), int(d.get("frames", "0"))))
    (t1, f1), (t2, f2) = states
    if not (t2 > t1 + 1.0 and f2 > f1):  # 3 s more of virtual time: the clock must move
        problems.append("the animation clock does not advance: %s s played (%d frames) after 1 s, "
                        "%s s (%d frames) after 4 s" % (t1, f1, t2, f2))
    shot = os.path.join(workdir, "screenshot.png")
    p, console = run(chromium, url, 2000, ["--window-size=900,700", "--screenshot=" + shot],
                     profile)
    problems += ["console: " + l.split("] ", 1)[-1] for l in console]
    if not os.path.exists(shot):
        problems.append("no screenshot: " + p.stderr[-300:])
        return problems
    width, height, rows = png_pixels(shot)
    # The canvas fills the middle band of the page; its background is #f3f4ef.
    band = [px for row in rows[int(height * 0.2):int(height * 0.85):2] for px in row[::2]]
    background = {(243, 244, 239), (255, 255, 255)}
    drawn = sum(1 for px in band if px not in background) / max(1, len(band))
    colours = len(set(band))
    if drawn < 0.03 or colours < 30:
        problems.append("blank canvas: %.1f %% of the pixels drawn, %d colours" %
                        (100 * drawn, colours))
    if replans:
        orange = sum(1 for row in rows for px in row if replan_orange(px))
        if orange < 20:
            problems.append("no replan drawn: %d orange pixels" % orange)
        print("browser_check: %d replan-orange pixels" % orange)
    print("browser_check: %s: played %.2f s -> %.2f s, %d -> %d frames, %.1f %% drawn, %d colours"
          % (os.path.basename(html), t1, t2, f1, f2, 100 * drawn, colours))
    return problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--chromium")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--expect-replans", type=int)
    ap.add_argument("html")
    a = ap.parse_args()
    chromium = find_chromium(a.chromium)
    if not chromium:
        print("browser_check: no chromium found; skipped")
        return SKIP
    with tempfile.TemporaryDirectory() as work:
        problems = check(chromium, a.html, work, a.expect_replans)
        for p in problems:
            print("browser_check: FAIL: " + p)
        if a.self_test:
            # The checker must catch what it is for: a script error, and a viewer that never runs.
            page = open(a.html, encoding="utf-8").read()
            broken = os.path.join(work, "broken.html")
            with open(broken, "w", encoding="utf-8") as f:
                f.write(page.replace("<script>", "<script>undefined_function();</script><script>", 1))
            dead = os.path.join(work, "dead.html")
            with open(dead, "w", encoding="utf-8") as f:
                f.write(re.sub(r"<script>(?:\s*//[^\n]*\n)*\s*\"use strict\";.*?</script>", "", page, flags=re.S))
            missed = []
            if not any(p.startswith("console") for p in check(chromium, broken, work)):
                missed.append("a page with a script error passed")
            found = check(chromium, dead, work)
            if not any("blank canvas" in p for p in found) or \
               not any("does not advance" in p for p in found):
                missed.append("a page whose viewer never runs passed: %s" % found)
            for m in missed:
                print("browser_check: FAIL: self-test: " + m)
            problems += missed
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
