"""The compass gait's bifurcation diagram in the slope, drawn with matplotlib: the stance leg's
angle after each heel strike of the walk at each slope (pdw.sweep's brute force), and the period-1,
-2, -4 branches it continued, stable solid, unstable dashed.

    PYTHONPATH=build/python python3 examples/python/bifurcation_diagram.py [--slopes 0.04:0.1:0.0005] [--out bifurcation.png]

The full range takes a minute; the flips are at 0.0766 (1 -> 2) and 0.0858 (2 -> 4) (docs/sweep.md)."""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files, no display
import matplotlib.pyplot as plt

import pdw

ROOT = pathlib.Path(__file__).resolve().parents[2]

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--walker", default=str(ROOT / "assets/walkers/compass-gait.json"))
parser.add_argument("--slopes", default="0.04:0.1:0.0005", help="A:B:STEP, A:B:nN or G1,G2,... as pdw sweep's")
parser.add_argument("--out", default="bifurcation.png")
args = parser.parse_args()

sweep = pdw.sweep(pdw.load_walker(args.walker), slopes=args.slopes)
coordinate = sweep["section_coordinates"].index("stance_thigh")

fig, ax = plt.subplots(figsize=(8, 5))
for sample in sweep["brute_force"]["samples"]:
    angles = [section[coordinate] for section in sample["sections"]]
    ax.plot([sample["slope"]] * len(angles), angles, ",", color="black")
for branch in sweep["branches"]:
    for stable in (True, False):
        points = [p for p in branch["points"] if p["stable"] == stable]
        for k in range(branch["period"]):
            ax.plot([p["slope"] for p in points], [p["orbit"][k][coordinate] for p in points], ".", markersize=2,
                    color="tab:blue" if stable else "tab:red", label=None)
for b in sweep["bifurcations"]:
    ax.axvline(b["slope"], color="grey", linewidth=0.5)
    print(f"{b['kind']} at slope {b['slope']:.10f}: period {b['period_before']} -> {b['period_after']}")
ax.set_xlabel("slope γ [rad]")
ax.set_ylabel("stance leg angle after heel strike [rad]")
ax.set_title("compass gait: walk (black), continued orbits (blue stable, red unstable)")
fig.savefig(args.out, dpi=120)
print(f"wrote {args.out}")
