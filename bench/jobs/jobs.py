"""Splitting a job into tiles: the tiles' total time and the merge against the whole (bench/jobs/run)."""
import os
import statistics
import subprocess
import sys
import tempfile
import time

build, root = sys.argv[1], sys.argv[2]
proctex = os.path.join(build, "cli", "proctex")
TILES = 8
JOBS = {
    "render 1024x1024, 2x2 spp (marble vase)": ["render", os.path.join(root, "examples/scenes/gallery/marble_vase.toml"),
                                                 "--size", "1024x1024", "--spp", "2"],
    "bake 4096x4096 (marble)": ["bake", os.path.join(root, "examples/textures/marble.ptl"), "--size", "4096x4096"],
    "atlas bake 4096x4096, gutter 8 (ball)": ["bake", os.path.join(root, "examples/textures/marble.ptl"), "--mesh",
                                              os.path.join(root, "examples/meshes/ball.obj"), "--size", "4096x4096",
                                              "--gutter", "8"],
}


def seconds(args):
    start = time.perf_counter()
    subprocess.run([proctex] + args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


with tempfile.TemporaryDirectory() as tmp:
    print(f"{TILES} tiles run one after another, and their merge, against the whole job (median of 3, end to end):")
    for name, args in JOBS.items():
        whole, split, merge = [], [], []
        for _ in range(3):
            whole.append(seconds(args + ["-o", os.path.join(tmp, "whole.exr")]))
            parts = [os.path.join(tmp, f"part_{i}.exr") for i in range(TILES)]
            split.append(sum(seconds(args + ["--tile", f"{i}/{TILES}", "-o", p]) for i, p in enumerate(parts)))
            merge.append(seconds(["merge", *parts, "-o", os.path.join(tmp, "merged.exr")]))
        same = open(os.path.join(tmp, "whole.exr"), "rb").read() == open(os.path.join(tmp, "merged.exr"), "rb").read()
        w, s, m = statistics.median(whole), statistics.median(split), statistics.median(merge)
        print(f"  {name}: whole {w:.2f} s; tiles {s:.2f} s ({s / w:.2f}x), merge {m:.2f} s ({m / w:.2f}x); "
              f"merged {'equals' if same else 'DIFFERS FROM'} the whole")
