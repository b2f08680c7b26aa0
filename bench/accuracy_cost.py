#!/usr/bin/env python3
"""What accuracy costs in time, for the accuracy knobs of chapters 06-11.

For each knob and setting, the chapter renders a fixed scene (--dt 0) headless, validation off.

Time (bench/timing.py): every setting runs `--repeats` times (default 7), interleaved with the
other settings of its knob (A B C, A B C, ...), each repeat a fresh process whose first frames are
left out (--warmup); a repeat's value is the median GPU time of the knob's pass over its frames,
or, for a pass paid once at load (the environment light's precomputation), that pass's one time.
A setting is published as the median of its repeats with a 95% interval.

Error, in one display unit for every image knob: the final 8-bit sRGB image against the
reference's, as CIEDE2000 (mean, 99th percentile, and mean where the knob acts), SSIM of the
sRGB luma with data_range 255, and the RMSE in code values. Chapter 10's images are HDR before
the tone map, so its knobs also get the HDR error: relative error |a - b| / max(|b|, eps) and the
RMSE of log luminance, over lit pixels. Depth and the particles are measured in their physical
unit (the scene's units, metres).

Each knob names its reference (REFERENCE_KINDS): a closed form, published reference transforms
in double, a direct measurement, or the same renderer at its most accurate setting (then the
error measures convergence, not correctness).

  accuracy_cost.py BUILD_DIR OUTDIR [--quick] [--check] [--repeats=N] [--only=KNOB,KNOB...]
  accuracy_cost.py --stability RUN1_DIR RUN2_DIR OUTDIR    the ratio of two runs' medians
  accuracy_cost.py --self-test                             the error metrics on known images

--quick: small images and few frames. --check: exit 1 when a knob has fewer rows than settings,
when any chapter run, reference or tool fails, when the error rises as accuracy rises beyond
the tolerance (a setting that is its own reference is no evidence and is left out of the chain),
when a rendered image (a setting's or the reference's) is black or a single colour, when the
region a knob is judged in is empty, when an error is not a number, or when every setting of a
knob renders the same image (the knob changes nothing; SAME_IMAGE).
--repeats=1 measures the errors alone (the CI run): times from it carry no interval and nothing
is ranked by them.
"""
import csv
import hashlib
import json
import os
import platform
import subprocess
import sys
import tempfile
from datetime import date

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import timing  # noqa: E402

FIELDS = ["knob", "setting", "rank", "group", "reference", "is_reference", "repeats", "time_pass", "time_ms_median",
          "time_ms_lo", "time_ms_hi", "cpu_frame_ms_median", "de00_mean", "de00_p99", "region_de00_mean", "ssim255",
          "code_rmse", "rel_err_mean", "rel_err_p99", "rel_err_max", "loglum_rmse", "physical", "physical_unit", "reference_error",
          "image", "device",
          "driver", "date", "size", "frames", "warmup"]

from accuracy_rules import REFERENCE_KINDS, TOLERANCE_ABS, TOLERANCE_REL  # noqa: E402,F401


class Failed(Exception):
    pass


class NotOffered(Failed):
    """The device does not offer a setting (8x MSAA on lavapipe): the chapter says so and exits."""


def parse_args(argv):
    opts = dict(quick="--quick" in argv, check="--check" in argv, repeats=7, only=[])
    for a in argv:
        if a.startswith("--repeats="):
            opts["repeats"] = int(a.split("=", 1)[1])
        elif a.startswith("--only="):
            opts["only"] = [o.replace("_", " ") for o in a.split("=", 1)[1].split(",")]
    return opts, [a for a in argv if not a.startswith("--")]


# ---- images ----

def read_pfm(path):
    with open(path, "rb") as f:
        if f.readline().strip() != b"PF":
            raise Failed(f"{path}: not a colour PFM")
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4").reshape(h, w, 3)
    return data[::-1].astype(np.float64)  # PFM stores the bottom row first


def write_pfm(path, img):
    h, w, _ = img.shape
    with open(path, "wb") as f:
        f.write(f"PF\n{w} {h}\n-1.0\n".encode())
        f.write(np.ascontiguousarray(img[::-1], dtype="<f4").tobytes())


def read_png(path):
    from skimage.io import imread
    img = imread(path)
    return img[..., :3].astype(np.float64)


def downsample(img, k):
    h, w, c = img.shape
    return img.reshape(h // k, k, w // k, k, c).mean(axis=(1, 3))


def srgb_encode(linear):
    """The sRGB transfer function (IEC 61966-2-1), to code values in [0, 255], unquantized."""
    x = np.clip(linear, 0.0, 1.0)
    return 255.0 * np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)


def luminance(img):
    return img @ np.array([0.2126, 0.7152, 0.0722])


def display_errors(img, ref, region):
    """img, ref: sRGB code values in [0, 255] (img 8-bit, ref unquantized)."""
    from skimage.color import deltaE_ciede2000, rgb2lab
    from skimage.metrics import structural_similarity
    de = deltaE_ciede2000(rgb2lab(ref / 255.0), rgb2lab(img / 255.0))
    ssim = structural_similarity(luminance(ref), luminance(img), data_range=255.0, win_size=7)
    d = img - ref
    return dict(de00_mean=float(de.mean()), de00_p99=float(np.percentile(de, 99)),
                region_de00_mean=float(de[region].mean()) if region.any() else float("nan"), ssim255=float(ssim),
                code_rmse=float(np.sqrt(np.mean(d * d))))


def hdr_errors(img, ref, region):
    """Relative error and log-luminance RMSE of linear HDR images, over `region`; rel_err_max is
    the largest per-channel relative error where the reference is a normal float16 (2^-14 to
    65504 in every channel), for the bound of the HDR target's format."""
    lum = luminance(ref)
    eps = 1e-3 * max(float(np.percentile(lum[lum > 0], 99)) if (lum > 0).any() else 1.0, 1e-12)
    rel = (np.abs(img - ref) / np.maximum(np.abs(ref), eps)).max(axis=2)[region]
    ll = np.log(np.maximum(luminance(img), eps)) - np.log(np.maximum(lum, eps))
    if not region.any():
        return dict(rel_err_mean=float("nan"), rel_err_p99=float("nan"), rel_err_max=float("nan"),
                    loglum_rmse=float("nan"))
    normal = region[..., None] & (ref >= 2.0 ** -14) & (ref <= 65504.0)
    rel_all = np.abs(img - ref) / np.where(normal, ref, 1.0)
    return dict(rel_err_mean=float(rel.mean()), rel_err_p99=float(np.percentile(rel, 99)),
                rel_err_max=float(rel_all[normal].max()) if normal.any() else float("nan"),
                loglum_rmse=float(np.sqrt(np.mean(ll[region] ** 2))))


def image_id(img):
    return hashlib.sha1(np.ascontiguousarray(img, dtype=np.float32).tobytes()).hexdigest()[:12]


def blank(png, lin=None):
    """What is wrong with an image that shows nothing: "black" (every code value 0), "a single
    colour", black in its float image alone, or None for an image that varies. A knob measured
    on such an image measures nothing."""
    if not png.size:
        return "empty"
    if not png.any():
        return "black"
    if (png == png[:1, :1]).all():
        return f"a single colour ({', '.join(f'{v:g}' for v in png[0, 0])})"
    if lin is not None and not np.nan_to_num(lin).any():
        return "black in its float read-back (not in its 8-bit image)"
    return None


# Two settings render the same image when they are this close (image_distance): 2^-20, a few
# roundings of fp32, and far below what any knob is meant to change (the least, the HDR target's
# float16 rounding, is about 2^-12 relative). Renders are deterministic (--dt 0), so a knob whose
# settings all lie this close changes nothing.
SAME_IMAGE = 2.0 ** -20


def image_distance(a, b):
    """a, b: (8-bit image, float image). The larger of the 8-bit images' mean difference over the
    code range and the float images' mean relative difference over the channels either lights."""
    (png_a, lin_a), (png_b, lin_b) = a, b
    if png_a.shape != png_b.shape or lin_a.shape != lin_b.shape:
        return float("inf")
    codes = float(np.mean(np.abs(png_a - png_b))) / 255.0
    la, lb = np.nan_to_num(lin_a), np.nan_to_num(lin_b)
    scale = np.maximum(np.abs(la), np.abs(lb))
    lit_ = scale > 0
    rel = float(np.mean(np.abs(la - lb)[lit_] / scale[lit_])) if lit_.any() else 0.0
    return max(codes, rel)


def changes_nothing(name, outcomes, accepted=None):
    """outcomes: [(label, (8-bit image, float image)) or (label, physical value)], one per measured
    setting. Fails the knob when every setting lies within SAME_IMAGE of the first (a physical
    value: within that much relative); `accepted` names why that is right for this knob, and
    then it is a note. Returns (failures, notes)."""
    if len(outcomes) < 2:
        return [], []
    first_label, first = outcomes[0]
    if isinstance(first, tuple):
        far = max(image_distance(first, o) for _, o in outcomes[1:])
        what = "image"
    else:
        far = max(abs(float(o) - float(first)) / max(abs(float(first)), 1e-300) for _, o in outcomes[1:])
        what = "value"
    if not far < SAME_IMAGE:
        return [], []
    said = (f"{name}: every setting renders the same {what} ({len(outcomes)} settings, none further from "
            f"{first_label} than {far:.2g}, below the noise of fp32 rounding, 2^-20)")
    if accepted:
        return [], [said + f"; accepted: {accepted}"]
    return [said + ": the knob changes nothing"], []


# The fields that hold a row's errors; where one is present it must be a number.
ERROR_FIELDS = ("de00_mean", "de00_p99", "region_de00_mean", "ssim255", "code_rmse", "rel_err_mean", "rel_err_p99",
                "rel_err_max", "loglum_rmse", "physical")


def row_failures(name, label, row, png=None, lin=None, region_empty=False):
    """A measured setting's image (black, a single colour) and errors (not a number), each named
    by knob and setting."""
    failures = []
    if png is not None:
        what = blank(png, lin)
        if what:
            failures.append(f"{name}: {label}: the image is {what}")
    nan = [k for k in ERROR_FIELDS if row.get(k) not in (None, "") and not np.isfinite(float(row[k]))]
    if nan:
        failures.append(f"{name}: {label}: its error is not a number ({', '.join(nan)})"
                        + ("; the region it is judged in is empty" if region_empty else ""))
    return failures


# ---- regions where a knob acts ----

def edges(ref_hi, ref, scale):
    """Pixels whose scale x scale block in the reference is not uniform: partial coverage."""
    h, w, _ = ref.shape
    blocks = ref_hi.reshape(h, scale, w, scale, 3)
    return (blocks.max(axis=(1, 3)) - blocks.min(axis=(1, 3))).max(axis=2) > 1e-3


def silhouettes(ref_hi, ref, scale):
    """Blocks that hold both background (exactly 0, the default scene's clear colour) and surface."""
    h, w, _ = ref.shape
    blocks = ref_hi.reshape(h, scale, w, scale, 3).max(axis=4)
    return (blocks.min(axis=(1, 3)) == 0) & (blocks.max(axis=(1, 3)) > 0)


def far_floor(ref_hi, ref, scale):
    """The grazing floor's far part: the rows just below the horizon, where texels shrink most."""
    mask = np.zeros(ref.shape[:2], dtype=bool)
    mask[int(ref.shape[0] * 0.30):int(ref.shape[0] * 0.55), :] = True
    return mask


def lit(ref_hi, ref, scale):
    return ref.max(axis=2) > 1e-4


def lit_interior(ref_hi, ref, scale):
    return lit(ref_hi, ref, scale) & (~edges(ref_hi, ref, scale) if scale > 1 else True)


def highlights(ref_hi, ref, scale):
    """The brightest 5% of lit pixels, those next to the background left out."""
    lum = luminance(ref)
    on = lum[lum > 0]
    background = np.pad(ref.max(axis=2) == 0, 1, constant_values=True)
    near = np.zeros_like(lum, dtype=bool)
    for dy in (0, 1, 2):
        for dx in (0, 1, 2):
            near |= background[dy:dy + lum.shape[0], dx:dx + lum.shape[1]]
    return (lum >= (np.percentile(on, 95) if on.size else 1.0)) & ~near


def highlights_inside(ref_hi, ref, scale):
    return edges(ref_hi, ref, scale) & ~silhouettes(ref_hi, ref, scale)


def env_lit(ref_hi, ref, scale):
    m = ref.max(axis=2)
    return (m > 1e-4) & (m < 10) & (~silhouettes(ref_hi, ref, scale) if scale > 1 else True)


# ---- the benchmark ----

def in_order(settings, measured):
    """The settings that were measured, in their knob's order, each with its measurement (what
    Bench.timed returns for it); a setting the device does not offer has none and is left out."""
    return [(s, measured[s[0]]) for s in settings if s[0] in measured]


class Bench:
    def __init__(self, build, out, opts):
        self.build, self.out, self.opts = build, out, opts
        self.quick = opts["quick"]
        self.w, self.h = (96, 72) if self.quick else (320, 240)
        self.repeats = opts["repeats"]
        # One repeat measures the errors alone (the renders are deterministic, --dt 0): a few frames do.
        self.frames, self.warmup = (4, 2) if self.repeats == 1 else (24, 6) if self.quick else (20, 5)
        self.tmp = tempfile.mkdtemp()
        self.device = self.driver = "?"
        self.results = {}  # knob -> (rows, note, expected row count)
        self.failures, self.notes = [], []
        self.pending = []  # the knobs' generators (add, run_all)
        self.scenes = os.path.join(build, "assets", "scenes")
        self.tool = timing.build_tool(self.build, "tonemap_reference")
        self.truths = {}  # (scene, size) -> what ibl_truth returns

    def ibl_truth(self, scene):
        """Chapter 10's environment light in double for `scene` at the benchmark's size, by
        tests/pbr/ibl_reference: (the mean of its two independent halves, half A, half B, its summary
        line). NaN where it does not compute (edges, textured surfaces)."""
        key = (scene, self.w, self.h)
        if key not in self.truths:
            tool = timing.build_tool(self.build, "ibl_reference")
            if tool is None:
                raise Failed("ibl_reference is not built")
            grid = 64 if self.quick else 128
            a, b = os.path.join(self.tmp, "truth_a.pfm"), os.path.join(self.tmp, "truth_b.pfm")
            done = subprocess.run([tool, scene, f"{self.w}x{self.h}", str(grid), a, b, "--background", "color"],
                                  capture_output=True, text=True)
            if done.returncode != 0:
                raise Failed(f"ibl_reference: {done.stderr.strip()}")
            ha, hb = read_pfm(a), read_pfm(b)
            self.truths[key] = ((ha + hb) / 2, ha, hb, done.stdout.strip())
        return self.truths[key]

    def want(self, name):
        return not self.opts["only"] or name in self.opts["only"]

    def process(self, chapter, args, name, env=None):
        """One headless run with --timings; returns (timings, stdout) or raises Failed."""
        js = os.path.join(self.tmp, name + ".json")
        cmd = [os.path.join(self.build, "bin", chapter), "--headless", "--validation", "off", "--timings", js] + args
        done = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, **(env or {})))
        if done.returncode != 0:
            errors = [l for l in done.stderr.splitlines() if ": error: " in l]
            last = errors[0] if errors else (done.stderr.strip().splitlines() or [f"exit {done.returncode}"])[-1]
            if errors and " offers " in errors[0]:
                raise NotOffered(last.split(": error: ", 1)[1])
            raise Failed(f"{chapter} {' '.join(args)}: {last}")
        t = json.load(open(js))
        self.device, self.driver = t["device"], t["driver"]
        return t, done.stdout

    def render(self, chapter, size, extra, name, load_time=False):
        """Renders and returns (linear image, 8-bit sRGB image, timings, stdout). load_time: the
        cost is a pass paid once at load, so two frames do, and the shaders come from a cache
        that an untimed run has filled (LOAD_TIME_ENV)."""
        pfm, png = os.path.join(self.tmp, name + ".pfm"), os.path.join(self.tmp, name + ".png")
        frames, warmup = (2, 1) if load_time else (self.frames + self.warmup, self.warmup)
        args = ["--size", f"{size[0]}x{size[1]}", "--frames", str(frames), "--warmup", str(warmup), "--dt", "0",
                "--output-float", pfm, "--output", png] + extra
        env = dict(MESA_SHADER_CACHE_DISABLE="false", MESA_SHADER_CACHE_DIR=os.path.join(self.tmp, "shader-cache")) \
            if load_time else None
        t, stdout = self.process(chapter, args, name, env)
        return read_pfm(pfm), read_png(png), t, stdout

    def timed(self, name, settings, run_one):
        """A knob's request to be timed: `yield from self.timed(name, settings, run_one)` hands the
        settings to the scheduler (run_all), which records the knob's failed runs, and returns
        (measured, not offered):
        measured is {label: (Summary of times, Summary of CPU frame times, payload of repeat 0)},
        where run_one(setting, repeat) -> (time ms, cpu ms, payload). A payload whose image
        changes between repeats (a render that is not deterministic) is a failure."""
        result = yield (name, settings, run_one)
        return result

    def add(self, knob):
        """Registers a knob: a generator that sets up (the reference, its regions), yields one
        request to be timed, then builds its rows from the times."""
        self.pending.append(knob)

    def run_all(self):
        """Every knob's settings, interleaved across all knobs: round after round, each round one
        repeat of every setting of every knob, so that each setting's repeats span the whole run
        and a change in the machine's speed falls on every setting alike."""
        requests = []
        for gen in self.pending:
            try:
                requests.append((gen, next(gen)))
            except StopIteration:
                pass
        states = []
        for _, (_, settings, run_one) in requests:
            st = dict(payload={}, failed={}, missing={}, values=[[] for _ in settings])

            def measure(s, r, st=st, run_one=run_one):
                label = s[0]
                if label in st["failed"] or label in st["missing"]:
                    return None
                try:
                    ms, cpu, p = run_one(s, r)
                except NotOffered as e:
                    st["missing"][label] = str(e)
                    return None
                except Failed as e:
                    st["failed"][label] = str(e)
                    return None
                if r == 0:
                    st["payload"][label] = p
                elif p.get("image") and p.get("image") != st["payload"][label].get("image"):
                    st["failed"][label] = (f"the image changed between repeats ({st['payload'][label]['image']} then "
                                           f"{p['image']})")
                return ms, cpu
            st["measure"] = measure
            states.append(st)
        for r in range(self.repeats):
            for (_, (_, settings, _)), st in zip(requests, states):
                for i, s in enumerate(settings):
                    st["values"][i].append(st["measure"](s, r))
            print(f"round {r + 1} of {self.repeats} done", flush=True)
        for (gen, (name, settings, _)), st in zip(requests, states):
            self.failures += [f"{name}: {label}: {why}" for label, why in st["failed"].items()]
            out = {}
            for s, vals in zip(settings, st["values"]):
                label = s[0]
                if label in st["failed"] or label in st["missing"]:
                    continue
                out[label] = (timing.Summary([v[0] for v in vals]), timing.Summary([v[1] for v in vals]),
                              st["payload"][label])
            try:
                gen.send((out, st["missing"]))
            except StopIteration:
                continue
            raise RuntimeError("a knob asked to be timed twice")

    def knob(self, *args, **kwargs):
        self.add(self._knob(*args, **kwargs))

    def _knob(self, name, chapter, settings, reference_extra, region_of, note, reference, scale=4, time_pass=None,
             cost_from_stdout=None, group_by_setting=False, clamp=None, display="srgb", reference_setting=None,
             bounds=(), truth=None, same_image_accepted=None):
        """settings: [(label, extra args, accuracy rank)]. scale: the reference's resolution factor
        (1: the reference is a setting at the same size). time_pass: the --timings pass whose GPU
        time is the cost (default: the first). cost_from_stdout: a function of the chapter's
        stdout giving a cost paid once per run instead. display: "srgb" (an LDR chapter: its
        --output-float is its 8-bit target decoded) or "filmic" (chapter 10: the reference's HDR
        through the scene's tone curve in double). reference_setting: the label of the setting
        that is the reference itself (error 0 by construction, no evidence). bounds: [(setting,
        field, limit, why)]: a derived bound that setting's error must keep under --check. truth: a
        scene whose ground truth tests/pbr/ibl_reference computes in double; it replaces the
        rendered reference, and the pixels it leaves out (NaN) are outside the region and count
        as no error in the whole-image figures (each setting's own value stands in for them).
        same_image_accepted: why every setting rendering the same image is right for this knob
        (on some devices), which is then a note instead of a failure."""
        if not self.want(name):
            return
        w, h = self.w, self.h
        known = None
        try:
            if truth:
                ref_lin, half_a, half_b, summary = self.ibl_truth(truth)
                known = np.isfinite(ref_lin).all(axis=2)
                ref_lin_hi = ref_lin = np.where(known[..., None], ref_lin, 0.0)
                note += f"; the ground truth: {summary}"
            else:
                ref_lin_hi, ref_png_hi, _, _ = self.render(chapter, (w * scale, h * scale), reference_extra,
                                                           slug(name) + "_ref")
        except Failed as e:
            self.failures.append(f"{name}: the reference failed: {e}")
            self.results[name] = ([], note, len(settings))
            return
        if not truth:
            ref_lin = downsample(ref_lin_hi, scale)
            what = blank(ref_png_hi, ref_lin_hi)
            if what:
                self.failures.append(f"{name}: the reference's image is {what}")
        region = region_of(ref_lin_hi, ref_lin, scale) & (known if known is not None else True)
        if not region.any():
            self.failures.append(f"{name}: the region where the knob is judged is empty ({region_of.__name__} of the "
                                 f"{'ground truth' if truth else 'reference'})")
        ref_codes = srgb_encode(ref_lin) if display == "srgb" else None
        ref_pfm = os.path.join(self.tmp, slug(name) + "_ref_down.pfm")
        write_pfm(ref_pfm, ref_lin)

        load_time = cost_from_stdout is not None
        if load_time:  # fill the shader cache: the first use of a shader compiles it, in the timed pass
            for label, extra, _ in settings:
                try:
                    self.render(chapter, (w, h), extra, f"{slug(name)}_{slug(label)}_cold", load_time=True)
                except Failed:
                    pass  # the timed runs meet the same failure and record it

        def run_one(s, r):
            label, extra, _ = s
            lin, png, t, stdout = self.render(chapter, (w, h), extra, f"{slug(name)}_{slug(label)}", load_time)
            passes = t["gpu_ms"]
            pname = time_pass or next(iter(passes))
            ms = cost_from_stdout(stdout) if cost_from_stdout else passes[pname]["median"]
            p = dict(image=image_id(png))
            if r == 0:
                p.update(lin=lin, png=png, pngpath=os.path.join(self.tmp, f"{slug(name)}_{slug(label)}.png"),
                         pass_name=("load: " + cost_from_stdout.__doc__) if cost_from_stdout else pname)
            return ms, t["cpu_frame_ms"]["median"], p

        measured, missing = yield from self.timed(name, settings, run_one)
        rows, outcomes = [], []
        own_error = None  # the ground truth's own error, in the region's CIEDE2000
        for (label, extra, rank), (tsum, csum, p) in in_order(settings, measured):
            codes, lin_ref = ref_codes, ref_lin
            exposure = chapter_exposure(extra, self.scenes)
            if truth:  # the setting's own pixels stand in where the ground truth has none
                lin_ref = np.where(known[..., None], ref_lin, p["lin"])
                write_pfm(ref_pfm, lin_ref)
            if codes is None:  # chapter 10: the reference's HDR through the tone curve in double
                try:
                    codes = self.tone_map(ref_pfm, p["pngpath"], exposure, "filmic")
                    if truth and own_error is None:
                        # Half the CIEDE2000 between the two independent halves: one standard
                        # deviation of their mean, in the unit the knob is judged by.
                        halves = []
                        for k, half in enumerate((half_a, half_b)):
                            path = os.path.join(self.tmp, f"truth_half_{k}.pfm")
                            write_pfm(path, np.where(known[..., None], half, p["lin"]))
                            halves.append(self.tone_map(path, p["pngpath"], exposure, "filmic"))
                        own_error = display_errors(halves[0], halves[1], region)["region_de00_mean"] / 2
                except Failed as e:
                    self.failures.append(f"{name}: {label}: {e}")
                    continue
            lin_img = p["lin"]
            if clamp is not None:
                lin_img, lin_ref = np.minimum(lin_img, clamp), np.minimum(lin_ref, clamp)
            row = dict(knob=name, setting=label, rank=rank, group=label if group_by_setting else "", reference=reference,
                       is_reference=int(label == reference_setting), time_pass=p["pass_name"])
            row.update(self.time_fields(tsum, csum))
            row.update(display_errors(p["png"], codes, region))
            if display != "srgb":
                row.update(hdr_errors(lin_img, lin_ref, region))
            row["image"] = p["image"]
            row["reference_error"] = own_error if own_error is not None else ""
            self.failures += row_failures(name, label, row, p["png"], p["lin"], not region.any())
            for setting, field, limit, why in bounds:
                value = row.get(field, float("nan"))
                if setting != label or value <= limit:
                    continue
                if np.isfinite(value):
                    self.failures.append(f"{name}: {label}: {field} {value:.3g} is above its bound {limit:.3g} ({why})")
                else:
                    self.failures.append(f"{name}: {label}: {field} is not a number, so its bound {limit:.3g} ({why}) "
                                         "is not shown to hold")
            rows.append(row)
            outcomes.append((label, (p["png"], p["lin"])))
        if own_error is not None:
            note += f"; its own error: {own_error:.3g} CIEDE2000 in the region"
            if not own_error < TOLERANCE_ABS:
                self.failures.append(f"{name}: the ground truth's own error ({own_error:.3g} CIEDE2000) is not below "
                                     f"the smallest difference the benchmark tells apart ({TOLERANCE_ABS})")
        self.settle(name, rows, note, settings, missing, outcomes, same_image_accepted)

    def time_fields(self, tsum, csum):
        return dict(repeats=tsum.n, time_ms_median=tsum.median, time_ms_lo=tsum.lo, time_ms_hi=tsum.hi,
                    cpu_frame_ms_median=csum.median)

    def tone_map(self, hdr_pfm, png, exposure, against, write_image=None):
        """Code values (0-255) of hdr_pfm through `against` in double, by tests/pbr/tonemap_reference."""
        if self.tool is None:
            raise Failed("tonemap_reference is not built")
        ref = os.path.join(self.tmp, "codes.pfm")
        cmd = [self.tool, hdr_pfm, png, repr(exposure), "--against", against, "--write", ref]
        if write_image:
            cmd += ["--write-image", write_image]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            raise Failed(f"tonemap_reference: {done.stderr.strip()}")
        return read_pfm(ref) * 255.0

    def settle(self, name, rows, note, settings, missing, outcomes=None, accepted=None):
        """Stores a knob's rows; settings the device does not offer (missing: label -> the
        chapter's reason) are named in the note and not expected as rows. outcomes: what each
        setting rendered, for changes_nothing (default: the rows' physical values); accepted: why
        its settings may all render the same."""
        if outcomes is None:
            outcomes = [(r["setting"], r["physical"]) for r in rows if r.get("physical") not in (None, "")]
        failures, notes = changes_nothing(name, outcomes, accepted)
        self.failures += failures
        self.notes += notes
        for r in rows:
            if r.get("physical") not in (None, ""):
                self.failures += row_failures(name, r["setting"], r)
        if missing:
            note += "; not offered here: " + "; ".join(f"{label} ({why})" for label, why in missing.items())
        self.results[name] = (rows, note, len(settings) - len(missing))

    def finish(self):
        stamp = dict(device=self.device, driver=self.driver, date=date.today().isoformat(), size=f"{self.w}x{self.h}",
                     frames=self.frames, warmup=self.warmup)
        for name, (rows, note, expected) in self.results.items():
            for r in rows:
                r.update(stamp)
            if len(rows) < expected:
                self.failures.append(f"{name}: {len(rows)} rows of {expected} settings")
            with open(os.path.join(self.out, slug(name) + ".csv"), "w", newline="") as f:
                wr = csv.DictWriter(f, fieldnames=FIELDS, extrasaction="ignore")
                wr.writeheader()
                wr.writerows(rows)
            self.failures += monotone_failures(name, rows)
        with open(os.path.join(self.out, "notes.json"), "w") as f:
            json.dump({name: note for name, (_, note, _) in self.results.items()}, f, indent=1)
        with open(os.path.join(self.out, "run.json"), "w") as f:
            json.dump(dict(stamp, host=platform.node(), repeats=self.repeats, quick=self.quick,
                           environment={k: os.environ.get(k, "") for k in ("MESA_SHADER_CACHE_DISABLE", "LP_NUM_THREADS")},
                           failures=self.failures), f, indent=1)


def slug(name):
    return name.replace(" ", "_").replace(",", "").replace("/", "-")


def chapter_exposure(extra, scenes):
    scene = extra[extra.index("--scene") + 1] if "--scene" in extra else os.path.join(scenes, "default.json")
    return float(json.load(open(scene)).get("exposure", 1.0))


def primary_error(row):
    """The error a knob is judged by: CIEDE2000 where the knob acts, else the physical unit."""
    for key in ("region_de00_mean", "physical"):
        v = row.get(key)
        if v not in (None, "") and np.isfinite(float(v)):
            return float(v)
    return float("nan")


def monotone_failures(name, rows):
    """Within a group, ordered by accuracy, the error may not rise beyond the tolerance. The
    setting that is its own reference is left out: its error is 0 by construction."""
    failures = []
    for group in sorted({r.get("group", "") for r in rows}):
        chain = sorted((r for r in rows if r.get("group", "") == group and not int(r.get("is_reference", 0))),
                       key=lambda r: int(r["rank"]))
        for a, b in zip(chain, chain[1:]):
            ea, eb = primary_error(a), primary_error(b)
            if eb > ea * (1 + TOLERANCE_REL) + TOLERANCE_ABS:
                failures.append(f"{name}: {b['setting']} (error {eb:.4g}) is worse than the less accurate "
                                f"{a['setting']} ({ea:.4g})")
    return failures


# ---- the knobs ----

def chapter_knobs(b):
    scenes = b.scenes
    aniso = [("nearest, no mips", ["--filter", "nearest", "--no-mipmaps", "--anisotropy", "1"], 0),
             ("linear, no mips", ["--no-mipmaps", "--anisotropy", "1"], 1), ("mips, aniso 1", ["--anisotropy", "1"], 2)]
    aniso += [(f"mips, aniso {a}", ["--anisotropy", str(a)], 2 + i) for i, a in enumerate([2, 4, 8, 16], start=1)]
    b.knob("texture filtering", "08_textures", aniso, ["--anisotropy", "16"], far_floor,
           "chapter 08's grazing floor; region: the far floor", "supersampled")

    hdr = ["--hdr-format", "rgba32f"]
    b.knob("pbr msaa", "10_pbr", [("1x", ["--msaa", "1"], 0), ("4x", ["--msaa", "4"], 1), ("8x", ["--msaa", "8"], 2)],
           ["--msaa", "4"] + hdr, silhouettes, "chapter 10's default scene; region: the silhouettes against the "
           "background", "supersampled", display="filmic")
    b.knob("pbr sample shading", "10_pbr",
           [("4x MSAA", ["--msaa", "4"], 0), ("4x MSAA, sample shading", ["--msaa", "4", "--sample-shading"], 1),
            ("4x MSAA, sample inputs", ["--msaa", "4", "--sample-inputs"], 2)],
           ["--msaa", "4", "--sample-shading"] + hdr, highlights_inside,
           "chapter 10's default scene; region: inside surfaces where the shading varies within a pixel (the "
           "highlights), the silhouettes left out; radiance clamped at 10 in both images for the HDR error (a "
           "highlight smaller than a sample's spacing would otherwise decide it alone)", "supersampled", clamp=10.0,
           display="filmic")
    b.knob("hdr target", "10_pbr", [("rgba16f", ["--hdr-format", "rgba16f"], 0), ("rgba32f", hdr, 1)], hdr, lit,
           "chapter 10's default scene, the float read-back of the HDR target; region: lit pixels", "convergence",
           scale=1, display="filmic", reference_setting="rgba32f",
           # Vulkan leaves the rounding of a conversion to a narrower float undefined: a value lands
           # on one of the two neighbouring float16 values, so a normal one is off by less than one
           # unit in the last place of a 10-bit significand, 2^-10 relative.
           bounds=[("rgba16f", "rel_err_max", 2.0 ** -10, "one float16 ulp, either rounding")])
    b.knob("brdf variants", "10_pbr",
           [(label, extra + hdr, rank) for label, extra, rank in [
               ("Schlick-GGX, Schlick", [], 0), ("Smith GGX, Schlick", ["--geometry", "smith-ggx"], 1),
               ("height-correlated, Schlick", ["--geometry", "height-correlated"], 2),
               ("height-correlated, Fresnel equations", ["--geometry", "height-correlated", "--fresnel", "exact"], 3)]],
           ["--geometry", "height-correlated", "--fresnel", "exact"] + hdr, highlights,
           "chapter 10's default scene; the variants differ in the model, not in sampling; region: the brightest 5% "
           "of lit pixels, the silhouettes left out", "convergence", scale=1, display="filmic",
           reference_setting="height-correlated, Fresnel equations")
    b.knob("shading precision", "10_pbr", [("fp16", ["--shading-precision", "fp16"] + hdr, 0), ("fp32", hdr, 1)], hdr,
           highlights, "chapter 10's default scene; region: the brightest 5% of lit pixels, the silhouettes left out",
           "convergence", scale=1, display="filmic", reference_setting="fp32")
    # precise: neither is more accurate by construction (a fused multiply-add rounds once, not
    # twice), so each setting is its own group and only the size of the difference is reported.
    b.knob("precise", "10_pbr", [("default", hdr, 0), ("precise", ["--precise"] + hdr, 0)], hdr, lit,
           "chapter 10's default scene; the light sum without contraction into fused multiply-adds; region: lit "
           "pixels", "convergence", scale=1, group_by_setting=True, display="filmic", reference_setting="default",
           same_image_accepted="a compiler may form the same fused multiply-adds with `precise` as without, and "
                               "then the two are one program (on lavapipe their float images are bit-identical)")
    eight = ["--scene", os.path.join(scenes, "effects", "eight_points.json")] + hdr
    b.knob("number of lights", "10_pbr", [(str(n), eight + ["--max-lights", str(n)], i) for i, n in enumerate([1, 2, 4, 8])],
           eight, lit, "chapter 10's eight-light scene with --max-lights N (the N lights with the most radiance at the "
           "scene's centre); region: lit pixels", "convergence", scale=1, display="filmic", reference_setting="8")
    full = ["--irradiance-samples", "1024", "--prefilter-samples", "1024", "--lut-samples", "1024"]
    # The environment scene without its background drawn: the error measured is the surfaces'
    # (the background is the same lookup at every setting).
    env_scene = os.path.join(scenes, "environment.json")
    env = ["--scene", env_scene, "--background", "color"] + hdr
    counts = [4, 16, 64, 1024] if b.quick else [4, 16, 64, 256, 1024]
    for flag, label, which in [("--irradiance-samples", "irradiance samples", "irradiance"),
                               ("--prefilter-samples", "prefilter samples", "prefiltered"),
                               ("--lut-samples", "BRDF-table samples", "BRDF table")]:
        settings = []
        for i, n in enumerate(counts):
            extra = list(full)
            extra[extra.index(flag) + 1] = str(n)
            settings.append((str(n), env + extra, i))
        b.knob(label, "10_pbr", settings, None, lit_interior,
               f"chapter 10's environment scene, {label} per texel (the others at 1024); reference: the split sum's "
               "integrals in double (tests/pbr/ibl_reference); region: lit pixels away from edges, untextured; cost: "
               "that pass's GPU time, paid once at load, not per frame",
               "monte carlo", scale=1, cost_from_stdout=load_pass(which), display="filmic", truth=env_scene)
    widths = [128, 256] if b.quick else [128, 256, 512]
    b.knob("prefiltered map size", "10_pbr",
           [(f"{w}x{w // 2}", env + full + ["--prefilter-width", str(w)], i) for i, w in enumerate(widths)], None,
           lit_interior, "chapter 10's environment scene, the prefiltered map's base level (each of its five levels "
           "halves it; level 4, roughness 1, is a sixteenth as wide), every sample count at 1024; reference: the split "
           "sum's integrals in double (tests/pbr/ibl_reference); region: lit pixels away from edges, untextured; "
           "cost: the prefiltered pass's GPU time, paid once at load", "monte carlo", scale=1,
           cost_from_stdout=load_pass("prefiltered"), display="filmic", truth=env_scene)
    envq = ["--scene", os.path.join(scenes, "environment.json"), "--background", "color"]
    b.knob("quality presets", "10_pbr", [(q, envq + ["--quality", q], i) for i, q in enumerate(["low", "medium", "high"])],
           envq + ["--quality", "reference"], env_lit,
           "chapter 10's environment scene with --quality; reference: --quality reference at 4x the resolution; "
           "region: lit pixels except the silhouettes and the sun's reflections (radiance above 10, smaller than a "
           "pixel)", "supersampled", display="filmic")


def load_pass(which):
    def cost(stdout):
        for line in stdout.splitlines():
            if "GPU ms:" in line:
                return float(line.split(which + " ")[1].split(" ")[0])
        raise Failed(f"no '{which}' time in the chapter's output")
    cost.__doc__ = which
    return cost


def tone_map_knob(b):
    """The two fits of the ACES look (aces: Narkowicz; aces-fitted: Hill) and the ACES transforms
    in float (aces-reference), against the same transforms in double applied by
    tests/pbr/tonemap_reference to the same render's float image. Reinhard, PBR Neutral and a
    clamp are other looks, with no ACES error: their cost alone is reported."""
    name = "tone map"
    if not b.want(name):
        return
    scene = os.path.join(b.scenes, "environment.json")
    exposure = float(json.load(open(scene)).get("exposure", 1.0))
    ops = ["aces", "aces-fitted", "aces-reference", "reinhard", "neutral", "none"]
    settings = [(op, ["--scene", scene, "--background", "color", "--tonemap", op], i) for i, op in enumerate(ops)]

    def run_one(s, r):
        op, extra, _ = s
        lin, png, t, _ = b.render("10_pbr", (b.w, b.h), extra, f"tone_{op}")
        p = dict(image=image_id(png))
        if r == 0:
            p.update(lin=lin, png=png, pfm=os.path.join(b.tmp, f"tone_{op}.pfm"), pngpath=os.path.join(b.tmp, f"tone_{op}.png"))
            if op.startswith("aces"):
                img_codes = os.path.join(b.tmp, f"tone_{op}_img.pfm")
                p["ref"] = b.tone_map(p["pfm"], p["pngpath"], exposure, "aces", write_image=img_codes)
        return t["gpu_ms"]["tone-map pass"]["median"], t["cpu_frame_ms"]["median"], p

    measured, missing = yield from b.timed(name, settings, run_one)
    rows, outcomes = [], []
    for (op, _, rank), (tsum, csum, p) in in_order(settings, measured):
        row = dict(knob=name, setting=op, rank=rank, group="ACES" if op.startswith("aces") else op,
                   reference="published transforms" if op.startswith("aces") else "", is_reference=0,
                   time_pass="tone-map pass")
        row.update(b.time_fields(tsum, csum))
        if op.startswith("aces"):
            ref = p["ref"]
            region = ref.max(axis=2) > 0.5 * 255
            row.update(display_errors(p["png"], ref, region))
            b.failures += row_failures(name, op, row, p["png"], p["lin"], not region.any())
        else:
            b.failures += row_failures(name, op, row, p["png"], p["lin"])
        row["image"] = p["image"]
        rows.append(row)
        outcomes.append((op, (p["png"], p["lin"])))
    b.settle(name, rows, "chapter 10's environment scene; reference: the ACES 1.0 reference rendering and sRGB "
                       "output transforms in double on the same render's float image, at the exposure / 0.6 that "
                       "Narkowicz's fit assumes (the renderer divides Hill's input by 0.6 to match); region: pixels whose reference is above half the code range in some channel (the "
                       "shoulder); time: the tone-map pass. Reinhard, neutral and none are other looks: time only",
             settings, missing, outcomes)
    curves = os.path.join(b.out, "tone_map_curves.csv")
    if b.tool:
        subprocess.run([b.tool, "--curves", curves], check=True, capture_output=True)


def depth_knobs(b):
    """The depth test's resolution: the smallest separation bench/depth_sweep resolves at 1000
    units, in scene units (a direct measurement); time: chapter 09's pass."""
    if not (b.want("depth") or b.want("depth format")):
        return
    sweep = os.path.join(b.out, "depth_sweep.csv")
    done = subprocess.run([os.path.join(b.build, "bin", "depth_sweep"), "--validation", "off", "--csv", sweep],
                          capture_output=True, text=True)
    if done.returncode != 0:
        b.failures.append(f"depth: depth_sweep failed: {done.stderr.strip()}")
        return
    resolved = {(r["mode"], r["format"]): float(r["smallest_resolved_delta"]) for r in csv.DictReader(open(sweep))
                if float(r["z"]) == 1000}
    rz = ["--reverse-z", "--infinite-far"]
    for name, cases, note in [
        ("depth", [("standard", [], 0, "", "D32_SFLOAT"), ("reverse-z", rz, 1, "", "D32_SFLOAT")],
         "chapter 09's torus in D32_SFLOAT"),
        ("depth format", [("D16_UNORM standard", ["--depth-format", "d16"], 0, "standard", "D16_UNORM"),
                          ("D24 standard", ["--depth-format", "d24"], 1, "standard", "D24"),
                          ("D32_SFLOAT standard", ["--depth-format", "d32"], 2, "standard", "D32_SFLOAT"),
                          ("D24 reverse-z", ["--depth-format", "d24"] + rz, 0, "reverse-z", "D24"),
                          ("D32_SFLOAT reverse-z", ["--depth-format", "d32"] + rz, 1, "reverse-z", "D32_SFLOAT")],
         "chapter 09's torus with --depth-format; standard depth has near 0.1 and far 10^5, reverse-Z an infinite "
         "far plane")]:
        if b.want(name):
            b.add(depth_knob(b, name, cases, note, resolved))


def depth_knob(b, name, cases, note, resolved):
    """One of the depth knobs: its settings timed, its error the sweep's resolved separation."""
    settings = []
    for label, extra, rank, group, fmt in cases:
        mode = "reverse-z" if "--reverse-z" in extra else "standard"
        key = next((k for k in resolved if k[0] == mode and k[1].startswith(fmt)), None)
        if key is None:
            b.notes.append(f"{name}: {label} is not offered by this device")
            continue
        settings.append((label, (["--depth-format", "d32"] if name == "depth" else []) + extra, rank, group, key))

    def run_one(s, r):
        label, extra = s[0], s[1]
        t, _ = b.process("09_depth", ["--size", f"{b.w}x{b.h}", "--frames", str(b.frames + b.warmup), "--warmup",
                                      str(b.warmup), "--dt", "0"] + extra, f"depth_{slug(label)}")
        return next(iter(t["gpu_ms"].values()))["median"], t["cpu_frame_ms"]["median"], {}

    measured, missing = yield from b.timed(name, [s[:3] for s in settings], run_one)
    rows = []
    for (label, _, rank, group, key), (tsum, csum, _) in in_order(settings, measured):
        row = dict(knob=name, setting=label, rank=rank, group=group, reference="direct measurement", is_reference=0,
                   time_pass="depth pass", physical=resolved[key], physical_unit="smallest separation resolved at "
                   "1000 units, in scene units")
        row.update(b.time_fields(tsum, csum))
        rows.append(row)
    b.settle(name, rows, note + "; error: the smallest separation bench/depth_sweep resolves at 1000 units, in "
             "scene units", settings, missing)


def particle_knob(b):
    """Each integrator at 1 to 8 substeps per 1/30 s frame on a projectile with gravity and linear
    drag, against its closed form; time: the update of many identical particles."""
    name = "particle integrators"
    if not b.want(name):
        return
    scene = os.path.join(b.scenes, "particles_accuracy.json")
    p = json.load(open(scene))["particles"]
    e, f = p["emitters"][0], p["forces"]
    g, k = np.array(f["gravity"], float), float(f["drag"])
    x0, v0 = np.array(e["position"], float), np.array(e["velocity"], float)
    dt, frames, count = 1.0 / 30, 12 if b.quick else 60, 4096 if b.quick else 65536
    t_end = frames * dt
    exact = x0 + g * t_end / k + (v0 - g / k) * (-np.expm1(-k * t_end) / k)
    subs = [1, 4] if b.quick else [1, 2, 4, 8]
    settings = [(f"{i} x{s}", (i, s), j) for i in ["euler", "semi-implicit", "verlet", "rk4", "exact"]
                for j, s in enumerate(subs)]

    def run_one(s, r):
        integrator, sub = s[1]
        dump = os.path.join(b.tmp, f"p_{integrator}_{sub}.dump.json")
        t, _ = b.process("11_compute_particles", ["--size", "32x32", "--frames", str(frames), "--warmup", "4", "--dt", repr(dt), "--scene",
                                                  scene, "--particles", str(count), "--integrator", integrator,
                                                  "--substeps", str(sub), "--dump-particles", dump], f"p_{integrator}_{sub}")
        xs = np.array([q[:3] for q in json.load(open(dump))["particles"][:64]], float)
        err = float(np.max(np.linalg.norm(xs - exact, axis=1)))
        return t["gpu_ms"]["particle update"]["median"], t["cpu_frame_ms"]["median"], dict(err=err, image=repr(err))

    measured, missing = yield from b.timed(name, settings, run_one)
    rows = []
    for (label, (integrator, _), rank), (tsum, csum, pl) in in_order(settings, measured):
        row = dict(knob=name, setting=label, rank=rank, group=integrator, reference="closed form", is_reference=0,
                   time_pass="particle update", physical=pl["err"], physical_unit="largest position error (m)")
        row.update(b.time_fields(tsum, csum))
        rows.append(row)
    b.settle(name, rows, f"chapter 11, a projectile under gravity and drag k = {k} 1/s, {frames} frames of 1/30 s; "
                       f"error: the largest distance from the closed form after {t_end:.1f} s (m); time: the update of "
                       f"{count} particles (every particle does the same arithmetic; the first 64 are compared)",
             settings, missing)


def stability(run1, run2, out):
    """The ratio of two runs' medians, per setting with a time in both."""
    rows = []
    for f in sorted(os.listdir(run1)):
        if not f.endswith(".csv") or not os.path.exists(os.path.join(run2, f)):
            continue
        a = {r["setting"]: r for r in csv.DictReader(open(os.path.join(run1, f))) if "time_ms_median" in r}
        bb = {r["setting"]: r for r in csv.DictReader(open(os.path.join(run2, f))) if "time_ms_median" in r}
        first = next((s for s in a if s in bb and a[s]["time_ms_median"] and bb[s]["time_ms_median"]), None)
        for s in a:
            if s in bb and a[s]["time_ms_median"] and bb[s]["time_ms_median"]:
                m1, m2 = float(a[s]["time_ms_median"]), float(bb[s]["time_ms_median"])
                # The setting's time relative to its knob's first setting, run 2 over run 1: what a
                # drift of the whole machine's speed between the runs leaves unchanged.
                f1, f2 = float(a[first]["time_ms_median"]), float(bb[first]["time_ms_median"])
                rows.append(dict(knob=a[s]["knob"], setting=s, run1_ms=m1, run2_ms=m2, ratio=m2 / m1 if m1 > 0 else float("nan"),
                                 ratio_in_knob=(m2 / f2) / (m1 / f1) if m1 > 0 and f2 > 0 else float("nan"),
                                 repeats=a[s]["repeats"], device=a[s]["device"]))
    with open(os.path.join(out, "stability.csv"), "w", newline="") as fo:
        w = csv.DictWriter(fo, fieldnames=["knob", "setting", "run1_ms", "run2_ms", "ratio", "ratio_in_knob", "repeats",
                                           "device"])
        w.writeheader()
        w.writerows(rows)
    above = [r for r in rows if max(r["run1_ms"], r["run2_ms"]) > 1.0]
    worst = max(above, key=lambda r: abs(np.log(r["ratio"])), default=None)
    print(f"{len(rows)} settings in both runs; {len(above)} above 1 ms, of which "
          f"{sum(abs(r['ratio'] - 1) > 0.10 for r in above)} differ by more than 10%"
          + (f"; the largest ratio: {worst['knob']} {worst['setting']} {worst['ratio']:.3f}" if worst else ""))
    return 1 if any(abs(r["ratio"] - 1) > 0.10 for r in above) else 0


def self_test():
    """The error metrics on images whose answer is known."""
    # The sRGB encoding at its defined points (IEC 61966-2-1): the linear segment's end, and 1.
    assert abs(srgb_encode(np.array([0.0031308]))[0] - 255 * 0.0031308 * 12.92) < 1e-9
    assert abs(srgb_encode(np.array([1.0]))[0] - 255.0) < 1e-9 and abs(srgb_encode(np.array([2.0]))[0] - 255.0) < 1e-9
    rng = np.random.default_rng(1)
    ref = rng.uniform(0, 255, (24, 32, 3))
    everywhere = np.ones((24, 32), dtype=bool)
    same = display_errors(ref, ref, everywhere)
    assert same["de00_mean"] == 0 and same["code_rmse"] == 0 and abs(same["ssim255"] - 1) < 1e-12, same
    # A grey raised by one code value: CIEDE2000 of a small lightness step is about the step in L*.
    grey = np.full((24, 32, 3), 128.0)
    step = display_errors(grey + 1, grey, everywhere)
    assert 0.2 < step["de00_mean"] < 0.6 and abs(step["code_rmse"] - 1) < 1e-12, step
    # A larger error scores larger, in every display metric.
    worse = display_errors(np.clip(ref + rng.normal(0, 8, ref.shape), 0, 255), ref, everywhere)
    better = display_errors(np.clip(ref + rng.normal(0, 2, ref.shape), 0, 255), ref, everywhere)
    assert worse["de00_mean"] > better["de00_mean"] and worse["ssim255"] < better["ssim255"]
    # HDR: a value 0.1% high is 1e-3 relative everywhere; luminance scaled by e gives log RMSE 1.
    hdr = rng.uniform(0.5, 100.0, (24, 32, 3))
    h = hdr_errors(hdr * 1.001, hdr, everywhere)
    assert abs(h["rel_err_mean"] - 1e-3) < 1e-9 and abs(h["rel_err_max"] - 1e-3) < 1e-9, h
    assert abs(hdr_errors(hdr * np.e, hdr, everywhere)["loglum_rmse"] - 1) < 1e-9
    # The chain rule: a more accurate setting worse beyond the tolerance fails, inside it does not.
    rows = [dict(setting="a", rank=0, region_de00_mean=1.0), dict(setting="b", rank=1, region_de00_mean=1.04)]
    assert not monotone_failures("k", rows)
    rows[1]["region_de00_mean"] = 1.2
    assert monotone_failures("k", rows)
    rows[1]["is_reference"] = 1  # a setting that is its own reference is no evidence
    assert not monotone_failures("k", rows)
    # An image that shows nothing, and errors that are not numbers, fail by knob and setting.
    black = np.zeros((24, 32, 3))
    assert blank(black, black) == "black" and blank(grey, grey / 255) == "a single colour (128, 128, 128)"
    assert blank(black, hdr) == "black" and blank(ref, black).startswith("black in its float")
    assert blank(ref, ref / 255) is None and blank(ref) is None
    assert row_failures("k", "a", dict(region_de00_mean=float("nan"), ssim255=1.0), black, black, True) == [
        "k: a: the image is black", "k: a: its error is not a number (region_de00_mean); the region it is judged in "
        "is empty"]
    assert not row_failures("k", "a", dict(region_de00_mean=0.5, rel_err_max=1e-3, physical=""), ref, hdr)
    # A knob changes nothing when every setting renders within SAME_IMAGE of the first: fp32
    # rounding is noise, one float16 rounding (2^-11 relative) or one code value in every pixel is not.
    same = [("a", (ref, hdr)), ("b", (ref, hdr * (1 + 2.0 ** -23))), ("c", (ref, hdr))]
    failed, _ = changes_nothing("k", same)
    assert len(failed) == 1 and failed[0].startswith("k: every setting renders the same image"), failed
    assert not changes_nothing("k", same[:2] + [("c", (ref, hdr * (1 + 2.0 ** -11)))])[0]
    assert not changes_nothing("k", same[:2] + [("c", (np.clip(ref + 1, 0, 255), hdr))])[0]
    said = failed[0].removesuffix(": the knob changes nothing")
    assert changes_nothing("k", same, accepted="why") == ([], [said + "; accepted: why"])
    assert changes_nothing("k", [("a", 1.5), ("b", 1.5)])[0] and not changes_nothing("k", [("a", 1.5), ("b", 2.0)])[0]
    assert not changes_nothing("k", same[:1])[0]  # one setting measured: nothing to compare
    print("accuracy metrics self-test ok")
    return 0


def main(argv):
    if argv == ["--self-test"]:
        return self_test()
    opts, args = parse_args(argv)
    if argv[:1] == ["--stability"] and len(argv) == 4:
        os.makedirs(argv[3], exist_ok=True)
        return stability(argv[1], argv[2], argv[3])
    if len(args) != 2 or opts["repeats"] < 1:
        sys.exit(__doc__)
    build, out = args
    os.makedirs(out, exist_ok=True)
    # lavapipe, on a 2-core machine: with Mesa's shader cache the same run of chapter 10 falls into
    # one of two frame times from one process to the next, one far slower, so shaders are compiled
    # afresh (a load-time pass, which would then time the compilation, gets a cache of its own that
    # an untimed run fills); and llvmpipe's rasterizer threads contend with the queue's and the
    # program's own, which the timestamps (taken on the CPU) then measure, so it runs without them.
    timing.steady_lavapipe(publishes_times=opts["repeats"] > 1)
    b = Bench(build, out, opts)
    chapter_knobs(b)
    depth_knobs(b)
    b.add(tone_map_knob(b))
    b.add(particle_knob(b))
    b.run_all()
    b.finish()
    for n in b.notes:
        print("note:", n)
    print(f"{len(b.results)} knobs, {sum(len(r) for r, _, _ in b.results.values())} rows, {b.repeats} repeats, "
          f"{b.device}; written to {out}")
    if b.failures:
        print("\n".join("FAILED: " + f for f in b.failures))
    if opts["check"] and b.failures:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
