"""Figures of docs/src/10_pbr_brdf.md's guard-cost paragraphs: the PBR pass with the numerical
guards against the same shaders with BRDF_GUARDS 0, from committed runs of bench/guard_cost.py on
lavapipe (this code) and on the H200 (two earlier versions; each run's README says which commit it
measured), and the H100's runs that found where the cost lay, with variants of the shaders."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from figures import fixed  # noqa: E402

PAGE = "docs/src/10_pbr_brdf.md"
# (name in the table's caption, name in its sentence, run, what code it measured)
RUNS = [("H100", "the H100", "bench/results/2026-12-25-h100/guard_cost", "this code"),
        ("lavapipe", "lavapipe", "bench/results/2026-12-24-lavapipe-guards/guard_cost", "this code"),
        ("H200", "H200", "bench/results/2026-12-24-h200-guards/guard_cost",
         "60c7e1b, which tested the material and the position in every fragment and gave the half vector a fallback"),
        ("H200 before", "H200, at 877a689", "bench/results/2026-12-24-h200-fixes/guard_cost",
         "877a689, before the normals' guards moved to the vertex shader")]
# The H100's attribution runs (bench/results/2026-12-24-h100-guards/README.md): 3e9ebfd's shaders
# against variants of them, the last of which this code writes out.
ATTRIBUTION = "bench/results/2026-12-24-h100-guards"


def collect(data):
    lines = []
    for name, said, run, code in RUNS:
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
        lines.append(f"On {said}, the guarded pass's median is {'within' if within else 'not within'} the 1.05 times "
                     "the unguarded one that the design allows"
                     + ("" if within else f" (at most {fixed(max(s['ratio'] for s in report['scenes']), 2)}x)")
                     + ("." if separated else "; these repeats do not separate the two builds, so the machine "
                        "could not measure the difference."))
        lines.append("")
    data.table("p10/guard_cost.md", "\n".join(lines).rstrip() + "\n")

    rows = ["| run | build | what it changes | eight_points | default |", "| --- | --- | --- | --- | --- |"]
    for run in range(1, 6):
        report = data.json(f"{ATTRIBUTION}/attribution{run}/guard_cost.json")
        scenes = {s["scene"]: s for s in report["scenes"]}
        first = report["scenes"][0]
        ratio = {n: f"{fixed(scenes[n]['ratio'], 3)}x" for n in scenes}
        if run == 1:
            rows.append(f"| 1-5 | 3e9ebfd, guarded | the shaders every run compares against | {ratio['eight_points']} | "
                        f"{ratio['default']} |")
        for i, v in enumerate(first["variants"]):
            cells = [f"{fixed(scenes[n]['variants'][i]['ratio'], 3)}x" for n in ("eight_points", "default")]
            rows.append(f"| {run} | {v['name']} | {v['why']} | {cells[0]} | {cells[1]} |")
    device = data.json(f"{ATTRIBUTION}/attribution1/guard_cost.json")
    data.table("p10/guard_attribution.md",
               f"<sub>{device['device']}, {device['driver']}, 1920x1080, 7 interleaved repeats of each build in each "
               f"run; each build's median over the unguarded build's. Data: `{ATTRIBUTION}/`.</sub>\n\n"
               + "\n".join(rows) + "\n")
