#!/usr/bin/env python3
"""The numerics harness catches bugs: each case plants one plausible bug in a copy of the shaders
(shaders/include/brdf_functions.glsl, colour.glsl or numerics.comp), compiles the harness's shaders from the copy
as the build does, and runs the harness on it, which must fail with the named check. A copy with
nothing planted must pass the same sections, and so must each copy in CONFORMANT, which does what a
conformant device may do in place of the shaders' arithmetic.

  numerics_planted.py NUMERICS_BINARY SHADER_SOURCE_DIR GLSLANG_VALIDATOR
"""
import os
import shutil
import subprocess
import sys
import tempfile

# x / y as a conformant device may compute it: x times 1 / y, the reciprocal one ULP above its
# rounded value. The precision rules allow a division 2.5 ULP (for |y| in [2^-126, 2^126]); this
# is within that (0.5 + 1 for the reciprocal, 0.5 for the product), and lavapipe, which divides
# exactly, never shows what such a device does. The statement is given the macro
# DIVIDE_AS_DEVICE(y), that reciprocal, on the line before it.
def divided_as_device(statement):
    return "\n#define DIVIDE_AS_DEVICE(y) uintBitsToFloat(floatBitsToUint(1.0 / (y)) + 1u)\n    " + statement


# (name, file, text, replacement, harness sections, what the failure must say)
CASES = [
    ("k = r^2 / 2 (the image-based k) for analytic lights", "include/brdf_functions.glsl",
     "    const real k = (roughness + real(1.0)) * (roughness + real(1.0)) / real(8.0);\n"
     "    return real(0.25) /",
     "    const real k = roughness * roughness / real(2.0);\n    return real(0.25) /",
     "shading", "outside the precision bound"),
    ("a Schlick exponent of 4", "include/brdf_functions.glsl",
     "return F0 + (real(1.0) - F0) * (b2 * b2 * base);", "return F0 + (real(1.0) - F0) * (b2 * b2);",
     "shading", "outside the precision bound"),
    ("F0 = 0.05 for dielectrics", "include/brdf_functions.glsl",
     "mix(real3(0.04), base, metal)", "mix(real3(0.05), base, metal)", "shading", "outside the precision bound"),
    ("the diffuse term without (1 - F)", "include/brdf_functions.glsl",
     "const real3 diffuse = (real(1.0) - F) * (real(1.0) - metal) * base / real(kPi);",
     "const real3 diffuse = (real(1.0) - metal) * base / real(kPi);", "shading", "outside the precision bound"),
    ("a constant error of 0.05%", "include/brdf_functions.glsl",
     "    return (diffuse + specular) * NdotL;\n}\n",
     "    return (diffuse + specular) * NdotL * real(1.0005);\n}\n", "shading", "outside the precision bound"),
    ("no guard against a NaN input", "include/brdf_functions.glsl",
     "        return real3(0.0);\n#endif\n    const real3 n = safeNormalize(N",
     "        {}\n#endif\n    const real3 n = safeNormalize(N", "shading",
     "NaN or infinite input"),
    # What the NVIDIA H200's compiler did to fp16's D where it was not `precise`: the two divisions
    # reassociated into a2 / (pi d d), and d d, below fp16's smallest normal, flushed to zero.
    ("D reassociated into a2 / (pi d d), d d flushed", "include/brdf_functions.glsl",
     "    precise real D = (a2 / d) / (real(kPi) * d);",
     "    const real dd = d * d;\n"
     "    const real D = a2 / (real(kPi) * (abs(dd) < real(BRDF_MIN_NORMAL) ? real(0.0) : dd));",
     "fp16", "fp16 values outside the fp16 bound"),
    ("the fp16 path evaluated in fp32 on fp16-rounded inputs", "numerics.comp",
     "const vec3 fp16 = vec3(cookTorrance(f16vec3(s.n.xyz), f16vec3(s.v.xyz), f16vec3(L), f16vec3(base),\n"
     "                                            float16_t(s.params.y), float16_t(s.params.x)));",
     "const vec3 fp16 = cookTorrance(vec3(f16vec3(s.n.xyz)), vec3(f16vec3(s.v.xyz)), vec3(f16vec3(L)),\n"
     "                                        vec3(f16vec3(base)), float(float16_t(s.params.y)), "
     "float(float16_t(s.params.x)));",
     "fp16", "not fp16 values"),
    # What the H200 did to Reinhard's quotient, and what it returned where nothing capped it:
    # 1.00000012 for x from 2e8 up.
    ("Reinhard without its cap, on a device that divides through the reciprocal", "include/colour.glsl",
     "return min(c / (1.0 + c), 1.0);", divided_as_device("return c * DIVIDE_AS_DEVICE(1.0 + c);"), "colour",
     "the colour functions failed"),
    ("a NaN leaking through srgbEncode", "include/colour.glsl",
     "const float c = clamp(finiteOr(linear, 0.0), 0.0, 1.0);", "const float c = linear;", "colour",
     "the colour functions failed"),
]

# Copies with what a conformant device may do in place of the shaders' arithmetic: each must pass.
CONFORMANT = [
    ("Reinhard divided through the reciprocal, one ULP above", "include/colour.glsl",
     "return min(c / (1.0 + c), 1.0);",
     divided_as_device("return min(c * DIVIDE_AS_DEVICE(1.0 + c), 1.0);"), "colour", None),
]


def compile_shader(glslang, src_dir, out_dir):
    # The harness's shader and its two fp16 variants, as shaders/CMakeLists.txt builds them.
    for name, define in (("numerics", None), ("numerics_half", "BRDF_HALF"),
                         ("numerics_half_float_floors", "BRDF_HALF_WITH_FLOAT_FLOORS")):
        out = os.path.join(out_dir, name + ".comp.spv")
        subprocess.run([glslang, "-V", "--target-env", "vulkan1.2", "--quiet", "-o", out]
                       + ([f"-D{define}"] if define else []) + [os.path.join(src_dir, "numerics.comp")],
                       check=True, stdout=subprocess.DEVNULL)


def run_case(binary, glslang, source, name, rel, text, replacement, sections, expect):
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "src")
        shutil.copytree(source, src)
        path = os.path.join(src, rel)
        body = open(path, encoding="utf-8").read()
        if text is not None:
            if body.count(text) != 1:
                print(f"FAIL {name}: the text to replace occurs {body.count(text)} times in {rel}")
                return False
            open(path, "w", encoding="utf-8").write(body.replace(text, replacement))
        spv = os.path.join(tmp, "spv")
        os.mkdir(spv)
        compile_shader(glslang, src, spv)
        r = subprocess.run([binary, "--validation", "strict", "--shader-dir", spv, "--only", sections],
                           capture_output=True, text=True)
        out = r.stdout + r.stderr
        if text is None or expect is None:
            ok = r.returncode == 0
            print(("ok  " if ok else "FAIL") + f" {'nothing planted' if text is None else name}: exit {r.returncode}")
        else:
            ok = r.returncode == 1 and expect in out
            error = next((line for line in out.splitlines() if line.startswith("numerics: error: ")), "")
            print(("ok  " if ok else "FAIL") + f" {name}: exit {r.returncode}"
                  + (f"; {error[len('numerics: error: '):]}" if ok else f", expected 1 and {expect!r}"))
        if not ok:
            print(out[-3000:])
        return ok


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    binary, source, glslang = argv
    caught = sum(run_case(binary, glslang, source, *case) for case in CASES)
    control = run_case(binary, glslang, source, "control", "numerics.comp", None, None, "shading,fp16,colour", None)
    conformant = sum(run_case(binary, glslang, source, *case) for case in CONFORMANT)
    print(f"{caught} of {len(CASES)} planted bugs caught; the copy without one {'passes' if control else 'FAILS'}; "
          f"{conformant} of {len(CONFORMANT)} conformant rewrites pass")
    return 0 if caught == len(CASES) and control and conformant == len(CONFORMANT) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
