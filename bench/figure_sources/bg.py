"""Figures of docs/src/10_pbr_environment.md's background section: what drawing the environment
behind chapter 10's environment scene costs, from a committed run of bench/background_cost.py."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from figures import fixed  # noqa: E402

PAGE = "docs/src/10_pbr_environment.md"
RUN = "bench/results/2026-12-18-lavapipe/background"


def collect(data):
    rows = {r["background"]: r for r in data.csv(f"{RUN}/background.csv")}
    colour, env = rows["color"], rows["environment"]

    def cell(r):
        lo, hi = r["gpu_lo_ms"], r["gpu_hi_ms"]
        interval = f" [{fixed(float(lo), 3)}, {fixed(float(hi), 3)}]" if lo and hi else ""
        return f"{fixed(float(r['gpu_ms']), 3)}{interval}"

    separated = colour["gpu_hi_ms"] and env["gpu_lo_ms"] and float(env["gpu_lo_ms"]) > float(colour["gpu_hi_ms"])
    ratio = float(env["gpu_ms"]) / float(colour["gpu_ms"])
    text = [f"<sub>{env['device']}, {env['driver']}; {RUN.split('/')[2][:10]}; {env['size']}, {env['frames']} frames "
            f"after {env['warmup']} of warm-up per process; {env['repeats']} interleaved repeats, each a fresh process; "
            f"the median and its 95% interval, in ms. Data: `{RUN}/`.</sub>", "",
            "| background | HDR pass, GPU ms |", "| --- | --- |",
            f"| color (the clear colour) | {cell(colour)} |",
            f"| environment | {cell(env)} |", "",
            f"The environment costs {fixed(ratio, 2)}x the pass without it"
            + ("." if separated else ", which these repeats do not separate from no cost at all.")]
    data.table("p10/background.md", "\n".join(text))
