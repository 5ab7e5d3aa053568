#!/usr/bin/env bash
# Other programs read what proctex writes: Pillow opens its PNGs (encoded by proctex itself, in
# parallel strips) and OpenImageIO's Python module its EXRs (every compression), and both hold
# exactly the values of the same bake written as .npy (PNG: quantised to 8 bits as proctex does).
# Usage: readers_test.sh PATH_TO_PROCTEX EXAMPLES_DIR
set -u
proctex=$1
examples=$2
source "$(dirname "$0")/lib.sh"
python=/usr/bin/python3

# 600x500 RGBA is 1.2 MB of filtered rows: five strips, so the joins between them are read too.
"$proctex" bake "$examples/textures/marble.ptl" --size 600x500 --threads 2 -o "$dir/m.npy" 2>/dev/null || fail "bake .npy"
"$proctex" bake "$examples/textures/marble.ptl" --size 600x500 --threads 2 -o "$dir/m.png" 2>/dev/null || fail "bake .png"
for c in zip none rle zips piz; do
  "$proctex" bake "$examples/textures/marble.ptl" --size 600x500 --threads 2 --compression $c -o "$dir/m_$c.exr" 2>/dev/null ||
    fail "bake .exr --compression $c"
done
"$proctex" noise --type gradient --size 333x257 -o "$dir/n.npy" 2>/dev/null || fail "noise .npy"
"$proctex" noise --type gradient --size 333x257 -o "$dir/n.png" 2>/dev/null || fail "noise .png"

"$python" - "$dir" <<'EOF2' || fail "another reader disagrees"
import sys
import numpy as np
from PIL import Image
import OpenImageIO as oiio

d = sys.argv[1]

def quantised(values):
    """proctex's 8-bit quantiser: 255 v (v clamped to [0, 1], NaN as 0) rounded half away from zero."""
    v = np.nan_to_num(values.astype(np.float32), nan=0.0)
    x = np.float32(255) * np.clip(v, np.float32(0), np.float32(1))
    whole = np.trunc(x)
    return (whole + (x - whole >= np.float32(0.5))).astype(np.uint8)

problems = []
bake = np.load(f"{d}/m.npy")
with Image.open(f"{d}/m.png") as png:
    if png.mode != "RGBA" or png.size != (600, 500):
        problems.append(f"m.png: Pillow reads {png.mode} {png.size}, want RGBA (600, 500)")
    else:
        got = np.asarray(png)
        want = quantised(bake)
        if not np.array_equal(got, want):
            problems.append(f"m.png: {np.count_nonzero(got != want)} samples differ from the bake")

noise = np.load(f"{d}/n.npy")
with Image.open(f"{d}/n.png") as png:
    got = np.asarray(png)
    # Signed noise is stored as 0.5 v + 0.5 in a PNG.
    want = quantised(np.float32(0.5) * noise.reshape(257, 333) + np.float32(0.5))
    if png.mode != "L" or not np.array_equal(got, want):
        problems.append(f"n.png: Pillow reads {png.mode} {got.shape}; {np.count_nonzero(got != want) if got.shape == want.shape else 'all'} samples differ")

for c in ["zip", "none", "rle", "zips", "piz"]:
    path = f"{d}/m_{c}.exr"
    image = oiio.ImageInput.open(path)
    if image is None:
        problems.append(f"{path}: OpenImageIO cannot open it: {oiio.geterror()}")
        continue
    spec = image.spec()
    pixels = image.read_image(oiio.FLOAT)
    image.close()
    names = list(spec.channelnames)
    if spec.get_string_attribute("compression") != c or sorted(names) != ["A", "B", "G", "R"]:
        problems.append(f"{path}: compression {spec.get_string_attribute('compression')}, channels {names}")
        continue
    order = [names.index(n) for n in "RGBA"]
    if not np.array_equal(pixels[:, :, order], bake):
        problems.append(f"{path}: the pixels differ from the bake")

for p in problems:
    print(p)
sys.exit(1 if problems else 0)
EOF2

[ "$failures" -eq 0 ] || exit 1
echo "readers: all passed"
