#!/usr/bin/env python3
"""The measures table of docs/measures.md from `pdw measure --out DIR` folders: one row per DIR
(its measures.json), in the order given.  Usage: scripts/measures_table.py DIR..."""
import json
import os
import sys


def num(v, digits=3):
    if isinstance(v, str):
        return "∞" if v == "inf" else v
    return f"{v:.{digits}g}"


def row(folder):
    j = json.load(open(os.path.join(folder, "measures.json")))
    g = j["gait_sensitivity"]
    a, b = g["at_height"], g["at_second_height"]
    gsn = f"{num(a['norm'], 4)} / {num(b['norm'], 4)}" + ("" if g["linear"] else " (not linear)")
    if not a["ok"]:
        gsn = "fell: " + a["failure"]
    if g.get("slope_step_at_height"):
        gsn += f" (slope step {num(g['slope_step_at_height']['norm'], 4)})"
    kind = "exact step-down" if g["disturbance"].startswith("exact") else "slope step"
    mc = j["first_passage"]["monte_carlo"]
    ch = j["first_passage"]["markov_chain"]
    mcs = (f"> {num(mc['lower'])}" if mc["falls"] == 0 else f"{num(mc['mfpt'])} [{num(mc['lower'])}, {num(mc['upper'])}]")
    chs = "refused (mesh > cells)" if ch["refused"] else f"{num(ch['mfpt_start'])} ({ch['cells']} cells; 1/(1−λ₂) {num(ch['mfpt_eigenvalue'])})"
    agree = j["first_passage"]["agreement"].split(":")[0]
    bs = j["basin"]
    basin = f"{100 * bs['share']:.1f}% [{100 * bs['lower']:.1f}, {100 * bs['upper']:.1f}] ({bs['dimension']}-D)"
    name = os.path.basename(os.path.normpath(folder))
    return (f"| {name} | {j['model']} | {num(j['slope'], 4)} | {j['period']} | {num(j['max_multiplier'])} | {gsn} | {kind} | "
            f"{mcs} ({mc['falls']} falls) | {chs} | {agree} | {basin} |")


print("| walker | model | slope | period | max \\|λ\\| | GSN at h 1e-4 / 2.5e-5 | step-down | MFPT, Monte Carlo [95%] | MFPT, Markov chain from the start | chain vs MC | basin, box ±0.05 [95%] |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for folder in sys.argv[1:]:
    if os.path.exists(os.path.join(folder, "measures.json")):
        print(row(folder))
