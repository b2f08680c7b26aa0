#!/usr/bin/env python3
"""What the numerical guards cost: chapter 10's PBR pass with the shading functions as they are
against the same shaders compiled with BRDF_GUARDS 0 (shaders/include/brdf.glsl: no finiteness
tests, plain normalize), on scenes where no guard changes a pixel, with the timing method of
bench/timing.py (the two builds interleaved, each repeat a fresh process whose warm-up frames are
left out; the median with its 95% interval). The images must agree within the bound stated below,
or the comparison is void and the run fails.

  guard_cost.py BUILD_DIR GLSLANG OUTDIR [--repeats=N (7)] [--frames=N (6)] [--warmup=N (2)]
                [--width=N (640)] [--height=N (360)] [--variants=FILE [--compile-only]]

Writes OUTDIR/guard_cost.csv (one row per scene and build), OUTDIR/guard_cost.json and
OUTDIR/guard_cost.md.

--variants=FILE adds builds that say where the cost lies, interleaved with the two above: a JSON
list of {"name": ..., "why": ..., "patches": [[FILE, OLD, NEW], ...], "files": {FILE: PATH}},
each the guarded sources (FILE relative to shaders/) with OLD replaced by NEW (OLD must occur
exactly once) and FILE replaced by PATH (relative to the repository), compiled like the rest.
Their rows and ratios to the unguarded build are reported beside the two; the verdict is on the
guarded build alone. bench/guard_attribution.json holds the set: one guard at a time compiled
out. --compile-only makes the variants' shaders and stops (CTest's guard_attribution_applies:
the patches still match the sources).

The bound on the images: the two builds differ only where a guard rescales a vector before it is
normalized (an exact power of two, then inversesqrt's 2 ULP) or normalizes V + L without
rescaling, so each cosine may move by a few ULP of float, and a pixel of the 8-bit image by at
most one step where it lies next to a rounding boundary: at most one code value in any channel.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import timing  # noqa: E402

SCENES = [("eight_points", "effects/eight_points.json"), ("default", "default.json")]
# The fragment shaders the PBR pass compiles from: every variant the build makes of pbr.frag.
VARIANTS = {"": [], "_half": ["PBR_HALF"], "_precise": ["PBR_PRECISE"], "_sample": ["PBR_SAMPLE_INPUTS"],
            "_half_precise": ["PBR_HALF", "PBR_PRECISE"], "_half_sample": ["PBR_HALF", "PBR_SAMPLE_INPUTS"],
            "_precise_sample": ["PBR_PRECISE", "PBR_SAMPLE_INPUTS"],
            "_half_precise_sample": ["PBR_HALF", "PBR_PRECISE", "PBR_SAMPLE_INPUTS"]}
MAX_CODE_STEP = 1  # the bound above, in 8-bit code values
MAX_RATIO = 1.05   # the guarded pass at most 5% slower (design.md)


ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def compiled_shaders(build, glslang, out, src, defines):
    """A copy of the build's shaders in OUT with pbr.vert and pbr.frag's variants compiled from SRC
    (a shaders/ directory) with DEFINES."""
    shutil.copytree(os.path.join(build, "shaders"), out)
    builds = [(f"pbr{suffix}.frag.spv", "pbr.frag", macros) for suffix, macros in VARIANTS.items()]
    for target, source, macros in builds + [("pbr.vert.spv", "pbr.vert", [])]:
        target = os.path.join(out, target)
        if not os.path.exists(target):
            continue
        subprocess.run([glslang, "-V", "--target-env", "vulkan1.2", "--quiet"] + [f"-D{d}" for d in defines]
                       + [f"-D{m}" for m in macros] + ["-o", target, os.path.join(src, source)],
                       check=True, stdout=subprocess.DEVNULL)
    return out


def unguarded_shaders(build, glslang, tmp):
    """A copy of the build's shaders with pbr.vert and pbr.frag's variants compiled with BRDF_GUARDS 0."""
    return compiled_shaders(build, glslang, os.path.join(tmp, "shaders"), os.path.join(ROOT, "shaders"),
                            ["BRDF_GUARDS=0"])


def variant_shaders(build, glslang, tmp, variant):
    """A copy of the build's shaders compiled from the sources with a variant's patches and files."""
    name = variant["name"]
    src = os.path.join(tmp, "src-" + name.replace(" ", "_"), "shaders")
    shutil.copytree(os.path.join(ROOT, "shaders"), src)
    for file, path in variant.get("files", {}).items():
        shutil.copyfile(os.path.join(ROOT, path), os.path.join(src, file))
    for file, old, new in variant.get("patches", []):
        text = open(os.path.join(src, file)).read()
        if text.count(old) != 1:
            sys.exit(f"guard_cost.py: variant '{name}': {file} holds {text.count(old)} copies of {old!r}, not one")
        open(os.path.join(src, file), "w").write(text.replace(old, new))
    return compiled_shaders(build, glslang, os.path.join(tmp, "shaders-" + name.replace(" ", "_")), src, [])


def largest_code_step(imgcheck, a, b):
    """The largest difference of two 8-bit images in any channel: the smallest TOL for which
    imgcheck finds no pixel differing by more than it (imgcheck compare A B TOL 0)."""
    for tol in range(256):
        if subprocess.run([imgcheck, "compare", a, b, str(tol), "0"], capture_output=True).returncode == 0:
            return tol
    return 256


def main(argv):
    variants_file = next((a.split("=", 1)[1] for a in argv if a.startswith("--variants=")), None)
    compile_only = "--compile-only" in argv
    argv = [a for a in argv if not a.startswith("--variants=") and a != "--compile-only"]
    (build, glslang, out), o = timing.command_line(argv, __doc__, 3, repeats=7, frames=6, warmup=2, width=640,
                                                   height=360)
    variants = json.load(open(variants_file)) if variants_file else []
    timing.steady_lavapipe()
    os.makedirs(os.path.join(out, "json"), exist_ok=True)
    exe = os.path.join(build, "bin", "10_pbr")
    imgcheck = timing.build_tool(build, "imgcheck")
    assets = os.path.join(build, "assets", "scenes")
    tmp = tempfile.mkdtemp()
    dirs = {"guarded": os.path.join(build, "shaders"), "unguarded": unguarded_shaders(build, glslang, tmp)}
    for v in variants:
        dirs[v["name"]] = variant_shaders(build, glslang, tmp, v)
    if compile_only:
        shutil.rmtree(tmp)
        print(f"{len(variants)} variant(s) compiled: " + ", ".join(v["name"] for v in variants))
        return 0
    settings = [(scene, b) for scene, _ in SCENES for b in dirs]
    device, failures = {}, []

    def measure(s, r):
        scene, b = s
        js = os.path.join(out, "json", f"{scene}-{b}-{r}.json")
        png = os.path.join(tmp, f"{scene}-{b}.png")
        cmd = [exe, "--validation", "strict", "--headless", "--size", f"{o['width']}x{o['height']}", "--frames",
               str(o["frames"] + o["warmup"]), "--warmup", str(o["warmup"]), "--dt", "0.01",
               "--scene", os.path.join(assets, dict(SCENES)[scene]), "--shader-dir", dirs[b],
               "--timings", js, "--output", png]
        j = timing.timed_run(cmd, js, f"{scene} {b}", failures, device)
        return j["gpu_ms"]["pbr pass"]["median"] if j else None

    values = timing.interleave(settings, o["repeats"], measure,
                               lambda r: print(f"round {r + 1} of {o['repeats']} done", flush=True))
    rows, report = [], {"device": device.get("device"), "driver": device.get("driver"), "scenes": []}
    ok = not failures
    for scene, _ in SCENES:
        g = timing.Summary(values[settings.index((scene, "guarded"))])
        u = timing.Summary(values[settings.index((scene, "unguarded"))])
        step = largest_code_step(imgcheck, os.path.join(tmp, f"{scene}-guarded.png"),
                                 os.path.join(tmp, f"{scene}-unguarded.png"))
        ratio = g.median / u.median
        within = ratio <= MAX_RATIO
        ok = ok and step <= MAX_CODE_STEP and within
        others = {v["name"]: timing.Summary(values[settings.index((scene, v["name"]))]) for v in variants}
        guarded_png = os.path.join(tmp, f"{scene}-guarded.png")
        variant_rows = [dict(name=v["name"], why=v["why"], median=t.median, lo=t.lo, hi=t.hi, ratio=t.median / u.median,
                             largest_code_step=largest_code_step(imgcheck, guarded_png,
                                                                 os.path.join(tmp, f"{scene}-{v['name']}.png")))
                        for v in variants for t in [others[v["name"]]]]
        for name, t in [("guarded", g), ("unguarded", u)] + list(others.items()):
            rows.append(dict(scene=scene, build=name, device=device.get("device"), driver=device.get("driver"),
                             size=f"{o['width']}x{o['height']}", pbr_median_ms=f"{t.median:.4f}",
                             pbr_lo_ms=f"{t.lo:.4f}", pbr_hi_ms=f"{t.hi:.4f}", repeats=t.n))
        report["scenes"].append(dict(scene=scene, ratio=ratio, separated=g.separated_from(u), largest_code_step=step,
                                     guarded=dict(median=g.median, lo=g.lo, hi=g.hi),
                                     unguarded=dict(median=u.median, lo=u.lo, hi=u.hi), variants=variant_rows))
        for v in variant_rows:
            print(f"  {scene}, {v['name']}: {v['median']:.3f} [{v['lo']:.3f}, {v['hi']:.3f}] ms, {v['ratio']:.3f}x "
                  f"the unguarded; {v['largest_code_step']} code value(s) from the guarded image")
        print(f"{scene}: guarded {g.text(3)} ms, unguarded {u.text(3)} ms: {ratio:.3f}x; images differ by at most "
              f"{step} code value(s)")
    timing.write_results(out, "guard_cost", rows, report)
    with open(os.path.join(out, "guard_cost.md"), "w") as f:
        f.write(f"Guard cost on {device.get('device')} ({device.get('driver')}), {o['width']}x{o['height']}, "
                f"{o['repeats']} interleaved repeats\n\n| scene | guarded (ms) | unguarded (ms) | ratio | "
                "largest 8-bit difference |\n| --- | --- | --- | --- | --- |\n")
        for s in report["scenes"]:
            f.write(f"| {s['scene']} | {s['guarded']['median']:.3f} [{s['guarded']['lo']:.3f}, "
                    f"{s['guarded']['hi']:.3f}] | {s['unguarded']['median']:.3f} [{s['unguarded']['lo']:.3f}, "
                    f"{s['unguarded']['hi']:.3f}] | {s['ratio']:.3f} | {s['largest_code_step']} |\n")
        if variants:
            f.write("\nWhere the cost lies: each variant against the unguarded build\n\n| scene | variant | what it "
                    "leaves out | median (ms) | ratio | 8-bit difference from the guarded image |\n"
                    "| --- | --- | --- | --- | --- | --- |\n")
            for s in report["scenes"]:
                for v in s["variants"]:
                    f.write(f"| {s['scene']} | {v['name']} | {v['why']} | {v['median']:.3f} [{v['lo']:.3f}, "
                            f"{v['hi']:.3f}] | {v['ratio']:.3f} | {v['largest_code_step']} |\n")
    shutil.rmtree(tmp)
    for fl in failures:
        print("FAILED:", fl)
    print("guard cost " + ("within" if ok else "NOT within") + f" {MAX_RATIO}x and images within "
          f"{MAX_CODE_STEP} code value")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
