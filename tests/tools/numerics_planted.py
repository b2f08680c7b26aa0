#!/usr/bin/env python3
"""The numerics harness catches bugs: each case plants one plausible bug in a copy of the shaders
(shaders/include/brdf_functions.glsl or colour.glsl), compiles the harness's shader from the copy
as the build does, and runs the harness on it, which must fail with the named check. A copy with
nothing planted must pass the same sections.

  numerics_planted.py NUMERICS_BINARY SHADER_SOURCE_DIR GLSLANG_VALIDATOR
"""
import os
import shutil
import subprocess
import sys
import tempfile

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
     "    return (diffuse + specular) * NdotL;\n}\n//< brdf",
     "    return (diffuse + specular) * NdotL * real(1.0005);\n}\n//< brdf", "shading", "outside the precision bound"),
    ("no guard against a NaN input", "include/brdf_functions.glsl",
     "        return real3(0.0);\n    const real3 base", "        {}\n    const real3 base", "shading",
     "NaN or infinite input"),
    ("a NaN leaking through srgbEncode", "include/colour.glsl",
     "const float c = clamp(finiteOr(linear, 0.0), 0.0, 1.0);", "const float c = linear;", "colour",
     "the colour functions failed"),
]


def compile_shader(glslang, src_dir, out_dir):
    out = os.path.join(out_dir, "numerics.comp.spv")
    subprocess.run([glslang, "-V", "--target-env", "vulkan1.2", "--quiet", "-o", out,
                    os.path.join(src_dir, "numerics.comp")], check=True, stdout=subprocess.DEVNULL)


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
        if text is None:
            ok = r.returncode == 0
            print(("ok  " if ok else "FAIL") + f" nothing planted: exit {r.returncode}")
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
    control = run_case(binary, glslang, source, "control", "numerics.comp", None, None, "shading,colour", None)
    print(f"{caught} of {len(CASES)} planted bugs caught; the copy without one {'passes' if control else 'FAILS'}")
    return 0 if caught == len(CASES) and control else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
