#!/usr/bin/env python3
"""The classes of bad input and fault closed for good, with the tests that hold each, as the table
that docs/reliability.md includes: written from the test list, so it names only tests that exist.

A test holds a class when it carries the CTest label "class:NAME" (vkt_class in tests/CMakeLists.txt;
hostile.py's Case(..., cls=NAME) for the hostile cases) or, for the unit tests (whose names
GoogleTest gives at test time), when its suite is listed in SUITES below.

  reliability_classes.py BUILD_DIR --write FILE    write the table (docs/data/reliability_classes.md)
  reliability_classes.py BUILD_DIR --check FILE    exit 1 when FILE differs from the table the tests give
"""
import json
import os
import subprocess
import sys

# Each class, in the page's order, with what holds for every member of it.
CLASSES = [
    ("escaped names", "every name a message takes from a file, a flag or the environment goes through one "
                      "escaping function: one line, no terminal escapes"),
    ("outputs and inputs", "every output is checked against every input and every other output, links resolved"),
    ("outputs all or nothing", "every file a run writes is written with the others or not at all, and whole"),
    ("signals and pipes", "every loop that can run long looks for a stop (loading, warnings, precompute, pipeline "
                          "creation, frames); warnings go to stderr, capped; a closed pipe ends the run cleanly"),
    ("material values", "every material value is range-checked, whatever its source, and named when wrong"),
    ("truncated and corrupt images", "an image file shorter than its header says, or with tables its format does not "
                                     "allow, is refused before the decoder reads it"),
    ("readers at their limits", "every reader with a line or size limit is tested at the limit and one past it"),
]
# GoogleTest suites and the class each holds.
SUITES = {"Printable": "escaped names", "MaterialValues": "material values", "ImageFiles": "truncated and corrupt images",
          "Limits": "readers at their limits"}


def tests_by_class(build):
    # The CTest of the build that lists its tests (VKT_CTEST, as the test sets it), else the first on PATH.
    shown = subprocess.run([os.environ.get("VKT_CTEST", "ctest"), "--test-dir", build, "--show-only=json-v1"],
                           capture_output=True, text=True, check=True).stdout
    found = {name: [] for name, _ in CLASSES}
    suites = {name: set() for name, _ in CLASSES}
    for test in json.loads(shown)["tests"]:
        labels = [l for p in test.get("properties", []) if p["name"] == "LABELS" for l in p["value"]]
        for label in labels:
            if label.startswith("class:"):
                if label[6:] not in found:
                    raise SystemExit("reliability_classes.py: %s has the label %r, a class not in CLASSES"
                                     % (test["name"], label))
                found[label[6:]].append(test["name"])
        suite = test["name"].split(".")[0]
        if "." in test["name"] and suite in SUITES:
            suites[SUITES[suite]].add(suite)
    return found, suites


def table(build):
    found, suites = tests_by_class(build)
    missing = sorted(set(SUITES) - set().union(*suites.values()))
    if missing:  # GoogleTest names them only once unit_tests is built: a stale build would drop them
        raise SystemExit("reliability_classes.py: no unit test of %s in %s: build unit_tests first"
                         % (", ".join(missing), build))
    lines = ["| class | what holds | tests (`ctest -R NAME`) |", "| --- | --- | --- |"]
    for name, promise in CLASSES:
        names = ["`%s`" % n for n in sorted(found[name])] + ["`%s.*` (unit)" % s for s in sorted(suites[name])]
        if not names:
            raise SystemExit("reliability_classes.py: no test holds the class %r" % name)
        lines.append("| %s | %s | %s |" % (name, promise, ", ".join(names)))
    return "\n".join(lines) + "\n"


def main():
    if len(sys.argv) != 4 or sys.argv[2] not in ("--write", "--check"):
        print(__doc__)
        return 2
    build, mode, path = sys.argv[1:]
    text = table(build)
    if mode == "--write":
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
        return 0
    current = open(path).read() if os.path.exists(path) else ""
    if current != text:
        print("%s differs from the classes the tests hold: run tests/tools/reliability_classes.py %s --write %s"
              % (path, build, path))
        return 1
    print("reliability classes fresh: %d classes" % len(CLASSES))
    return 0


if __name__ == "__main__":
    sys.exit(main())
