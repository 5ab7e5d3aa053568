#!/usr/bin/python3
"""Shaders as people paste them (examples/shaders): each rendered by headless Chromium (WebGL2
on SwiftShader) as its own tool runs it, and by `proctex bake` of the unchanged file at the same
size; at least 95% of pixels must agree within 8/255 (colours clamped to [0, 1] and rounded to
8 bits, as both show them). Shaders marked sine-hash depend on how a GPU rounds sin() of huge
arguments, where GPUs differ among themselves; their agreement is printed, not required.

  pasted_shaders_test.py PROCTEX
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PASTED = os.path.join(ROOT, "examples", "shaders")
RUN_PASTED = os.path.join(ROOT, "web", "tools", "run_pasted.mjs")
WIDTH, HEIGHT = 80, 48  # not square, so that a swapped axis shows
REQUIRED = 0.95


def meta_of(path):
    """The `// tool: ...; time: ...` line as a dict."""
    for line in open(path).read().splitlines()[:2]:
        m = re.match(r"\s*//\s*tool:\s*(.*)", line)
        if m:
            fields = {}
            for part in ("tool: " + m.group(1)).split(";"):
                key, _, value = part.partition(":")
                fields[key.strip()] = value.strip()
            return fields
    raise SystemExit(f"{path}: no '// tool:' line")


def main():
    proctex = sys.argv[1]
    if not shutil.which("node"):
        print("node is missing: scripts/setup installs it")
        return 1
    names = sorted(n for n in os.listdir(PASTED) if n.endswith((".frag", ".glsl")))
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        jobs = []
        for name in names:
            path = os.path.join(PASTED, name)
            meta = meta_of(path)
            args = [proctex, "bake", path, "--size", f"{WIDTH}x{HEIGHT}", "--time", meta.get("time", "0"),
                    "-o", os.path.join(tmp, name + ".npy")]
            if "mouse" in meta:
                args += ["--mouse", meta["mouse"]]
            textures = []  # "NAME=FILE[:WRAP] NAME=..." relative to the shader
            for binding in meta.get("textures", "").split():
                sampler, _, file = binding.partition("=")
                file, _, wrap = file.partition(":")
                file = os.path.normpath(os.path.join(PASTED, file))
                args += ["--set", f"{sampler}={file}" + (f":{wrap}" if wrap else "")]
                textures.append({"name": sampler, "file": file, "wrap": wrap or "repeat"})
            run = subprocess.run(args, capture_output=True, text=True)
            if run.returncode != 0:
                failures.append(f"{name}: proctex bake failed:\n{run.stderr}")
                continue
            mouse = [float(v) for v in meta["mouse"].split(",")] if "mouse" in meta else [0, 0]
            jobs.append({"name": name, "source": open(path).read(), "tool": meta["tool"], "width": WIDTH,
                         "height": HEIGHT, "time": float(meta.get("time", "0")), "mouse": mouse,
                         "textures": textures})
        with open(os.path.join(tmp, "jobs.json"), "w") as f:
            json.dump(jobs, f)
        subprocess.run(["node", RUN_PASTED, os.path.join(tmp, "jobs.json"), tmp], check=True)
        for job in jobs:
            name = job["name"]
            error = os.path.join(tmp, name + ".error")
            if os.path.exists(error):
                failures.append(f"{name}: the browser refuses it: {open(error).read()}")
                continue
            gpu = np.fromfile(os.path.join(tmp, name + ".f32"), dtype=np.float32).reshape(HEIGHT, WIDTH, 4)
            cpu = np.load(os.path.join(tmp, name + ".npy")).reshape(HEIGHT, WIDTH, 4)
            eight_bit = lambda a: np.round(np.clip(np.nan_to_num(a[..., :3], nan=0.0), 0, 1) * 255)
            diff = np.abs(eight_bit(gpu) - eight_bit(cpu)).max(axis=2)
            if os.environ.get("PASTED_KEEP"):
                np.save(os.path.join(os.environ["PASTED_KEEP"], name + ".gpu.npy"), gpu)
                np.save(os.path.join(os.environ["PASTED_KEEP"], name + ".cpu.npy"), cpu)
            within = float((diff <= 8).mean())
            colours = len(np.unique(eight_bit(cpu).reshape(-1, 3), axis=0))
            if colours < 3:
                failures.append(f"{name}: proctex's picture has only {colours} colours: not the shader's picture")
            sine_hash = "sine-hash" in meta_of(os.path.join(PASTED, name))
            print(f"{name}: {100 * within:.1f}% of pixels within 8/255, largest difference {diff.max():.0f}/255"
                  + (" (sine hash: not required)" if sine_hash else ""))
            if within < REQUIRED and not sine_hash:
                failures.append(f"{name}: only {100 * within:.1f}% of pixels within 8/255 (need {100 * REQUIRED:.0f}%)")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
