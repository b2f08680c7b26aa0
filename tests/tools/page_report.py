#!/usr/bin/env python3
"""The pages as a reader meets them: for every rendered page in docs/, its size, the share of its
lines that are prose, and its links to the Vulkan specification; fails on a page over the limits.

A line is prose when it is outside a fenced code block, not blank, not a table row, not an image
and not an HTML comment: what a reader reads as sentences. The share is prose / (prose + code),
where code counts every line of a fenced block, its fences included.

Limits: every page at most 40 KB; every chapter page (NN_*.md) at least half prose and at least one
link to the specification. tests/data/page_exceptions.txt lists the pages not yet within the prose
limit, each with its reason; a listed page that meets the limit is reported as stale, so the list
can only shrink.

  page_report.py REPO_ROOT     the report; exit 1 on a page over a limit that is not excepted
"""
import glob
import os
import re
import sys

MAX_BYTES = 40 * 1024
MIN_PROSE = 0.5
SPEC = re.compile(r"https://(registry\.khronos\.org|docs\.vulkan\.org)/")


def measure(text):
    prose = code = 0
    fenced = False
    for line in text.splitlines():
        if line.startswith("```"):
            fenced = not fenced
            code += 1
        elif fenced:
            code += 1
        elif line.strip() and not line.lstrip().startswith(("|", "<!--", "![", "<img", "<sub>")):
            prose += 1
    return prose, code


def main():
    root = sys.argv[1]
    excepted = {}
    path = os.path.join(root, "tests", "data", "page_exceptions.txt")
    for line in open(path, encoding="utf-8"):
        if line.strip() and not line.startswith("#"):
            name, _, reason = line.strip().partition(" ")
            excepted[name] = reason
    failures, stale = [], []
    print(f"{'page':34} {'KB':>6} {'prose':>6} {'code':>6} {'share':>6} {'spec links':>10}")
    for page in sorted(glob.glob(os.path.join(root, "docs", "*.md"))):
        name = os.path.basename(page)
        text = open(page, encoding="utf-8").read()
        size = len(text.encode("utf-8"))
        prose, code = measure(text)
        share = prose / max(prose + code, 1)
        links = len(SPEC.findall(text))
        chapter = re.match(r"^\d\d_", name) is not None
        problems = []
        if size > MAX_BYTES:
            problems.append(f"{size / 1024:.1f} KB is over {MAX_BYTES // 1024} KB")
        if chapter and links == 0:
            problems.append("no link to the specification")
        low = chapter and share < MIN_PROSE
        mark = ""
        if low and name in excepted:
            mark = "  (excepted: " + excepted[name] + ")"
        elif low:
            problems.append(f"prose is {share:.0%} of its lines, under {MIN_PROSE:.0%}")
        elif name in excepted:
            stale.append(name)
        print(f"{name:34} {size / 1024:6.1f} {prose:6} {code:6} {share:6.0%} {links:10}{mark}")
        failures += [f"{name}: {p}" for p in problems]
    for name in excepted:
        if not os.path.exists(os.path.join(root, "docs", name)):
            stale.append(name)
    for f in failures:
        print("FAIL " + f)
    for s in stale:
        print(f"FAIL {s}: listed in page_exceptions.txt but within the limits (or gone): remove it")
    print(f"{len(failures) + len(stale)} pages over a limit")
    return 1 if failures or stale else 0


if __name__ == "__main__":
    sys.exit(main())
