#!/usr/bin/env python3
"""Opens an evaluation page (eval/report_html.hpp, `vernacopter eval`'s DIR/report.html) in
headless Chromium and checks what the browser made of it:

    report_browser_check.py [--chromium PATH] [--self-test] [--min-svgs N] FILE.html

Fails (exit 1) on any console message, if the page's script did not run (data-ready), if
fewer than --min-svgs pictures are on it, if any picture has an empty bounding box as drawn
(data-drawn < data-svgs), if it has no table, or if a screenshot is blank. --self-test also
checks that the checker catches a page with a script error and one whose picture is not
drawn. Exit 77 (CTest's SKIP_RETURN_CODE) only if no Chromium is installed. Shares its
Chromium and PNG helpers with browser_check.py (the flight viewer's test).
"""
import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from browser_check import SKIP, body_data, find_chromium, png_pixels, run  # noqa: E402


def check(chromium, html, workdir, min_svgs):
    problems = []
    url = "file://" + os.path.abspath(html)
    profile = tempfile.mkdtemp(dir=workdir)
    p, console = run(chromium, url, 2000, ["--dump-dom"], profile)
    if p.returncode != 0:
        return ["chromium exited with %d: %s" % (p.returncode, p.stderr[-500:])]
    problems += ["console: " + l.split("] ", 1)[-1] for l in console]
    d = body_data(p.stdout)
    if d.get("ready") != "1":
        problems.append("the page's script did not run")
    svgs, drawn, tables = (int(d.get(k, "0")) for k in ("svgs", "drawn", "tables"))
    if svgs < min_svgs:
        problems.append("%d pictures on the page, expected at least %d" % (svgs, min_svgs))
    if drawn < svgs:
        problems.append("%d of %d pictures drawn with an empty bounding box" % (svgs - drawn, svgs))
    if tables < 1:
        problems.append("no table on the page")
    shot = os.path.join(workdir, "report.png")
    p, console = run(chromium, url, 1000, ["--window-size=1200,1600", "--screenshot=" + shot],
                     profile)
    problems += ["console: " + l.split("] ", 1)[-1] for l in console]
    if not os.path.exists(shot):
        return problems + ["no screenshot: " + p.stderr[-300:]]
    width, height, rows = png_pixels(shot)
    px = [q for row in rows[::3] for q in row[::3]]
    inked = sum(1 for q in px if q != (255, 255, 255)) / max(1, len(px))
    if inked < 0.02:
        problems.append("blank page: %.1f %% of the pixels drawn" % (100 * inked))
    print("report_browser_check: %s: %d tables, %d of %d pictures drawn, %.1f %% inked" %
          (os.path.basename(html), tables, drawn, svgs, 100 * inked))
    return problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--chromium")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--min-svgs", type=int, default=2)
    ap.add_argument("html")
    a = ap.parse_args()
    chromium = find_chromium(a.chromium)
    if not chromium:
        print("report_browser_check: no chromium found; skipped")
        return SKIP
    with tempfile.TemporaryDirectory() as work:
        problems = check(chromium, a.html, work, a.min_svgs)
        for p in problems:
            print("report_browser_check: FAIL: " + p)
        if a.self_test:
            page = open(a.html, encoding="utf-8").read()
            broken = os.path.join(work, "broken.html")
            with open(broken, "w", encoding="utf-8") as f:
                f.write(page.replace("<script>", "<script>undefined_function();</script><script>", 1))
            hidden = os.path.join(work, "hidden.html")
            with open(hidden, "w", encoding="utf-8") as f:
                f.write(page.replace("<svg ", "<svg style=\"display:none\" ", 1))
            missed = []
            if not any(p.startswith("console") for p in check(chromium, broken, work, a.min_svgs)):
                missed.append("a page with a script error passed")
            if not any("empty bounding box" in p for p in check(chromium, hidden, work, a.min_svgs)):
                missed.append("a page with a picture not drawn passed")
            for m in missed:
                print("report_browser_check: FAIL: self-test: " + m)
            problems += missed
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
