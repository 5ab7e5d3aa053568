"""Turns fastnoise2_bench's JSON into the README's table: proctex against FastNoise2, each row's
Mpoints/s (medians of the repetitions) and their ratio, with the issue's goal where it set one."""
import json
import sys

GOALS = {("gradient", 3): 1.0, ("gradient", 2): 1.0, ("simplex", 3): 1.2, ("fbm_gradient", 3): 1.2,
         ("cellular_f1", 3): 1.0}

runs = json.load(open(sys.argv[1]))["benchmarks"]
rate = {}
for r in runs:
    if r.get("aggregate_name", "median") != "median":
        continue
    rate[r.get("run_name", r["name"])] = r["Mpoints/s"]

print("| noise (one thread, 2^16 random points; median of 5) | proctex Mpoints/s | FastNoise2 Mpoints/s | proctex / FastNoise2 | goal |")
print("|---|---:|---:|---:|---:|")
for name, value in rate.items():
    if not name.startswith("proctex/"):
        continue
    row = name[len("proctex/"):]
    peer = rate.get("fastnoise2/" + row)
    if peer is None:
        continue
    basis, dims = row.split("/")
    goal = GOALS.get((basis, int(dims[0])))
    goal_text = f">= {goal:.1f}" if goal else ""
    label = basis.replace("_", " ").replace("fbm", "fBm 6 octaves of").replace("cellular f1", "cellular F1 (Euclidean)")
    print(f"| {dims} {label} | {value:.0f} | {peer:.0f} | {value / peer:.2f} | {goal_text} |")
