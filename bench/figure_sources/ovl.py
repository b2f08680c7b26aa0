"""Figures of docs/src/10_pbr.md's overlay section: what the overlay costs, from committed runs of
bench/overlay_cost.py (--overlay off, --overlay on, and the build before the overlay existed)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from figures import fixed  # noqa: E402

PAGE = "docs/src/10_pbr.md"
# (name in the table's caption, run)
RUNS = [("H200", "bench/results/2026-12-25-h200-overlay"), ("lavapipe", "bench/results/2026-12-25-lavapipe-overlay")]
ORDER = ["cpu frame", "pbr pass", "tone-map pass", "overlay pass", "GPU, all passes"]


def collect(data):
    lines = []
    for name, run in RUNS:
        report = data.json(f"{run}/overlay_cost.json")
        present = {s["measure"] for s in report["settings"]}
        measures = [m for m in ORDER if m in present] + sorted(present - set(ORDER))
        settings = []
        for s in report["settings"]:
            if s["setting"] not in settings:
                settings.append(s["setting"])
        cell = {(s["setting"], s["measure"]): s for s in report["settings"]}
        lines.append(f"<sub>{name}: {report['device']}, {report['driver']}, {report['size']}, headless, "
                     f"{report['repeats']} interleaved repeats of each setting, each a fresh process; the median and "
                     f"its 95% interval, in ms. Data: `{run}/`.</sub>")
        lines.append("")
        lines.append("| setting | " + " | ".join(measures) + " |")
        lines.append("| --- |" + " --- |" * len(measures))
        for setting in settings:
            row = []
            for m in measures:
                c = cell.get((setting, m))
                row.append(f"{fixed(c['median'], 3)} [{fixed(c['lo'], 3)}, {fixed(c['hi'], 3)}]" if c else "none")
            lines.append(f"| {setting} | " + " | ".join(row) + " |")
        lines.append("")
        verdict = report.get("off_against_baseline")
        if verdict is not None:
            sep = verdict["separated"]
            lines.append(f"On {name}, `--overlay off` and the build without the overlay are "
                         + ("separated in " + ", ".join(sep) + "." if sep else
                            "not separated in any measure: their intervals overlap."))
            lines.append("")
    data.table("p10/overlay_cost.md", "\n".join(lines).rstrip() + "\n")
