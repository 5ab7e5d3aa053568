#!/usr/bin/python3
"""Every texture of the library as GLSL, checked two ways.

  validate PROCTEX TEXTURES   each texture's shader for each target passes glslangValidator
  pixels PROCTEX TEXTURES     each texture rendered by headless Chromium (WebGL2 on SwiftShader)
                              agrees with `proctex bake` of it: mean error under 1/255 and
                              99.9% of pixels within 4/255 (colours clamped to [0, 1] first)

Textures that cannot run on a GPU must be refused with a clear error (EXPECTED_REFUSALS), and
any other refusal fails. Pixel agreement is checked at 1 sample per pixel, the GPU's.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
RUN_FRAGMENT = os.path.join(ROOT, "web", "tools", "run_fragment.mjs")
TARGETS = ["webgl2", "glsl330", "shadertoy"]
# Textures whose inputs only a mesh supplies; the message is what the user sees.
EXPECTED_REFUSALS = {
    "rd_spots.ptl": "surface field",
    "surface_colour.ptl": "surface field",
    # Curvature inputs: proctex render computes them from the surface.
    "crevice_moss.ptl": "surface field 'curvature'",
    "principal_streaks.ptl": "surface field 'principal_dir'",
    "geodesic_rings.ptl": "surface field 'geodesic'",
    "rust_spread.ptl": "surface field 'geodesic'",
}
SIZE = 64
# Images the library's image textures are shown with, on the CPU (--set) and the GPU alike.
IMAGES = {"image_wrap.ptl": [{"name": "image", "file": os.path.join(ROOT, "examples", "exemplars", "bricks.png")}]}
# Textures whose filter widths come from fwidth() along sharp edges. The VM takes fine
# derivatives (each row and column of a 2x2 quad its own difference, vm/detail/scalar_ops.h);
# WebGL2 has no dFdxFine, and SwiftShader, like many GPUs, takes coarse ones (one difference per
# quad), so these textures differ where an edge crosses a quad. Measured on SwiftShader at 64x64:
# bozo mean 0.39/255 with 93.9% within 4/255, cells 1.35/255 and 78.4%, stars 0.46/255 and
# 90.6%. They are held to these looser bounds instead: (mean, fraction within 4/255).
COARSE_DERIVATIVE_BOUNDS = {
    "bozo.ptl": (0.6, 0.90),
    "cells.ptl": (1.8, 0.72),
    "stars.ptl": (0.7, 0.86),
}

# A Shadertoy shader is a body without a version or main; this is what Shadertoy wraps it in.
SHADERTOY_PRELUDE = """#version 300 es
precision highp float;
precision highp int;
uniform vec3 iResolution;
uniform float iTime;
out vec4 ptl_shadertoy_out;
"""
SHADERTOY_MAIN = "\nvoid main() { mainImage(ptl_shadertoy_out, gl_FragCoord.xy); }\n"


def gallery_settings(textures):
    """--set options per texture file, from the gallery list (the first line naming it)."""
    settings = {}
    with open(os.path.join(textures, "gallery.txt")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            name, texture, _caption, options = [c.strip() for c in line.split("|")]
            words = options.split()
            sets = [words[i + 1] for i, w in enumerate(words) if w == "--set"]
            settings.setdefault(texture, sets)
    return settings


def glsl(proctex, path, target, extra=()):
    return subprocess.run([proctex, "glsl", path, "--target", target, *extra],
                          capture_output=True, text=True)


def library(textures):
    return sorted(f for f in os.listdir(textures) if f.endswith(".ptl"))


# Refusals for one target only: Shadertoy takes images only as iChannel0-3.
EXPECTED_TARGET_REFUSALS = {
    ("image_wrap.ptl", "shadertoy"): "Shadertoy binds images only as iChannel0 to iChannel3",
}


def refused(name, result, target=None):
    """True when the texture is an expected refusal and was refused as expected."""
    want = EXPECTED_REFUSALS.get(name) or EXPECTED_TARGET_REFUSALS.get((name, target))
    if want is None:
        return False
    if result.returncode != 1 or want not in result.stderr:
        raise AssertionError(f"{name}: expected a refusal mentioning '{want}', got status "
                             f"{result.returncode}: {result.stderr}")
    return True


def validate(proctex, textures):
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in library(textures):
            for target in TARGETS:
                result = glsl(proctex, os.path.join(textures, name), target)
                if refused(name, result, target):
                    continue
                if result.returncode != 0:
                    failures.append(f"{name} [{target}]: proctex glsl failed: {result.stderr}")
                    continue
                source = result.stdout
                if target == "shadertoy":
                    source = SHADERTOY_PRELUDE + source + SHADERTOY_MAIN
                path = os.path.join(tmp, f"{name}.{target}.frag")
                with open(path, "w") as f:
                    f.write(source)
                check = subprocess.run(["glslangValidator", path], capture_output=True, text=True)
                if check.returncode != 0:
                    failures.append(f"{name} [{target}]: glslangValidator:\n{check.stdout}{check.stderr}")
                else:
                    print(f"ok {name} [{target}]")
    return failures


def uniforms_for(meta, sets):
    """The JSON uniforms for the harness: defaults, overridden by --set NAME=VALUES."""
    values = {u["name"]: u["default"] for u in meta["uniforms"]}
    for s in sets:
        name, value = s.split("=", 1)
        numbers = [float(v) for v in value.split(",")]
        values[name] = numbers[0] if len(numbers) == 1 else numbers
    return {k: (v if isinstance(v, list) else [v]) for k, v in values.items()}


def pixels(proctex, textures):
    failures = []
    settings = gallery_settings(textures)
    with tempfile.TemporaryDirectory() as tmp:
        for name in library(textures):
            path = os.path.join(textures, name)
            meta_run = glsl(proctex, path, "webgl2", ["--json"])
            if refused(name, meta_run):
                continue
            if meta_run.returncode != 0:
                failures.append(f"{name}: proctex glsl --json failed: {meta_run.stderr}")
                continue
            meta = json.loads(meta_run.stdout)
            frag = os.path.join(tmp, name + ".frag")
            with open(frag, "w") as f:
                f.write(meta["glsl"])
            sets = settings.get(name, [])
            cpu_path = os.path.join(tmp, name + ".npy")
            bake = [proctex, "bake", path, "-o", cpu_path, "--size", f"{SIZE}x{SIZE}", "--spp", "1"]
            for s in sets:
                bake += ["--set", s]
            for image in IMAGES.get(name, []):
                bake += ["--set", f"{image['name']}={image['file']}"]
            subprocess.run(bake, check=True, capture_output=True)
            gpu_path = os.path.join(tmp, name + ".f32")
            run = subprocess.run(["node", RUN_FRAGMENT, "--frag", frag, "--size", f"{SIZE}x{SIZE}",
                                  "--uniforms", json.dumps(uniforms_for(meta, sets)),
                                  "--textures", json.dumps(IMAGES.get(name, [])), "--out", gpu_path],
                                 capture_output=True, text=True)
            if run.returncode != 0:
                failures.append(f"{name}: the browser could not run the shader:\n{run.stderr}")
                continue
            cpu = np.clip(np.load(cpu_path).astype(np.float64).reshape(SIZE, SIZE, 4), 0, 1)
            gpu = np.clip(np.fromfile(gpu_path, dtype="<f4").astype(np.float64).reshape(SIZE, SIZE, 4), 0, 1)
            error = np.abs(cpu - gpu).max(axis=2) * 255.0
            mean = float(np.abs(cpu - gpu).mean() * 255.0)
            within = float((error <= 4.0).mean())
            line = f"{name}: mean error {mean:.4f}/255, {100 * within:.3f}% of pixels within 4/255, max {error.max():.2f}/255"
            bound_mean, bound_within = COARSE_DERIVATIVE_BOUNDS.get(name, (1.0, 0.999))
            print(line + ("" if name not in COARSE_DERIVATIVE_BOUNDS else " (coarse derivatives)"))
            if not (mean < bound_mean and within >= bound_within):
                failures.append(line)
    return failures


def main():
    mode, proctex, textures = sys.argv[1:4]
    if mode == "pixels" and not shutil.which("node"):
        print("node is missing: scripts/setup installs it")
        return 1
    failures = validate(proctex, textures) if mode == "validate" else pixels(proctex, textures)
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
