#!/usr/bin/python3
"""A short tour of proctex from Python, cell by cell as in a notebook.

Run from the repository after scripts/setup:
    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/tutorial.py
It writes tutorial_*.png into the current directory (with Pillow, python3-pil).
"""
import os

import numpy as np
from PIL import Image

import proctex

# %% Noise over a grid: an (h, w) float32 array, row 0 at the top, as `proctex noise` samples
# the image plane. frequency is the number of lattice cells across the width.
clouds = proctex.noise.grid((256, 384), fractal="fbm", frequency=4, octaves=6, seed=1)
print("fbm grid", clouds.shape, clouds.dtype, "range", clouds.min(), clouds.max())


def save(name, gray_or_rgba):
    a = np.clip(gray_or_rgba, 0, 1)
    if a.ndim == 3:
        a = a[:, :, :3]
    Image.fromarray((a * 255 + 0.5).astype(np.uint8)).save(name)


save("tutorial_clouds.png", 0.5 + 0.5 * clouds)

# %% A tileable tile: one period across the grid, so np.tile shows no seams.
tile = proctex.noise.grid((128, 128), type="simplex", fractal="fbm", frequency=4, lacunarity=2, tileable=True)
save("tutorial_tiled.png", 0.5 + 0.5 * np.tile(tile, (2, 2)))

# %% Noise at your own points, with its analytic gradient (the seed's DNoise).
points = np.random.default_rng(0).uniform(0, 10, (5, 3)).astype(np.float32)
values, gradients = proctex.noise.points(points, gradient=True)
print("noise at 5 points", values, "\ngradients\n", gradients)

# %% Porting code written for the `noise` package: pnoise3 is Perlin's improved noise, the same
# values for one octave, and it takes arrays.
print("pnoise3(3.14, 42, 7) =", float(proctex.noise.pnoise3(3.14, 42, 7)))

# %% A PTL texture: compile once, set uniforms by name, bake to an (h, w, 4) RGBA array.
textures = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "textures")
marble = proctex.Texture(os.path.join(textures, "marble.ptl"), Frequency=4)
print("marble's uniforms:", marble.uniforms)
save("tutorial_marble.png", marble.bake((384, 256), spp=2))

# %% Or write the texture inline; errors come back with their line and column.
try:
    proctex.Texture("void main() {\n  gl_FragColor = vec4(brightness);\n}\n", name="mine.ptl")
except proctex.CompileError as error:
    print("compile error:", error.diagnostics[0])

# %% Evaluate a texture at points (a mesh's vertices, say), with normals and uv if you have them.
rings = proctex.Texture("""
uniform float Rings = 8.0;
varying vec3 P;
void main() {
    float r = fract(length(P.xy) * Rings);
    gl_FragColor = vec4(vec3(smoothstep(0.4, 0.6, r)), 1.0);
}
""")
print("rings at 3 points:\n", rings.evaluate(np.array([[0, 0, 0], [0.05, 0, 0], [0.1, 0, 0]], np.float32)))

# %% Reaction-diffusion (Turk 1991): the chemicals after the run, one float32 array each.
spots = proctex.rd.run(model="turing", size=(192, 128), seed=3)
print(spots)  # proctex.rd.Chemicals(turing; a: (128, 192), b: (128, 192))
b = spots["b"]
save("tutorial_spots.png", (b - b.min()) / (b.max() - b.min()))

# %% The same on a mesh's surface: one value per cell, with the cells' positions and normals.
bunny = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "meshes", "bunny_res4.ply")
on_bunny = proctex.rd.run(model="turing", mesh=bunny, cells=2000, seed=3)
print("spots on the bunny:", on_bunny["b"].shape, "cells at", on_bunny.positions.shape)

# %% Render a texture on an object (or a whole scene file) to a linear RGB array; display=True
# gives the PNG's colours (exposure, tone map, sRGB).
torus = proctex.render(marble, object="torus", size=(256, 192), spp=2, display=True)
save("tutorial_torus.png", torus)

# %% Texture synthesis: more of an exemplar (a file, or an array of your own), with the map of
# which exemplar pixel each output pixel copies, for companion maps (height, roughness).
exemplars = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "exemplars")
stone, where = proctex.synth(os.path.join(exemplars, "stone.png"), (192, 128), seed=2, coords=True)
save("tutorial_stone.png", stone)
print("synthesised", stone.shape, "from exemplar pixels like", where[0, 0])
