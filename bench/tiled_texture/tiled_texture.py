"""Whole against tiled image textures: time and peak memory of maketx and bakes (bench/tiled_texture/run)."""
import os
import subprocess
import sys
import tempfile
import time

proctex, root = sys.argv[1], sys.argv[2]
marble = os.path.join(root, "examples", "textures", "marble.ptl")

# uv in [0, 1] seen whole (the bake's pixels each cover several texels: levels 2 and 3), or a
# 1/16 corner of it at about one texel per pixel (level 0, a few of its tiles).
VIEW = """uniform sampler2D image;
uniform float Zoom = 1.0;
varying vec2 uv;
void main() {{ gl_FragColor = vec4(texture(image, uv * Zoom).rgb, 1.0); }}
"""


def run(args, env=None):
    """Seconds and peak resident MiB of one command."""
    start = time.perf_counter()
    child = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    _, status, usage = os.wait4(child.pid, 0)
    seconds = time.perf_counter() - start
    err = child.stderr.read().decode()
    if status != 0:
        raise SystemExit(f"{' '.join(args)} failed: {err}")
    return seconds, usage.ru_maxrss / 1024.0


with tempfile.TemporaryDirectory(dir=os.environ.get("TMPDIR", "/tmp")) as tmp:
    view = os.path.join(tmp, "view.ptl")
    with open(view, "w") as f:
        f.write(VIEW.format())
    env = dict(os.environ, PROCTEX_TEXTURE_CACHE_MB="256")
    print("cache: 256 MiB; bakes 2048x2048, 1 spp\n")
    for side in (8192, 12000):
        source = os.path.join(tmp, f"marble_{side}.png")
        tiled = os.path.join(tmp, f"marble_{side}.exr")
        run([proctex, "bake", marble, "--size", f"{side}x{side}", "-o", source])
        print(f"{side}x{side} RGB PNG ({os.path.getsize(source) / 2**20:.0f} MiB on disk)")
        s, mib = run([proctex, "maketx", source, "-o", tiled])
        print(f"  maketx: {s:6.2f} s, peak {mib:7.0f} MiB; tiled texture {os.path.getsize(tiled) / 2**20:.0f} MiB on disk")
        for zoom, what in (("1.0", "all of it"), ("0.0625", "a 1/16 corner")):
            out = os.path.join(tmp, "out.png")
            row = f"  bake seeing {what:14}"
            tiled_s, tiled_mib = run([proctex, "bake", view, "--size", "2048x2048", "--set", f"image={tiled}",
                                      "--set", f"Zoom={zoom}", "-o", out], env)
            try:
                whole_s, whole_mib = run([proctex, "bake", view, "--size", "2048x2048", "--set", f"image={source}",
                                          "--set", f"Zoom={zoom}", "-o", out], env)
                row += (f" whole {whole_s:6.2f} s {whole_mib:7.0f} MiB | tiled {tiled_s:6.2f} s {tiled_mib:7.0f} MiB"
                        f" | tiled/whole: time {tiled_s / whole_s:4.2f}x, memory {tiled_mib / whole_mib:4.2f}x")
            except SystemExit as e:
                message = str(e)
                reason = message[message.find("it is too large"):].splitlines()[0]
                row += f" whole: refused | tiled {tiled_s:6.2f} s {tiled_mib:7.0f} MiB\n    (whole: {reason})"
            print(row)
