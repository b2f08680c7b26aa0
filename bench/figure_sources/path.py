"""The learner's path in docs/src/README.md: each chapter's reading path (the include closure of its
main.cpp, each header with its .cpp, minus the files tagged harness or support), counted from the
sources themselves (the committed data here is the code) by tests/tools/path_budget.py, the
path_budget test's own measure, so the table counts what the budgets hold. Lines are every line,
blank and comment lines included (a reader sees them); code lines are neither blank nor comment
only. The whole closure is what the program is built from: the closure that goes on through the
tagged files too. The folder counts ("lines it adds") are every .cpp and .hpp file of the
chapter's folder."""
import os
import sys

PAGE = "docs/src/README.md"
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tests", "tools"))
import path_budget  # noqa: E402


def stems(files):
    """common/app.hpp, common/app.cpp, common/error.hpp -> `app`, `error`."""
    seen = []
    for f in files:
        s = os.path.splitext(os.path.basename(f))[0]
        if s not in seen:
            seen.append(s)
    return ", ".join(f"`{s}`" for s in sorted(seen))


def count(n, noun):
    """2 -> "2 lesson files", 1 -> "1 lesson file", 0 -> "no lesson file"."""
    return f"no {noun}" if n == 0 else f"{n:,} {noun}" + ("s" if n > 1 else "")


def collect(data):
    m = path_budget.Measure(ROOT)
    first = m.first_reached()
    rows = ["| chapter | files on its path | code lines | lines | its whole closure (files, lines) "
            "| common/ it reaches first (header and .cpp) |",
            "| --- | --- | --- | --- | --- | --- |"]
    for c in m.chapters:
        path = m.path(c)
        code, lines = m.totals(path)
        whole = m.totals(m.built[c])[1]
        reached = first[c]
        common = f"{stems(reached)} ({m.totals(reached)[0]:,} code lines)" if reached else "none"
        rows.append(f"| {c} | {len(path)} | {code:,} | {lines:,} | {len(m.built[c])}, {whole:,} | {common} |")
    data.table("readme/path.md", "<sub>Counted by tests/tools/path_budget.py (through bench/figure_sources/"
               "path.py) from the sources as they are committed.</sub>\n\n" + "\n".join(rows))

    # Where the first triangle's path comes from: by folder, and its largest files.
    c06 = path_budget.PATH_CHAPTER
    path = m.path(c06)
    folders = []
    for f in path:
        d = os.path.dirname(f)
        if d not in folders:
            folders.append(d)
    rows = ["| folder | files | code lines | lines | its largest files (code lines) |", "| --- | --- | --- | --- | --- |"]
    for d in sorted(folders):
        files = [f for f in path if os.path.dirname(f) == d]
        code, lines = m.totals(files)
        top = sorted(files, key=lambda f: (-m.sources[f].code, f))[:3]
        rows.append(f"| {d}/ | {len(files)} | {code:,} | {lines:,} | "
                    + ", ".join(f"{os.path.basename(f)} ({m.sources[f].code:,})" for f in top) + " |")
    code, lines = m.totals(path)
    rows.append(f"| all | {len(path)} | {code:,} | {lines:,} | |")
    data.table("readme/path-06.md", "\n".join(rows))

    for c in m.chapters:
        folder = [f for f in m.sources if f.startswith(f"chapters/{c}/") and f.endswith((".cpp", ".hpp"))]
        data.fig(f"path.adds.{c[:2]}", f"{m.totals(folder)[1]:,}")
    data.fig("path.06.files", str(len(path)))
    data.fig("path.06.code", f"{code:,}")
    data.fig("path.06.lines", f"{lines:,}")
    own = [f for f in path if f.startswith(f"chapters/{c06}/")]
    data.fig("path.06.own", f"{m.totals(own)[0]:,}")
    earlier = [f for f in path if f.startswith("chapters/") and f not in own]
    data.fig("path.06.earlier", f"{m.totals(earlier)[0]:,}")
    common = [f for f in path if f.startswith("common/")]
    data.fig("path.06.common", f"{m.totals(common)[0]:,}")
    data.fig("path.06.common-files", str(len(common)))
    folder03 = m.folder_files(path_budget.FOLDER_CHAPTER)
    data.fig("path.ch03.code", f"{m.totals(folder03)[0]:,}")
    data.fig("path.ch03.lines", f"{m.totals(folder03)[1]:,}")
    lesson = {f: m.sources[f].lines for f in m.lesson_files()}
    largest = max(lesson, key=lesson.get)
    data.fig("path.largest", f"{lesson[largest]:,}")
    data.fig("path.largest-file", largest)
    data.fig("path.over-350", count(sum(1 for n in lesson.values() if n > path_budget.FILE_LIMIT), "lesson file"))
    data.fig("path.tagged", count(sum(1 for s in m.sources.values() if s.tag), "file"))
