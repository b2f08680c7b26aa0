#!/usr/bin/env bash
# make_bad_shaders.sh GLSLANG SHADER_BUILD_DIR DIR: for chapter 06's --shader-dir, one folder per way
# a well-formed-looking SPIR-V file can still be wrong. Each folder holds triangle.vert.spv and
# triangle.frag.spv; one of them is bad.
set -euo pipefail
glslang=$1 spv=$2 dir=$3
cases="wrong-stage not-main id-bound random-operands vertex-interface fragment-interface"
for c in $cases; do rm -rf "$dir/$c"; mkdir -p "$dir/$c"; cp "$spv/triangle.vert.spv" "$spv/triangle.frag.spv" "$dir/$c/"; done
cp "$spv/triangle.frag.spv" "$dir/wrong-stage/triangle.vert.spv"             # a fragment shader as the vertex shader
cp "$spv/mesh.vert.spv" "$dir/vertex-interface/triangle.vert.spv"           # reads locations 0-3: no vertex input feeds them
python3 - "$dir" <<'PY'
import random, struct, sys
d = sys.argv[1]
def patch(case, f):
    path = f"{d}/{case}/triangle.vert.spv"
    data = bytearray(open(path, "rb").read())
    f(data)
    open(path, "wb").write(data)
def not_main(b): b[:] = b.replace(b"main\0", b"mian\0")                     # the entry point renamed
def id_bound(b): b[12:16] = struct.pack("<I", 0xFFFFFFFF)                   # header word 3: the id bound
def random_operands(b):                                                     # keep every length, scramble operands
    rng = random.Random(7)
    words = list(struct.unpack(f"<{len(b) // 4}I", bytes(b)))
    i, n = 5, 0
    while i < len(words):
        count = words[i] >> 16
        if n > 8 and count > 1:
            for k in range(1, count): words[i + k] = rng.getrandbits(32)
        i, n = i + count, n + 1
    b[:] = struct.pack(f"<{len(words)}I", *words)
patch("not-main", not_main)
patch("id-bound", id_bound)
patch("random-operands", random_operands)
PY
cat >"$dir/fragment-interface/two.frag" <<'GLSL'
#version 450
layout(location = 0) in vec3 colour;
layout(location = 0) out vec4 first;
layout(location = 1) out vec4 second; // the render pass has one colour attachment
void main() { first = vec4(colour, 1.0); second = first; }
GLSL
"$glslang" -V --quiet -o "$dir/fragment-interface/triangle.frag.spv" "$dir/fragment-interface/two.frag"
