#!/usr/bin/env python3
"""No reach-forward: the public names each chapter folder declares that its own chapter never uses.

A chapter's folder should hold what its own program uses; a later chapter adds what it needs in its
own folder. This lists, for every chapters/NN_*/ folder (chapter 03's with harness/, which counts as
chapter 03), the names its headers declare at namespace
scope (functions, types, aliases, constants) that no code of that folder uses apart from their
declaration and definition, and fails on any that tests/data/public_name_exceptions.txt does not
list with a reason.

Names are matched as words, not resolved: a member that shares its name with another in the
same folder (PbrRenderer::record and an environment pass's record, say) counts as used. The test
can miss such a name; it cannot flag a name that is used.

  public_names.py REPO_ROOT            the report; exit 1 on a name not excepted
  public_names.py REPO_ROOT --list     every such name, excepted or not (to write the exceptions)
"""
import functools
import os
import re
import sys

DECL = [
    re.compile(r"^(?:inline\s+|constexpr\s+|static\s+)*(?:const\s+)?[A-Za-z_][\w:<>,\s\*&]*?[\s\*&]([A-Za-z_]\w*)\s*\("),
    re.compile(r"^(?:struct|class|enum class|enum)\s+([A-Za-z_]\w*)\b(?!;)"),
    re.compile(r"^using\s+([A-Za-z_]\w*)\s*="),
    re.compile(r"^inline\s+constexpr\s+[\w:<>]+\s+([A-Za-z_]\w*)\s*[={]"),
]
KEYWORDS = {"if", "for", "while", "switch", "return", "operator", "namespace"}


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return "\n".join(line.split("//", 1)[0] for line in text.splitlines())


@functools.lru_cache(maxsize=None)
def code_lines(path):
    """A file's lines without comments, read once however many names are looked up in it."""
    return strip_comments(open(path, encoding="utf-8").read()).splitlines()


def declared(header):
    """Namespace-scope names, and the public member functions of the classes and structs there."""
    names = {}
    depth = 0
    current, public = None, False
    for line in code_lines(header):
        if line.startswith("namespace"):
            depth = 0  # a namespace does not nest what it holds
            continue
        if depth == 0 and not line.startswith((" ", "\t", "#", "}")):
            for rx in DECL:
                m = rx.match(line)
                if m and m.group(1) not in KEYWORDS:
                    names.setdefault(m.group(1), line.strip())
                    break
            m = re.match(r"^(struct|class)\s+([A-Za-z_]\w*)\b[^;]*$", line)
            if m:
                current, public = m.group(2), m.group(1) == "struct"
        elif depth == 1 and current:
            if re.match(r"^\s*public:", line):
                public = True
            elif re.match(r"^\s*(private|protected):", line):
                public = False
            elif public and re.match(r"^    [^ ]", line):
                m = DECL[0].match(line.strip())
                if m and m.group(1) not in KEYWORDS and m.group(1) != current and "operator" not in line:
                    names.setdefault(m.group(1), current + "::" + line.strip())
        depth += line.count("{") - line.count("}")
        if depth == 0:
            current = None
    return names


def uses(name, files):
    """Occurrences of `name` as a word in the folder's code, less its declarations and definitions."""
    word = re.compile(r"\b%s\b" % re.escape(name))
    definition = re.compile(r"^[A-Za-z_][\w:<>,\s\*&]*?\b(?:\w+::)?%s\s*\(" % re.escape(name))
    count = 0
    for f in files:
        for line in code_lines(f):
            if not word.search(line):
                continue
            m = DECL[0].match(line.strip())
            if f.endswith(".hpp") and m and m.group(1) == name:
                continue  # its declaration (a member's, indented)
            if not line.startswith((" ", "\t")):
                # a declaration or definition at namespace scope: not a use
                if f.endswith(".hpp") or definition.match(line) or re.match(
                        r"^(?:struct|class|enum|using|inline constexpr)\b", line):
                    continue
            count += len(word.findall(line))
    return count


def main(argv):
    if not argv:
        sys.exit(__doc__)
    root = argv[0]
    listing = "--list" in argv
    exceptions = {}
    path = os.path.join(root, "tests", "data", "public_name_exceptions.txt")
    if os.path.exists(path):
        for line in open(path, encoding="utf-8"):
            line = line.strip()
            if line and not line.startswith("#"):
                key, _, reason = line.partition(" ")
                if not reason.strip():
                    sys.exit(f"{path}: {key} has no reason")
                exceptions[key] = reason.strip()
    unexpected, found = [], set()
    chapters = sorted(d for d in os.listdir(os.path.join(root, "chapters")) if re.match(r"^\d\d_", d))
    for c in chapters:
        folder = os.path.join(root, "chapters", c)
        files = sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith((".cpp", ".hpp")))
        headers = [f for f in files if f.endswith(".hpp")]
        # harness/ builds on chapter 03 and chapter 03's frame loop on it (the layering counts it as
        # chapter 03): what it uses of chapter 03 is used by chapter 03's program.
        harness = os.path.join(root, "harness")
        if c.startswith("03_") and os.path.isdir(harness):
            files += sorted(os.path.join(harness, f) for f in os.listdir(harness) if f.endswith((".cpp", ".hpp")))
        for header in headers:
            for name, decl in sorted(declared(header).items()):
                if uses(name, files) > 0:
                    continue
                key = f"{c}:{name}"
                found.add(key)
                if listing:
                    print(f"{key} {exceptions.get(key, '(not excepted)')}")
                elif key not in exceptions:
                    unexpected.append(f"{key}: declared in {os.path.relpath(header, root)} ({decl}) and never used by "
                                      f"chapter {c[:2]}")
    stale = sorted(set(exceptions) - found)
    for s in stale:
        print(f"stale exception (now used, or gone): {s}")
    for u in unexpected:
        print(u)
    print(f"{len(found)} public names unused by their own chapter, {len(found) - len(unexpected)} of them excepted "
          f"with a reason; {len(unexpected)} not excepted; {len(stale)} stale exceptions")
    return 1 if unexpected or stale else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
