#!/usr/bin/env python3
"""The README's short generated tables, from the figures scripts/figures.sh wrote.

docs/figures/headline-cost.md: the triangle rows of the cost table (docs/figures/cost/cost.csv)
that are on a Pareto frontier (error or bits) or are a method's scalar f32 or f64 row, sorted by
ns per pair. The source line names the commit and machine of docs/figures/machine-cost.txt (written by
scripts/figures.sh with the cost table).
docs/figures/headline-sweep.md: the offset strategies clean at the most placements, per precision
and scene, from the sweep's summary (docs/figures/sweep-summary.md).
"""
import csv
import pathlib

fig = pathlib.Path(__file__).resolve().parent.parent / "docs" / "figures"
machine = {}
for line in (fig / "machine-cost.txt").read_text().splitlines():
    if ":" in line:
        k, v = line.split(":", 1)
        machine.setdefault(k.strip(), v.strip())

rows = [r for r in csv.DictReader(open(fig / "cost" / "cost.csv")) if r["primitive"] == "triangle"]
keep = [r for r in rows if r["checks"] and (r["pareto_error"] == "1" or r["pareto_bits"] == "1" or r["mode"] == "scalar")]
keep.sort(key=lambda r: float(r["ns_per_case"]))


def pct(x):
    return "0" if float(x) == 0 else f"{100 * float(x):.3g}%"


out = ["| method | precision | mode | ns per pair | false miss | false hit | leaks / groups | bits mean | Pareto |",
       "|---|---|---|--:|--:|--:|--:|--:|:-:|"]
for r in keep:
    par = ("error" if r["pareto_error"] == "1" else "") + (" bits" if r["pareto_bits"] == "1" else "")
    out.append(f"| {r['method']} | {r['precision']} | {r['mode']} | {float(r['ns_per_case']):.3g} | "
               f"{pct(r['false_miss_rate'])} | {pct(r['false_hit_rate'])} | {r['leaks']}/{r['groups']} | "
               f"{float(r['bits_mean']):.3g} | {par.strip()} |")
out.append("")
out.append(f"`isect table cost` (docs/figures/cost/cost.md for every row and primitive), on commit "
           f"{machine.get('commit', '?')}, {machine.get('cpu', '?')}; {machine.get('build', '')}. ns: the "
           f"median per (ray, triangle) pair on the random family, one thread; accuracy over every family "
           f"of the default campaign (a batched kernel has its scalar twin's accuracy).")
(fig / "headline-cost.md").write_text("\n".join(out) + "\n")

# docs/figures/headline-sweep.md: from the sweep's summary (docs/figures/sweep-summary.md), per
# precision and scene, the strategies clean at every placement, else those clean at the most; and
# the spread of the render times with --maps off.
summary = (fig / "sweep-summary.md").read_text().splitlines()
section, header, best, times = None, None, {}, []
for line in summary:
    if line.startswith("## "):
        section, header = line[3:].strip(), None
        continue
    if not line.startswith("|") or line.startswith("|--") or line.startswith("|---"):
        continue
    cells = [c.strip() for c in line.strip("|").split("|")]
    if header is None:
        header = cells
        continue
    if section in ("f32", "f64"):
        name = cells[0] + ("" if cells[1] == "—" else f" {cells[1]}")
        for scene, cell in zip(header[2:], cells[2:]):
            k = int(cell.split("/")[0])
            entry = best.setdefault((section, scene), [-1, []])
            if k > entry[0]:
                entry[0], entry[1] = k, [name]
            elif k == entry[0]:
                entry[1].append(name)
    elif section and section.startswith("Render time"):
        times += [float(c.split("x")[0]) for c in cells[1:]]
prov = next((l for l in summary if l.startswith("_`isect sweep`")), "")
scenes = [s for (p, s) in best if p == "f32"]
out = ["| precision | scene | clean at the most placements (of 9: scale × offset from the origin) |",
       "|---|---|---|"]
for p in ("f32", "f64"):
    for s in scenes:
        k, names = best[(p, s)]
        out.append(f"| {p} | {s} | {k}/9: {', '.join(names)} |")
out.append("")
if times:
    out.append(f"Render time with `--maps` off, relative to `none` on the same scene: {min(times):.2f}x to "
               f"{max(times):.2f}x over every strategy and scene. Every cell, rate and time: "
               f"docs/figures/sweep-summary.md.")
out.append("")
out.append(prov)
(fig / "headline-sweep.md").write_text("\n".join(out) + "\n")
