"""Turns surface_bench's JSON and rd_surface_scipy.py's output into the README's surface tables:
placement and relaxation on a generated sphere (per-pass time against the number of points), and
reaction-diffusion on 100k cells against the grid solver and SciPy, measured in the same run;
then the check that SciPy computed the same steps as proctex.

Usage: surface_report.py surface.json scipy.json"""
import json
import sys

bench = json.load(open(sys.argv[1]))
scipy = json.load(open(sys.argv[2]))
mesh = bench["mesh"]
pipeline = bench["pipeline"]
relaxation = bench["relaxation"]
passes = relaxation[0]["passes"]
repetitions = relaxation[0]["repetitions"]

print(f"| uv_sphere(128, 256), {mesh['triangles']} triangles: points | threads | random_points ms "
      f"| relaxation ms per pass ({passes} passes from the random start) | Mpoint-passes/s "
      "| per-pass time / previous size's (linear: 4.0) | points sorted first: ms per pass "
      "| build_cells ms |")
print("|---:|---:|---:|---:|---:|---:|---:|---:|")
by = {(r["points"], r["threads"]): r for r in relaxation}
sizes = sorted({r["points"] for r in relaxation})
for i, n in enumerate(sizes):
    for threads in (1, 2):
        r = by[(n, threads)]
        growth = ""
        if i:
            previous = by[(sizes[i - 1], threads)]
            growth = (f"{r['pass_s'] / previous['pass_s']:.2f} "
                      f"(sorted: {r['sorted_pass_s'] / previous['sorted_pass_s']:.2f})")
        print(f"| {n} | {threads} | {r['random_points_s'] * 1e3:.1f} | {r['pass_s'] * 1e3:.1f} | "
              f"{n / r['pass_s'] * 1e-6:.2f} | {growth} | {r['sorted_pass_s'] * 1e3:.1f} | "
              f"{r['build_cells_s'] * 1e3:.0f} |")
reps = ", ".join(f"{n // 1000}k best of {by[(n, 1)]['repetitions']}" for n in sizes)
scaling = ", ".join(f"{n // 1000}k {by[(n, 1)]['pass_s'] / by[(n, 2)]['pass_s']:.2f}x" for n in sizes)
sort = ", ".join(f"{n // 1000}k {by[(n, 1)]['sort_spatially_s'] * 1e3:.1f} ms" for n in sizes)
print(f"\nRelaxation ({reps}): 1 thread / 2 threads per pass {scaling}. "
      f"random_points and build_cells timed once; sort_spatially (1 thread) {sort}.")
print(f"build_pipeline, {pipeline['cells']} cells on {pipeline['threads']} threads (random points, "
      f"relaxation until settled: {pipeline['relax_passes']} passes, cells): "
      f"{pipeline['seconds']:.2f} s; {pipeline['mean_degree']:.2f} neighbours per cell on average, "
      f"{pipeline['max_degree']} at most.")

print()
rd = bench["rd"]
cells = rd[0]["cells"]
side = int(round(rd[0]["grid_cells"] ** 0.5))
print(f"| model, {cells // 1000}k cells (Turk Laplacian) | threads | surface Mcell-updates/s | "
      f"grid {side}x{side} Mcell-updates/s | surface / grid (goal: at least 0.40) | "
      "x SciPy (goal: at least 20) |")
print("|---|---:|---:|---:|---:|---:|")
for r in rd:
    base = scipy[r["model"]]["mcells"]
    print(f"| {r['model']} | {r['threads']} | {r['surface_mcells']:.0f} | {r['grid_mcells']:.0f} | "
          f"{r['surface_mcells'] / r['grid_mcells']:.2f} | {r['surface_mcells'] / base:.1f} |")
models = [m for m in ("turing", "gray-scott") if m in scipy]
print(f"\nMedians of {rd[0]['repetitions']}, surface and grid runs interleaved; "
      f"{rd[0]['substeps']} sub-step(s) per step on the cells (dt 1). "
      f"SciPy {scipy['scipy']} (CSR float32 L = W - diag(W 1), one thread, best of 3 runs of "
      f"{scipy[models[0]]['steps']} steps): "
      + ", ".join(f"{m} {scipy[m]['mcells']:.1f}" for m in models) + " Mcell-updates/s.")
isa = bench.get("rd_isa", {})
if isa:
    print(f"Surface solver by instruction set (turing, 1 thread, Mcell-updates/s; the run above "
          f"used {bench['isa']}): " + ", ".join(f"{k} {v:.0f}" for k, v in isa.items()) + ".")

ok = True
checks = []
for m in models:
    c = scipy[m]
    tolerance = 1e-4 * max(1.0, c["max_abs_value"])
    ok = ok and c["max_abs_difference"] <= tolerance and c["max_abs_difference"] < 1e-3 * c["largest_change"]
    checks.append(f"{m} max |SciPy - proctex| {c['max_abs_difference']:.2g} "
                  f"(values up to {c['max_abs_value']:.3g}; largest change from the start "
                  f"{c['largest_change']:.3g})")
print(f"Same computation: after {scipy[models[0]]['check_steps']} steps from the same start, "
      + "; ".join(checks) + f": {'PASS' if ok else 'FAIL'} (tolerance 1e-4 x max(1, |value|), and below 1/1000 of the "
      "largest change).")
if not ok:
    sys.exit(1)
