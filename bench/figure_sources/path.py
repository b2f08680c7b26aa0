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
    common = lines_of("common")
    common_total = sum(common.values())
    rows = ["| chapter | files | lines it adds | largest file | lines read by its end (with common/) |",
            "| --- | --- | --- | --- | --- |"]
    read = common_total
    first_six = 0
    largest_lesson = ("", 0)
    for c in chapters:
        files = lines_of(f"chapters/{c}")
        added = sum(files.values())
        read += added
        name, biggest = max(files.items(), key=lambda kv: kv[1])
        if biggest > largest_lesson[1]:
            largest_lesson = (name, biggest)
        if int(c[:2]) <= 6:
            first_six += added
        rows.append(f"| {c} | {len(files)} | {added:,} | {os.path.basename(name)} ({biggest:,}) | {read:,} |")
    rows.append(f"| common/ | {len(common)} | {common_total:,} | | |")
    data.table("readme/path.md", "<sub>Counted by bench/figure_sources/path.py from the sources as they "
               "are committed.</sub>\n\n" + "\n".join(rows))
    data.fig("path.first-six", f"{first_six:,}")
    data.fig("path.ch03", f"{sum(lines_of('chapters/03_swapchain').values()):,}")
    data.fig("path.largest", f"{largest_lesson[1]:,}")
    data.fig("path.largest-file", os.path.relpath(largest_lesson[0], "chapters"))
    over = sum(1 for c in chapters for n in lines_of(f"chapters/{c}").values() if n > 350)
    data.fig("path.over-350", str(over))
