"""Curvature and geodesic inputs: preprocessing and render overhead (bench/surface_inputs/run)."""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

build, root = sys.argv[1], sys.argv[2]
proctex = os.path.join(build, "cli", "proctex")

TEXTURES = {
    "plain": "varying vec3 P;\nvoid main() { gl_FragColor = vec4(0.5 + 0.5 * fbm(P * 4.0, 4.0), 0.6, 0.5, 1.0); }\n",
    "curvature": "in float curvature;\nin vec3 principal_dir;\nvarying vec3 P;\nvoid main() { gl_FragColor = vec4(0.5 + 0.5 * fbm(P * 4.0, 4.0), 0.5 + 0.1 * curvature, abs(principal_dir.x), 1.0); }\n",
    "geodesic": "in float geodesic;\nvarying vec3 P;\nvoid main() { gl_FragColor = vec4(0.5 + 0.5 * fbm(P * 4.0, 4.0), fract(geodesic * 4.0), 0.5, 1.0); }\n",
}


def bumpy_torus(path, n=224):
    """An n x n torus with noise-like bumps: 2 n^2 triangles, as binary PLY."""
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, n, endpoint=False), np.linspace(0, 2 * np.pi, n, endpoint=False), indexing="ij")
    r = 0.35 + 0.03 * np.sin(7 * u) * np.cos(5 * v) + 0.015 * np.sin(23 * u + 11 * v)
    x, y, z = (1 + r * np.cos(v)) * np.cos(u), r * np.sin(v), (1 + r * np.cos(v)) * np.sin(u)
    verts = np.stack([x, y, z], -1).reshape(-1, 3).astype("<f4")
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a, b, c, d = i * n + j, i * n + (j + 1) % n, ((i + 1) % n) * n + (j + 1) % n, ((i + 1) % n) * n + j
    faces = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    with open(path, "wb") as f:
        f.write(f"ply\nformat binary_little_endian 1.0\nelement vertex {len(verts)}\nproperty float x\nproperty float y\n"
                f"property float z\nelement face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n".encode())
        f.write(verts.tobytes())
        rows = np.empty(len(faces), dtype=[("n", "u1"), ("v", "<i4", 3)])
        rows["n"], rows["v"] = 3, faces
        f.write(rows.tobytes())
    return len(faces)


def median_seconds(args, runs=5):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(args, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


with tempfile.TemporaryDirectory() as tmp:
    mesh = os.path.join(tmp, "torus.ply")
    triangles = bumpy_torus(mesh)
    kernels = json.loads(subprocess.run([os.path.join(build, "bench", "surface_inputs_bench"), mesh], check=True,
                                        capture_output=True, text=True).stdout)
    print(f"mesh: {kernels['vertices']} vertices, {kernels['triangles']} triangles")
    print(f"  vertex_curvature: {kernels['curvature_s']:.3f} s (averaged over 0.05: {kernels['curvature_scale_0.05_s']:.3f} s)")
    print(f"  geodesic_distance: {kernels['geodesic_1_source_s']:.3f} s from 1 source, {kernels['geodesic_8_sources_s']:.3f} s from 8")
    times = {}
    for name, source in TEXTURES.items():
        path = os.path.join(tmp, name + ".ptl")
        with open(path, "w") as f:
            f.write(source)
        args = [proctex, "render", path, "--object", mesh, "--size", "512x512", "-o", os.path.join(tmp, name + ".png")]
        if name == "geodesic":
            args += ["--geodesic-from", "1.35,0,0"]
        times[name] = median_seconds(args)
    print("proctex render --size 512x512 of the mesh, median of 5 (end to end, loading included):")
    for name, seconds in times.items():
        print(f"  {name:10} {seconds:6.3f} s  {seconds / times['plain']:5.2f}x the plain texture")
