#!/usr/bin/env bash
# The test command: installs what is missing, builds with warnings as errors, and runs every test
# (headless ones on lavapipe, windowed ones on an Xvfb server that CTest starts and stops itself).
#   scripts/test.sh [ctest arguments...]     e.g. scripts/test.sh -L 02_device (then the asan stage is skipped)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" ci
cd "$root"
ctest --preset ci "$@"
# The full run (no arguments) also builds the asan preset and runs the unit tests and a few
# headless chapters under AddressSanitizer (stack-use-after-return on) and UBSan.
# Then every libFuzzer target runs for 20 seconds, one per core at a time (scripts/fuzz.sh).
if [ $# -eq 0 ]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan
  ctest --preset asan-smoke
  "$root/scripts/fuzz.sh" 20
fi
