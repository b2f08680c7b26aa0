"""The learner's path in docs/src/README.md: the lines each chapter folder adds and the lines a
reader has read by its end, counted from the sources themselves (the committed data here is the
code). A line is any line of a .cpp or .hpp file, blank and comment lines included: a reader reads
those too. common/ is counted once, as what every chapter leans on."""
import glob
import os
import re

PAGE = "docs/src/README.md"
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def lines_of(folder):
    files = sorted(glob.glob(os.path.join(ROOT, folder, "*.cpp")) + glob.glob(os.path.join(ROOT, folder, "*.hpp")))
    counts = {os.path.relpath(f, ROOT): sum(1 for _ in open(f, encoding="utf-8")) for f in files}
    return counts


def collect(data):
    chapters = sorted(d for d in os.listdir(os.path.join(ROOT, "chapters")) if re.match(r"^\d\d_", d))
    files = {c: lines_of(f"chapters/{c}") for c in chapters}
    common = lines_of("common")
    common_total = sum(common.values())
    rows = ["| chapter | files | lines it adds | largest file | lines read by its end (with common/) |",
            "| --- | --- | --- | --- | --- |"]
    read = common_total
    for c in chapters:
        added = sum(files[c].values())
        read += added
        name, biggest = max(files[c].items(), key=lambda kv: kv[1])
        rows.append(f"| {c} | {len(files[c])} | {added:,} | {os.path.basename(name)} ({biggest:,}) | {read:,} |")
    rows.append(f"| common/ | {len(common)} | {common_total:,} | | |")
    data.table("readme/path.md", "<sub>Counted by bench/figure_sources/path.py from the sources as they "
               "are committed.</sub>\n\n" + "\n".join(rows))
    every = {name: n for c in chapters for name, n in files[c].items()}
    largest = max(every, key=every.get)
    for c in chapters:
        data.fig(f"path.adds.{c[:2]}", f"{sum(files[c].values()):,}")
    data.fig("path.first-six", f"{sum(sum(files[c].values()) for c in chapters if int(c[:2]) <= 6):,}")
    data.fig("path.ch03", f"{sum(files['03_swapchain'].values()):,}")
    data.fig("path.largest", f"{every[largest]:,}")
    data.fig("path.largest-file", os.path.relpath(largest, "chapters"))
    data.fig("path.over-350", str(sum(1 for n in every.values() if n > 350)))
