#!/usr/bin/env bash
# The test command: installs what is missing, builds with warnings as errors, and runs every test
# (headless ones on lavapipe, windowed ones on an Xvfb server that CTest starts and stops itself).
#   scripts/test.sh [ctest arguments...]     e.g. scripts/test.sh -L 02_device
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" ci
cd "$root"
ctest --preset ci "$@"
