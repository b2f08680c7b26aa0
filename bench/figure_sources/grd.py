"""Figures of docs/src/10_pbr_brdf.md's guard-cost paragraph: the PBR pass with the numerical
guards against the same shaders with BRDF_GUARDS 0, from committed runs of bench/guard_cost.py on
lavapipe and on the H200 (twice: this code, and the code before the normal map's normal went
through normalizeFinite; each run's README says which commit it measured)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from figures import fixed  # noqa: E402

PAGE = "docs/src/10_pbr_brdf.md"
RUNS = [("lavapipe", "bench/results/2026-12-24-lavapipe/guard_cost", "this code"),
        ("H200", "bench/results/2026-12-24-h200-guards/guard_cost", "this code"),
        ("H200 before", "bench/results/2026-12-24-h200-fixes/guard_cost",
         "877a689, before the normals' guards moved to the vertex shader")]


def collect(data):
    lines = []
    for name, run, code in RUNS:
        rows = data.csv(f"{run}/guard_cost.csv")
        report = data.json(f"{run}/guard_cost.json")
        first = rows[0]
        lines.append(f"<sub>{name}: {first['device']}, {first['driver']}, {first['size']}, {first['repeats']} "
                     f"interleaved repeats of each build, each a fresh process; the median and its 95% interval, in "
                     f"ms; {code}. Data: `{run}/`.</sub>")
        lines.append("")
        lines += ["| scene | with the guards | without | ratio | largest 8-bit difference |",
                  "| --- | --- | --- | --- | --- |"]
        for s in report["scenes"]:
            g, u = s["guarded"], s["unguarded"]
            lines.append(f"| {s['scene']} | {fixed(g['median'], 3)} [{fixed(g['lo'], 3)}, {fixed(g['hi'], 3)}] | "
                         f"{fixed(u['median'], 3)} [{fixed(u['lo'], 3)}, {fixed(u['hi'], 3)}] | "
                         f"{fixed(s['ratio'], 3)}x{'' if s['separated'] else ' (not separated)'} | "
                         f"{s['largest_code_step']} |")
        within = all(s["ratio"] <= 1.05 for s in report["scenes"])
        lines.append("")
        separated = all(s["separated"] for s in report["scenes"])
        lines.append(f"On {name.replace(' before', ', at 877a689')}, the guarded pass's median is {'within' if within else 'not within'} the 1.05 times "
                     "the unguarded one that the design allows"
                     + ("" if within else f" (at most {fixed(max(s['ratio'] for s in report['scenes']), 2)}x)")
                     + ("." if separated else "; these repeats do not separate the two builds, so the machine "
                        "could not measure the difference."))
        lines.append("")
    data.table("p10/guard_cost.md", "\n".join(lines).rstrip() + "\n")
