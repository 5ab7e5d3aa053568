"""Times `proctex check` and `proctex bake --size 1024x1024` of each shader of examples/shaders (bench/pasted/run)."""
import os
import statistics
import subprocess
import sys
import tempfile
import time

proctex, root = sys.argv[1], sys.argv[2]
pasted = os.path.join(root, "examples", "shaders")
shaders = sorted(os.path.join(pasted, n) for n in os.listdir(pasted) if n.endswith((".frag", ".glsl")))
shaders.append(os.path.join(root, "examples", "textures", "marble.ptl"))


def median_seconds(args, runs=5):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(args, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "out.png")
    print(f"{'shader':28} {'check (ms)':>10} {'bake 1024x1024 (ms)':>20} {'Mpixels/s':>10}")
    for path in shaders:
        check = median_seconds([proctex, "check", path])
        bake = median_seconds([proctex, "bake", path, "--size", "1024x1024", "--time", "1", "-o", out])
        print(f"{os.path.basename(path):28} {check * 1e3:10.1f} {bake * 1e3:20.1f} {1.048576 / bake:10.1f}")
