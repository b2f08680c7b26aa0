#!/usr/bin/env python3
"""bench/summarize.py RESULTS_DIR...: a Markdown table of the GPU pass times and CPU frame times in
each results folder's timings.txt (written by bench/chapter_timings.sh), the device named per column."""
import json
import re
import sys


def load(folder):
    text = open(f"{folder}/timings.txt").read()
    parts = re.split(r"^== (\S+)\n", text, flags=re.M)[1:]
    return {name: json.loads(body) for name, body in zip(parts[::2], parts[1::2])}


runs = [(folder, load(folder)) for folder in sys.argv[1:]]
names = sorted({name for _, run in runs for name in run})
header = "| run | " + " | ".join(f"{next(iter(r.values()))['device']}: GPU median (p95), CPU frame median" for _, r in runs) + " |"
print(header)
print("|" + " --- |" * (len(runs) + 1))
for name in names:
    cells = []
    for _, run in runs:
        if name not in run:
            cells.append("n/a")
            continue
        d = run[name]
        pass_name, g = next(iter(d["gpu_ms"].items()))
        cells.append(f"{g['median']:.3f} ms ({g['p95']:.3f}), {d['cpu_frame_ms']['median']:.3f} ms")
    print(f"| {name} | " + " | ".join(cells) + " |")
