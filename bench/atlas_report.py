"""Turns atlas_bench's JSON into the README's atlas rows: baking 2048x2048 marble into a
100,000-triangle UV sphere's atlas against baking it over a 2048x2048 grid, interleaved in the
same run (medians of the repetitions' means)."""
import sys

from benchmark_json import medians


runs = medians(sys.argv[1])
print("| 2048x2048 marble (median of 5) | threads | grid bake ms | atlas bake ms | atlas / grid (goal: at most 1.5) |")
print("|---|---:|---:|---:|---:|")
for threads in (1, 2):
    r = runs[f"BM_atlas_vs_grid_marble_2048/{threads}/manual_time"]
    covered = r.get("covered", 0) * 100
    print(f"| UV sphere, 100k triangles, {covered:.1f}% of texels covered | {threads} | "
          f"{r['grid_ms']:.1f} | {r['atlas_ms']:.1f} | {r['atlas/grid']:.2f} |")
