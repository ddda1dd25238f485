#!/usr/bin/env python3
"""Renders the crowd benchmarks' JSON (scripts/scaling.sh) as results/scaling.svg and a
markdown table, results/scaling.md. Usage: render_scaling.py JSON SVG MD [LOAD]"""
import json
import sys

GOAL_RTF = 100.0


def medians(benchmarks, prefix):
    """{walkers: counters} of the *_median aggregates whose name starts with prefix."""
    out = {}
    for b in benchmarks:
        if b.get("aggregate_name") == "median" and b["run_name"].startswith(prefix):
            out[int(b["walkers"]) if "walkers" in b else int(b["run_name"].split("/")[1])] = b
    return dict(sorted(out.items()))


def polyline(points, color, dash=""):
    pts = " ".join(f"{x:.1f},{y:.1f}" for x, y in points)
    d = f' stroke-dasharray="{dash}"' if dash else ""
    return f'<polyline points="{pts}" fill="none" stroke="{color}" stroke-width="2"{d}/>'


def panel(x0, title, ylabel, series, y_max, goal=None):
    """One plot 380 x 260 at x0: series = [(label, color, [(walkers, value)])]."""
    w, h, top = 380, 260, 40
    sx = lambda n: x0 + 50 + n / 100.0 * (w - 70)
    sy = lambda v: top + h - v / y_max * h
    out = [f'<text x="{x0 + 50}" y="{top - 15}" font-size="14">{title}</text>',
           f'<line x1="{sx(0)}" y1="{sy(0)}" x2="{sx(100)}" y2="{sy(0)}" stroke="black"/>',
           f'<line x1="{sx(0)}" y1="{sy(0)}" x2="{sx(0)}" y2="{top}" stroke="black"/>',
           f'<text x="{sx(50)}" y="{sy(0) + 35}" font-size="12" text-anchor="middle">walkers in the hall</text>',
           f'<text x="{x0 + 12}" y="{top + h / 2}" font-size="12" text-anchor="middle" '
           f'transform="rotate(-90 {x0 + 12} {top + h / 2})">{ylabel}</text>']
    for n in (0, 10, 25, 50, 100):
        out.append(f'<text x="{sx(n)}" y="{sy(0) + 15}" font-size="10" text-anchor="middle">{n}</text>')
    for k in range(5):
        v = y_max * k / 4
        out.append(f'<text x="{sx(0) - 4}" y="{sy(v) + 3}" font-size="10" text-anchor="end">{v:.0f}</text>')
    if goal is not None:
        out.append(f'<line x1="{sx(0)}" y1="{sy(goal)}" x2="{sx(100)}" y2="{sy(goal)}" stroke="gray" '
                   f'stroke-dasharray="4 3"/><text x="{sx(100)}" y="{sy(goal) - 4}" font-size="10" '
                   f'text-anchor="end">goal {goal:.0f}x</text>')
    for i, (label, color, pts) in enumerate(series):
        dash = "5 3" if "baseline" in label else ""
        out.append(polyline([(sx(n), sy(v)) for n, v in pts], color, dash))
        out.append(f'<text x="{sx(2)}" y="{top + 12 + 13 * i}" font-size="11" fill="{color}">{label}</text>')
    return out


def main():
    json_path, svg_path, md_path = sys.argv[1:4]
    load = sys.argv[4] if len(sys.argv) > 4 else ""
    data = json.load(open(json_path))
    bms = data["benchmarks"]
    sim = medians(bms, "BM_HallSim/")
    prop = medians(bms, "BM_Hall/proposed/")
    base = medians(bms, "BM_Hall/baseline/")
    ns = sorted(set(sim) & set(prop) & set(base))
    cost = [("physics (Box2D step)", "#555555", [(n, sim[n]["physics_us"]) for n in ns]),
            ("lidar (751 beams)", "#999999", [(n, sim[n]["lidar_us"]) for n in ns]),
            ("proposed perception", "#1f77b4", [(n, prop[n]["perception_us"]) for n in ns]),
            ("proposed planning", "#d62728", [(n, prop[n]["planning_us"]) for n in ns]),
            ("baseline perception", "#1f77b4", [(n, base[n]["perception_us"]) for n in ns]),
            ("baseline planning", "#d62728", [(n, base[n]["planning_us"]) for n in ns])]
    rtf = [("proposed", "#2ca02c", [(n, prop[n]["cpu_real_time_factor"]) for n in ns]),
           ("baseline", "#2ca02c", [(n, base[n]["cpu_real_time_factor"]) for n in ns])]
    y_cost = max(v for _, _, pts in cost for _, v in pts) * 1.1
    y_rtf = max([GOAL_RTF] + [v for _, _, pts in rtf for _, v in pts]) * 1.1
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="820" height="350" font-family="sans-serif">',
           '<rect width="820" height="350" fill="white"/>']
    svg += panel(0, "cost per 10 Hz tick [us] (median)", "us per tick", cost, y_cost)
    svg += panel(420, "closed loop, real-time factor per core", "sim time / CPU time", rtf, y_rtf, GOAL_RTF)
    svg.append("</svg>")
    open(svg_path, "w").write("\n".join(svg) + "\n")

    ctx = data.get("context", {})
    lines = ["# Scaling with the crowd", "",
             "Made by `scripts/scaling.sh` (Google Benchmark JSON in results/scaling.json, rendered by",
             "scripts/render_scaling.py into results/scaling.svg). A 30 m x 24 m hall",
             "(bench/benchmarks/hall.yaml), N walkers on looping routes, the robot crossing it for up to 30 s",
             "(a trial ends at a collision: the walkers do not avoid the robot; sim s is how long it ran).",
             f"Machine: {ctx.get('num_cpus', '?')} CPUs, {ctx.get('date', '')}; load: {load.strip()}", "",
             "| walkers | physics us/tick | lidar us/tick | proposed perception us | proposed planning us | "
             "proposed real-time factor / core | proposed sim s | baseline perception us | baseline planning us | "
             "baseline real-time factor / core | baseline sim s |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for n in ns:
        lines.append(f"| {n} | {sim[n]['physics_us']:.0f} | {sim[n]['lidar_us']:.0f} | "
                     f"{prop[n]['perception_us']:.0f} | {prop[n]['planning_us']:.0f} | "
                     f"{prop[n]['cpu_real_time_factor']:.0f}x | {prop[n]['sim_s']:.1f} | {base[n]['perception_us']:.0f} | "
                     f"{base[n]['planning_us']:.0f} | {base[n]['cpu_real_time_factor']:.0f}x | {base[n]['sim_s']:.1f} |")
    lines += ["", "Perception and planning: the trial's median wall time per tick (inflated by the load); physics and lidar:",
              "BM_HallSim's mean thread CPU time per tick; real-time factor: the trial's sim time over its process CPU time (the known-map cache shared, as in an experiment).", "",
              "## Tracker complexity (Google Benchmark fits, CPU time)", "",
              "| case | N | median CPU us per scan |", "|---|---:|---:|"]
    for prefix, what in (("BM_TrackerCrowd/", "obstacles (movers + 4 walls)"), ("BM_TrackerBeams/", "beams")):
        for b in bms:
            if b["run_name"].startswith(prefix) and b.get("aggregate_name") == "median":
                lines.append(f"| {b['run_name'].split('/repeats')[0]} | {what} | {b['cpu_time']:.1f} |")
        for b in bms:
            if b["run_name"].startswith(prefix.rstrip("/")) and b.get("aggregate_name") in ("BigO", "RMS"):
                unit = b.get("big_o", "")
                value = b.get("cpu_coefficient", b.get("rms", ""))
                label = f"coefficient [ns] x {unit}" if b["aggregate_name"] == "BigO" else "RMS of the fit [-]"
                lines.append(f"| {prefix.rstrip('/')} {label} | {what} | {value:.4g} |")
    for b in bms:
        if b["run_name"].startswith("BM_TebCycleCrowd100") and b.get("aggregate_name") == "median":
            lines += ["", f"BM_TebCycleCrowd100 (100 obstacles, 30 dynamic): median {b['cpu_time']:.0f} us CPU per cycle."]
    open(md_path, "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
