#!/usr/bin/env python3
"""The learner's path against its budgets, measured by what a chapter's main.cpp pulls in.

A chapter's reading path is the include closure of its main.cpp, minus the files tagged harness or
support. A reader skips a tagged file, so the closure does not go on through it: a lesson that
only the harness includes (chapter 05's memory, with which the harness makes its images) is on its
own chapter's path, not on every path whose frame loop reaches the harness. The report lists such
lessons for each chapter as "behind tagged files", and fails on one that no chapter's path counts.
The closure follows every quoted `#include "..."` (angle includes are the system's and the
libraries', not this project's), resolved as the build resolves it: the including file's folder
first, then every chapter folder, common/, harness/ and shaders/ (the include directories of the targets);
each header it reaches brings its .cpp beside it, where there is one, and that .cpp's includes. A
.cpp with no header of its own (chapter 10's passes.cpp, which defines what renderer.hpp declares)
comes with the first header of its own folder that it includes, when the closure reaches that
header; a main.cpp is a program, never part of another chapter's path. A quoted
include that resolves nowhere fails: the closure would be missing a file.

A file is tagged when its first comment block says "harness: safe to skip on a first read" or
"support: safe to skip on a first read". A tagged file never makes a lesson call of chapters 01-06:
one that calls (or looks up by name) any of CALLS below fails, wherever it lives.

Two counts per file: lines (every line, blank and comment lines included: a reader sees them) and
code lines (not blank and not comment only; // and /* */ comments, outside string literals).

The budgets (docs: /shared/design.md, "Budgets"): chapter 06's reading path, the first triangle,
at most 1,800 code lines and 2,400 lines; chapter 03's folder (its untagged files) at most 520 code
lines and 700 lines; no lesson file (an untagged file on some chapter's path or in a chapter
folder) over 350 lines.

A budget not yet met must be listed in tests/data/path_budget_exceptions.txt as NAME CEILING
REASON, NAME being one of 06_pipeline:path:code, 06_pipeline:path:lines, 03_swapchain:folder:code,
03_swapchain:folder:lines or a file's path. The test fails when something is over budget and not
listed, over its ceiling, or listed and already within budget (stale), and when a ceiling is more
than SLACK lines above what it bounds: the ceilings follow the code down, so the list can only
shrink.

  path_budget.py REPO_ROOT [--file-limit N] [--exceptions FILE] [--plant DIR] [--show CHAPTER]
      the report; exit 1 on a failure. --plant DIR lays DIR over the tree (a file there adds or
      replaces the file of the same path; NAME.append adds its lines to the end of NAME), for the
      tests that prove a rule can fail. --show lists CHAPTER's path file by file (06_pipeline's is
      always listed).

bench/figure_sources/path.py imports this module, so the table in docs/README.md counts what
this test counts.
"""
import os
import re
import sys

PATH_CHAPTER, PATH_CODE, PATH_LINES = "06_pipeline", 1800, 2400
FOLDER_CHAPTER, FOLDER_CODE, FOLDER_LINES = "03_swapchain", 520, 700
FILE_LIMIT = 350
SLACK = 100
SOURCE_SUFFIXES = (".cpp", ".hpp", ".h")
TAGS = ("harness", "support")
# The lesson calls of chapters 01-06 (instance, device, swapchain, acquire and present, render
# pass, rendering, shader module, pipeline, draw); their KHR and EXT spellings count as the same.
CALLS = ("vkCreateInstance", "vkCreateDevice", "vkCreateSwapchainKHR", "vkAcquireNextImageKHR",
         "vkQueuePresentKHR", "vkCreateRenderPass2", "vkCmdBeginRenderPass2", "vkCmdBeginRendering",
         "vkCreateShaderModule", "vkCreateGraphicsPipelines", "vkCmdDraw")
CALL = re.compile(r"\b(" + "|".join(CALLS) + r")(KHR|EXT)?\b")
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
RAW_PREFIX = re.compile(r"(?:^|[^A-Za-z0-9_])(?:u8|u|U|L)?R$")


class Tree:
    """The sources as the tool reads them: the repository, with a planted folder laid over it."""

    def __init__(self, root, plant=None):
        self.root, self.plant = root, plant
        self.cache = {}

    def _planted(self, rel):
        return self.plant and os.path.isfile(os.path.join(self.plant, rel))

    def exists(self, rel):
        return self._planted(rel) or os.path.isfile(os.path.join(self.root, rel))

    def listdir(self, folder):
        names = set()
        for base in (self.root, self.plant):
            if base and os.path.isdir(os.path.join(base, folder)):
                names.update(n for n in os.listdir(os.path.join(base, folder))
                             if os.path.isfile(os.path.join(base, folder, n)))
        return sorted(n for n in names if not n.endswith(".append"))

    def text(self, rel):
        if rel not in self.cache:
            base = self.plant if self._planted(rel) else self.root
            text = open(os.path.join(base, rel), encoding="utf-8").read()
            if self._planted(rel + ".append"):
                text += ("" if text.endswith("\n") else "\n") + open(os.path.join(self.plant, rel + ".append"),
                                                                     encoding="utf-8").read()
            self.cache[rel] = text
        return self.cache[rel]


def lex(text):
    """Each line of C++ source as (code, literals): the line with its comments removed and the
    contents of its string and character literals blanked, and the string literals it holds."""
    out = []
    block = False        # inside /* */
    raw_end = None       # inside a raw string literal: the text that ends it
    raw = ""             # and what it holds so far
    for line in text.split("\n"):
        code, literals, i, n = [], [], 0, len(line)
        while i < n:
            if raw_end is not None:
                j = line.find(raw_end, i)
                if j < 0:
                    raw += line[i:] + "\n"
                    code.append('"')
                    i = n
                    continue
                literals.append(raw + line[i:j])
                code.append('"')
                i, raw_end = j + len(raw_end), None
                continue
            if block:
                j = line.find("*/", i)
                if j < 0:
                    i = n
                    continue
                i, block = j + 2, False
                code.append(" ")
                continue
            c = line[i]
            if line.startswith("//", i):
                break
            if line.startswith("/*", i):
                block, i = True, i + 2
                continue
            if c == '"' and RAW_PREFIX.search(line[:i]):
                j = line.find("(", i)
                delim = line[i + 1:j] if j >= 0 else ""
                raw_end, raw = ")" + delim + '"', ""
                code.append('"')
                i = j + 1 if j >= 0 else n
                continue
            if c == '"' or (c == "'" and not (i > 0 and line[i - 1].isalnum())):
                j, value = i + 1, []
                while j < n and line[j] != c:
                    if line[j] == "\\" and j + 1 < n:
                        value.append(line[j:j + 2])
                        j += 2
                        continue
                    value.append(line[j])
                    j += 1
                if c == '"':
                    literals.append("".join(value))
                code.append(c + c)
                i = j + 1
                continue
            code.append(c)
            i += 1
        out.append(("".join(code), literals))
    if out and out[-1] == ("", []) and text.endswith("\n"):
        out.pop()
    return out


class Source:
    def __init__(self, rel, text):
        self.rel = rel
        self.lexed = lex(text)
        self.lines = text.count("\n") + (0 if text.endswith("\n") or not text else 1)
        self.code = sum(1 for code, _ in self.lexed if code.strip())
        self.tag = tag_of(text)
        self.includes = []
        for (code, _), raw in zip(self.lexed, text.split("\n")):
            if code.lstrip().startswith("#"):
                m = INCLUDE.match(raw)
                if m:
                    self.includes.append(m.group(1))


def tag_of(text):
    """"harness" or "support" when the first comment block carries that tag, else None."""
    lines = text.split("\n")
    i = 0
    while i < len(lines) and not lines[i].strip():
        i += 1
    words = []
    if i < len(lines) and lines[i].lstrip().startswith("//"):
        while i < len(lines) and lines[i].lstrip().startswith("//"):
            words.append(lines[i].lstrip()[2:])
            i += 1
    elif i < len(lines) and lines[i].lstrip().startswith("/*"):
        rest = "\n".join(lines[i:])
        end = rest.find("*/")
        words = [w.lstrip(" *") for w in rest[2:end if end >= 0 else len(rest)].split("\n")]
    block = " ".join(" ".join(words).split()).lower()
    for tag in TAGS:
        if f"{tag}: safe to skip on a first read" in block:
            return tag
    return None


class Measure:
    """Every source of the include directories, and each chapter's closure over them."""

    def __init__(self, root, plant=None):
        self.tree = Tree(root, plant)
        self.chapters = sorted(d for d in os.listdir(os.path.join(root, "chapters")) if re.match(r"^\d\d_", d))
        self.folders = [f"chapters/{c}" for c in self.chapters] + ["common", "harness", "shaders"]
        self.sources = {}
        for folder in self.folders:
            for name in self.tree.listdir(folder):
                if name.endswith(SOURCE_SUFFIXES):
                    rel = f"{folder}/{name}"
                    self.sources[rel] = Source(rel, self.tree.text(rel))
        self.unresolved = []
        # A .cpp with no header of its own joins the closure with a header of its folder.
        self.orphans = {}
        for rel, s in self.sources.items():
            stem, ext = os.path.splitext(rel)
            if (ext == ".cpp" and os.path.basename(rel) != "main.cpp"
                    and not any(stem + h in self.sources for h in (".hpp", ".h"))):
                for name in s.includes:
                    target = self.resolve(rel, name, quiet=True)
                    if target and os.path.dirname(target) == os.path.dirname(rel) and target != rel:
                        self.orphans.setdefault(target, []).append(rel)
                        break
        self.closure = {c: self.close(f"chapters/{c}/main.cpp") for c in self.chapters
                        if f"chapters/{c}/main.cpp" in self.sources}
        self.built = {c: self.close(f"chapters/{c}/main.cpp", through_tagged=True) for c in self.closure}

    def resolve(self, including, name, quiet=False):
        for folder in [os.path.dirname(including)] + self.folders:
            rel = os.path.normpath(os.path.join(folder, name))
            if rel in self.sources:
                return rel
            if self.tree.exists(rel):
                self.sources[rel] = Source(rel, self.tree.text(rel))
                return rel
        if not quiet and (including, name) not in self.unresolved:
            self.unresolved.append((including, name))
        return None

    def close(self, main, through_tagged=False):
        """The files reached from main, in the order a reader meets them; `through_tagged`: the
        build's closure, which goes on through tagged files too."""
        order, seen, todo = [], {main}, [main]
        while todo:
            rel = todo.pop(0)
            order.append(rel)
            if self.sources[rel].tag and not through_tagged:  # skipped by the reader, and what it includes
                continue
            reached = [self.resolve(rel, name) for name in self.sources[rel].includes]
            stem, ext = os.path.splitext(rel)
            if ext in (".hpp", ".h"):
                reached.append(stem + ".cpp" if stem + ".cpp" in self.sources else None)
                reached += self.orphans.get(rel, [])
            for r in reached:
                if r and r not in seen:
                    seen.add(r)
                    todo.append(r)
        return order

    def path(self, chapter):
        return [f for f in self.closure[chapter] if not self.sources[f].tag]

    def behind_tagged(self, chapter):
        """Lesson files the chapter's program is built with that only tagged files include."""
        return [f for f in self.built[chapter] if not self.sources[f].tag and f not in self.closure[chapter]]

    def totals(self, files):
        return sum(self.sources[f].code for f in files), sum(self.sources[f].lines for f in files)

    def folder_files(self, chapter):
        return [f for f in self.sources if f.startswith(f"chapters/{chapter}/") and not self.sources[f].tag]

    def lesson_files(self):
        files = set(f for c in self.closure for f in self.path(c))
        files.update(f for c in self.chapters for f in self.folder_files(c))
        return sorted(files)

    def first_reached(self):
        """Chapter -> the common/ files its closure reaches that no earlier chapter's did."""
        seen, first = set(), {}
        for c in self.chapters:
            new = [f for f in self.closure.get(c, []) if f.startswith("common/") and f not in seen]
            seen.update(new)
            first[c] = new
        return first

    def lesson_calls(self):
        """(file, line, tag, call) for every lesson call that a tagged file makes or looks up."""
        found = []
        for rel, s in sorted(self.sources.items()):
            if not s.tag:
                continue
            for number, (code, literals) in enumerate(s.lexed, 1):
                for m in CALL.finditer(code):
                    found.append((rel, number, s.tag, "calls " + m.group(0)))
                for lit in literals:
                    if CALL.fullmatch(lit):
                        found.append((rel, number, s.tag, f'looks up "{lit}"'))
        return found


def read_exceptions(path, failures):
    ceilings = {}
    listing = os.path.basename(path)
    for number, line in enumerate(open(path, encoding="utf-8"), 1):
        if line.strip() and not line.startswith("#"):
            fields = line.split(None, 2)
            if len(fields) < 3 or not fields[1].isdigit():
                failures.append(f"{listing}:{number}: expected NAME CEILING REASON")
                continue
            ceilings[fields[0]] = (int(fields[1]), fields[2].strip())
    return ceilings


def main():
    args = sys.argv[1:]
    root = args[0]

    def option(name, default=None):
        return args[args.index(name) + 1] if name in args else default

    file_limit = int(option("--file-limit", FILE_LIMIT))
    exceptions = option("--exceptions", os.path.join(root, "tests", "data", "path_budget_exceptions.txt"))
    m = Measure(root, option("--plant"))
    show = {PATH_CHAPTER, option("--show", PATH_CHAPTER)}
    failures = []
    ceilings = read_exceptions(exceptions, failures)
    listing = os.path.basename(exceptions)

    print(f"{'chapter':22} {'closure':>8} {'tagged':>7} {'path files':>10} {'code lines':>11} {'lines':>7}")
    for c in m.chapters:
        if c not in m.closure:
            continue
        path = m.path(c)
        code, lines = m.totals(path)
        print(f"{c:22} {len(m.closure[c]):8} {len(m.closure[c]) - len(path):7} {len(path):10} {code:11} {lines:7}")
    for c in sorted(show):
        if c not in m.closure:
            failures.append(f"--show {c}: no such chapter")
            continue
        print(f"\n{c}'s reading path, by code lines (code / lines):")
        for f in sorted(m.path(c), key=lambda f: (-m.sources[f].code, f)):
            print(f"  {m.sources[f].code:5} / {m.sources[f].lines:5}  {f}")
        skipped = [f for f in m.closure[c] if m.sources[f].tag]
        for f in skipped:
            print(f"  skipped ({m.sources[f].tag}): {f}")
        for f in m.behind_tagged(c):
            print(f"  behind tagged files (on its own chapter's path): {f}")
    print()

    path_code, path_lines = m.totals(m.path(PATH_CHAPTER)) if PATH_CHAPTER in m.closure else (0, 0)
    folder_code, folder_lines = m.totals(m.folder_files(FOLDER_CHAPTER))
    measured = {f"{PATH_CHAPTER}:path:code": (path_code, PATH_CODE, "code lines"),
                f"{PATH_CHAPTER}:path:lines": (path_lines, PATH_LINES, "lines"),
                f"{FOLDER_CHAPTER}:folder:code": (folder_code, FOLDER_CODE, "code lines"),
                f"{FOLDER_CHAPTER}:folder:lines": (folder_lines, FOLDER_LINES, "lines")}
    for f in m.lesson_files():
        measured[f] = (m.sources[f].lines, file_limit, "lines")

    for name, (value, budget, unit) in measured.items():
        listed = ceilings.get(name)
        if value > budget and not listed:
            failures.append(f"{name}: {value} {unit}, over its budget of {budget}")
        elif value > budget and value > listed[0]:
            failures.append(f"{name}: {value} {unit}, over the ceiling of {listed[0]} in {listing}")
        elif value > budget and listed[0] - value > SLACK:
            failures.append(f"{name}: {value} {unit}; lower its ceiling of {listed[0]} to at most {value + SLACK}")
        elif value <= budget and listed:
            failures.append(f"{name}: {value} {unit}, within its budget of {budget}: remove it from the exceptions")
        if value > budget:
            print(f"over budget: {name} {value} > {budget}" + (f" (excepted to {listed[0]}: {listed[1]})" if listed else ""))
    for name in ceilings:
        if name not in measured:
            failures.append(f"{name}: listed in {listing} but no such budget or lesson file")
    for including, name in m.unresolved:
        failures.append(f'{including}: #include "{name}" is in none of the include directories '
                        "(its own folder, every chapter folder, common/, harness/, shaders/)")
    on_a_path = {f for c in m.closure for f in m.path(c)}
    for f in sorted({f for c in m.closure for f in m.behind_tagged(c)} - on_a_path):
        failures.append(f"{f}: only tagged files include it, so no chapter's reading path counts it")
    for rel, number, tag, what in m.lesson_calls():
        failures.append(f"{rel}:{number}: tagged {tag}, {what}: a lesson call of chapters 01-06")
    for f in failures:
        print("FAIL " + f)
    print(f"{len(failures)} budget failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
