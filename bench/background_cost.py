#!/usr/bin/env python3
"""What drawing the environment behind the scene costs: chapter 10's environment scene with
"background": "color" (the clear colour) against "environment" (background.vert/.frag after the
opaque draws), the HDR pass's GPU time from timestamps, with the timing method of bench/timing.py
(fresh processes, warm-up frames left out, the settings interleaved, the median with its 95%
interval). The scene's spheres and panel cover part of the screen, so the background is shaded
only where they leave it visible.

  background_cost.py BIN_DIR ASSETS_DIR OUTDIR [--repeats=N (7)] [--frames=N (10)] [--warmup=N (3)]

Writes OUTDIR/background.csv.
"""
import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import timing  # noqa: E402

SIZE = "640x360"
FIELDS = ["background", "size", "pass", "gpu_ms", "gpu_lo_ms", "gpu_hi_ms", "repeats", "frames", "warmup", "device",
          "driver"]


def fmt(v):
    return "" if v is None else f"{v:.4f}"


def main(argv):
    (bin_dir, assets, out), opts = timing.command_line(argv, __doc__, 3, repeats=7, frames=10, warmup=3)
    timing.steady_lavapipe()
    os.makedirs(out, exist_ok=True)
    scene = os.path.join(assets, "scenes", "environment.json")
    settings = [("color",), ("environment",)]
    device = {}

    def measure(setting, r):
        js = os.path.join(out, f".{setting[0]}-{r}.json")
        cmd = [os.path.join(bin_dir, "10_pbr"), "--headless", "--validation", "off", "--size", SIZE, "--scene", scene,
               "--background", setting[0], "--frames", str(opts["frames"] + opts["warmup"]), "--warmup",
               str(opts["warmup"]), "--dt", "0", "--timings", js]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"background_cost: {' '.join(cmd)}: {done.stderr.strip()[-300:]}")
        t = json.load(open(js))
        os.remove(js)
        device.update(device=t["device"], driver=t["driver"])
        return t["gpu_ms"]["pbr pass"]["median"]

    values = timing.interleave(settings, opts["repeats"], measure, lambda r: print(f"round {r + 1} of {opts['repeats']}"))
    with open(os.path.join(out, "background.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for (name,), runs in zip(settings, values):
            s = timing.Summary(runs)
            w.writerow(dict(background=name, size=SIZE, **{"pass": "pbr pass"}, gpu_ms=fmt(s.median),
                            gpu_lo_ms=fmt(s.lo), gpu_hi_ms=fmt(s.hi), repeats=s.n, frames=opts["frames"],
                            warmup=opts["warmup"], **device))
    print(f"written to {os.path.join(out, 'background.csv')}")


if __name__ == "__main__":
    main(sys.argv[1:])
