#!/usr/bin/env python3
"""What chapter 10's overlay costs: the default scene rendered headless with --overlay off and
with --overlay on, and (with BASELINE_BUILD) by a build without the overlay, interleaved, with the
timing method of bench/timing.py (each repeat a fresh process whose warm-up frames are left out;
the median with its 95% interval). Per setting: the CPU time per frame (what sets the frame rate),
each pass's GPU time, and their sum.

  overlay_cost.py BUILD_DIR OUTDIR [BASELINE_BUILD_DIR] [--repeats=N (9)] [--frames=N (30)]
                  [--warmup=N (5)] [--width=N (640)] [--height=N (360)]

Writes OUTDIR/overlay_cost.csv (one row per setting and measure), OUTDIR/overlay_cost.json and
OUTDIR/overlay_cost.md. With a baseline, the verdict is whether --overlay off is separated from the
build without the overlay in any measure (it should not be: nothing of the overlay is built or
recorded then).
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import timing  # noqa: E402

PASSES = ["pbr pass", "tone-map pass", "overlay pass"]


def main(argv):
    positional = [a for a in argv if not a.startswith("--")]
    args, o = timing.command_line(argv, __doc__, len(positional) if len(positional) in (2, 3) else 2, repeats=9,
                                  frames=30, warmup=5, width=640, height=360)
    build, out = args[0], args[1]
    base = args[2] if len(args) == 3 else None
    timing.steady_lavapipe()
    os.makedirs(os.path.join(out, "json"), exist_ok=True)
    settings = ([("no overlay (baseline build)", base, [])] if base else []) + [
        ("--overlay off", build, ["--overlay", "off"]), ("--overlay on", build, ["--overlay", "on"])]
    tmp = tempfile.mkdtemp()
    failures, device = [], {}

    def measure(s, r):
        name, b, flags = s
        js = os.path.join(out, "json", f"{settings.index(s)}-{r}.json")
        cmd = [os.path.join(b, "bin", "10_pbr"), "--validation", "off", "--headless", "--size",
               f"{o['width']}x{o['height']}", "--frames", str(o["frames"] + o["warmup"]), "--warmup",
               str(o["warmup"]), "--dt", "0.01", "--timings", js, "--output", os.path.join(tmp, "frame.png")] + flags
        j = timing.timed_run(cmd, js, name, failures, device)
        if not j:
            return None
        values = {"cpu frame": j["cpu_frame_ms"]["median"]}
        for p in PASSES:
            if p in j["gpu_ms"]:
                values[p] = j["gpu_ms"][p]["median"]
        values["GPU, all passes"] = sum(values[p] for p in PASSES if p in values)
        return values

    results = timing.interleave(settings, o["repeats"], measure,
                                lambda r: print(f"round {r + 1} of {o['repeats']} done", flush=True))
    if failures:
        print("\n".join(failures))
        return 1
    measures = ["cpu frame"] + PASSES + ["GPU, all passes"]
    rows, report = [], {"device": device.get("device"), "driver": device.get("driver"),
                        "size": f"{o['width']}x{o['height']}", "repeats": o["repeats"], "settings": []}
    summaries = {}
    for (name, _, _), runs in zip(settings, results):
        for m in measures:
            got = [v[m] for v in runs if v and m in v]
            if not got:
                continue
            t = timing.Summary(got)
            summaries[(name, m)] = t
            rows.append(dict(setting=name, measure=m, median_ms=f"{t.median:.4f}", lo_ms=f"{t.lo:.4f}",
                             hi_ms=f"{t.hi:.4f}", repeats=t.n, device=device.get("device"),
                             driver=device.get("driver"), size=report["size"]))
            report["settings"].append(dict(setting=name, measure=m, median=t.median, lo=t.lo, hi=t.hi, n=t.n))
    verdict = None
    if base:
        separated = [m for m in measures if ("--overlay off", m) in summaries and ("no overlay (baseline build)", m)
                     in summaries and summaries[("--overlay off", m)].separated_from(
                         summaries[("no overlay (baseline build)", m)])]
        verdict = dict(separated=separated)
        report["off_against_baseline"] = verdict
    timing.write_results(out, "overlay_cost", rows, report)
    with open(os.path.join(out, "overlay_cost.md"), "w") as f:
        f.write(f"Overlay cost on {device.get('device')} ({device.get('driver')}), {report['size']}, "
                f"{o['repeats']} interleaved repeats, medians in ms with their 95% intervals\n\n")
        f.write("| setting | " + " | ".join(measures) + " |\n| --- |" + " --- |" * len(measures) + "\n")
        for name, _, _ in settings:
            cells = [summaries[(name, m)].text(3) if (name, m) in summaries else "none" for m in measures]
            f.write(f"| {name} | " + " | ".join(cells) + " |\n")
    print(open(os.path.join(out, "overlay_cost.md")).read())
    if verdict is not None:
        print("--overlay off against the build without the overlay: " +
              ("separated in " + ", ".join(verdict["separated"]) if verdict["separated"] else "not separated in any measure"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
