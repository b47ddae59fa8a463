#!/usr/bin/env python3
"""The README's short generated tables, from the figures scripts/figures.sh wrote.

docs/figures/headline-cost.md: the triangle rows of the cost table (docs/figures/cost/cost.csv)
that are on a Pareto frontier (error or bits) or are a method's scalar f32 or f64 row, sorted by
ns per pair. The source line names the commit and machine of docs/figures/machine.txt.
"""
import csv
import pathlib

fig = pathlib.Path(__file__).resolve().parent.parent / "docs" / "figures"
machine = {}
for line in (fig / "machine.txt").read_text().splitlines():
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
