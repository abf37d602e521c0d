#!/usr/bin/env python3
"""Lints the pages' scripts (share/vernacopter/pages/*.js): every one parses (node --check).

The files under share/vernacopter/pages/ are the only copy of the pages' scripts and styles:
a CMake build embeds them (cmake/vernacopterPages.cmake), a plain `-I include` build reads them
at run time (include/vernacopter/viz/page_assets.hpp). Exit 77 (skipped) without node.
"""
import pathlib
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
PAGES = ROOT / "share" / "vernacopter" / "pages"


def main() -> int:
    node = shutil.which("node") or shutil.which("nodejs")
    if not node:
        print("skipped: node is not installed (apt-get install nodejs)")
        return 77
    scripts = sorted(PAGES.glob("*.js"))
    if not scripts:
        print(f"no script in {PAGES}", file=sys.stderr)
        return 1
    for js in scripts:
        r = subprocess.run([node, "--check", str(js)], capture_output=True, text=True)
        if r.returncode != 0:
            print(f"{js.relative_to(ROOT)}: does not parse:\n{r.stderr}", file=sys.stderr)
            return 1
    print(f"page assets: every script of share/vernacopter/pages/ parses ({node} --check)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
