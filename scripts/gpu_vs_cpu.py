#!/usr/bin/python3
"""A gallery figure: a texture rendered by the GPU (its `proctex glsl` shader in headless
Chromium's WebGL2) beside `proctex bake` of it on the CPU, at one sample per pixel.

  gpu_vs_cpu.py PROCTEX TEXTURE OUT.png [SIZE]
Prints the mean and largest difference in 1/255 steps.
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    proctex, texture, out = sys.argv[1:4]
    size = int(sys.argv[4]) if len(sys.argv) > 4 else 256
    meta = json.loads(subprocess.run([proctex, "glsl", texture, "--json"], check=True, capture_output=True,
                                     text=True).stdout)
    uniforms = {u["name"]: (u["default"] if isinstance(u["default"], list) else [u["default"]]) for u in meta["uniforms"]}
    with tempfile.TemporaryDirectory() as tmp:
        frag, gpu_path, cpu_path = (os.path.join(tmp, n) for n in ("t.frag", "gpu.f32", "cpu.npy"))
        with open(frag, "w") as f:
            f.write(meta["glsl"])
        subprocess.run(["node", os.path.join(ROOT, "web", "tools", "run_fragment.mjs"), "--frag", frag, "--size",
                        f"{size}x{size}", "--uniforms", json.dumps(uniforms), "--out", gpu_path], check=True)
        subprocess.run([proctex, "bake", texture, "--size", f"{size}x{size}", "--spp", "1", "-o", cpu_path],
                       check=True, capture_output=True)
        gpu = np.clip(np.fromfile(gpu_path, dtype="<f4").reshape(size, size, 4), 0, 1)
        cpu = np.clip(np.load(cpu_path).reshape(size, size, 4), 0, 1)
    difference = np.abs(gpu - cpu) * 255
    both = np.concatenate([gpu, np.ones((size, 8, 4)), cpu], axis=1)[:, :, :3]
    Image.fromarray((both * 255 + 0.5).astype(np.uint8)).save(out + ".tmp.png")
    os.replace(out + ".tmp.png", out)
    print(f"mean {difference.mean():.3f}/255, max {difference.max():.2f}/255")


if __name__ == "__main__":
    main()
