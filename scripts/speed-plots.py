#!/usr/bin/env python3
"""Plots of the benchmarks, both backends of each in one run (docs/speed.md, "Plots").

Runs the benchmark program (Google Benchmark, JSON out, repetitions randomly interleaved), pairs
each benchmark's sampled run (first argument 0) with its exact one (1), and writes an SVG in the
manner of OMPL's Planner Arena: per benchmark the median CPU time of each backend on a shared log
axis, the spread of the repetitions as a whisker, and beside it the ratio exact / sampled against
1. Also writes the medians as JSON beside the SVG, so that the picture can be checked.

    scripts/speed-plots.py [--program build/release/tests/benchmark/regrasp_benchmarks]
                           [--filter REGEX] [--repetitions 3] [--out docs/speed]
"""

import argparse
import json
import math
import pathlib
import re
import statistics
import subprocess
import sys

DEFAULT_FILTER = ("BM_Grasp/|BM_Parallel/|BM_ParallelValid/|BM_SequentialAllOrders/|BM_GraspGraph50/|BM_GraspGraph50NonConvex/"
                  "|BM_Roadmap50OneThread/|BM_MoveQueries1000/|BM_CorridorMove3000/")
COLOURS = {"sampled": "#1f77b4", "exact": "#d62728"}


def run_benchmarks(program, pattern, repetitions):
    command = [program, f"--benchmark_filter={pattern}", "--benchmark_format=json",
               f"--benchmark_repetitions={repetitions}", "--benchmark_enable_random_interleaving=true"]
    print("speed-plots:", " ".join(command), file=sys.stderr)
    out = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    return json.loads(out)["benchmarks"]


def paired(benchmarks):
    """{setting: {"sampled": [seconds...], "exact": [...]}}, a setting being the name with its
    backend argument taken out (BM_Roadmap50OneThread/1/2 -> BM_Roadmap50OneThread/·/2)."""
    pairs = {}
    for b in benchmarks:
        if b.get("run_type") != "iteration":
            continue
        match = re.match(r"^([^/]+)/([01])(/.*)?$", b["run_name"] if "run_name" in b else b["name"])
        if not match:
            continue
        setting = match.group(1) + "/·" + re.sub(r"/iterations:\d+", "", match.group(3) or "")
        backend = "sampled" if match.group(2) == "0" else "exact"
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
        pairs.setdefault(setting, {}).setdefault(backend, []).append(b["cpu_time"] * scale)
    return {k: v for k, v in pairs.items() if "sampled" in v and "exact" in v}


def seconds_text(s):
    for unit, size in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6)):
        if s >= size:
            return f"{s / size:.3g} {unit}"
    return f"{s / 1e-9:.3g} ns"


def svg(pairs, title):
    rows = sorted(pairs)
    left, bar_width, ratio_width, row = 260, 360, 220, 34
    width, height = left + bar_width + ratio_width + 60, 90 + row * len(rows) + 40
    values = [t for p in pairs.values() for ts in p.values() for t in ts]
    lo, hi = math.floor(math.log10(min(values))), math.ceil(math.log10(max(values)))
    x_time = lambda s: left + (math.log10(s) - lo) / max(1, hi - lo) * bar_width
    ratios = [statistics.median(p["exact"]) / statistics.median(p["sampled"]) for p in pairs.values()]
    r_hi = max(2.0, max(ratios) * 1.1)
    x0 = left + bar_width + 40
    x_ratio = lambda r: x0 + r / r_hi * ratio_width
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'viewBox="0 0 {width} {height}" font-family="sans-serif">',
           '<rect width="100%" height="100%" fill="white"/>',
           f'<text x="12" y="22" font-size="15">{title}</text>',
           f'<text x="{left}" y="50" font-size="11">CPU time, median of the repetitions (log axis; whiskers: '
           'their spread)</text>',
           f'<text x="{x0}" y="50" font-size="11">exact / sampled</text>']
    for d in range(lo, hi + 1):
        x = x_time(10.0 ** d)
        out.append(f'<line x1="{x:.1f}" y1="60" x2="{x:.1f}" y2="{height - 40}" stroke="#eee"/>')
        out.append(f'<text x="{x:.1f}" y="{height - 26}" font-size="10" text-anchor="middle">'
                   f'{seconds_text(10.0 ** d)}</text>')
    one = x_ratio(1.0)
    out.append(f'<line x1="{one:.1f}" y1="60" x2="{one:.1f}" y2="{height - 40}" stroke="#555" '
               'stroke-dasharray="4 3"/>')
    out.append(f'<text x="{one:.1f}" y="{height - 26}" font-size="10" text-anchor="middle">1</text>')
    for k, name in enumerate(rows):
        y = 70 + row * k
        out.append(f'<text x="{left - 8}" y="{y + 14}" font-size="11" text-anchor="end">{name}</text>')
        for j, backend in enumerate(("sampled", "exact")):
            times = pairs[name][backend]
            m, yy = statistics.median(times), y + 4 + 12 * j
            out.append(f'<rect class="bar" x="{left}" y="{yy}" width="{x_time(m) - left:.1f}" height="10" '
                       f'fill="{COLOURS[backend]}"><title>{name} {backend}: {seconds_text(m)}</title></rect>')
            out.append(f'<line x1="{x_time(min(times)):.1f}" y1="{yy + 5}" x2="{x_time(max(times)):.1f}" '
                       f'y2="{yy + 5}" stroke="black"/>')
        r = statistics.median(pairs[name]["exact"]) / statistics.median(pairs[name]["sampled"])
        out.append(f'<circle cx="{x_ratio(r):.1f}" cy="{y + 15}" r="5" fill="{"#2ca02c" if r <= 1 else "#d62728"}">'
                   f'<title>{name}: {r:.2f}</title></circle>')
        out.append(f'<text x="{x_ratio(r) + 9:.1f}" y="{y + 19}" font-size="11">{r:.2f}</text>')
    legend = height - 8
    out.append(f'<rect x="{left}" y="{legend - 9}" width="10" height="10" fill="{COLOURS["sampled"]}"/>'
               f'<text x="{left + 14}" y="{legend}" font-size="11">sampled (o = 0.95)</text>'
               f'<rect x="{left + 140}" y="{legend - 9}" width="10" height="10" fill="{COLOURS["exact"]}"/>'
               f'<text x="{left + 154}" y="{legend}" font-size="11">exact (certified)</text>'
               f'<text x="{x0}" y="{legend}" font-size="11">green: the exact backend is faster</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--program", default="build/release/tests/benchmark/regrasp_benchmarks")
    parser.add_argument("--filter", default=DEFAULT_FILTER)
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--out", default="docs/speed")
    parser.add_argument("--title", default="regrasp benchmarks: both backends in one run")
    args = parser.parse_args()
    if not pathlib.Path(args.program).is_file():
        sys.exit(f"speed-plots: no benchmark program at {args.program} (build it first)")
    pairs = paired(run_benchmarks(args.program, args.filter, args.repetitions))
    if not pairs:
        sys.exit(f"speed-plots: no benchmark pairs (sampled /0, exact /1) match {args.filter!r}")
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "benchmarks.svg").write_text(svg(pairs, args.title))
    medians = {k: {b: statistics.median(v[b]) for b in ("sampled", "exact")} for k, v in sorted(pairs.items())}
    for m in medians.values():
        m["ratio"] = m["exact"] / m["sampled"]
    (out / "benchmarks.json").write_text(json.dumps(medians, indent=2) + "\n")
    for name, m in medians.items():
        print(f"{name}: sampled {seconds_text(m['sampled'])}, exact {seconds_text(m['exact'])}, "
              f"ratio {m['ratio']:.2f}")
    print(f"speed-plots: wrote {out / 'benchmarks.svg'} and {out / 'benchmarks.json'}")


if __name__ == "__main__":
    main()
