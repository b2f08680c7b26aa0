#!/usr/bin/env python3
"""Every test's PASS_REGULAR_EXPRESSION is one pattern. CTest reads the property as a list and
passes a test when ANY of its patterns matches (and then ignores the exit code), and CMake splits a
quoted "a; b" into the list [a, b]: a pattern written "3 of 3 caught; the copy passes" passes on
"1 of 3 caught; the copy passes". This lists every test whose property holds more than one pattern.

  pass_patterns.py CTEST BUILD_DIR     (the tests of a configured build)
  pass_patterns.py --json FILE         (the output of ctest --show-only=json-v1, saved)
"""
import json
import subprocess
import sys


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    if argv[0] == "--json":
        text = open(argv[1], encoding="utf-8").read()
    else:
        text = subprocess.run([argv[0], "--test-dir", argv[1], "--show-only=json-v1"], check=True,
                              capture_output=True, text=True).stdout
    tests = json.loads(text)["tests"]
    bad = 0
    for t in tests:
        for p in t.get("properties", []):
            if p["name"] == "PASS_REGULAR_EXPRESSION" and len(p["value"]) > 1:
                bad += 1
                parts = " | ".join(repr(v) for v in p["value"])
                print(f"FAIL {t['name']}: PASS_REGULAR_EXPRESSION is {len(p['value'])} patterns, any of which "
                      f"passes the test: {parts} (a ';' in the quoted pattern splits it; write '.' instead)")
    print(f"{len(tests)} tests, {bad} with more than one pass pattern")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
