#!/usr/bin/env python3
"""The accuracy benchmark's check can fail: each case plants one fault in a copy of the build (a
chapter replaced by a script that breaks one run, or changes what one setting renders) and expects
`accuracy_cost.py --check` to exit 1 naming it; the unbroken copy must pass.

  accuracy_check_fails.py BUILD_DIR
"""
import os
import shutil
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
bench = os.path.join(here, "..", "..", "bench", "accuracy_cost.py")
build = os.path.abspath(sys.argv[1])

WRAPPER = """#!/usr/bin/env bash
# A planted fault: when the arguments contain MATCH, ACTION (fail, or replace the match by TEXT).
args="$*"
if [[ "$args" == *"{match}"* ]]; then
  {action}
fi
exec "{real}" "$@"
"""


def fake_build(tmp, program=None, match=None, action=None):
    """A copy of the build of links, with `program` (bin/NAME, or tests/NAME for a test tool)
    replaced by the planted fault."""
    root = os.path.join(tmp, "build")
    for folder in ("bin", "tests"):
        os.makedirs(os.path.join(root, folder))
        for name in os.listdir(os.path.join(build, folder)):
            os.symlink(os.path.join(build, folder, name), os.path.join(root, folder, name))
    for name in ("assets", "shaders"):
        if os.path.exists(os.path.join(build, name)):
            os.symlink(os.path.join(build, name), os.path.join(root, name))
    if program:
        folder, name = program.split("/") if "/" in program else ("bin", program)
        path = os.path.join(root, folder, name)
        os.remove(path)
        with open(path, "w") as f:
            f.write(WRAPPER.format(match=match, action=action, real=os.path.join(build, folder, name)))
        os.chmod(path, 0o755)
    return root


def run(root, knob):
    out = os.path.join(os.path.dirname(root), "out")
    done = subprocess.run([sys.executable, bench, root, out, "--quick", "--check", "--repeats=1", f"--only={knob}"],
                          capture_output=True, text=True)
    return done.returncode, done.stdout + done.stderr


def replace(old, new):
    # Rebuilds the argument list with `old` replaced (word splitting is what the case wants).
    return f'set -- ${{args/"{old}"/"{new}"}}'


cases = [
    # (what, knob, chapter, match, action, expected rc, text the output must hold)
    ("unbroken", "texture_filtering", None, None, None, 0, "1 knobs, 7 rows"),
    ("a chapter run fails", "texture_filtering", "08_textures", "--anisotropy 4", "echo 'planted' >&2; exit 1", 1,
     "FAILED: texture filtering: mips, aniso 4:"),
    ("a run fails, so a row is missing", "texture_filtering", "08_textures", "--anisotropy 4", "exit 1", 1,
     "texture filtering: 6 rows of 7 settings"),
    ("the reference fails", "texture_filtering", "08_textures", "--size 384x288", "exit 1", 1,
     "FAILED: texture filtering: the reference failed"),
    ("error rises with accuracy", "texture_filtering", "08_textures", "--anisotropy 8",
     replace("--anisotropy 8", "--anisotropy 1 --filter nearest --no-mipmaps"), 1,
     "mips, aniso 8 (error"),
    ("the HDR target breaks its bound", "hdr_target", "10_pbr", "--hdr-format rgba16f",
     replace("--hdr-format rgba16f", "--hdr-format rgba16f --max-lights 3"), 1,
     "hdr target: rgba16f: rel_err_max"),
    ("the ground truth fails", "prefilter_samples", "tests/ibl_reference", "96x72", "echo 'planted' >&2; exit 1", 1,
     "FAILED: prefilter samples: the reference failed: ibl_reference: planted"),
    ("the ground truth is too noisy to rank the settings", "prefilter_samples", "tests/ibl_reference", "96x72 64",
     replace("96x72 64", "96x72 2"), 1, "prefilter samples: the ground truth's own error"),
]
bad = 0
for what, knob, chapter, match, action, rc, text in cases:
    tmp = tempfile.mkdtemp()
    try:
        got, output = run(fake_build(tmp, chapter, match, action), knob)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    ok = got == rc and text in output
    print(f"{'ok' if ok else 'FAILED'}: {what}: exit {got} (expected {rc})")
    if not ok:
        print("  expected output to hold:", text)
        print("  " + output.strip().replace("\n", "\n  "))
        bad += 1
print(f"{len(cases) - bad} of {len(cases)} cases as expected")
sys.exit(1 if bad else 0)
