"""Figures of docs/src/numerics.md: the numerics harness (tests/numerics/numerics.cpp) on lavapipe
and on the H200 (a run before the fixes it led to), its older run on the H100, the hard-case scenes
of chapter 10 on all three, and the integrators' order from the accuracy benchmark."""
import os
import re
import sys
from decimal import ROUND_HALF_UP, Decimal

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import figures  # noqa: E402
from figures import sci, sig  # noqa: E402

PAGE = "docs/src/numerics.md"
# The harness's run on lavapipe through bench/numerics_gpu.sh: numerics.txt is its stdout,
# numerics.md its report, albedo.csv its albedo grid.
LAVAPIPE = "bench/results/2026-12-18-lavapipe/numerics"
# The planted bugs, run again once the harness had more of them (same machine and Mesa).
PLANTED = "bench/results/2026-12-24-lavapipe/numerics"
# One run on the H100 of an older version of the harness: it printed no float controls and no fp16
# line, and stopped at the colour checks.
H100 = "bench/results/2026-12-14-h100/numerics.txt"
# The harness on the H200 through bench/numerics_gpu.sh, and its re-run on the same device and build.
H200 = f"{figures.H200}/numerics"
H200_RERUN = f"{figures.H200}/numerics-rerun"
# The harness on the H200 again, after the fixes that run led to (its README names the commit).
H200_FIXED = "bench/results/2026-12-24-h200-fixes/numerics"
# The hard-case scenes of chapter 10, rendered by bench/pbr_gpu.sh on each device.
SCENES = {"lavapipe": "bench/results/2026-12-18-lavapipe/pbr", "h100": "bench/results/2026-12-14-h100/pbr",
          "h200": f"{figures.H200}/pbr"}
# The accuracy benchmark's particle integrators (error after 2 s against the closed form).
INTEGRATORS = "bench/results/2026-12-18-lavapipe/accuracy/particle_integrators.csv"

NUMBER = r"([-+0-9.eE]+|nan|inf)"
WORDS = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight", 9: "nine",
         10: "ten"}


def find(data, rel, pattern):
    """The groups of the first line of `rel` that matches `pattern` (NUMBER stands in for `#`)."""
    regex = "^" + re.escape(pattern).replace(re.escape("#"), NUMBER) + "$"
    m = re.search(regex, data.text(rel), re.M)
    if not m:
        raise SystemExit(f"bench/figures.py: {rel}: no line reads like {pattern!r}")
    return m.groups()


def claim(ok, says, rel):
    """A statement of the page that the data must bear out; when it stops doing so the page needs
    new words, not a new number."""
    if not ok:
        raise SystemExit(f"bench/figures.py: {PAGE} says {says}, which {rel} no longer shows")


def thousands(v):
    return f"{int(v):,}"


def words(n):
    return WORDS.get(int(n), str(int(n)))


def short_e(v, digits=2):
    """1.2e-5, as the page writes small numbers in prose."""
    m, e = f"{float(v):.{digits - 1}e}".split("e")
    return f"{m}e{int(e)}"


def half_up(text, digits):
    """A value as printed, rounded half up (230.5 -> 231) to `digits` decimals."""
    q = Decimal(1).scaleb(-digits)
    return str(Decimal(text).quantize(q, rounding=ROUND_HALF_UP))


def gpu_number(v, digits=3):
    """A number as the H200 columns write it: plain where it has few digits, else as a power of ten."""
    v = float(v)
    return sig(v, digits) if v == 0 or 0.01 <= abs(v) < 1000 else sci(v, digits)


def fraction(v):
    """A share of the light in words where it is near a simple fraction, else a percentage."""
    for f, w in ((1 / 4, "a quarter"), (1 / 3, "a third"), (1 / 2, "half"), (2 / 3, "two thirds")):
        if abs(v - f) < 0.025:
            return w
    return f"{100 * v:.0f}%"


def run_line(data, rel):
    """Device and driver from the harness's first line: 'numerics on DEVICE (DRIVER)'."""
    line = data.match(rel, r"^numerics on (.+)$")
    m = re.match(r"(.+?) \(llvmpipe (Mesa [\d.]+)", line) or re.match(r"(.+?) \(NVIDIA ([\d.]+)\)$", line)
    if not m:
        raise SystemExit(f"bench/figures.py: {rel}: no device and driver in {line!r}")
    date = re.search(r"\d{4}-\d{2}-\d{2}", rel).group(0)
    return m.group(1), m.group(2), date


def caption(device, driver, date, what, source):
    return f"<sub>{device}, {driver}, {date}: {what} (`{source}`).</sub>\n\n"


def harness(data):
    txt = f"{LAVAPIPE}/numerics.txt"
    device, driver, date = run_line(data, txt)
    one_run = lambda source: caption(device, driver, date, "one run of the harness", source)  # noqa: E731
    j = data.json(f"{LAVAPIPE}/numerics.json")
    sh = j["shading"]
    totals = sh["totals"]

    # The inputs, their families and their coverage.
    data.fig("num.inputs", thousands(sh["inputs"]))
    data.fig("num.families", words(len(sh["families"])))
    stratified = sh["families"][0]
    claim(stratified["family"].startswith("stratified") and stratified["inputs"] >= 10**6,
          "the first family is the stratified one, with 10^6 inputs", f"{LAVAPIPE}/numerics.json")
    data.fig("num.stratified", thousands(stratified["inputs"]))
    distinct = sh["coverage"]["distinct"]
    data.fig("num.distinct-min", thousands(min(distinct.values())))
    data.fig("num.nonzero-share", f"{100 * sh['coverage']['nonzero_share']:.0f}%")
    data.fig("num.stratified-nonzero", f"{100 * stratified['nonzero_reference'] / stratified['inputs']:.0f}%")
    claim(totals["non_finite"] == 0 and totals["not_black"] == 0 and totals["out_of_bound"] == 0
          and totals["falloff_out"] == 0, "every value of ours is finite, black where the contract says, and within "
          "its bound", f"{LAVAPIPE}/numerics.json")
    data.fig("num.worst", sig(sh["worst_of_bound"], 2))
    gpu = figures.h200(data)
    hj = data.json(f"{H200}/numerics.json")
    hfam = {f["family"]: f for f in hj["shading"]["families"]}
    claim(set(hfam) == {f["family"] for f in sh["families"]}, "both devices ran the same families",
          f"{H200}/numerics.json")
    lines = ["| family | inputs | reference not 0 | the guide's code: NaN or Inf | H200: ours outside the bound | "
             "H200: the guide's NaN or Inf |", "| --- | --- | --- | --- | --- | --- |"]
    for f in sh["families"]:
        g = hfam[f["family"]]
        claim(g["inputs"] == f["inputs"], "both devices ran the same inputs", f"{H200}/numerics.json")
        lines.append(f"| {f['family']} | {thousands(f['inputs'])} | {thousands(f['nonzero_reference'])} | "
                     f"{thousands(f['guide_non_finite'])} | {thousands(g['out_of_bound'])} | "
                     f"{thousands(g['guide_non_finite'])} |")
    h200_caption = (f"H200 columns: {gpu['label']}: one run of the harness (`{H200}/numerics.json`), "
                    f"{gpu['before']}.")
    data.table("numerics/families.md", one_run(f"{LAVAPIPE}/numerics.json") + f"<sub>{h200_caption}</sub>\n\n"
               + "\n".join(lines))

    # The guide's failures, once per cause.
    causes = sh["guide_causes"]
    claim(all(c["cause"] != "other" for c in causes), "every failure of the guide's code has a named cause",
          f"{LAVAPIPE}/numerics.json")
    data.fig("num.guide-nonfinite", thousands(totals["guide_non_finite"]))
    data.fig("num.guide-causes", words(len(causes)))
    hcauses = {c["cause"]: c for c in hj["shading"]["guide_causes"]}
    lines = ["| why the guide's code gives NaN or Inf | inputs | families of inputs where it occurs | H200: inputs | "
             "H200: families |", "| --- | --- | --- | --- | --- |"]
    for c in sorted(causes, key=lambda c: -c["inputs"]):
        g = hcauses.get(c["cause"], {"inputs": 0, "families": []})
        lines.append(f"| {c['cause']} | {thousands(c['inputs'])} | {len(c['families'])} | {thousands(g['inputs'])} | "
                     f"{len(g['families'])} |")
    claim(set(hcauses) <= {c["cause"] for c in causes}, "the H200's causes are lavapipe's", f"{H200}/numerics.json")
    data.table("numerics/guide_causes.md", one_run(f"{LAVAPIPE}/numerics.json") + f"<sub>{h200_caption}</sub>\n\n"
               + "\n".join(lines))
    strat_guide = stratified["guide_non_finite"]
    data.fig("num.guide-stratified", "none" if strat_guide == 0 else thousands(strat_guide))

    # The old count, on the earlier harness's inputs, and the corrected one on the same inputs.
    old_txt = f"{LAVAPIPE}/earlier_harness.txt"
    old_inputs, _nf, _out, _worst, old_guide = find(
        data, old_txt, "# inputs: # non-finite outputs of ours, # outside the precision bound (worst: # of the bound); "
                       "the guide's functions: # inputs with NaN or Inf")
    old_rows = re.findall(r"^\| (.*?) \| (\d+) \|$", data.text(f"{LAVAPIPE}/earlier_harness.md"), re.M)
    at_surface = sum(int(n) for where, n in old_rows if "light at the surface" in where)
    claim(sum(int(n) for _w, n in old_rows) == int(old_guide), "the earlier table adds up to its count",
          f"{LAVAPIPE}/earlier_harness.md")
    specials = next(f for f in sh["families"] if f["family"] == "the earlier special geometries")
    grid = sh["earlier_grid"]
    corrected = grid["guide_non_finite"] + specials["guide_non_finite"]
    claim(grid["cells"] + specials["inputs"] == int(old_inputs), "the earlier grid and geometries are the earlier inputs",
          f"{LAVAPIPE}/numerics.json")
    claim(set(grid["by_cause"]) <= {c["cause"] for c in causes if c["cause"].startswith("roughness")},
          "the corrected count on the earlier inputs is the roughness cause alone", f"{LAVAPIPE}/numerics.json")
    data.fig("num.old-inputs", thousands(old_inputs))
    data.fig("num.old-guide", thousands(old_guide))
    data.fig("num.old-at-surface", thousands(at_surface))
    data.fig("num.old-rest", thousands(int(old_guide) - at_surface))
    data.fig("num.corrected-guide", thousands(corrected))

    # fp16.
    h = j["fp16"]
    claim(h["non_finite"] == 0 and h["not_black"] == 0 and h["out_of_bound"] == 0,
          "fp16 is finite and within its bound everywhere", f"{LAVAPIPE}/numerics.json")
    g = hj["fp16"]
    claim(g["inputs"] == h["inputs"], "both devices ran the same fp16 inputs", f"{H200}/numerics.json")
    data.table("numerics/fp16.md", one_run(f"{LAVAPIPE}/numerics.json") + f"<sub>{h200_caption}</sub>\n\n" + "\n".join([
        f"| over the {thousands(h['inputs'])} inputs | fp16, fp16's floors | fp16, float's floors | "
        "H200: fp16, fp16's floors | H200: fp16, float's floors |",
        "| --- | --- | --- | --- | --- |",
        f"| inputs with NaN or Inf | {h['non_finite']} | {thousands(h['float_floors_non_finite'])} | "
        f"{g['non_finite']} | {thousands(g['float_floors_non_finite'])} |",
        f"| outside the fp16 bound | {h['out_of_bound']} (worst: {sig(h['worst_of_bound'], 2)} of the bound) | | "
        f"{thousands(g['out_of_bound'])} (worst: {gpu_number(g['worst_of_bound'])} of the bound) | |",
        f"| relative error, roughness >= 0.25, values above 0.01 | median {sci(h['median_relative'], 2)}, worst "
        f"{sci(h['worst_relative'], 2)} | | median {gpu_number(g['median_relative'], 2)}, worst "
        f"{gpu_number(g['worst_relative'], 2)} | |",
        f"| inputs fp16 cannot hold (only finiteness checked) | {thousands(h['bound_not_checked'])} | | "
        f"{thousands(g['bound_not_checked'])} | |",
    ]))

    # Colour.
    c = j["colour"]
    data.fig("num.colour-values", thousands(c["inputs"]))
    data.fig("num.colour-outputs", thousands(c["outputs"]))
    data.fig("num.pow22-error", sig(c["guide_decode_worst"], 2))
    claim(c["non_finite"] == 0 and c["out_of_bound"] == 0,
          "every colour output is finite, in [0, 1] and within its bound or contract", f"{LAVAPIPE}/numerics.json")

    # The integrators, and (1 - e^(-kh)) / k.
    g = j["integrators"]
    data.fig("num.int-states", thousands(g["states"]))
    data.fig("num.int-worst", sig(g["worst_of_bound"], 2))
    data.fig("num.int-expected", thousands(g["expected_non_finite"]))
    claim(g["non_finite"] == 0 and g["out_of_bound"] == 0,
          "no step is non-finite where float can be finite and none is outside its bound", f"{LAVAPIPE}/numerics.json")
    claim(g["decay_worst"] <= 1e-3, "no state of the guarded form is off by more than 1e-3", f"{LAVAPIPE}/numerics.json")
    hg = hj["integrators"]
    claim(hg["decay_states"] == g["decay_states"], "both devices ran the same decay states", f"{H200}/numerics.json")
    claim(hg["decay_worst"] <= 1e-3, "no state of the guarded form is off by more than 1e-3 on the H200",
          f"{H200}/numerics.json")
    head = one_run(f"{LAVAPIPE}/numerics.json") + f"<sub>{h200_caption}</sub>\n\n"
    data.table("numerics/decay.md", head + "\n".join([
        f"| (1 − e^(−kh)) / k over the {thousands(g['decay_states'])} states with drag and kh from 10⁻¹² to 10⁶ | "
        "largest relative error | states off by more than 10⁻³ | H200: largest relative error | "
        "H200: states off by more than 10⁻³ |",
        "| --- | --- | --- | --- | --- |",
        f"| guarded (series below kh = 0.1) | {sci(g['decay_worst'], 2)} | 0 | {sci(hg['decay_worst'], 2)} | 0 |",
        f"| naive | {sci(g['naive_worst'], 2)} | {thousands(g['naive_over_1e-3'])} | "
        f"{gpu_number(hg['naive_worst'], 2)} | {thousands(hg['naive_over_1e-3'])} |",
    ]))

    # The directional albedo.
    a = j["albedo"]
    rows = data.csv(f"{LAVAPIPE}/albedo.csv")
    top = max(rows, key=lambda r: float(r["albedo"]))
    claim(abs(float(top["albedo"]) - a["max_albedo"]) < 1e-6, "the albedo grid's largest cell is the harness's maximum",
          f"{LAVAPIPE}/albedo.csv")
    claim(a["max_albedo"] <= 1.0, "no albedo cell exceeds 1", f"{LAVAPIPE}/numerics.json")
    data.fig("num.albedo-max", sig(a["max_albedo"], 4))
    floor = float(top["roughness"]) < 0.045  # the shading clamps roughness to 0.045
    data.fig("num.albedo-max-where", f"at N.V = {sig(top['n_dot_v'], 2)} "
             + ("on the roughness floor" if floor else f"at roughness {sig(top['roughness'], 2)}"))
    data.fig("num.albedo-vs-double", short_e(a["worst_relative"], 2))
    grid = {(r["n_dot_v"], r["roughness"]): float(r["albedo"]) for r in rows}
    axis = sorted({r["n_dot_v"] for r in rows}, key=float)
    picks = [axis[0], axis[len(axis) // 2 - 1], axis[-1]]  # the grazing, middle and normal rows
    head = [f"{sig(picks[0], 2)} (clamped to 0.045)"] + [sig(p, 2) for p in picks[1:]]
    lines = ["| N.V (rows), roughness (columns) | " + " | ".join(head) + " |", "| --- | --- | --- | --- |"]
    for nv in picks:
        lines.append(f"| {sig(nv, 2)} | " + " | ".join(f"{grid[(nv, r)]:.3f}" for r in picks) + " |")
    hgrid = {(r["n_dot_v"], r["roughness"]): float(r["albedo"]) for r in data.csv(f"{H200}/albedo.csv")}
    claim(set(hgrid) == set(grid), "both devices computed the same albedo grid", f"{H200}/albedo.csv")
    apart = max(abs(hgrid[k] - grid[k]) for k in grid)
    data.table("numerics/albedo.md", one_run(f"{LAVAPIPE}/albedo.csv") + "\n".join(lines) + "\n\n"
               f"<sub>The H200's grid differs from this one by at most {short_e(apart, 1)} in any of its {len(grid)} "
               f"cells: {gpu['label']}, {gpu['before']} (`{H200}/albedo.csv`).</sub>")
    data.fig("num.albedo-rough-normal", fraction(grid[(picks[-1], picks[-1])]))
    data.fig("num.albedo-smooth-grazing", f"{100 * grid[(picks[0], picks[0])]:.0f}%")

    # The weak white furnace and the smooth limit.
    data.fig("num.furnace-gpu", sci(a["furnace_gpu"], 2))
    data.fig("num.furnace-converged", sci(a["furnace_converged"], 2))
    data.fig("num.smith-smooth-lowest", f"{a['smooth_lowest']:.4f}")
    data.fig("num.smith-smooth-converged", f"{a['smooth_converged_lowest']:.4f}")
    data.fig("num.smith-smooth-worst", sci(a["smooth_worst"], 2))
    data.fig("num.schlick-grazing", sig(a["schlick_lowest_nv"], 2))

    # The planted bugs.
    planted = data.text(f"{PLANTED}/planted.txt")
    lines = ["| bug planted in a copy of the shaders | what the harness reports |", "| --- | --- |"]
    caught = re.findall(r"^ok   (.+?): exit 1; (.+)$", planted, re.M)
    claim(re.search(r"^(\d+) of \1 planted bugs caught; the copy without one passes; (\d+) of \2 conformant "
                    r"rewrites pass$", planted, re.M) is not None,
          "every planted bug is caught and every conformant rewrite passes", f"{PLANTED}/planted.txt")
    for name, what in caught:
        lines.append(f"| {name} | {what} |")
    for name in re.findall(r"^ok   (.+?): exit 0$", planted, re.M):
        if name != "nothing planted":
            lines.append(f"| (must pass) {name} | passes |")
    data.table("numerics/planted.md", caption(device, driver, "2026-12-24", "one run of tests/tools/numerics_planted.py",
                                              f"{PLANTED}/planted.txt") + "\n".join(lines))

    # The integrators' orders against the true motion.
    orders = data.text(f"{LAVAPIPE}/orders.txt")
    found = re.findall(r"^== (\S+) (\S+)\n(?:.*\n)*?\S+: measured order ([0-9.]+)", orders, re.M)
    theory = {"euler": (1, 1), "semi-implicit": (1, 1), "verlet": (2, 2), "rk4": (4, 2)}
    table = {}
    for scene, integrator, measured in found:
        table[(integrator, scene)] = float(measured)
    lines = ["| integrator | order without drag (theory) | with drag, split around the step (theory) |",
             "| --- | --- | --- |"]
    for integrator, (plain, drag) in theory.items():
        m0, m1 = table[(integrator, "orbit_order")], table[(integrator, "orbit_drag_order")]
        claim(abs(m0 - plain) <= 0.3 and abs(m1 - drag) <= 0.3, f"{integrator} converges at its order",
              f"{LAVAPIPE}/orders.txt")
        lines.append(f"| {integrator} | {m0:.2f} ({plain}) | {m1:.2f} ({drag}) |")
    data.table("numerics/orders.md", caption(device, driver, date, "one run of bench/particle_orders.sh",
                                             f"{LAVAPIPE}/orders.txt") + "\n".join(lines))
    return int(old_guide)


def h200(data):
    """The harness on the H200, before the fixes it led to: what failed there, beside lavapipe's run."""
    gpu = figures.h200(data)
    txt, js = f"{H200}/numerics.txt", f"{H200}/numerics.json"
    claim(data.text(txt) == data.text(f"{H200_RERUN}/numerics.txt")
          and data.text(js) == data.text(f"{H200_RERUN}/numerics.json"),
          "the harness's re-run on the H200 gave the same output", H200_RERUN)
    device, driver, _date = run_line(data, txt)
    claim(device == gpu["device"], "the harness ran on the device of the run's report", txt)
    lj, hj = data.json(f"{LAVAPIPE}/numerics.json"), data.json(js)
    controls = lambda rel: data.match(rel, r"^float controls \(fp32\): (.+)$")  # noqa: E731
    hs, ls = hj["shading"], lj["shading"]
    out_families = [f for f in hs["families"] if f["out_of_bound"]]
    claim(len(out_families) == 1 and out_families[0]["out_of_bound"] == hs["totals"]["out_of_bound"],
          "every shading value outside the bound on the H200 is in one family", js)
    data.fig("num.h200.device", f"{gpu['device']} (driver {gpu['driver']}, Vulkan {gpu['vulkan']})")
    data.fig("num.h200.commit", gpu["commit"])
    data.fig("num.h200.out", thousands(hs["totals"]["out_of_bound"]))
    data.fig("num.h200.out-family", out_families[0]["family"])
    data.fig("num.h200.out-family-inputs", thousands(out_families[0]["inputs"]))
    data.fig("num.h200.fp16-out", thousands(hj["fp16"]["out_of_bound"]))
    colour = re.findall(r"^  colour function (\d+) at (\S+): (\S+)$", data.text(txt), re.M)
    claim(len(colour) == hj["colour"]["non_finite"] and {f for f, _, _ in colour} == {"2"},
          "the colour outputs outside [0, 1] on the H200 are all Reinhard's (function 2)", txt)
    claim(all(float(y) > 1 for _, _, y in colour), "those outputs are above 1", txt)
    data.fig("num.h200.colour-bad", thousands(len(colour)))
    data.fig("num.h200.colour-at", " and ".join(short_e(x, 1) for _, x, _ in colour))
    data.fig("num.h200.colour-gave", " and ".join(sorted({y for _, _, y in colour})))
    fp32_controls = controls(txt)
    claim("DenormPreserve not offered" in fp32_controls, "the H200 does not offer DenormPreserve for fp32", txt)

    fj = data.json(f"{H200_FIXED}/numerics.json")
    claim(fj["device"] == hj["device"], "the run after the fixes is on the same device", f"{H200_FIXED}/numerics.json")
    claim(fj["shading"]["inputs"] == hj["shading"]["inputs"], "the run after the fixes has the same inputs",
          f"{H200_FIXED}/numerics.json")

    def row(what, lav, gpu_value, fixed_value):
        return f"| {what} | {lav} | {gpu_value} | {fixed_value} |"

    def shading(j):
        s = j["shading"]["totals"]
        return (f"{s['non_finite']} non-finite; {thousands(s['out_of_bound'])} outside the bound (worst: "
                f"{gpu_number(j['shading']['worst_of_bound'])} of it)")

    def fp16(j):
        f = j["fp16"]
        return (f"{f['non_finite']} non-finite; {thousands(f['out_of_bound'])} outside the fp16 bound (worst: "
                f"{gpu_number(f['worst_of_bound'])} of it)")

    def colour_of(j):
        c = j["colour"]
        return f"{c['non_finite']} non-finite or outside [0, 1]; {c['out_of_bound']} outside the bound"

    def integrators(j):
        g = j["integrators"]
        return (f"{g['non_finite']} non-finite; {g['out_of_bound']} outside the bound (worst: "
                f"{sig(g['worst_of_bound'], 2)})")

    verdict = lambda rel: data.match(rel, r"^numerics: (.+)$") if re.search(r"^numerics: ", data.text(rel), re.M) \
        else "passed"  # noqa: E731
    lav_device, lav_driver, lav_date = run_line(data, f"{LAVAPIPE}/numerics.txt")
    lines = [f"<sub>lavapipe: {lav_device}, {lav_driver}, {lav_date}, one run (`{LAVAPIPE}/`). H200: {gpu['label']}, "
             f"one run and its re-run, identical (`{H200}/`, `{H200_RERUN}/`), {gpu['before']}. "
             f"H200 after the fixes: the same device, one run of the code after them (`{H200_FIXED}/`).</sub>", "",
             "| over the same inputs | lavapipe | H200 | H200 after the fixes |", "| --- | --- | --- | --- |",
             row("float controls (fp32)", controls(f"{LAVAPIPE}/numerics.txt"), fp32_controls,
                 controls(f"{H200_FIXED}/numerics.txt")),
             row(f"our shading functions, {thousands(ls['inputs'])} inputs", shading(lj), shading(hj), shading(fj)),
             row("the guide's code: inputs with NaN or Inf", thousands(ls["totals"]["guide_non_finite"]),
                 thousands(hs["totals"]["guide_non_finite"]), thousands(fj["shading"]["totals"]["guide_non_finite"])),
             row(f"fp16, {thousands(lj['fp16']['inputs'])} inputs", fp16(lj), fp16(hj), fp16(fj)),
             row(f"the colour functions, {thousands(lj['colour']['outputs'])} outputs", colour_of(lj), colour_of(hj),
                 colour_of(fj)),
             row(f"the integrators, {thousands(lj['integrators']['states'])} states", integrators(lj), integrators(hj),
                 integrators(fj)),
             row("the directional albedo: largest cell; difference from double",
                 f"{sig(lj['albedo']['max_albedo'], 4)}; {short_e(lj['albedo']['worst_relative'], 2)}",
                 f"{sig(hj['albedo']['max_albedo'], 4)}; {short_e(hj['albedo']['worst_relative'], 2)}",
                 f"{sig(fj['albedo']['max_albedo'], 4)}; {short_e(fj['albedo']['worst_relative'], 2)}"),
             row("the harness's verdict", verdict(f"{LAVAPIPE}/numerics.txt"), verdict(txt),
                 verdict(f"{H200_FIXED}/numerics.txt"))]
    data.table("numerics/h200.md", "\n".join(lines))


def h100(data, lavapipe_guide):
    _device, _driver, _date = run_line(data, H100)
    _inputs, nonfinite, out, worst, guide = find(
        data, H100, "# inputs: # non-finite outputs of ours, # outside the precision bound (worst: # of the bound); "
                    "the guide's functions: # inputs with NaN or Inf")
    claim(int(nonfinite) == 0 and int(out) == 0, "our functions stayed finite and within their bounds on the H100", H100)
    data.fig("num.h100-worst", sig(worst, 2))
    data.fig("num.h100-guide-nonfinite", thousands(guide))
    fewer = lavapipe_guide - int(guide)
    claim(fewer != 0, "the two devices differ in the guide's NaN count", f"{LAVAPIPE}/numerics.txt")
    data.fig("num.h100-guide-vs-lavapipe", f"{words(abs(fewer))} {'fewer' if fewer > 0 else 'more'}")
    _f, at, got = find(data, H100, "  colour function # out of bound at #: #")
    data.fig("num.h100-colour-at", short_e(at, 2))
    data.fig("num.h100-colour-gave", sig(got, 2))
    _values, bad, _out, _decode = find(
        data, H100, "colour functions over # values: # outputs non-finite or outside [0, 1], # outside the bound; "
                    "decoding with pow(x, 2.2) is off by up to #")
    data.fig("num.h100-colour-outside", words(bad))


def scenes(data):
    """Largest luminance of each hard case, lavapipe / H100, as pbr_reference --finite printed it."""
    found, runs = {}, {}
    for dev, folder in SCENES.items():
        j = data.json(f"{folder}/json/default.json")
        runs[dev] = (j["device"], re.sub(r"^(llvmpipe|NVIDIA) | \(LLVM [\d.]+\)$", "", j["driver"]))
        for r in data.csv(f"{folder}/hard_cases.csv"):
            m = re.search(r"(\d+) channel\(s\) not finite or negative, largest luminance (\S+) \(bound", r["finite_check"])
            if m:
                found[(dev, r["scene"], r["format"], r["brdf"])] = (int(m.group(1)), m.group(2))
    ours_bad = [k for k, (n, _) in found.items() if k[3] == "ours" and n]
    claim(not ours_bad, "ours is finite in every hard case", "the hard_cases.csv files")

    def one(value, digits):
        bad, lum = value
        if bad:
            return f"**NaN** at the centre, {half_up(lum, 0)} elsewhere"
        if float(lum) == 65504:
            return "65504 (clamped)"
        return sci(lum, 2) if digits is None else half_up(lum, digits)

    def cell(scene, fmt, brdf, digits, note=""):
        per = [found.get((dev, scene, fmt, brdf)) for dev in SCENES]
        text = [one(v, digits) if v else "—" for v in per]
        if len(set(text)) == 1 and ("clamped" in text[0] or "NaN" in text[0]):
            return text[0] + note
        return " / ".join(text) + note

    rows = [
        ("grazing", "the camera 1 mm above a 100 m plane, N·V → 0", (2, 2, 2), ""),
        ("light_on_surface", "a point light touching a sphere", (0, 0, 0), ""),
        ("mirror_highlight", "roughness 0, N = V = L exactly at the centre pixel", (0, 0, 0), ""),
        ("sun_fp16", "a 10⁵ W/m² sun on a smooth sphere", (0, None, 0), " (no highlight)"),
        ("normal_away", "a normal map tilted 80° away from a viewer above", (2, 2, 1), ""),
        ("degenerate", "a zero-area triangle and a collapsed UV mapping", (2, 2, 2), ""),
    ]
    names = {"light_on_surface": "light on surface", "mirror_highlight": "mirror highlight",
             "sun_fp16": "sun in RGBA16F", "normal_away": "normal away"}
    (ld, lv), (hd, hv) = runs["lavapipe"], runs["h100"]
    gpu = figures.h200(data)
    lines = ["| scene | what is hard | ours, RGBA16F | ours, RGBA32F | the guide's, RGBA32F |",
             "| --- | --- | --- | --- | --- |"]
    for scene, what, (d16, d32, dg), note in rows:
        lines.append(f"| {names.get(scene, scene)} | {what} | {cell(scene, 'rgba16f', 'ours', d16)} | "
                     f"{cell(scene, 'rgba32f', 'ours', d32)} | {cell(scene, 'rgba32f', 'guide', dg, note)} |")
    gaps = " —: that device's run has no value." if any("—" in line for line in lines) else ""
    claim(runs["h200"] == (gpu["device"], gpu["driver"]), "the scenes ran on the H200 of the run's report",
          SCENES["h200"])
    head = (f"<sub>lavapipe / H100 / H200. lavapipe: {ld}, {lv}, one run of `bench/pbr_gpu.sh` ({SCENES['lavapipe']}); "
            f"H100: {hd}, driver {hv}, one run on 2026-12-14 ({SCENES['h100']}); H200: {gpu['label']}, one run "
            f"({SCENES['h200']}), {gpu['before']}; each `hard_cases.csv`.{gaps}</sub>\n\n")
    data.table("numerics/scenes.md", head + "\n".join(lines))
    touching = {dev: float(found[(dev, "light_on_surface", "rgba32f", "guide")][1]) for dev in SCENES}
    claim(touching["h200"] < min(touching["lavapipe"], touching["h100"]),
          "the guide's peak for the light on the surface is lower on the H200 than on the other two",
          f"{SCENES['h200']}/hard_cases.csv")
    mirror = {found[(dev, "mirror_highlight", "rgba32f", "ours")][1] for dev in SCENES}
    claim(len(mirror) == 1, "the mirror's peak is the same on every device", "the hard_cases.csv files")
    data.fig("num.mirror-peak", half_up(mirror.pop(), 0))


def order(data):
    """Error at 1 substep over error at 4: 16 for a second-order integrator."""
    for name in ("verlet", "rk4"):
        one = float(data.row(INTEGRATORS, setting=f"{name} x1")["physical"])
        four = float(data.row(INTEGRATORS, setting=f"{name} x4")["physical"])
        data.fig(f"num.order-{name}", f"{one / four:.0f}")


def collect(data):
    guide = harness(data)
    h200(data)
    h100(data, guide)
    scenes(data)
    order(data)
