"""Turns noise_bench's JSON into the README's table: Mpoints/s and ratios to libnoise."""
import json
import sys

runs = json.load(open(sys.argv[1]))["benchmarks"]
rate = {}
label = {}
# Medians of the repetitions: this machine is shared, and the median resists the outliers.
for r in runs:
    if r.get("aggregate_name", "median") != "median":
        continue
    name = r.get("run_name", r["name"])
    rate[name] = r["Mpoints/s"]
    label[name] = r.get("label", name)

gcn = rate["BM_libnoise_GradientCoherentNoise3D"]
perlin6 = rate["BM_libnoise_Perlin6"]
print("| benchmark (one thread unless noted; median of 5) | Mpoints/s | ratio |")
print("|---|---:|---|")
print(f"| libnoise GradientCoherentNoise3D (quintic) | {gcn:.1f} | baseline |")
print(f"| libnoise module::Perlin, 6 octaves | {perlin6:.2f} | baseline |")
for name, value in rate.items():
    if not name.startswith("BM_proctex"):
        continue
    text = label[name]
    if "fbm" in text:
        ratio = f"{value / perlin6:.1f}x libnoise Perlin"
    elif "gradient 3D" in text:
        ratio = f"{value / gcn:.1f}x libnoise gradient"
    else:
        ratio = ""
    print(f"| {text} | {value:.1f} | {ratio} |")
one = rate.get("BM_proctex_threads/1/real_time")
two = rate.get("BM_proctex_threads/2/real_time")
if one and two:
    print(f"\n2 threads / 1 thread (6-octave fBm, 2^20 points): {two / one:.2f}x")
