#!/usr/bin/env python3
"""What accuracy costs in time, for the knobs of chapters 06-11.

For each knob and setting: the chapter renders a fixed scene with a fixed --dt; GPU time comes from
its --timings (median, p5 and p95 of the frames), the error from comparing its linear --output-float
with a high-accuracy reference of the same scene: the same chapter at 4x the resolution with the
most accurate setting, box-filtered down. Errors are RMSE and PSNR in linear colour, SSIM on
luminance, and the RMSE where the knob acts (edge pixels for MSAA, the far floor for texture
filtering). Chapter 10's knobs: MSAA and sample shading on the PBR scene, the HDR target's format,
the BRDF's variants, the shading precision (fp16 or fp32), `precise`, the number of lights, the
sample counts of the environment light's precomputation, whose cost is paid once at load (the
GPU time of that pass, not per frame), and the tone map's two fits of ACES and the ACES
transforms in float, against those transforms in double. Chapter 11's: the particle integrator and its substeps, against the closed form of a
projectile with drag. Depth precision comes from bench/depth_sweep. Writes a CSV per knob, a
Markdown report and a plot per knob with the Pareto front marked.

  accuracy_cost.py BUILD_DIR OUTDIR [--quick] [--check] [--only=KNOB,KNOB...]

--quick: small images and few frames (the CI run). --check: exit 1 unless the error does not rise
as accuracy rises, within a stated tolerance, for every knob.
"""
import csv
import json
import os
import platform
import subprocess
import sys
import tempfile
from datetime import date

import numpy as np

QUICK = "--quick" in sys.argv
CHECK = "--check" in sys.argv
ONLY = [a[len("--only="):].replace("_", " ") for a in sys.argv[1:] if a.startswith("--only=")]
args = [a for a in sys.argv[1:] if not a.startswith("--")]


def want(name):
    """--only=NAME[,...]: measure these knobs alone (names with _ for spaces)."""
    return not ONLY or any(name in o.split(",") for o in ONLY)
if len(args) != 2:
    sys.exit(__doc__)
BUILD, OUT = args
os.makedirs(OUT, exist_ok=True)
W, H = (96, 72) if QUICK else (320, 240)
FRAMES = 12 if QUICK else 60
SCALE = 4  # the reference's resolution factor
TOLERANCE = 0.05  # a more accurate setting may be at most 5% worse (noise of 8-bit outputs)
tmp = tempfile.mkdtemp()


last_stdout = ""


def run_timed(chapter, args, js):
    """Runs a chapter headless without validation with `args` and --timings js, keeping its stdout;
    returns (its timings, None), setting the device and driver they name, or (None, its error)."""
    global last_stdout, device, driver
    done = subprocess.run([os.path.join(BUILD, "bin", chapter), "--headless", "--validation", "off", "--timings", js]
                          + args, capture_output=True, text=True)
    last_stdout = done.stdout
    if done.returncode != 0:
        return None, done.stderr.strip().splitlines()[-1] if done.stderr.strip() else f"exit {done.returncode}"
    timings = json.load(open(js))
    device, driver = timings["device"], timings["driver"]
    return timings, None


def run(chapter, size, extra, name):
    """Renders FRAMES frames headless; returns (linear RGB image, timings dict), or (None, the error)."""
    pfm, js = os.path.join(tmp, name + ".pfm"), os.path.join(tmp, name + ".json")
    t, error = run_timed(chapter, ["--size", f"{size[0]}x{size[1]}", "--frames", str(FRAMES), "--dt", "0",
                                   "--output-float", pfm] + extra, js)
    return (None, error) if t is None else (read_pfm(pfm), t)


def read_pfm(path):
    with open(path, "rb") as f:
        assert f.readline().strip() == b"PF"
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4").reshape(h, w, 3)
    return data[::-1].astype(np.float64)  # PFM stores the bottom row first


def downsample(img, k):
    h, w, c = img.shape
    return img.reshape(h // k, k, w // k, k, c).mean(axis=(1, 3))


def luminance(img):
    return img @ np.array([0.2126, 0.7152, 0.0722])


def errors(img, ref, region):
    d = img - ref
    rmse = float(np.sqrt(np.mean(d * d)))
    psnr = float("inf") if rmse == 0 else float(20 * np.log10(1.0 / rmse))
    try:
        from skimage.metrics import structural_similarity
        ssim = float(structural_similarity(luminance(ref), luminance(img), data_range=1.0, win_size=7))
    except ImportError:  # python3-skimage missing (a GPU machine, say): SSIM is left out
        ssim = float("nan")
    local = float(np.sqrt(np.mean(d[region] ** 2))) if region.any() else 0.0
    return rmse, psnr, ssim, local


def gpu(timings):
    passes = timings["gpu_ms"]
    p = passes[next(iter(passes))]
    return p["median"], p.get("p5", p["median"]), p["p95"], timings["cpu_frame_ms"]["median"], timings["device"], timings["driver"]


rows = {}
device = driver = "?"


def pass_ms(which):
    """The GPU time of one environment pass that chapter 10 printed ("GPU ms: irradiance X (N
    samples), BRDF table X (N), prefiltered X (N)"): `which` is irradiance, BRDF table or prefiltered."""
    for line in last_stdout.splitlines():
        if "GPU ms:" in line:
            return float(line.split(which + " ")[1].split(" ")[0])
    return float("nan")


def knob(name, chapter, settings, reference_extra, region_of, note, scale=SCALE, cost=None, group_by_setting=False,
         clamp=None):
    """settings: [(label, extra args, accuracy rank)]; rank orders the settings by accuracy.
    scale: the reference's resolution factor (1 for knobs that do not sample the pixel: there the
    reference is the most accurate setting at the same size). cost: a function giving the cost in
    ms from the run instead of its GPU time per frame. group_by_setting: no accuracy order between
    the settings (each its own group for the monotonicity check). clamp: radiance above this counts
    as this in the error (the reference is averaged first), for knobs measured where sub-pixel
    highlights would otherwise decide the error alone."""
    global device, driver
    if not want(name):
        return
    ref_hi, ref_t = run(chapter, (W * scale, H * scale), reference_extra, name + "_ref")
    if ref_hi is None:
        print(f"{name}: reference failed: {ref_t}")
        return
    ref = downsample(ref_hi, scale)
    region = region_of(ref_hi, ref)
    if clamp is not None:
        ref = np.minimum(ref, clamp)
    out = []
    for label, extra, rank in settings:
        img, t = run(chapter, (W, H), extra, f"{name}_{label}")
        if img is None:
            print(f"{name} {label}: not run here ({t})")
            continue
        rmse, psnr, ssim, local = errors(img if clamp is None else np.minimum(img, clamp), ref, region)
        med, p5, p95, cpu, device, driver = gpu(t)
        if cost:
            med = p5 = p95 = cost()
        out.append(dict(knob=name, setting=label, rank=rank, group=label if group_by_setting else "", gpu_ms_median=med,
                        gpu_ms_p5=p5, gpu_ms_p95=p95,
                        cpu_frame_ms=cpu, rmse=rmse, psnr=psnr, ssim=ssim, region_rmse=local))
    rows[name] = (out, note)


def edges(ref_hi, ref):
    # Pixels whose SCALE x SCALE block in the reference is not uniform: where coverage is partial.
    h, w, _ = ref.shape
    blocks = ref_hi.reshape(h, SCALE, w, SCALE, 3)
    return (blocks.max(axis=(1, 3)) - blocks.min(axis=(1, 3))).max(axis=2) > 1e-3


def far_floor(ref_hi, ref):
    # The grazing floor's far part: the rows just below the horizon, where texels are minified most.
    h = ref.shape[0]
    mask = np.zeros(ref.shape[:2], dtype=bool)
    mask[int(h * 0.30):int(h * 0.55), :] = True
    return mask


msaa = [("1x", ["--msaa", "1"], 0), ("4x", ["--msaa", "4"], 1), ("8x", ["--msaa", "8"], 2)]
knob("msaa", "06_pipeline", msaa, ["--msaa", "4"], edges, "chapter 06's triangle; region: edge pixels")

aniso = [("nearest, no mips", ["--filter", "nearest", "--no-mipmaps", "--anisotropy", "1"], 0),
         ("linear, no mips", ["--no-mipmaps", "--anisotropy", "1"], 1),
         ("mips, aniso 1", ["--anisotropy", "1"], 2)]
aniso += [(f"mips, aniso {a}", ["--anisotropy", str(a)], 2 + i) for i, a in enumerate([2, 4, 8, 16], start=1)]
knob("texture filtering", "08_textures", aniso, ["--anisotropy", "16"], far_floor,
     "chapter 08's grazing floor; region: the far floor")

# Chapter 10. The region: lit pixels away from edges (the reference at 4x the resolution agrees
# with a single sample there only to the shading's variation across a pixel).
SCENES = os.path.join(BUILD, "assets", "scenes")


def lit_interior(ref_hi, ref):
    return (ref.max(axis=2) > 1e-4) & ~edges(ref_hi, ref) if ref_hi.shape != ref.shape else (ref.max(axis=2) > 1e-4)


def silhouettes(ref_hi, ref):
    # Pixels whose block in the reference holds both background (exactly 0: the default scene's
    # clear colour) and surface: where coverage is partial. Shading that varies inside a pixel (a
    # highlight) is not an edge: MSAA shades once per pixel and cannot change it.
    h, w, _ = ref.shape
    blocks = ref_hi.reshape(h, SCALE, w, SCALE, 3).max(axis=4)
    return (blocks.min(axis=(1, 3)) == 0) & (blocks.max(axis=(1, 3)) > 0)


pbr_msaa = [("1x", ["--msaa", "1"], 0), ("4x", ["--msaa", "4"], 1), ("8x", ["--msaa", "8"], 2)]
knob("pbr msaa", "10_pbr", pbr_msaa, ["--msaa", "4", "--hdr-format", "rgba32f"], silhouettes,
     "chapter 10's default scene; region: the silhouettes against the background")
knob("pbr sample shading", "10_pbr",
     [("4x MSAA", ["--msaa", "4"], 0), ("4x MSAA, sample shading", ["--msaa", "4", "--sample-shading"], 1),
      ("4x MSAA, sample inputs", ["--msaa", "4", "--sample-inputs"], 2)],
     ["--msaa", "4", "--sample-shading", "--hdr-format", "rgba32f"],
     lambda hi, ref: edges(hi, ref) & ~silhouettes(hi, ref),
     "chapter 10's default scene; region: inside surfaces where the shading varies within a pixel (highlights), "
     "the silhouettes left out; radiance clamped at 10 in both images (the roughness-floor spheres' highlights are "
     "smaller than a sample's spacing: one sample that hits one outweighs the rest of the frame, in either image)",
     clamp=10.0)
knob("hdr target", "10_pbr", [("rgba16f", ["--hdr-format", "rgba16f"], 0), ("rgba32f", ["--hdr-format", "rgba32f"], 1)],
     ["--hdr-format", "rgba32f"], lit_interior,
     "chapter 10's default scene, the float read-back of the HDR target; reference: RGBA32F at the same size; "
     "region: lit pixels", scale=1)
# The BRDF's model variants, against the most physical one (height-correlated Smith GGX with the
# Fresnel equations) at the same size; region: the highlights, where the specular term lives.
def highlights(ref_hi, ref):
    lum = luminance(ref)
    lit = lum[lum > 0]
    background = np.pad(ref.max(axis=2) == 0, 1, constant_values=True)
    near_background = np.zeros_like(lum, dtype=bool)  # a pixel next to the background is a silhouette
    for dy in (0, 1, 2):
        for dx in (0, 1, 2):
            near_background |= background[dy:dy + lum.shape[0], dx:dx + lum.shape[1]]
    return (lum >= (np.percentile(lit, 95) if lit.size else 1.0)) & ~near_background


knob("brdf variants", "10_pbr",
     [(label, extra + ["--hdr-format", "rgba32f"], rank) for label, extra, rank in [
         ("Schlick-GGX, Schlick", [], 0), ("Smith GGX, Schlick", ["--geometry", "smith-ggx"], 1),
         ("height-correlated, Schlick", ["--geometry", "height-correlated"], 2),
         ("height-correlated, Fresnel equations", ["--geometry", "height-correlated", "--fresnel", "exact"], 3)]],
     ["--geometry", "height-correlated", "--fresnel", "exact", "--hdr-format", "rgba32f"], highlights,
     "chapter 10's default scene; reference: height-correlated Smith GGX with the Fresnel equations at the same "
     "size (the variants differ in the model, not in sampling); region: the brightest 5% of lit pixels (the "
     "highlights), the silhouettes left out", scale=1)
# Shading precision: the lights' BRDF in fp16 against fp32, on the default scene at the same size
# (the precision changes the arithmetic, not the sampling); region: the highlights. fp16 has its own
# roughness floor (0.089, docs/numerics.md): the smoothest spheres' highlights widen.
knob("shading precision", "10_pbr",
     [("fp16", ["--shading-precision", "fp16", "--hdr-format", "rgba32f"], 0),
      ("fp32", ["--hdr-format", "rgba32f"], 1)],
     ["--hdr-format", "rgba32f"], highlights,
     "chapter 10's default scene; reference: fp32 at the same size; region: the brightest 5% of lit pixels, the "
     "silhouettes left out", scale=1)
# precise: the light sum without contraction into fused multiply-adds, against the default build.
# Neither is more accurate by construction (a fused multiply-add rounds once, not twice), so each
# setting is a group of its own: no order between them is asserted.
knob("precise", "10_pbr",
     [(label, extra + ["--hdr-format", "rgba32f"], 0) for label, extra in [("default", []), ("precise", ["--precise"])]],
     ["--hdr-format", "rgba32f"], lit_interior,
     "chapter 10's default scene; reference: the default build at the same size; region: lit pixels", scale=1,
     group_by_setting=True)
# The number of lights: the N that contribute most at the scene's centre (--max-lights), against
# all eight on the eight-light scene at the same size; region: lit pixels.
eight = ["--scene", os.path.join(SCENES, "effects", "eight_points.json"), "--hdr-format", "rgba32f"]
knob("number of lights", "10_pbr", [(str(n), eight + ["--max-lights", str(n)], i) for i, n in enumerate([1, 2, 4, 8])],
     eight, lit_interior,
     "chapter 10's eight-light scene with --max-lights N (the N lights with the most radiance at the scene's "
     "centre); reference: all eight at the same size; region: lit pixels", scale=1)
FULL = ["--irradiance-samples", "1024", "--prefilter-samples", "1024", "--lut-samples", "1024"]
COUNTS = [4, 16, 64] if QUICK else [4, 16, 64, 256]
for flag, label, which in [("--irradiance-samples", "irradiance samples", "irradiance"),
                           ("--prefilter-samples", "prefilter samples", "prefiltered"),
                           ("--lut-samples", "BRDF-table samples", "BRDF table")]:
    settings = []
    for i, n in enumerate(COUNTS):
        extra = list(FULL)
        extra[extra.index(flag) + 1] = str(n)
        settings.append((str(n), ["--scene", os.path.join(SCENES, "environment.json"), "--hdr-format", "rgba32f"] + extra, i))
    knob(label, "10_pbr", settings, ["--scene", os.path.join(SCENES, "environment.json"), "--hdr-format", "rgba32f"] + FULL,
         lit_interior, f"chapter 10's environment scene, {label} per texel (the others at 1024); reference: 1024 at the "
         "same size; region: lit pixels; cost: that pass's GPU time, paid once at load, not per frame",
         scale=1, cost=lambda: pass_ms(which))

# The presets of --quality, against the reference preset at 4x the resolution: what each costs a
# frame and the error it leaves, on the environment scene (every knob above acts there).
env_scene = ["--scene", os.path.join(SCENES, "environment.json")]
knob("quality presets", "10_pbr", [(q, env_scene + ["--quality", q], i) for i, q in enumerate(["low", "medium", "high"])],
     env_scene + ["--quality", "reference"],
     lambda hi, ref: (ref.max(axis=2) > 1e-4) & (ref.max(axis=2) < 10) & ~silhouettes(hi, ref),
     "chapter 10's environment scene with --quality; reference: --quality reference at 4x the resolution; "
     "region: lit pixels except the silhouettes and the sun's reflections (radiance above 10, smaller than a "
     "pixel: only resolution resolves them, and in linear HDR they would outweigh everything else)")


# The tone map: the two fits of the ACES look, Narkowicz's curve (aces) and Hill's fit with its colour
# matrices (aces-fitted), and the ACES transforms themselves in float (aces-reference), against the
# same transforms (RRT and the sRGB output transform) in double, applied by tests/pbr/tonemap_reference
# to the same render's float read-back; the error in sRGB code values of the 8-bit image. Cost: the
# tone-map pass. Reinhard, PBR Neutral and a plain clamp are
# other looks, not approximations of ACES: their cost alone goes in the note.
def tone_map_knob():
    tool = next((os.path.join(BUILD, d, "tonemap_reference") for d in ("tests", "bin")
                 if os.path.exists(os.path.join(BUILD, d, "tonemap_reference"))), None)
    if tool is None:
        print("tone map: tonemap_reference is not built here")
        return
    scene = os.path.join(SCENES, "environment.json")
    exposure = float(json.load(open(scene)).get("exposure", 1.0))
    out, other = [], []
    for rank, op in enumerate(["aces", "aces-fitted", "aces-reference", "reinhard", "neutral", "none"]):
        png, pfm = os.path.join(tmp, f"tone_{op}.png"), os.path.join(tmp, f"tone_{op}.pfm")  # run's float image
        _, t = run("10_pbr", (W, H), ["--scene", scene, "--tonemap", op, "--output", png], f"tone_{op}")
        if _ is None:
            print(f"tone map {op}: not run here ({t})")
            continue
        p = t["gpu_ms"]["tone-map pass"]
        if rank >= 3:
            other.append(f"{op} {p['median']:.3f} ms")
            continue
        ref_pfm, img_pfm = os.path.join(tmp, f"tone_{op}_ref.pfm"), os.path.join(tmp, f"tone_{op}_img.pfm")
        subprocess.run([tool, pfm, png, repr(exposure), "--against", "aces", "--write", ref_pfm, "--write-image", img_pfm],
                       check=True, capture_output=True)
        ref, img = read_pfm(ref_pfm), read_pfm(img_pfm)
        rmse, psnr, ssim, local = errors(img, ref, ref.max(axis=2) > 0.5)
        out.append(dict(knob="tone map", setting=op, rank=rank, gpu_ms_median=p["median"], gpu_ms_p5=p["p5"],
                        gpu_ms_p95=p["p95"], cpu_frame_ms=t["cpu_frame_ms"]["median"], rmse=rmse, psnr=psnr, ssim=ssim,
                        region_rmse=local))
    # The curves themselves, computed in double by the tool (no device): a grey ramp, and how much a
    # pure red's green channel rises as it brightens (ACES takes bright saturated colours to white).
    curves = os.path.join(OUT, "tone_map_curves.csv")
    subprocess.run([tool, "--curves", curves], check=True, capture_output=True)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        c = list(csv.DictReader(open(curves)))
        x = [float(r["x"]) for r in c]
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
        for ax, prefix, title in [(axes[0], "grey", "a grey: sRGB code value"),
                                  (axes[1], "red_g", "a pure red: its green channel's code value")]:
            for key, label, colour, dashes in [("aces", "ACES RRT + sRGB ODT (reference)", "black", "-"),
                                               ("filmic", "aces: Narkowicz", "tab:orange", "--"),
                                               ("fitted", "aces-fitted: Hill", "tab:blue", "--")]:
                ax.plot(x, [float(r[f"{prefix}_{key}"]) for r in c], dashes, color=colour, label=label, linewidth=1.3)
            ax.set_xscale("log")
            ax.set_xlabel("scene-linear value times the exposure")
            ax.set_title(title, fontsize=9)
        axes[0].legend(fontsize=8)
        fig.suptitle("chapter 10's ACES fits against the reference transforms, computed in double", fontsize=9)
        fig.tight_layout()
        fig.savefig(os.path.join(OUT, "tone_map_curves.png"), dpi=100)
        plt.close(fig)
    except ImportError:
        pass
    rows["tone map"] = (out, "chapter 10's environment scene; reference: the ACES 1.0 reference rendering and sRGB output "
                        "transforms in double on the same render's float image, at the exposure / 0.6 that both fits "
                        "assume; error in sRGB code values of the 8-bit image; region: pixels whose reference is above "
                        "0.5 in some channel (the shoulder); time: the tone-map pass. The other operators are other "
                        "looks, with no ACES error to measure; their tone-map pass: " + ", ".join(other))


if want("tone map"):
    tone_map_knob()

if want("depth") or want("depth format"):
    # Depth: the error is the smallest separation resolved at 1000 units, relative to the distance.
    sweep = os.path.join(OUT, "depth_sweep.csv")
    subprocess.run([os.path.join(BUILD, "bin", "depth_sweep"), "--validation", "off", "--csv", sweep], check=True,
                   capture_output=True)
    resolved = {(r["mode"], r["format"]): float(r["relative"]) for r in csv.DictReader(open(sweep)) if float(r["z"]) == 1000}
    depth = []
    for mode, extra, rank in [("standard", [], 0), ("reverse-z", ["--reverse-z", "--infinite-far"], 1)]:
        _, t = run("09_depth", (W, H), extra + ["--depth-format", "d32"], "depth_" + mode)
        med, p5, p95, cpu, device, driver = gpu(t)
        depth.append(dict(knob="depth", setting=mode, rank=rank, gpu_ms_median=med, gpu_ms_p5=p5, gpu_ms_p95=p95,
                          cpu_frame_ms=cpu, rmse=resolved[(mode, "D32_SFLOAT")], psnr=float("nan"), ssim=float("nan"),
                          region_rmse=resolved[(mode, "D32_SFLOAT")]))
    rows["depth"] = (depth, "chapter 09's torus in D32_SFLOAT; error: smallest resolved separation at 1000 units, relative")
    # The depth format: 16-bit and 24-bit fixed point against 32-bit float, with standard depth (near
    # 0.1, far 10^5) and reverse-Z; the error again the separation resolved at 1000 units.
    formats = []
    names = {"d16": "D16_UNORM", "d24": None, "d32": "D32_SFLOAT"}
    for fmt, mode, extra, rank, group in [("d16", "standard", [], 0, "standard"), ("d24", "standard", [], 1, "standard"),
                                          ("d32", "standard", [], 2, "standard"),
                                          ("d24", "reverse-z", ["--reverse-z", "--infinite-far"], 0, "reverse-z"),
                                          ("d32", "reverse-z", ["--reverse-z", "--infinite-far"], 1, "reverse-z")]:
        key = next((k for k in resolved if k[0] == mode and (k[1] == names[fmt] or (names[fmt] is None and "D24" in k[1]))), None)
        if key is None:
            print(f"depth format {fmt} {mode}: not offered here")
            continue
        _, t = run("09_depth", (W, H), extra + ["--depth-format", fmt], f"depthfmt_{fmt}_{mode}")
        if _ is None:
            print(f"depth format {fmt} {mode}: not run here ({t})")
            continue
        med, p5, p95, cpu, device, driver = gpu(t)
        formats.append(dict(knob="depth format", setting=f"{key[1]} {mode}", rank=rank, group=group, gpu_ms_median=med,
                            gpu_ms_p5=p5, gpu_ms_p95=p95, cpu_frame_ms=cpu, rmse=resolved[key], psnr=float("nan"),
                            ssim=float("nan"), region_rmse=resolved[key]))
    rows["depth format"] = (formats, "chapter 09's torus with --depth-format; error: the smallest separation bench/depth_sweep "
                            "resolves at 1000 units, relative; standard depth has near 0.1 and far 10^5, reverse-Z an "
                            "infinite far plane")


# Chapter 11: each integrator at 1 to 8 substeps per 1/30 s frame, on a projectile with gravity and
# linear drag, whose closed form is known. Error: the largest position error after the run (m);
# time: the update's GPU time for 2^16 (quick: 2^12) identical particles.
def particle_knob():
    scene_path = os.path.join(SCENES, "particles_accuracy.json")
    p = json.load(open(scene_path))["particles"]
    e, f = p["emitters"][0], p["forces"]
    g, k = np.array(f["gravity"], float), float(f["drag"])
    x0, v0 = np.array(e["position"], float), np.array(e["velocity"], float)
    dt, frames, count = 1.0 / 30, FRAMES, 4096 if QUICK else 65536
    t = frames * dt
    s = -np.expm1(-k * t) / k
    exact = x0 + g * t / k + (v0 - g / k) * s
    out = []
    for rank_base, integrator in enumerate(["euler", "semi-implicit", "verlet", "rk4", "exact"]):
        for i, sub in enumerate([1, 4] if QUICK else [1, 2, 4, 8]):
            js, dump = os.path.join(tmp, f"p_{integrator}_{sub}.json"), os.path.join(tmp, f"p_{integrator}_{sub}.dump.json")
            timings, error = run_timed("11_compute_particles",
                                       ["--size", "32x32", "--frames", str(frames), "--dt", repr(dt), "--scene", scene_path,
                                        "--particles", str(count), "--integrator", integrator, "--substeps", str(sub),
                                        "--dump-particles", dump], js)
            if timings is None:
                print(f"particle integrators {integrator} x{sub}: not run here ({error})")
                continue
            u = timings["gpu_ms"]["particle update"]
            xs = np.array([r[:3] for r in json.load(open(dump))["particles"][:64]], float)
            err = float(np.max(np.linalg.norm(xs - exact, axis=1)))
            out.append(dict(knob="particle integrators", setting=f"{integrator} x{sub}", rank=i, group=integrator,
                            gpu_ms_median=u["median"], gpu_ms_p5=u["p5"], gpu_ms_p95=u["p95"],
                            cpu_frame_ms=timings["cpu_frame_ms"]["median"], rmse=err, psnr=float("nan"), ssim=float("nan"),
                            region_rmse=err))
    rows["particle integrators"] = (out, f"chapter 11, a projectile under gravity and drag k = {k} 1/s, {frames} frames "
                                    f"of 1/30 s, each integrator at 1 to 8 substeps; error: the largest distance from the "
                                    f"closed form after {t:.1f} s (m), the same in every error column; time: the update "
                                    f"of {count} particles")


if want("particle integrators"):
    particle_knob()

stamp = f"{device}, {driver}, {date.today().isoformat()}, {platform.node()}"
fields = ["knob", "setting", "rank", "gpu_ms_median", "gpu_ms_p5", "gpu_ms_p95", "cpu_frame_ms", "rmse", "psnr", "ssim",
          "region_rmse"]
report = [f"# Accuracy against cost: {device}", "", f"{stamp}; {W}x{H}, {FRAMES} frames per setting, "
          f"reference {SCALE}x the resolution, box-filtered.", ""]
failures = []
for name, (out, note) in rows.items():
    slug = name.replace(" ", "_")
    with open(os.path.join(OUT, f"{slug}.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        w.writerows(out)
    # Pareto front: settings no other setting beats on both error (where the knob acts) and time.
    front = [r for r in out if not any(o["region_rmse"] <= r["region_rmse"] and o["gpu_ms_median"] <= r["gpu_ms_median"]
                                       and o is not r and (o["region_rmse"] < r["region_rmse"] or o["gpu_ms_median"] < r["gpu_ms_median"])
                                       for o in out)]
    report += [f"## {name}", "", note + ".", "",
               "| setting | GPU ms median (p5-p95) | CPU ms/frame | RMSE | PSNR dB | SSIM | RMSE where it acts | Pareto |",
               "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in out:
        report.append(f"| {r['setting']} | {r['gpu_ms_median']:.3f} ({r['gpu_ms_p5']:.3f}-{r['gpu_ms_p95']:.3f}) | "
                      f"{r['cpu_frame_ms']:.3f} | {r['rmse']:.3g} | {r['psnr']:.1f} | {r['ssim']:.4f} | "
                      f"{r['region_rmse']:.3g} | {'yes' if r in front else ''} |")
    report += ["", f"![{name}: error against time]({slug}.png)", ""]
    # Settings are ordered by accuracy within a group (chapter 11: one integrator's substeps).
    for group in sorted({r.get("group", "") for r in out}):
        ordered = sorted((r for r in out if r.get("group", "") == group), key=lambda r: r["rank"])
        for a, b in zip(ordered, ordered[1:]):
            if b["region_rmse"] > a["region_rmse"] * (1 + TOLERANCE) + 1e-5:
                failures.append(f"{name}: {b['setting']} ({b['region_rmse']:.4g}) is worse than {a['setting']} ({a['region_rmse']:.4g})")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.scatter([r["gpu_ms_median"] for r in out], [r["region_rmse"] for r in out], color="tab:blue")
        for r in out:
            ax.annotate(r["setting"], (r["gpu_ms_median"], r["region_rmse"]), fontsize=8, xytext=(4, 4),
                        textcoords="offset points")
        f_sorted = sorted(front, key=lambda r: r["gpu_ms_median"])
        ax.plot([r["gpu_ms_median"] for r in f_sorted], [r["region_rmse"] for r in f_sorted], color="tab:red",
                label="Pareto front")
        ax.set_xlabel("GPU time per frame, median (ms)")
        ax.set_ylabel("error where the knob acts")
        ax.set_yscale("log")
        ax.set_title(f"{name}\n{stamp}", fontsize=8)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(OUT, f"{slug}.png"), dpi=100)
        plt.close(fig)
    except ImportError:
        report.append("(no plot: python3-matplotlib is not installed)")
report += ["## Monotonicity", "", f"A more accurate setting must not be more than {TOLERANCE:.0%} worse where the knob acts: "
           + ("holds for every knob." if not failures else "; ".join(failures)), ""]
open(os.path.join(OUT, "accuracy-cost.md"), "w").write("\n".join(report))
print("\n".join(report))
if CHECK and failures:
    sys.exit("error rises with accuracy: " + "; ".join(failures))
