#!/usr/bin/env python3
"""The step-down responses of docs/measures.md's figure from `pdw measure --out DIR` folders:
|dT_k / h| per step k after the step-down (the phase of the largest norm), one curve per DIR, and
for a model with an exact step-down also its slope-step equivalent.  Writes OUT.dat, OUT.gp and,
with gnuplot, OUT.png.  Usage: scripts/measures_response_figure.py OUT DIR..."""
import json
import os
import subprocess
import sys

out, folders = sys.argv[1], sys.argv[2:]
curves = []
for folder in folders:
    j = json.load(open(os.path.join(folder, "measures.json")))
    name = os.path.basename(os.path.normpath(folder))
    g = j["gait_sensitivity"]
    for key, label in (("at_height", name), ("slope_step_at_height", name + " (slope step)")):
        s = g.get(key)
        if not s:
            continue
        if key == "at_height" and g["disturbance"].startswith("exact"):
            label = name + " (exact step-down)"
        r = s["responses"][s["phase"]]
        curves.append((f"{label}, GSN {s['norm']:.3g}", [abs(v) for v in r["step_time_response"]]))
with open(out + ".dat", "w") as f:
    for label, values in curves:
        f.write(f"# {label}\n")
        for k, v in enumerate(values):
            if v > 0:
                f.write(f"{k} {v:.10g}\n")
        f.write("\n\n")
plots = ", ".join(f"'{os.path.basename(out)}.dat' index {i} with linespoints pt 7 ps 0.5 title '{label}'" for i, (label, _) in enumerate(curves))
with open(out + ".gp", "w") as f:
    f.write(f"""set terminal pngcairo size 1000,600
set output '{os.path.basename(out)}.png'
set logscale y
set format y '10^{{%L}}'
set xrange [0:40]
set xlabel 'step k after the step-down'
set ylabel '|dT_k / h|  (time per unit height)'
set title 'Step-time response to a step-down of h = 1e-4 (pdw measure)'
set key top right
plot {plots}
""")
subprocess.run(["gnuplot", os.path.basename(out) + ".gp"], cwd=os.path.dirname(os.path.abspath(out)), check=True)
