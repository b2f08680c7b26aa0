#!/usr/bin/env bash
# outputs.sh PROGRAM ENOSPC_LIBRARY DIR: a rendering chapter's outputs are all or nothing, and
# never replace what is not a regular file.
set -uo pipefail
prog=$1 enospc=$2 dir=$3
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir" || exit 1
fail() { echo "FAIL: $*"; cat err.log 2>/dev/null; exit 1; }
run() { "$prog" --headless --validation strict --size 32x24 "$@" >out.log 2>err.log; }
leftovers() { ls -A | grep -v '^\(out\|err\)\.log$' | grep -v "^keep" ; }

# A full disk: every write fails with ENOSPC. Exit 1, the real reason named, nothing left behind.
LD_PRELOAD=$enospc VKT_FULL_DISK_PATH="$dir" run --output frame.png; rc=$?
[ $rc -eq 1 ] || fail "full disk: exit $rc, expected 1"
grep -q "cannot write .*frame.png: No space left on device" err.log || fail "full disk: the reason is not named"
[ -z "$(leftovers)" ] || fail "full disk left files: $(leftovers)"
LD_PRELOAD=$enospc VKT_FULL_DISK_PATH="$dir" run --timings t.json; rc=$?
[ $rc -eq 1 ] && [ -z "$(leftovers)" ] || fail "full disk, --timings: exit $rc, left: $(leftovers)"

# All or nothing: when the second output cannot be written, the first is not left either.
run --output frame.png --timings no-such-folder/t.json; rc=$?
[ $rc -eq 1 ] || fail "second output unwritable: exit $rc, expected 1"
grep -q "no-such-folder/t.json: No such file or directory" err.log || fail "the failing output's reason is not named"
[ -z "$(leftovers)" ] || fail "a failed run left: $(leftovers)"

# Targets that are not regular files are refused, and stay what they were.
mkfifo keep.fifo.pfm
run --output-float keep.fifo.pfm; rc=$?
[ $rc -eq 1 ] && grep -q "refusing to write keep.fifo.pfm: it is a FIFO" err.log || fail "FIFO target: exit $rc"
[ -p keep.fifo.pfm ] || fail "the FIFO was replaced"
echo original >keep.target; ln -s keep.target keep.link.png
run --output keep.link.png; rc=$?
[ $rc -eq 1 ] && grep -q "refusing to write keep.link.png: it is a symbolic link" err.log || fail "symlink target: exit $rc"
[ -L keep.link.png ] && [ "$(cat keep.target)" = original ] || fail "the link or its target changed"
mkdir keep.dir.png
run --output keep.dir.png; rc=$?
[ $rc -eq 1 ] && grep -q "it is a folder" err.log || fail "folder target: exit $rc"
rm -f keep.fifo.pfm

# And a good run writes exactly what was asked for, with the permissions of a new file.
run --output frame.png --output-float frame.pfm --timings t.json || fail "a good run failed"
[ -s frame.png ] && [ -s frame.pfm ] && [ -s t.json ] || fail "a good run did not write all outputs"
expected=$(printf '%o' $(( 0666 & ~0$(umask) )))
[ "$(stat -c %a frame.png)" = "$expected" ] || fail "permissions $(stat -c %a frame.png), expected $expected"
echo "outputs ok"
